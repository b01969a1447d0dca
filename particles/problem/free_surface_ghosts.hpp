#pragma once
/// Ghost particles beyond the free surfaces of the bodies (option `free_surface: "ghost"`,
/// docs/particles.md §3.7): the empty lattice sites within the support of a body particle
/// along a lattice axis from a body particle whose next site is empty (the body is open
/// there). They form one dummy group (contact traction_free, engine/walls.hpp) whose stress
/// makes the traction zero on the body's surface, dx/2 beyond the outer centres, and whose
/// velocity is the body's, extrapolated. Diagonal sites beyond a convex corner get none.
#include <string>

#include "particles/problem/problem.hpp"

namespace geo::particles::problem {

/// The name of the ghosts' group.
inline constexpr const char* kGhostGroup = "free_surface";

/// The problem with the ghost group added (its particles right after the body particles; none
/// and no group if no body particle is open). support: the kernel's support radius. Throws
/// InputError at /options/free_surface for a group with a release_time (a surface that opens
/// during the run: the ghosts are built once on the initial surface).
Problem with_free_surface_ghosts(Problem pb, double support, const std::string& file);

}  // namespace geo::particles::problem
