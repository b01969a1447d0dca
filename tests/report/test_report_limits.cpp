// Hostile input through the report executable (issue 14): exact exit codes and JSON paths,
// an unknown quantity, and a plotting interpreter that never returns.
#include <catch2/catch.hpp>
#include <chrono>

#include "test_util.hpp"

using namespace geo::report::test;

namespace {

const char* kRun = R"({"method": "ssph", "specimen": {"width": 1, "height": 1, "nx": 4, "ny": 4},
  "material": {"model": "linear_elastic", "parameters": {"G": 10, "nu": 0.3}},
  "loading": {"path": "simple_shear", "gamma": 1.0}, "output": {"every_gamma": 0.05},
  "fake": {"scale_error": 0.01}})";

/// A one-run report; QUANT and LIMIT are replaced.
std::string report_text(const std::string& quantities, const std::string& limit = "0.5") {
  return R"({"title": "limits", "gamma_limits": [)" + limit + R"(],
    "runs": [{"name": "a", "program": "particles", "file": "runs/a.json"}],
    "comparisons": [{"name": "c", "reference": {"analytic": "green_naghdi"}, "runs": ["a"],
                     "quantities": )" +
         quantities + R"(}],
    "figures": [{"kind": "shear_curves", "name": "tau", "comparison": "c", "gamma_max": 1.0}]})";
}

void setup(const TempDir& t, const std::string& report) {
  fs::create_directories(t / "bin");
  fs::create_symlink(FAKE_RUN_EXE, t / "bin/particles");
  fs::create_symlink(FAKE_RUN_EXE, t / "bin/elementtest");
  write_file(t / "runs/a.json", kRun);
  write_file(t / "report.json", report);
}

CommandResult run(const TempDir& t, const std::string& env = "") {
  return run_command(env + " " + REPORT_EXE + " " + (t / "report.json") + " -o " + (t / "out") +
                         " --bin " + (t / "bin"),
                     t.path());
}

}  // namespace

TEST_CASE("report class 1 and 2: 1e999 and deep nesting are exit 1 with the path",
          "[report][exe]") {
  {
    TempDir t("lim_overflow");
    setup(t, report_text(R"(["sig_xy"])", "1e999"));
    const CommandResult r = run(t);
    INFO(r.err);
    CHECK(r.code == 1);
    CHECK_THAT(r.err, Catch::Contains("report.json: /gamma_limits/0: number overflow"));
  }
  {
    TempDir t("lim_deep");
    setup(t, report_text(std::string(100000, '[') + std::string(100000, ']')));
    const CommandResult r = run(t);
    INFO(r.err.substr(0, 1000));
    CHECK(r.code == 1);
    CHECK_THAT(r.err, Catch::Contains("report.json: /comparisons/0/quantities/0/0"));
    CHECK_THAT(r.err, Catch::Contains("nested deeper than 64"));
  }
}

TEST_CASE("report class 8: an unknown quantity is exit 1 with a hint (was all-NaN metrics)",
          "[report][exe]") {
  TempDir t("lim_quantity");
  setup(t, report_text(R"(["sig_xy", "sig_xyz"])"));
  const CommandResult r = run(t);
  INFO(r.err);
  CHECK(r.code == 1);
  CHECK_THAT(r.err, Catch::Contains("/comparisons/0/quantities/1: unknown quantity \"sig_xyz\""));
  CHECK_THAT(r.err, Catch::Contains("did you mean \"sig_xy\"?"));
  CHECK_FALSE(fs::exists(t / "out"));
}

TEST_CASE("report class 9: a plotting interpreter that never returns is timed out",
          "[report][exe]") {
  TempDir t("lim_plot");
  setup(t, report_text(R"(["sig_xy"])"));
  // A "python" that passes the matplotlib probe (-c) and hangs on the plot script (exec: the
  // report's SIGTERM reaches the sleeping process itself).
  write_file(t / "hang_python", "#!/bin/sh\n[ \"$1\" = -c ] && exit 0\nexec sleep 600\n");
  fs::permissions(t / "hang_python", fs::perms::owner_all);
  const auto t0 = std::chrono::steady_clock::now();
  const CommandResult r = run(t, "GEO_PYTHON=" + (t / "hang_python") + " GEO_PLOT_TIMEOUT_S=1");
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  INFO(r.out << r.err);
  CHECK(r.code == 0);
  CHECK(s < 60.0);
  CHECK(fs::is_regular_file(t / "out/report.md"));
  CHECK(fs::is_regular_file(t / "out/metrics.csv"));
  CHECK_THAT(r.out, Catch::Contains("plot_report.py stopped after 1 s"));
  CHECK_THAT(read_file(t / "out/report.md"),
             Catch::Contains("tau skipped:* plot_report.py did not"));
}
