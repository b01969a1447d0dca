#include "particles/driver.hpp"

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <limits>

#include "common/cli.hpp"
#include "common/interrupt.hpp"
#include "common/output.hpp"
#include "particles/advance.hpp"
#include "particles/run_checkpoint.hpp"
#include "particles/run_output.hpp"
#include "particles/simulation.hpp"
#include "particles/thread_tuner.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace geo::particles {

namespace {

using Clock = RunOutput::Clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Whether the body is at rest by the schedule's criteria (`ke_max`: the max KE of the rows).
bool at_rest(const Simulation& sim, const Rest& rest, double& ke_max) {
  const double ke = sim.kinetic_energy();
  ke_max = std::max(ke_max, ke);
  if (!rest.on() || !(sim.time() >= rest.after)) return false;
  return (rest.max_speed > 0.0 && sim.max_body_speed() < rest.max_speed) ||
         (rest.ke_ratio > 0.0 && ke_max > 0.0 && ke < rest.ke_ratio * ke_max);
}

}  // namespace

RunSummary run_particles(const RunFile& run, const std::string& out_dir, bool quiet, bool resume) {
  const auto t_start = Clock::now();
  const Numerics& cfg = run.numerics;
  const Schedule& sc = run.schedule;
#ifdef _OPENMP
  if (cfg.options.threads > 0) omp_set_num_threads(cfg.options.threads);
  const int threads = omp_get_max_threads();
#else
  const int threads = 1;
#endif
  Simulation sim(cfg, run.problem);
  // "auto": 1 or all threads, whichever steps faster on the machine as it is (only where the
  // loops run in parallel at all).
  ThreadTuner tuner(cfg.options.threads < 0 && sim.parallel() ? threads : 1);
  auto last_step = Clock::now();
  const auto tune = [&] {
    if (!tuner.active()) return;
    const auto now = Clock::now();
    tuner.record(std::chrono::duration<double>(now - last_step).count());
    last_step = now;
#ifdef _OPENMP
    omp_set_num_threads(tuner.threads());
#endif
  };
#ifdef _OPENMP
  if (tuner.active()) omp_set_num_threads(tuner.threads());
#endif
  const problem::Progress& progress = sim.problem().progress;
  const std::unique_ptr<Observer> observer = run.observer(run, sim);
  RunOutput out(run, *observer, out_dir, threads, t_start);
  RunStats stats;
  stats.initial = sim.diagnostics();
  stats.dt0 = sim.stable_dt();
  stats.dt_min = std::numeric_limits<double>::infinity();
  stats.cond_max = stats.initial.cond_max;
  stats.status = "running";
  stats.ended_by = "time";

  RunCheckpoint ckpt(run, out_dir);
  EventState ev;
  const InterruptGuard interrupt_guard;
  if (resume) {
    ckpt.load(sim, out, ev, stats);
    out.write_history();  // the rows after the checkpoint are dropped
    out.write_meta(sim, stats, "");
    if (!quiet)
      std::fprintf(stderr, "particles: resumed at %s = %s (step %ld)\n", progress.name.c_str(),
                   format_double(progress.at(sim.time())).c_str(), sim.steps());
  } else {
    out.add_row(sim);
    out.write_history();
    out.snapshot(sim);
    out.write_meta(sim, stats, "");
  }

  // Events in the progress variable s = progress.at(t): history rows at sgn k every,
  // snapshots, the end; each is reached at t = s / scale.
  const double s_end = sc.end;
  const double sgn = s_end > 0 ? 1.0 : -1.0;
  const double tol = 1e-12 * std::abs(s_end);
  const long n_rows = static_cast<long>(std::floor(std::abs(s_end) / sc.every + 1e-9));
  const std::vector<double>& snaps = sc.snapshots;
  long& next_row = ev.next_row;
  std::size_t& next_snap = ev.next_snap;
  if (!resume)
    while (next_snap < snaps.size() && std::abs(snaps[next_snap]) <= 0.0) ++next_snap;
  double& ke_max = ev.ke_max;
  auto last_flush = Clock::now();
  double& next_progress = ev.next_progress;
  // Between two steps: the test hook, a checkpoint when due, and on SIGTERM / SIGINT a last
  // one; false then (the run ends as interrupted).
  int interrupted = 0;
  const auto checkpoint_point = [&] {
    ckpt.test_hook(sim.steps());
    interrupted = InterruptGuard::received();
    if (interrupted != 0 || ckpt.due(sim.steps())) ckpt.save(sim, out, ev, stats);
    return interrupted == 0;
  };
  bool ok = true;
  std::string reason;
  while (true) {
    const double s_row = next_row <= n_rows ? sgn * next_row * sc.every : s_end;
    double s_target = std::abs(s_row) < std::abs(s_end) ? s_row : s_end;
    if (next_snap < snaps.size() && std::abs(snaps[next_snap]) < std::abs(s_target))
      s_target = snaps[next_snap];
    ok = advance_to(
        sim, s_target / progress.scale, cfg.max_steps,
        [&] { return progress.name + " = " + format_double(progress.at(sim.time())); }, reason,
        [&] {
          tune();
          stats.threads = {tuner.active(), threads, tuner.steps_on_max(), tuner.steps_on_one(),
                           tuner.probes()};
          stats.dt_min = std::min(stats.dt_min, sim.last_dt());
          stats.dt_max = std::max(stats.dt_max, sim.last_dt());
          if (cfg.method != Method::ssph) return;
          if (!observer->cond_over_run()) {
            stats.fallback_steps += sim.n_fallback();
            return;
          }
          const Diagnostics d = sim.diagnostics();
          if (std::isfinite(d.cond_max)) stats.cond_max = std::max(stats.cond_max, d.cond_max);
          stats.fallback_steps += d.n_fallback;
        },
        checkpoint_point);
    if (!ok) break;
    const double s = progress.at(sim.time());
    const bool is_row = next_row <= n_rows && std::abs(s - s_row) <= tol;
    const bool is_end = std::abs(s - s_end) <= tol;
    bool rest = false;
    if (is_row || is_end) {
      out.add_row(sim);
      if (is_row) ++next_row;
      rest = sc.rest.on() && at_rest(sim, sc.rest, ke_max);
      if (rest) stats.ended_by = "rest";
    }
    bool snap = false;
    while (next_snap < snaps.size() &&
           std::abs(snaps[next_snap]) <= std::abs(s) * (1 + sc.snapshot_rel) + sc.snapshot_abs) {
      ++next_snap;
      snap = true;
    }
    const bool done = is_end || rest;
    if (snap || done) {
      out.snapshot(sim);
      out.write_history();
      out.write_meta(sim, stats, "");
      last_flush = Clock::now();
    } else if (seconds_since(last_flush) > 5.0) {
      out.write_history();
      last_flush = Clock::now();
    }
    const double ptol = sc.progress_tolerance;
    if (std::abs(s) >= next_progress * std::abs(s_end) - ptol) {
      if (!quiet)
        std::fprintf(stderr, "particles: %s = %.4g (%ld steps, %.1f s)\n", progress.name.c_str(), s,
                     sim.steps(), seconds_since(t_start));
      while (next_progress * std::abs(s_end) <= std::abs(s) + ptol) next_progress += 0.1;
    }
    if (done || !checkpoint_point()) break;
  }
  if (interrupted != 0) {
    const char* name = interrupted == SIGINT ? "SIGINT" : "SIGTERM";
    out.write_history();
    stats.status = "interrupted";
    const std::string why = std::string("interrupted by ") + name + "; continue with --resume";
    out.write_meta(sim, stats, why);
    if (!quiet)
      std::fprintf(stderr,
                   "particles: interrupted by %s at %s = %s (step %ld); checkpoint %s written "
                   "(%.1f MB, %.2f s); continue with --resume\n",
                   name, progress.name.c_str(), format_double(progress.at(sim.time())).c_str(),
                   sim.steps(), ckpt.path().c_str(), ckpt.last_bytes() / 1e6, ckpt.save_seconds());
    RunSummary res;
    res.exit_code = kExitInterrupted;
    res.status = stats.status;
    res.reason = why;
    res.progress_reached = progress.at(sim.time());
    res.steps = sim.steps();
    res.wall_time = seconds_since(t_start);
    return res;
  }

  RunSummary res;
  if (ok) {
    res.status = "completed";
    res.exit_code = 0;
    res.ended_by = stats.ended_by;
  } else {
    res.status = "breakdown";
    res.exit_code = 2;
    res.reason = sim.breakdown().happened ? sim.breakdown().reason : reason;
    out.add_last_row(sim);
    try {
      out.snapshot(sim);
    } catch (const std::exception&) {
      // A snapshot of a broken state is a courtesy; the history and meta.json matter.
    }
  }
  out.write_history();
  observer->finish(sim, out_dir);
  res.progress_reached = progress.at(sim.time());
  res.steps = sim.steps();
  res.wall_time = seconds_since(t_start);
  stats.status = res.status;
  out.write_meta(sim, stats, res.reason);
  ckpt.remove();  // the run has ended: meta.json says how
  if (!quiet) {
    if (ok)
      std::fprintf(stderr, "particles: completed (%s), %s = %.6g, %ld steps, %.2f s\n",
                   res.ended_by.c_str(), progress.name.c_str(), res.progress_reached, res.steps,
                   res.wall_time);
    else
      std::fprintf(stderr, "particles: breakdown: %s\n", res.reason.c_str());
  }
  return res;
}

}  // namespace geo::particles
