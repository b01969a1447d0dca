// Hostile input through the particles executable (issue 14): exact exit codes and JSON paths
// for the defect classes of the fuzz campaign; the progress and memory guards; the dt column.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "helpers.hpp"

using namespace geo::particles::test;
namespace fs = std::filesystem;

namespace {

/// A 6 x 6 elastic run (finishes in a fraction of a second) with `patch` merged in, as text
/// with `raw` substituted for the string "RAW" (for values JSON libraries cannot write).
std::string run_file(const std::string& dir, const std::string& name, const std::string& patch,
                     const std::string& raw = "") {
  geo::Json base = geo::parse_json_text(R"({
    "schema_version": 1, "method": "ssph", "kernel": "cubic_spline", "h_over_dx": 1.2,
    "specimen": { "width": 1.0, "height": 1.0, "nx": 6, "ny": 6, "boundary_layers": 1 },
    "density": 1.0, "objective_rate": "green_naghdi",
    "loading": { "path": "simple_shear", "gamma": 0.05, "shear_rate": 0.1 },
    "time_step": { "cfl": 0.2 }, "output": { "every_gamma": 0.01, "snapshots": [0.02] } })",
                                        "base");
  base["material"] = std::string(GEO_SOURCE_DIR) + "/data/materials/elastic_table1.json";
  base.merge_patch(geo::parse_json_text(patch, "patch"));
  std::string text = base.dump(2);
  if (!raw.empty()) text.replace(text.find("\"RAW\""), 5, raw);
  const std::string path = dir + "/" + name + ".json";
  std::ofstream(path) << text;
  return path;
}

/// Runs `run` into dir/out; checks the exit code and that the output names each of `expect`.
ExeResult check_run(const std::string& dir, const std::string& run, int code,
                    const std::vector<std::string>& expect, const std::string& extra = "-q") {
  const ExeResult r =
      run_particles_exe("\"" + run + "\" -o \"" + dir + "/out\" " + extra, dir + "/log");
  INFO(run << "\n" << r.output.substr(0, 2000));
  CHECK(r.code == code);
  if (code == 1) {
    CHECK(r.output.find(run) != std::string::npos);
    CHECK_FALSE(fs::exists(dir + "/out"));
  }
  for (const auto& e : expect) CHECK(r.output.find(e) != std::string::npos);
  return r;
}

}  // namespace

TEST_CASE("class 1: 1e999 is exit 1 with the path (was exit 2 without meta.json)", "[exe]") {
  const std::string dir = temp_dir("lim_overflow");
  check_run(dir, run_file(dir, "r", R"({"density": "RAW"})", "1e999"), 1,
            {"/density:", "overflow"});
}

TEST_CASE("class 4: sizes that cannot run are refused before allocating", "[exe]") {
  const std::string dir = temp_dir("lim_size");
  // 7000 x 7000 is under the particle cap but needs ~300 GB: the estimate is in the message.
  check_run(dir, run_file(dir, "big", R"({"specimen": {"nx": 7000, "ny": 7000}})"), 1,
            {"/specimen/nx:", "49028004 particles need about", "MB of memory"});
  check_run(dir, run_file(dir, "wide", R"({"specimen": {"width": 1e300, "height": 1e300}})"), 1,
            {"/specimen/width:", "particle spacing"});
}

TEST_CASE("class 5: integer keys as huge doubles are range errors (were wrapped)", "[exe]") {
  const std::string dir = temp_dir("lim_int");
  check_run(dir, run_file(dir, "steps", R"({"time_step": {"max_steps": 1e300}})"), 1,
            {"/time_step/max_steps:", "must be an integer in [1, 1000000000000]"});
  check_run(dir, run_file(dir, "nx", R"({"specimen": {"nx": 1e300}})"), 1,
            {"/specimen/nx:", "must be an integer in [3, 1000000]"});
}

TEST_CASE("class 6: runs that cannot progress are refused with the estimate", "[exe]") {
  const std::string dir = temp_dir("lim_progress");
  check_run(dir, run_file(dir, "cfl", R"({"time_step": {"cfl": 1e-9}})"), 1,
            {"/time_step/max_steps:", "steps (duration gamma/shear_rate = 0.5", "cfl = 1e-09"});
  check_run(
      dir,
      run_file(dir, "rate", R"({"loading": {"shear_rate": 1e-12}, "output": {"snapshots": []}})"),
      1, {"/time_step/max_steps:", "more than max_steps = 100000000"});
  std::string many = "[";
  for (int i = 0; i < 100000; ++i) many += (i ? "," : "") + std::string("0.01");
  check_run(dir, run_file(dir, "snaps", R"({"output": {"snapshots": "RAW"}})", many + "]"), 1,
            {"/output/snapshots:", "more than the limit of 1000"});
  check_run(dir, run_file(dir, "rows", R"({"output": {"every_gamma": 1e-9}})"), 1,
            {"/output/every_gamma:", "history rows"});
}

TEST_CASE("class 10: --overwrite removes an earlier run's snapshots, keeps other files", "[exe]") {
  const std::string dir = temp_dir("lim_overwrite");
  fs::create_directories(dir + "/out");
  std::ofstream(dir + "/out/particles_999999.vtp") << "stale";
  std::ofstream(dir + "/out/notes.txt") << "mine";
  const std::string run = run_file(dir, "ok", "{}");
  const ExeResult r =
      run_particles_exe("\"" + run + "\" -o \"" + dir + "/out\" -q --overwrite", dir + "/log");
  REQUIRE(r.code == 0);
  CHECK_FALSE(fs::exists(dir + "/out/particles_999999.vtp"));
  CHECK(fs::exists(dir + "/out/notes.txt"));
  CHECK(fs::exists(dir + "/out/meta.json"));
}

TEST_CASE("class 12: the dt column is 0 in row 0 (no step yet), then the steps' dt", "[exe]") {
  const std::string dir = temp_dir("lim_dt");
  const std::string run = run_file(dir, "ok", "{}");
  const ExeResult r = run_particles_exe("\"" + run + "\" -o \"" + dir + "/out\" -q", dir + "/log");
  REQUIRE(r.code == 0);
  std::ifstream in(dir + "/out/history.csv");
  std::string header, row0, row1;
  std::getline(in, header);
  std::getline(in, row0);
  std::getline(in, row1);
  auto column = [&](const std::string& row, const std::string& name) {
    std::size_t col = 0, pos = 0;
    for (std::size_t next; (next = header.find(',', pos)) != std::string::npos; pos = next + 1) {
      if (header.substr(pos, next - pos) == name) break;
      ++col;
    }
    std::stringstream ss(row);
    std::string cell;
    for (std::size_t i = 0; i <= col; ++i) std::getline(ss, cell, ',');
    return cell;
  };
  CHECK(column(row0, "dt") == "0");
  CHECK(std::stod(column(row1, "dt")) > 0.0);
  CHECK(row0.find("nan") == std::string::npos);
}
