#pragma once
/// What a boundary-value run reports of its rigid bodies and of the wall guard
/// (problem_observer.hpp): history.csv columns per rigid body and meta.json keys.
#include <string>
#include <vector>

#include "common/json_input.hpp"
#include "particles/simulation.hpp"

namespace geo::particles {

/// Per rigid body <name>: _fx, _fy (the soil's reaction R on the body; _fy > 0: pushed up,
/// the history handles of a prescribed footing), _mz (its moment about the rectangle's
/// centre, counter-clockwise), _ux, _uy (displacement), _vx, _vy, _load (the applied downward
/// force P(t) of a load drive, 0 otherwise), _contacts (particles in contact); then
/// wall_guard (the wall guard's corrections so far). None without rigid bodies.
std::vector<std::string> rigid_columns(const Simulation& sim);
void append_rigid_row(const Simulation& sim, std::vector<double>& row);
/// meta.json: "wall_guard" {corrections, impulse} always; "rigid" per body (k_n, drive,
/// friction, guard corrections) when there are rigid bodies.
void rigid_meta(const Simulation& sim, Json& m);

}  // namespace geo::particles
