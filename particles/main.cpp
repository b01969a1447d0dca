/// particles RUN.json [-o DIR] [--overwrite | --resume] [-q]: one 2D plane-strain SPH or SSPH
/// particle run, the simple shear or a boundary-value problem (docs/interface.md). Exit codes: 0
/// completed, 1 invalid input, 2 breakdown, 3 I/O error, 4 interrupted (SIGTERM / SIGINT).
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "common/output.hpp"
#include "common/run_main.hpp"
#include "models/registry.hpp"
#include "particles/driver.hpp"
#include "particles/run_checkpoint.hpp"
#include "particles/run_file.hpp"

namespace {

const char* kUsage = R"(usage: particles RUN.json [-o DIR] [--overwrite | --resume] [-q] [--help]

Runs one 2D plane-strain SPH or SSPH particle simulation: the simple shear of a
specimen (docs/interface.md, "Particle run file") or a boundary-value problem (a run
file with "bodies", below), and writes DIR/history.csv, DIR/particles_NNNNNN.vtp,
DIR/particles.pvd and DIR/meta.json. DIR defaults to out/<RUN stem>; a non-empty
DIR is refused unless --overwrite is given.

Checkpoints: DIR/checkpoint.bin every output.checkpoint_every_s seconds of wall time
(default 60; 0: none) and on SIGTERM / SIGINT (then meta.json status "interrupted",
exit 4). --resume continues the run in DIR from its checkpoint (the outputs end
byte-identical to an uninterrupted run's); without one it starts from t = 0, and a
run that has ended is left as it is. A checkpoint of another input or build is
refused (exit 1).

Exit codes: 0 completed, 1 invalid input, 2 breakdown (history kept, meta.json says
why), 3 I/O error, 4 interrupted (checkpoint written; continue with --resume).

Run file keys: schema_version (1), title, method ("sph" | "ssph" | "tlsph"), kernel
("cubic_spline" | "wendland_c2" | "gaussian" | "revised_super_gauss"; the last for
ssph only), h_over_dx, specimen {width, height, nx, ny, boundary_layers}, density,
material (object or file name), objective_rate ("green_naghdi" | "jaumann" |
"truesdell" | "logarithmic"), loading {path: "simple_shear", gamma, shear_rate},
time_step {cfl, max_dt, max_steps}, output {every_gamma, snapshots, checkpoint_every_s},
options.

options (defaults = the paper's formulation; all of them: particles/README.md, "Options"):
  divergence       "sum" (Eq. (10) / SPH symmetric form) | "difference" (exact for
                   uniform stress) | "adjoint" (variationally consistent; tlsph's)
  configuration    "current" | "reference" (neighbours, kernel and K in the reference
                   configuration; gradients mapped with F^-T)
  density_update   "continuity" (Eq. (7)) | "deformation_gradient" (rho0/det F)
  boundary_state   "homogeneous" (prescribed particles carry the homogeneous
                   simple-shear state) | "computed" (their own first-order L and F)
  ill_conditioned  "none" | "first_order" | "tikhonov" | "tsvd" | "sph" (SSPH, where
                   cond(K) > fallback_cond) | "graded" (orders 2/1/0 blended by cond)
  solver           "ldlt" (positive kernels, default) | "lu" | "eigen"
  f_formula        "corrected" | "as_printed" (Eq. (11) as printed returns F^T)
  cond_limit       1e12: K numerically singular above this (breakdown)
  fallback_cond    1e6
  regularization   1e-6 (Tikhonov mu/lambda_max, TSVD relative tolerance)
  artificial_viscosity {alpha, beta} (Monaghan 1992; 0, 0)
  ke_limit         100: breakdown when the kinetic energy of the velocity fluctuation
                   exceeds ke_limit x the homogeneous kinetic energy (+ ke_floor)
  ke_floor         0
  threads          "auto" (1 or all threads, whichever steps faster, re-timed every
                   5 s) | 0 (OpenMP default) | N
  kernel_correction false (SPH: Bonet & Lok corrected gradient)
  artificial_stress {epsilon, n} (Gray, Monaghan & Swift 2001; sum form; off)
  xsph             0 (Monaghan 1989 XSPH epsilon, e.g. 0.5; body particles only)
  hourglass        0 (tlsph: 2; Ganzenmueller 2015 zero-energy-mode control)
  hourglass_form   "vector" (sph, ssph) | "central" (tlsph: the pair error along x_ab)
  free_surface     "none" | "ghost" (ghost particles beyond the free surfaces)

A run file with "bodies" is a boundary-value problem (docs/interface.md, "Boundary-value
run file"): dx, gravity, bodies [{name, region {rectangle | polygon}, material, density,
initial_stress, initial_velocity, clamp}], walls [{name, region, contact, density}], prescribed
[{name, region, velocity, contact, density, release_time}], rigid [{name, region,
velocity | load, contact}], damping {type
mass_proportional: alpha | local: coefficient (Cundall), until},
end {time, rest {max_speed, ke_ratio, after}}, output {every_time, snapshots, probes,
checkpoint_every_s},
time_step, options; outputs history.csv, snapshots, final_particles.csv, meta.json.

)";

bool g_resume = false;  ///< --resume

/// Removes --resume from the arguments.
void take_options(std::vector<char*>& args) {
  std::vector<char*> keep;
  for (char* a : args)
    if (std::string(a) == "--resume")
      g_resume = true;
    else
      keep.push_back(a);
  args = keep;
}

/// Reads the run file, runs the simulation (or resumes it) and writes its outputs; returns the
/// exit code.
int run(const geo::CommandLine& cl) {
  namespace gp = geo::particles;
  if (g_resume && cl.overwrite)
    throw geo::InputError(cl.input, "", "--resume and --overwrite exclude each other");
  const gp::RunFile run = gp::read_run_file(cl.input);
  for (const auto& w : run.warnings)
    if (!cl.quiet) std::fprintf(stderr, "particles: warning: %s\n", w.c_str());
  const std::vector<std::string> outputs = {"history.csv",         "meta.json",
                                            "particles.pvd",       "particles_*.vtp",
                                            "final_particles.csv", "checkpoint.bin"};
  bool resume = false;
  if (g_resume && std::filesystem::exists(cl.output_dir)) {
    std::string status;
    switch (gp::RunCheckpoint(run, cl.output_dir).find(status)) {
      case gp::ResumePoint::finished:
        if (!cl.quiet)
          std::fprintf(stderr, "particles: %s: the run has ended (%s); nothing to resume\n",
                       cl.output_dir.c_str(), status.c_str());
        return status == "completed" ? geo::kExitOk : geo::kExitBreakdown;
      case gp::ResumePoint::checkpoint:
        resume = true;
        break;
      case gp::ResumePoint::start:
        if (!cl.quiet)
          std::fprintf(stderr, "particles: %s: no checkpoint; starting from the beginning\n",
                       cl.output_dir.c_str());
        break;
    }
  }
  // Resuming keeps the outputs (temporary files of a killed write go); a fresh start clears
  // the program's files (--overwrite, or --resume without a checkpoint).
  geo::prepare_output_dir(cl.output_dir, cl.overwrite || g_resume,
                          resume ? std::vector<std::string>{} : outputs);
  return gp::run_particles(run, cl.output_dir, cl.quiet, resume).exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  geo::MainSpec spec;
  spec.program = "particles";
  spec.usage = kUsage;
  spec.help_extra = geo::models::models_help;
  spec.internal_error_exit = geo::kExitBreakdown;
  spec.take_options = take_options;
  return geo::run_main(argc, argv, spec, run);
}
