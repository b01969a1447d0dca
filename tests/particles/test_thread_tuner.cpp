// The thread count chosen while a run runs (particles/thread_tuner.hpp, options.threads
// "auto"): the decision from timed steps, the probes' schedule, and results that do not depend
// on it (the executable with "auto" against one thread).
#include <catch2/catch.hpp>
#include <fstream>

#include "helpers.hpp"
#include "particles/thread_tuner.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

using geo::particles::ThreadTuner;
using namespace geo::particles::test;

namespace {

/// Feeds `steps` steps timed `t_max` [s] on the tuner's max threads and `t_one` on one.
void feed(ThreadTuner& tuner, int steps, double t_max, double t_one) {
  for (int k = 0; k < steps; ++k) tuner.record(tuner.threads() == 1 ? t_one : t_max);
}

}  // namespace

TEST_CASE("thread tuner: one thread only is inactive", "[threads]") {
  ThreadTuner t(1);
  CHECK_FALSE(t.active());
  feed(t, 100, 1.0, 1.0);
  CHECK(t.threads() == 1);
  CHECK(t.probes() == 0);
  CHECK(t.steps_on_max() + t.steps_on_one() == 0);
}

TEST_CASE("thread tuner: keeps all threads where they are faster, one where they collapse",
          "[threads]") {
  ThreadTuner::Settings s;  // probes of 1 + 8 steps per candidate, period 5 s
  {
    ThreadTuner t(2, s);
    CHECK(t.threads() == 2);  // the first probe starts on all threads
    feed(t, 9, 0.001, 0.0017);
    CHECK(t.threads() == 1);  // then times one
    feed(t, 9, 0.001, 0.0017);
    CHECK(t.threads() == 2);  // 1.7x faster: all threads
    feed(t, 100, 0.001, 0.0017);
    CHECK(t.threads() == 2);
    CHECK(t.probes() == 1);
    CHECK(t.steps_on_one() == 9);
    CHECK(t.steps_on_max() == 109);
  }
  {
    ThreadTuner t(2, s);  // another process keeps a core busy: 2 threads 0.47x
    feed(t, 18, 0.0036, 0.0017);
    CHECK(t.threads() == 1);
    feed(t, 100, 0.0036, 0.0017);
    CHECK(t.threads() == 1);
  }
  {
    ThreadTuner t(2, s);  // within the margin (5 %): one thread, kinder to a shared machine
    feed(t, 18, 0.00097, 0.001);
    CHECK(t.threads() == 1);
  }
}

TEST_CASE("thread tuner: the warm-up step after a switch is not timed", "[threads]") {
  ThreadTuner t(2);
  t.record(1.0);  // waking the threads: slow, ignored
  feed(t, 8, 0.001, 0.002);
  t.record(1.0);  // the first one-thread step: ignored too
  feed(t, 8, 0.001, 0.002);
  CHECK(t.threads() == 2);
}

TEST_CASE("thread tuner: probes again after the period and at once when all threads slow down",
          "[threads]") {
  ThreadTuner::Settings s;
  s.period_s = 1.0;
  ThreadTuner t(4, s);
  feed(t, 18, 0.001, 0.0017);
  REQUIRE(t.threads() == 4);
  // 999 steps of 1 ms stay inside the period; the 1000th reaches it and starts a probe.
  feed(t, 999, 0.001, 0.0017);
  CHECK(t.probes() == 1);
  feed(t, 1, 0.001, 0.0017);
  CHECK(t.probes() == 2);
  CHECK(t.threads() == 4);
  feed(t, 18, 0.001, 0.0017);
  REQUIRE(t.threads() == 4);
  // Another process starts: all-thread steps take 3.5 ms. Eight of them (the window's median)
  // trigger a probe long before the period, and the probe picks one thread.
  feed(t, 7, 0.0035, 0.0017);
  CHECK(t.probes() == 2);
  feed(t, 1, 0.0035, 0.0017);
  CHECK(t.probes() == 3);
  feed(t, 18, 0.0035, 0.0017);
  CHECK(t.threads() == 1);
  // On one thread it looks again after the period and returns when the cores are free again.
  feed(t, 600, 0.001, 0.0017);
  CHECK(t.probes() == 4);
  feed(t, 18, 0.001, 0.0017);
  CHECK(t.threads() == 4);
}

#ifdef _OPENMP
TEST_CASE("threads \"auto\": the run's outputs equal a one-thread run's", "[threads][exe]") {
  if (omp_get_max_threads() < 2) return;  // nothing to choose from
  const std::string dir = temp_dir("threads_auto");
  // 50 x 50 free particles (the loops run in parallel from 2048 particles), ~60 steps: the
  // first probe runs 9 steps on all threads and 9 on one, so both are used.
  auto write = [&](const std::string& name, const std::string& threads) {
    const std::string path = dir + "/" + name + ".json";
    std::ofstream(path) << R"({
      "schema_version": 1, "title": "threads", "method": "ssph", "kernel": "cubic_spline",
      "h_over_dx": 1.2,
      "specimen": { "width": 5.0, "height": 5.0, "nx": 50, "ny": 50, "boundary_layers": 2 },
      "density": 1.0, "objective_rate": "green_naghdi",
      "material": ")" << GEO_SOURCE_DIR
                        << R"(/data/materials/elastic_table1.json",
      "loading": { "path": "simple_shear", "gamma": 0.01, "shear_rate": 0.1 },
      "time_step": { "cfl": 0.2 }, "output": { "every_gamma": 0.002, "snapshots": [0.01] },
      "options": { "threads": )"
                        << threads << "} }";
    return path;
  };
  const std::string one = write("one", "1"), any = write("auto", "\"auto\"");
  REQUIRE(run_particles_exe("\"" + one + "\" -o \"" + dir + "/one\" -q", dir + "/log1").code == 0);
  REQUIRE(run_particles_exe("\"" + any + "\" -o \"" + dir + "/auto\" -q", dir + "/log2").code == 0);
  CHECK(read_text(dir + "/one/history.csv") == read_text(dir + "/auto/history.csv"));
  CHECK(read_text(dir + "/one/particles_000001.vtp") ==
        read_text(dir + "/auto/particles_000001.vtp"));
  const geo::Json meta = geo::parse_json_text(read_text(dir + "/auto/meta.json"), "meta");
  REQUIRE(meta.contains("threads_auto"));
  INFO(meta["threads_auto"].dump());
  CHECK(meta["threads_auto"]["probes"].get<int>() >= 1);
  CHECK(meta["threads_auto"]["steps_on_max"].get<long>() >= 9);
  CHECK(meta["threads_auto"]["steps_on_one"].get<long>() >= 9);
  CHECK(meta["input"]["options"]["threads"] == "auto");
}
#endif
