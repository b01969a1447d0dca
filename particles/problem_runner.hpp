#pragma once
/// Runs a boundary-value problem (a run file with "bodies"): drives the Simulation in time
/// and writes history.csv, particles_NNNNNN.vtp + particles.pvd, final_particles.csv and
/// meta.json (docs/interface.md, "Boundary-value run file").
#include <string>
#include <vector>

#include "particles/runner.hpp"

namespace geo::particles {

class Simulation;

RunSummary run_problem(const RunConfig& config, const std::string& out_dir, bool quiet);

/// history.csv columns of a boundary-value run.
std::vector<std::string> problem_history_columns(const RunConfig& config);

/// Probe particle: the body particle nearest the point in the reference configuration.
int nearest_body_particle(const Simulation& sim, double x, double y);

}  // namespace geo::particles
