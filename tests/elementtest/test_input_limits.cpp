// Hostile input through the elementtest executable (issue 14): the exact exit code and the
// JSON path in the message for each defect class the fuzz campaign found.
#include <catch2/catch.hpp>
#include <filesystem>

#include "helpers.hpp"

using namespace geo;
using namespace geo::elementtest::testing;
namespace fs = std::filesystem;

namespace {

/// A case (as JSON text, "MATERIAL" replaced by the mcc_check material file).
std::string case_text(std::string text) {
  const auto p = text.find("MATERIAL");
  if (p != std::string::npos) text.replace(p, 8, source_path("data/materials/mcc_check.json"));
  return text;
}

const char* kGood = R"({"material": "MATERIAL",
  "loading": [ { "path": "simple_shear", "gamma": 0.01, "outputs": 5 } ]})";

/// Runs `text` as case.json; checks `exit_code`, that stderr names the file and each of
/// `expect`, is short, and (exit 1) that no output folder was made.
ProcessResult run_text(const std::string& name, const std::string& text, int exit_code,
                       const std::vector<std::string>& expect, const std::string& extra = "") {
  const std::string dir = temp_dir("limits_" + name);
  const std::string file = dir + "/case.json";
  write_text(file, text);
  const ProcessResult r = run_elementtest("'" + file + "' -o '" + dir + "/out' -q " + extra);
  INFO(name << ": " << r.err.substr(0, 2000));
  CHECK(r.exit_code == exit_code);
  if (exit_code == 1) {
    CHECK(r.err.find(file) != std::string::npos);
    CHECK_FALSE(exists(dir + "/out"));
  }
  for (const auto& e : expect) CHECK(r.err.find(e) != std::string::npos);
  CHECK(r.err.size() < 4000);
  return r;
}

/// A case with the mcc_check material inlined and N = `n`.
std::string mcc_case(const std::string& n) {
  std::string m =
      R"({"model": "sys_cam_clay", "parameters": { "lambda": 0.25, "kappa": 0.05, "M": 1.2, "N": NVAL,
               "p_ref": 100.0, "nu": 0.3, "m": 0.06, "a": 2.2, "b": 1.0, "c": 1.0, "c_s": 1.0,
               "b_r": 0.0, "m_b": 0.7 },
               "initial_state": { "p": 100.0, "ocr": 1.0, "structure": 1.0, "zeta": 0.0 }})";
  m.replace(m.find("NVAL"), 4, n);
  return R"({"material": )" + m +
         R"(, "loading": [ { "path": "simple_shear", "gamma": 0.01, "outputs": 5 } ]})";
}

std::string with(const std::string& from, const std::string& to) {
  std::string s = case_text(kGood);
  s.replace(s.find(from), from.size(), to);
  return s;
}

}  // namespace

TEST_CASE("class 1: 1e999 is exit 1 with the JSON path (was an abort)") {
  run_text("overflow", with("0.01", "1e999"), 1, {"/loading/0/gamma", "overflow"});
}

TEST_CASE("class 2: 100,000 nesting levels are exit 1 (was a stack overflow)") {
  run_text("deep",
           with("\"material\"", "\"title\": " + std::string(100000, '[') +
                                    std::string(100000, ']') + ", \"material\""),
           1, {"/title/0/0", "nested deeper than 64"});
}

TEST_CASE("class 3: devices and folders are refused as input and material files") {
  const std::string dir = temp_dir("limits_dev");
  ProcessResult r = run_elementtest("/dev/zero -o '" + dir + "/out' -q");
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("/dev/zero: not a regular file") != std::string::npos);
  run_text("dev_material", with(source_path("data/materials/mcc_check.json"), "/dev/urandom"), 1,
           {"/material", "not a regular file"});
  r = run_elementtest("'" + dir + "' -o '" + dir + "/out' -q");
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("not a regular file (a folder)") != std::string::npos);
}

TEST_CASE("class 4: the stages' rows are bounded before the run (memory)") {
  run_text("rows", case_text(R"({"material": "MATERIAL", "loading": [
             {"path": "simple_shear", "gamma": 0.01, "outputs": 600000},
             {"path": "simple_shear", "gamma": 0.02, "outputs": 600000}]})"),
           1, {"/loading/1/outputs", "more than the limit of 1000000 rows", "MB in memory"});
}

TEST_CASE("class 5: integer keys given as huge doubles are range errors (were wrapped)") {
  run_text("max_steps", with("\"loading\"", "\"integrator\": {\"max_steps\": 1e300}, \"loading\""),
           1, {"/integrator/max_steps", "must be an integer in [1, 1000000000000]"});
  run_text("outputs", with("\"outputs\": 5", "\"outputs\": 1e300"), 1,
           {"/loading/0/outputs", "must be an integer in [1, 1000000]"});
  run_text("switches",
           with("\"loading\"", "\"integrator\": {\"max_switches\": -1e300}, \"loading\""), 1,
           {"/integrator/max_switches", "must be an integer in"});
}

