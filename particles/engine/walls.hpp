#pragma once
/// Walls and prescribed groups: the prescribed motion of the non-body particles (velocity
/// v0 + L (X - x0) written once, affine_field.hpp; straight-line positions) and the dummy
/// particles after Adami, Hu & Adams (2012): the body neighbours' velocity and stress (their
/// first-order fits at the dummy's mirror point; the stress with the gravity term), mirrored in
/// each group's frame by its contact condition (no-slip, free-slip, Coulomb friction); Shepard
/// averages where no fit is well posed.
#include <vector>

#include "particles/engine/free_surface_ghosts.hpp"
#include "particles/engine/momentum_stress.hpp"
#include "particles/engine/neighbour_table.hpp"
#include "particles/engine/particle_data.hpp"
#include "particles/engine/stress_fit.hpp"
#include "particles/problem/problem.hpp"

namespace geo::particles::walls {

class Walls {
 public:
  /// h: the kernel's smoothing length. `groups`: the problem's, in every call. `quadratic`:
  /// the wall dummies mirror the tangential-quadratic velocity fit (fit_tangential_quadratic,
  /// options.wall_velocity_fit) where it is well posed, else the first-order one.
  Walls(const Vec2& gravity, double h, bool quadratic = false);

  /// One unit normal per group (walls are flat), into the body, from the initial table: a
  /// rectangular group's face the body touches (+-e_x, +-e_y), else the mean direction.
  void setup_normals(const std::vector<problem::Group>& groups, const engine::ParticleData& d,
                     const operators::NeighbourTable& t);
  /// Non-body particles: v = v0 + L (X - x0) (zero for walls).
  static void prescribe_velocities(const std::vector<problem::Group>& groups,
                                   engine::ParticleData& d);
  /// Non-body particles at time t: x = X + t (v0 + L (X - x0)); the free-surface ghosts are
  /// left to drift_ghosts.
  static void move_prescribed(const std::vector<problem::Group>& groups, engine::ParticleData& d,
                              double t);
  /// The free-surface ghosts drift with their (extrapolated) velocity: x += dt v.
  static void drift_ghosts(const std::vector<problem::Group>& groups, engine::ParticleData& d,
                           double dt);
  /// Dummy particles: velocity (and, if `stress`, stress and its momentum copy) from the body
  /// neighbours.
  void update_dummies(const std::vector<problem::Group>& groups, engine::ParticleData& d,
                      const operators::NeighbourTable& t, forces::MomentumStress& ms, bool stress,
                      bool parallel) const;

  /// Per particle: the dummy particle's unit normal into the body (zero for the others).
  const std::vector<Vec2>& normals() const { return normal_; }

 private:
  /// Dummy w's stress before the contact condition: the first-order extrapolation of the
  /// body's (own fit, else the neighbouring dummies' fits at x_w); false if neither exists.
  bool extrapolated_stress(const engine::ParticleData& d, const operators::NeighbourTable& t, int w,
                           Mat2& S, double& szz) const;
  /// The same fits evaluated at (px, py) (at_w: the point is x_w itself).
  bool fitted_stress(const engine::ParticleData& d, const operators::NeighbourTable& t, int w,
                     double px, double py, bool at_w, Stress4& s) const;
  /// The body velocity extrapolated to (px, py): dummy w's own velocity fit, else the
  /// neighbouring dummies' fits (only the ghosts' if `ghosts_only`: a ghost's) evaluated there
  /// (Shepard average); false if neither exists. With `along` (a unit vector) also the same
  /// fits' derivative along it at (px, py) into *dv_along [1/time].
  bool fitted_velocity(const std::vector<problem::Group>& groups, const engine::ParticleData& d,
                       const operators::NeighbourTable& t, int w, double px, double py,
                       bool ghosts_only, Vec2& v, const Vec2* along = nullptr,
                       Vec2* dv_along = nullptr) const;
  /// Adami's mirror data of wall dummy w (a group with a face): vm = the body velocity's
  /// first-order fit at the mirror point x_m = x_w + 2 e n, vp = the wall's velocity at the
  /// face point; false (vm, vp unchanged) where the face or the fits are missing.
  bool mirror_velocity(const std::vector<problem::Group>& groups, const engine::ParticleData& d,
                       const operators::NeighbourTable& t, int w, Vec2& vm, Vec2& vp) const;
  /// Dummy w's stress (S, szz) where it faces the body: the body stress's first-order fit at
  /// the mirror point x_m, r = x_w - x_m; false (nothing changed) where the face or the fits
  /// are missing.
  bool mirror_stress(const engine::ParticleData& d, const operators::NeighbourTable& t, int w,
                     Mat2& S, double& szz, Vec2& r) const;
  /// A ghost's velocity (free_surface_ghosts.hpp, Eq. (G4)): the body velocity's fit at the
  /// mirror point x_m = x_w + 2 e n, plus 2 e (dv_n/dt) t, the rotation the zero shear rate
  /// dv_t/dn = -dv_n/dt carries across the plane (in: the Shepard v, kept without a fit).
  void ghost_velocity(const std::vector<problem::Group>& groups, const engine::ParticleData& d,
                      const operators::NeighbourTable& t, int w, Vec2& v) const;
  /// A ghost's stress (free_surface_ghosts.hpp) from the extrapolated S (in: Shepard S).
  void ghost_stress(const engine::ParticleData& d, const operators::NeighbourTable& t, int w,
                    Mat2& S, double& szz) const;

  Vec2 gravity_;
  Mat2 gravity_projector_;  ///< g g^T / |g|^2 (zero without gravity)
  double h_;
  bool quadratic_;
  std::vector<Vec2> normal_;
  /// Per dummy (index w - n_free): e, the reference distance of X_w beyond its group's face
  /// (the face dx/2 beyond the body's outer centres along n); NaN: no face known.
  std::vector<double> depth_;
  std::vector<GhostPlane> planes_;      ///< per dummy (index w - n_free): free-surface ghosts
  mutable std::vector<StressFit> fit_;  ///< per dummy (index w - n_free): scratch of the pass
};

}  // namespace geo::particles::walls
