// The laboratory additions of the report (issue 12): the lab-data misfit on points with a known
// offset from a known curve, and a liquefaction study end to end with the real elementtest.
#include <catch2/catch.hpp>
#include <cmath>

#include "common/json_input.hpp"
#include "report/liquefaction.hpp"
#include "report/report_spec.hpp"
#include "test_util.hpp"

using namespace geo::report;
using namespace geo::report::test;

TEST_CASE("lab misfit: RMS and max of known offsets from a piecewise-linear model", "[report]") {
  TempDir t("lab_misfit");
  // Model: stage 1, q = 1000 eps_a on rows eps_a = 0, 0.01, ..., 0.1 (exactly linear, so the
  // interpolation is exact); measured points with offsets d = +3, -4, +1 kPa.
  write_file(t / "lab.csv", "eps_a,q\n0.015,18\n0.05,46\n0.095,96\n");
  write_file(t / "case.json", R"({"material": {"model": "linear_elastic",
    "parameters": {"G": 1, "nu": 0.3}}, "loading": [{"path": "triaxial_undrained",
    "eps_a": 0.1, "lab_data": "lab.csv"}]})");
  write_file(t / "report.json", R"({"runs": [{"name": "r", "program": "elementtest",
    "file": "case.json"}]})");
  const ReportSpec spec = read_report_spec(t / "report.json");
  REQUIRE(spec.runs.size() == 1);
  // report_spec made the lab file absolute.
  CHECK(spec.runs[0].input["loading"][0]["lab_data"] == t / "lab.csv");
  std::vector<double> stage, eps, q;
  for (int i = 0; i <= 10; ++i) {
    stage.push_back(i == 0 ? 0.0 : 1.0);
    eps.push_back(0.01 * i);
    q.push_back(10.0 * i);
  }
  RunOutcome o;
  o.name = "r";
  o.available = true;
  o.table = Table({"stage", "eps_a", "q"}, {stage, eps, q});
  o.meta = {{"input", spec.runs[0].input}};
  const std::map<std::string, RunOutcome> outcomes = {{"r", o}};
  const auto m = lab_misfits(spec, outcomes);
  REQUIRE(m.size() == 1);
  CHECK(m[0].quantity == "q");
  CHECK(m[0].points == 3);
  CHECK(m[0].rms == Approx(std::sqrt((9.0 + 16.0 + 1.0) / 3.0)).epsilon(1e-12));
  CHECK(m[0].max == Approx(4.0).epsilon(1e-12));
  CHECK(m[0].scale == 96.0);
}

#if defined(ELEMENTTEST_EXE)
TEST_CASE("liquefaction study with the real elementtest", "[report][exe][real]") {
  TempDir t("liquefaction");
  const std::string src = GEO_SOURCE_DIR;
  // Loose sand at CSR 0.15 (liquefies within a few cycles) and dense sand in simple shear at
  // CSR 0.1 limited to 3 cycles (not reached).
  const geo::Json report = {
      {"title", "liquefaction test"},
      {"runs",
       {{{"name", "loose"},
         {"program", "elementtest"},
         {"file", src + "/data/elementtest/case1_cyclic_triaxial.json"},
         {"set",
          {{"loading",
            {{{"path", "triaxial_undrained"},
              {"q", {88.29, -88.29}},
              {"cycles", 20},
              {"outputs", 16},
              {"stop", {{"da_eps_a", 0.05}}}}}}}}},
        {{"name", "dense"},
         {"program", "elementtest"},
         {"file", src + "/data/elementtest/case3_cyclic_simple_shear.json"},
         {"set",
          {{"loading",
            {{{"path", "simple_shear"},
              {"tau", {29.43, -29.43}},
              {"cycles", 3},
              {"outputs", 16},
              {"stop", {{"da_gamma", 0.075}}}}}}}}}}},
      {"studies",
       {{{"kind", "liquefaction"},
         {"name", "liq"},
         {"series", {{{"label", "both"}, {"runs", {"loose", "dense"}}}}}}}},
      {"figures", {{{"kind", "study"}, {"name", "liq_curves"}, {"study", "liq"}}}}};
  write_file(t / "report.json", report.dump(2));
  const std::string bin = fs::path(ELEMENTTEST_EXE).parent_path().string();
  const CommandResult r = run_command(
      std::string(REPORT_EXE) + " " + (t / "report.json") + " -o " + (t / "out") + " --bin " + bin,
      t.path());
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  const std::string md = read_file(t / "out/report.md");
  const geo::Json meta = geo::load_json_file(t / "out/runs/loose/meta.json");
  REQUIRE(meta["stages"][0].contains("stop"));
  const double n = meta["stages"][0]["stop"]["cycles"].get<double>();
  CHECK(n > 0.5);
  CHECK(n < 20.0);
  // The table row: CSR = 88.29 / (2 * 294.3) = 0.15, N as in meta.json (3 significant digits).
  char row[128];
  std::snprintf(row, sizeof row, "| both | loose | triaxial | 0.15 | %.3g |", n);
  CHECK(md.find(row) != std::string::npos);
  CHECK(md.find("| both | dense | simple_shear | 0.1 | not reached (3 cycles) |") !=
        std::string::npos);
}
#endif
