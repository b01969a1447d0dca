// The particles executable: exit codes, messages with JSON paths, output files
// (docs/interface.md), breakdown kept as a result.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "helpers.hpp"

using namespace geo::particles::test;
namespace fs = std::filesystem;

namespace {

/// Writes a run file into `dir` (material paths absolute) and returns its path.
std::string write_run(const std::string& dir, const std::string& name, const std::string& patch) {
  geo::Json base = geo::parse_json_text(R"({
    "schema_version": 1, "title": "test", "method": "ssph", "kernel": "cubic_spline",
    "h_over_dx": 1.2,
    "specimen": { "width": 1.0, "height": 1.0, "nx": 6, "ny": 6, "boundary_layers": 1 },
    "density": 1.0, "objective_rate": "green_naghdi",
    "loading": { "path": "simple_shear", "gamma": 0.05, "shear_rate": 0.1 },
    "time_step": { "cfl": 0.2 }, "output": { "every_gamma": 0.01, "snapshots": [0.02] } })",
                                        "base");
  base["material"] = std::string(GEO_SOURCE_DIR) + "/data/materials/elastic_table1.json";
  base.merge_patch(geo::parse_json_text(patch, "patch"));
  const std::string path = dir + "/" + name + ".json";
  std::ofstream(path) << base.dump(2);
  return path;
}

}  // namespace

TEST_CASE("particles --help", "[exe]") {
  const std::string dir = temp_dir("help");
  const ExeResult r = run_particles_exe("--help", dir + "/log");
  CHECK(r.code == 0);
  CHECK(r.output.find("usage: particles") != std::string::npos);
  CHECK(r.output.find("linear_elastic") != std::string::npos);
}

TEST_CASE("bad input gives exit code 1 and a message naming the file and JSON path", "[exe]") {
  const std::string dir = temp_dir("bad");
  struct Case {
    const char* patch;
    const char* path;
  };
  const Case cases[] = {
      {R"({"method": "mps"})", "/method"},
      {R"({"kernel": "quintic_spline"})", "/kernel"},
      {R"({"h_over_dx": 0.95})", "/h_over_dx"},  // support 1.9 dx: no second row
      {R"({"method": "sph", "kernel": "revised_super_gauss"})", "/kernel"},
      {R"({"specimen": {"nx": 2}})", "/specimen/nx"},
      {R"({"density": -1.8})", "/density"},
      {R"({"material": {"model": "linear_elastic", "parameters": {"G": -10.0, "nu": 0.3}}})",
       "/material/parameters/G"},
      {R"({"material": {"model": "no_such_model"}})", "/material/model"},
      {R"({"options": {"divergense": "difference"}})", "/options/divergense"},
      {R"({"loading": {"gamma": -1.0}})", "/loading/gamma"},
      {R"({"output": {"snapshots": [0.5]}})", "/output/snapshots/0"},
      {R"({"options": {"threads": "many"}})", "/options/threads"}};
  int k = 0;
  for (const Case& c : cases) {
    const std::string run = write_run(dir, "bad" + std::to_string(k++), c.patch);
    const ExeResult r =
        run_particles_exe("\"" + run + "\" -o \"" + dir + "/out\" --overwrite", dir + "/log");
    INFO(c.patch << "\n" << r.output);
    CHECK(r.code == 1);
    CHECK(r.output.find(run) != std::string::npos);
    CHECK(r.output.find(std::string(c.path) + ":") != std::string::npos);
  }
  // The "did you mean" hint of an unknown option key.
  const std::string run = write_run(dir, "hint", R"({"options": {"divergense": "sum"}})");
  const ExeResult r =
      run_particles_exe("\"" + run + "\" -o \"" + dir + "/out\" --overwrite", dir + "/log");
  CHECK(r.output.find("did you mean \"divergence\"") != std::string::npos);
}

