#include "particles/run_output.hpp"

#include <cmath>
#include <filesystem>

#include "particles/checkpoint.hpp"
#include "particles/snapshot.hpp"

namespace geo::particles {

RunOutput::RunOutput(const RunFile& run, const Observer& observer, std::string dir, int threads,
                     Clock::time_point start)
    : run_(run),
      observer_(observer),
      dir_(std::move(dir)),
      threads_(threads),
      start_(start),
      history_(observer.columns()) {}

std::string RunOutput::path(const std::string& file) const {
  return (std::filesystem::path(dir_) / file).string();
}

double RunOutput::seconds() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

void RunOutput::add_last_row(const Simulation& sim) {
  const std::vector<double> row = observer_.row(sim);
  for (std::size_t i = 0; i < observer_.key_columns(); ++i)
    if (!std::isfinite(row[i])) return;
  history_.add_row(row);
}

void RunOutput::write_history() const { history_.write(path("history.csv")); }

void RunOutput::snapshot(const Simulation& sim) {
  const std::string name = snapshot_name(sim.steps());
  write_snapshot(sim, observer_.snapshot_fields(), path(name));
  list_snapshot(sim, sim.time(), name);
  pvd_.write(path("particles.pvd"));
}

void RunOutput::list_snapshot(const Simulation& sim, double time, const std::string& name) {
  pvd_.add(time, name);
  Json entry = {{"file", name}, {"time", time}};
  const problem::Progress& progress = sim.problem().progress;
  if (progress.name != "t") entry[progress.name] = progress.at(time);
  snapshots_.push_back(entry);
}

void RunOutput::save(checkpoint::Writer& w) const {
  w.section("history");
  w.u64(history_.header().size());
  w.f64s(history_.values());
  w.section("snapshots");
  w.u64(pvd_.size());
  for (const auto& [time, name] : pvd_.entries()) {
    w.f64(time);
    w.str(name);
  }
}

void RunOutput::restore(checkpoint::Reader& r, const Simulation& sim) {
  r.section("history");
  const std::size_t columns = r.u64();
  const std::vector<double> values = r.f64s();
  if (columns != history_.header().size() || history_.rows() != 0 ||
      (columns > 0 && values.size() % columns != 0))
    throw checkpoint::Error("history rows of another table");
  for (std::size_t k = 0; k + columns <= values.size() && columns > 0; k += columns)
    history_.add_row(std::vector<double>(values.begin() + k, values.begin() + k + columns));
  r.section("snapshots");
  const std::size_t n = r.u64();
  if (pvd_.size() != 0) throw checkpoint::Error("snapshots listed already");
  for (std::size_t i = 0; i < n; ++i) {
    const double time = r.f64();
    const std::string name = r.str();
    if (name.find('/') != std::string::npos) throw checkpoint::Error("bad snapshot name");
    list_snapshot(sim, time, name);
  }
  pvd_.write(path("particles.pvd"));
}

void RunOutput::write_meta(const Simulation& sim, const RunStats& stats,
                           const std::string& reason) const {
  const Numerics& cfg = run_.numerics;
  Json m;
  m["program"] = "particles";
  m["status"] = stats.status;
  if (!reason.empty()) m["reason"] = reason;
  m["time_reached"] = sim.time();
  m["steps"] = sim.steps();
  m["input_file"] = cfg.file;
  m["input"] = run_.resolved;
  m["title"] = cfg.title;
  m["build_info"] = build_info();
  m["conventions"] = conventions();
  const Diagnostics& d0 = stats.initial;
  m["particles"] = {{"dx", sim.dx()},
                    {"h", sim.h()},
                    {"support_radius", sim.kernel().support()},
                    {"neighbors_initial", {{"min", d0.neighbors_min}, {"max", d0.neighbors_max}}}};
  m["time_step"] = {{"initial", stats.dt0},
                    {"min", std::isfinite(stats.dt_min) ? stats.dt_min : stats.dt0},
                    {"max", stats.dt_max > 0 ? stats.dt_max : stats.dt0}};
  if (cfg.method == Method::ssph) m["ssph"] = {{"fallback_particle_steps", stats.fallback_steps}};
  const double wall = seconds();
  m["wall_time_s"] = wall;
  m["particle_steps_per_s"] =
      wall > 0 ? sim.n_free() * static_cast<double>(sim.steps()) / wall : 0.0;
  m["threads"] = threads_;
  if (stats.threads.tuned)
    m["threads_auto"] = {{"max", stats.threads.max},
                         {"steps_on_max", stats.threads.steps_max},
                         {"steps_on_one", stats.threads.steps_one},
                         {"probes", stats.threads.probes}};
  m["parallel_loops"] = sim.parallel();
  m["warnings"] = run_.warnings;
  m["outputs"] = {
      {"history", "history.csv"}, {"collection", "particles.pvd"}, {"snapshots", snapshots_}};
  observer_.meta(sim, stats, m);
  atomic_write(path("meta.json"), m.dump(2) + "\n");
}

}  // namespace geo::particles
