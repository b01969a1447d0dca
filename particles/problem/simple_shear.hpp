#pragma once
/// The paper's simple-shear specimen as a problem: one body of nx x ny particles centred at
/// the origin, and one prescribed group (the outer `boundary_layers` rings) with the affine
/// velocity v = L X, L = [[0, rate], [0, 0]] and the homogeneous material state.
#include "particles/problem/problem.hpp"
#include "particles/run_config.hpp"

namespace geo::particles::problem {

Problem simple_shear(const RunConfig& config);

}  // namespace geo::particles::problem