TEST_CASE("a completed run writes history.csv, snapshots, particles.pvd and meta.json", "[exe]") {
  const std::string dir = temp_dir("ok");
  const std::string run = write_run(dir, "ok", "{}");
  const std::string out = dir + "/out";
  const ExeResult r = run_particles_exe("\"" + run + "\" -o \"" + out + "\" -q", dir + "/log");
  REQUIRE(r.code == 0);
  const std::string hist = read_text(out + "/history.csv");
  CHECK(hist.rfind("t,gamma,sig_xx,sig_yy,sig_zz,sig_xy,p,q,F_xx,F_xy,F_yx,F_yy,F11_min,F11_max,"
                   "kinetic_energy,",
                   0) == 0);
  CHECK(std::count(hist.begin(), hist.end(), '\n') == 1 + 6);  // header, gamma = 0 .. 0.05
  const geo::Json meta = geo::load_json_file(out + "/meta.json");
  CHECK(meta["status"] == "completed");
  CHECK(meta["gamma_reached"].get<double>() == Approx(0.05).epsilon(1e-12));
  CHECK(meta["particles"]["free"] == 36);
  CHECK(meta["particles"]["prescribed"] == 28);
  CHECK(meta["input"]["options"]["divergence"] == "sum");
  CHECK(meta.contains("build_info"));
  CHECK(meta.contains("conventions"));
  CHECK(meta["steps"].get<long>() > 0);
  // Snapshots at gamma = 0, 0.02 and the end, all listed in the collection with their time.
  const std::string pvd = read_text(out + "/particles.pvd");
  std::size_t entries = 0;
  for (auto pos = pvd.find("<DataSet"); pos != std::string::npos;
       pos = pvd.find("<DataSet", pos + 1))
    ++entries;
  CHECK(entries == 3);
  REQUIRE(meta["outputs"]["snapshots"].size() == 3);
  CHECK(meta["outputs"]["snapshots"][1]["gamma"].get<double>() == Approx(0.02).epsilon(1e-12));
  CHECK(meta["outputs"]["snapshots"][1]["time"].get<double>() == Approx(0.2).epsilon(1e-12));
  for (const auto& snap : meta["outputs"]["snapshots"]) {
    CHECK(pvd.find(snap["file"].get<std::string>()) != std::string::npos);
    const std::string vtp = read_text(out + "/" + snap["file"].get<std::string>());
    CHECK(vtp.find("Name=\"TimeValue\"") != std::string::npos);
    CHECK(vtp.find("Name=\"gamma\"") != std::string::npos);
    CHECK(vtp.find("Name=\"cond_K\"") != std::string::npos);
    CHECK(vtp.find("Name=\"free\"") != std::string::npos);
    CHECK(vtp.find("NumberOfPoints=\"64\"") != std::string::npos);
  }
  // A non-empty output folder is refused without --overwrite (I/O error, exit 3).
  const ExeResult again = run_particles_exe("\"" + run + "\" -o \"" + out + "\" -q", dir + "/log");
  CHECK(again.code == 3);
}

TEST_CASE("a breakdown is a result: exit 2, reason and gamma in meta.json, history kept",
          "[exe][breakdown]") {
  const std::string dir = temp_dir("breakdown");
  // A documented condition-number limit below what the acute corners reach under shear
  // (current configuration; the difference form and hourglass control keep it otherwise
  // stable): "K numerically singular" at gamma ~ 0.3.
  const std::string run = write_run(dir, "singular", R"({
      "specimen": {"nx": 10, "ny": 10}, "loading": {"gamma": 1.0, "shear_rate": 0.1},
      "output": {"every_gamma": 0.02, "snapshots": []},
      "options": {"divergence": "difference", "hourglass": 0.5, "cond_limit": 4.7}})");
  const std::string out = dir + "/out";
  const ExeResult r = run_particles_exe("\"" + run + "\" -o \"" + out + "\" -q", dir + "/log");
  INFO(r.output);
  REQUIRE(r.code == 2);
  const geo::Json meta = geo::load_json_file(out + "/meta.json");
  CHECK(meta["status"] == "breakdown");
  const std::string reason = meta["reason"];
  CHECK(reason.find("K numerically singular") != std::string::npos);
  const double g = meta["gamma_reached"];
  CHECK(g > 0.05);
  CHECK(g < 1.0);
  const std::string hist = read_text(out + "/history.csv");
  const auto rows = std::count(hist.begin(), hist.end(), '\n') - 1;
  CHECK(rows >= static_cast<long>(g / 0.02));  // every output row up to the breakdown
  CHECK(fs::exists(out + "/particles.pvd"));
}
