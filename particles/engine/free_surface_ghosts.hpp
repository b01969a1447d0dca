#pragma once
/// The ghosts beyond a free surface (option `free_surface: "ghost"`; the particles:
/// problem/free_surface_ghosts.hpp; docs/particles.md §3.7). Each ghost w has a surface plane:
/// its unit normal N into the body (the lattice axis nearest to the direction of its body
/// neighbours, sum_b w_wb (X_b - X_w)), its depth e beyond the plane (the nearest body centre
/// along N less dx/2: the body's surface lies dx/2 beyond the outer centres) and its source,
/// that nearest body particle, whose polar rotation turns N with the body. walls.cpp gives the
/// ghost the body's velocity and stress extrapolated to x_w (the first-order fits of
/// stress_fit.hpp) and then makes the traction odd across the plane (traction_free_stress).
#include <vector>

#include "particles/deformation.hpp"
#include "particles/engine/neighbour_table.hpp"
#include "particles/engine/particle_data.hpp"
#include "particles/problem/problem.hpp"

namespace geo::particles::walls {

struct GhostPlane {
  Vec2 normal = Vec2::Zero();  ///< N, reference configuration, into the body
  double depth = 0.0;          ///< e: x_w's distance beyond the surface plane [length]
  int source = -1;             ///< the body particle nearest along N (-1: not a ghost)
};

/// Particle p belongs to a traction_free group.
bool is_ghost(const std::vector<problem::Group>& groups, const engine::ParticleData& d, int p);

/// The planes of the ghosts among the dummies (index w - n_free; source -1 for the others),
/// from the table at the reference positions; dx = the lattice spacing sqrt(m_w / rho0_w).
std::vector<GhostPlane> ghost_planes(const std::vector<problem::Group>& groups,
                                     const engine::ParticleData& d,
                                     const operators::NeighbourTable& t);

/// The plane's current normal: N turned by the source particle's polar rotation.
Vec2 current_normal(const GhostPlane& g, const engine::ParticleData& d);

/// The ghost's stress: S (the body stress extrapolated to x_w) less twice the traction part
/// of S_p (the extrapolated stress at the surface point x_p = x_w + e n below the ghost):
///   sig_w = S - 2 [(S_p n) (x) n + n (x) (S_p n) - (n . S_p n) n (x) n],
/// i.e. sig_nn(w) = S_nn - 2 S_p,nn, sig_nt(w) = S_nt - 2 S_p,nt, sig_tt(w) = S_tt. For a
/// linear field this is the odd reflection of the normal and shear components across the
/// plane, sig_nn(w) = 2 sig_nn(x_p) - sig_nn(x_mirror) - 2 sig_nn(x_p), so the traction
/// interpolated to the plane is zero, and the tangential component extrapolated.
Mat2 traction_free_stress(const Mat2& S, const Mat2& Sp, const Vec2& n);

}  // namespace geo::particles::walls
