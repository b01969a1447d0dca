// elementtest CASE.json [-o DIR] [--overwrite] [-q] [--help]
// Integrates one material point along the loading stages of CASE (docs/interface.md).
// Exit codes: 0 done, 1 invalid input, 2 the integration broke down (outputs kept), 3 I/O.
#include <iostream>

#include "common/error.hpp"
#include "common/output.hpp"
#include "common/run_main.hpp"
#include "elementtest/case_file.hpp"
#include "elementtest/driver.hpp"
#include "elementtest/run_output.hpp"
#include "models/registry.hpp"

namespace {

const char* kUsage =
    "usage: elementtest CASE.json [-o DIR] [--overwrite] [-q] [--help]\n"
    "\n"
    "Integrates one material point along the loading stages of CASE.json with SUNDIALS CVODE\n"
    "and writes DIR/response.csv and DIR/meta.json (default DIR: out/<CASE stem>; an existing\n"
    "non-empty DIR is refused unless --overwrite). On a breakdown the rows computed so far are\n"
    "kept, meta.json says where and why, and DIR/replay.json restarts from the last good state.\n"
    "\n"
    "Case file (comments allowed):\n"
    "  schema_version 1; title; material (object or file name, relative to the case file);\n"
    "  objective_rate: green_naghdi (default) | jaumann | truesdell | logarithmic;\n"
    "  loading: [ {\"path\": P, <end key>: value, \"outputs\": 100}, ... ] with absolute end "
    "values:\n"
    "    simple_shear        gamma  isochoric plane-strain simple shear, F = I + gamma e_x(x)e_y\n"
    "    triaxial_undrained  eps_a  isochoric axisymmetric about y, eps_a = -ln F_yy\n"
    "    triaxial_drained    eps_a  axial strain, lateral Cauchy stresses held constant\n"
    "    isotropic           p      drained, p = -tr(sigma)/3 to the target, deviator held\n"
    "    oedometer           eps_a  K0 (lateral strains zero); also p\n"
    "    simple_shear_constant_load gamma  drained simple shear, sig_yy held; also tau\n"
    "    plane_strain_compression   eps_a  D_zz = 0, sig_xx held\n"
    "    general             duration  each of xx yy zz xy yz zx: {stress|stress_rate|strain|\n"
    "                        strain_rate: value}\n"
    "  stress targets in place of the strain key: q (signed sigma'_a - sigma'_r), p, eta, tau\n"
    "  (simple_shear: tau; triaxial_undrained: q, eta; triaxial_drained: q, p, eta);\n"
    "  cyclic: \"q\": [a, b], \"cycles\": N (writes cycles.csv); \"stop\": {da_eps_a, da_gamma,\n"
    "  p_ratio, conditions: [{column, above|below}]}; \"lab_data\": measured CSV;\n"
    "  integrator: {rtol 1e-8, atol 1e-10, max_steps 1e6, max_step_fraction 0.02,\n"
    "               max_switches 1000, max_strain 1} (stress unknowns use atol times a stress\n"
    "               scale; stress-controlled stages end, exit 2, beyond max_strain);\n"
    "  restart: {stress, internal: {name: value}, F} starts from a complete state.\n"
    "\n"
    "Exit codes: 0 done, 1 invalid input, 2 integration failed, 3 I/O error.\n";

/// Reads the case, runs it and writes its outputs (exit codes of docs/interface.md).
int run(const geo::CommandLine& cl) {
  // A missing case file is invalid input (exit 1); one that exists but cannot be read is an
  // I/O error (exit 3, docs/interface.md).
  const geo::elementtest::Case c = geo::elementtest::read_case(cl.input);
  geo::prepare_output_dir(cl.output_dir, cl.overwrite, geo::elementtest::output_files());
  for (const auto& w : c.material.warnings) std::cerr << "elementtest: warning: " << w << "\n";
  const geo::elementtest::RunResult r =
      geo::elementtest::run_case(c, cl.quiet ? nullptr : &std::cout);
  geo::elementtest::write_outputs(c, r, cl.output_dir);
  if (!r.completed()) {
    std::cerr << "elementtest: " << c.file << ": stage " << r.failure->stage
              << " failed: " << r.failure->message << " (rows kept, see " << cl.output_dir
              << "/meta.json and replay.json)\n";
    return geo::kExitBreakdown;
  }
  if (!cl.quiet)
    std::cout << "elementtest: " << r.table.rows() << " rows in " << cl.output_dir
              << "/response.csv, " << geo::elementtest::format_ms(r.wall_s) << "\n";
  return geo::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  geo::MainSpec spec;
  spec.program = "elementtest";
  spec.usage = kUsage;
  spec.help_extra = [] { return "\nModels:\n" + geo::models::models_help(); };
  spec.usage_separator = "\n\n";
  spec.input_error_names_input = false;  // the case reader names the file itself
  spec.internal_error_exit = geo::kExitBreakdown;
  return geo::run_main(argc, argv, spec, run);
}