TEST_CASE("class 6: an implausible N or m_b is refused with its reason") {
  run_text("N", mcc_case("1.2e29"), 1, {"/material/parameters/N", "must be in (1, 100]"});
  // m_b = 1e308 (found by the long fuzz run: 35 s until CVODE gave up): the limit of zeta it
  // sets must stay below M.
  std::string mb = mcc_case("2.0");
  mb.replace(mb.find("\"m_b\": 0.7"), 10, "\"m_b\": 1e308");
  run_text("m_b", mb, 1, {"/material/parameters/m_b", "must be smaller than M (1.2)"});
}

TEST_CASE("class 7: a stage already at its end value still gives the initial-state row") {
  const std::string dir = temp_dir("limits_noop");
  write_text(dir + "/case.json", case_text(R"({"material": "MATERIAL",
               "loading": [ { "path": "simple_shear", "gamma": 0.0, "outputs": 5 } ]})"));
  const ProcessResult r = run_elementtest("'" + dir + "/case.json' -o '" + dir + "/out' -q");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const Csv csv = read_csv(dir + "/out/response.csv");
  REQUIRE(csv.rows == 1);
  CHECK(csv["stage"][0] == 0.0);
  CHECK(csv["gamma"][0] == 0.0);
  CHECK(csv["p"][0] > 0.0);  // the material's initial pressure
  const Json meta = read_json(dir + "/out/meta.json");
  CHECK(meta.at("status") == "completed");
  CHECK(meta.at("warnings").dump().find("skipped") != std::string::npos);
}

TEST_CASE("class 8: duplicate keys, NUL in a path, -o '', restart F_zz 1e308 are exit 1") {
  run_text("dup", with("\"outputs\": 5", "\"outputs\": 5, \"outputs\": 7"), 1,
           {"/loading/0/outputs", "duplicate key"});
  run_text("nul", with("mcc_check.json", "mcc_check.json\\u0000junk"), 1, {"NUL byte"});
  const std::string dir = temp_dir("limits_o");
  write_text(dir + "/case.json", case_text(kGood));
  const ProcessResult r = run_elementtest("'" + dir + "/case.json' -o '' -q");
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("-o needs a non-empty folder name") != std::string::npos);
  CHECK_FALSE(exists("out/case"));
  run_text("restart_F",
           case_text(R"({"material": {"model": "linear_elastic", "parameters": {"G": 10, "nu": 0.3},
               "initial_state": {"p": 1}},
             "loading": [ { "path": "simple_shear", "gamma": 0.1, "outputs": 5 } ],
             "restart": {"stress": [[-1,0,0],[0,-1,0],[0,0,-1]], "internal": {},
                         "F": [[1,0,0],[0,1,0],[0,0,1e308]]}})"),
           1, {"/restart/F", "must lie in [-1e4, 1e4]"});
}

TEST_CASE("class 10: --overwrite clears the replay.json of an earlier failed run") {
  const std::string dir = temp_dir("limits_overwrite");
  write_text(dir + "/fail.json",
             "{\"material\": \"" + source_path("data/materials/sand_case1.json") +
                 "\", \"loading\": [{\"path\": \"simple_shear\", \"gamma\": 0.5, \"outputs\": 2}],"
                 " \"integrator\": {\"max_steps\": 5}}");
  ProcessResult r = run_elementtest("'" + dir + "/fail.json' -o '" + dir + "/out' -q");
  REQUIRE(r.exit_code == 2);
  REQUIRE(exists(dir + "/out/replay.json"));
  write_text(dir + "/ok.json", case_text(kGood));
  r = run_elementtest("'" + dir + "/ok.json' -o '" + dir + "/out' -q --overwrite");
  REQUIRE(r.exit_code == 0);
  CHECK_FALSE(exists(dir + "/out/replay.json"));
  CHECK(read_json(dir + "/out/meta.json").at("status") == "completed");
}

TEST_CASE("class 11: a misspelled parameter is named with its hint, not the missing one") {
  std::string text = mcc_case("2.0");
  text.replace(text.find("\"kappa\""), 7, "\"kapa\"");
  const ProcessResult r = run_text(
      "kapa", text, 1, {"/material/parameters/kapa: unknown key; did you mean \"kappa\"?"});
  CHECK(r.err.find("/material/parameters/kappa:") == std::string::npos);
}

TEST_CASE("class 12: long values are cut; a missing file is exit 1") {
  run_text("long", with("\"simple_shear\"", "\"" + std::string(400000, 'z') + "\""), 1,
           {"/loading/0/path", "characters)"});
  const std::string dir = temp_dir("limits_missing");
  const ProcessResult r = run_elementtest("'" + dir + "/none.json' -o '" + dir + "/out' -q");
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("none.json: cannot open file") != std::string::npos);
}
