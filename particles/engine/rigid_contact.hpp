#pragma once
/// Rigid bodies in contact with the body particles (problem/rigid_body.hpp; particles/README.md,
/// "Rigid bodies"). Each rigid rectangle translates as one body (no rotation; its moment is
/// reported). A body particle a is a disc of radius r = dx/2 against the rectangle: with
/// c_a the rectangle's point nearest x_a, n = (x_a - c_a)/|x_a - c_a| (a face normal where the
/// particle is over a face, radial at the corners: the corners are rounded) and the overlap
/// delta = r - |x_a - c_a| (> 0 in contact), the particle gets the force (per unit thickness)
///   f_n = max(k_n delta - c_n (v_a - V) . n, 0),  c_n = 2 zeta sqrt(k_n m_a),
///   f_t = -k_t xi_t, |f_t| <= mu f_n (Coulomb; xi the tangential spring's elongation,
///         accumulated from the relative tangential velocity while in contact, reset to the
///         limit on slip; mu = 0 smooth, infinity rough), k_t = k_n,
/// with k_n = kappa max_a(rho_a c_a^2) (the soil's P-wave modulus at t = 0: the stiffness of
/// a dx x dx cell, per unit thickness). The body gets minus the sum (its reaction R). A
/// penalty in the spirit of the discrete-element contact (Cundall & Strack 1979), the soil
/// seeing the body as a traction on its surface, never as kernel neighbours.
///
/// Leapfrog, like the particles: forces at x^n with v^{n-1/2}, the kick v^{n+1/2} += kick f/m,
/// the body's M dV/dt = R + M g - P(t) e_y - alpha M V (load drive; V prescribed with a velocity
/// drive), then the drift X^{n+1} = X^n + dt V^{n+1/2} and the springs xi += dt (v_a - V). A
/// particle whose centre still ends inside a rectangle is put back on the nearest face (the
/// relative normal velocity into the body removed; counted in guard_corrections).
#include <vector>

#include "particles/engine/particle_data.hpp"
#include "particles/problem/rigid_body.hpp"

namespace geo::particles::checkpoint {
class Writer;
class Reader;
}  // namespace geo::particles::checkpoint

namespace geo::particles::contact {

/// A rigid body's state and the last evaluation of its contact.
struct RigidState {
  Vec2 u = Vec2::Zero();  ///< displacement from the reference rectangle [length]
  Vec2 V = Vec2::Zero();  ///< velocity (V^{n+1/2} after a step) [length/time]
  long guard_corrections = 0;
};

/// The reaction of the soil on a body at the current state (evaluate()).
struct Reaction {
  Vec2 force = Vec2::Zero();  ///< R [force/length]; R_y > 0: the soil pushes the body up
  double moment = 0.0;        ///< about the rectangle's centre, counter-clockwise positive
  int n_contact = 0;          ///< particles in contact
};

class RigidContact {
 public:
  RigidContact() = default;
  /// k_n from the body particles' P-wave moduli rho c^2 (d.c set); `gravity` acts on the load-
  /// driven bodies.
  RigidContact(const std::vector<problem::RigidBody>& bodies, const engine::ParticleData& d,
               double dx, const Vec2& gravity);

  bool active() const { return !bodies_.empty(); }
  const std::vector<problem::RigidBody>& bodies() const { return bodies_; }
  const RigidState& state(int b) const { return state_[b]; }
  double normal_stiffness() const { return k_n_; }

  /// The contact forces at the current state (x^n, v^{n-1/2}: before the particles' kick).
  void compute(const engine::ParticleData& d);
  /// The kick by the forces of compute(): the body particles by `kick` times f/m, the bodies
  /// (load drive; the applied load at time t).
  void kick(engine::ParticleData& d, double kick, double t);
  /// X += dt V, the tangential springs, the inside-guard.
  void drift(engine::ParticleData& d, double dt);
  /// Body b's reaction at the current state (the forces kick() would apply now).
  Reaction evaluate(const engine::ParticleData& d, int b) const;
  /// The penalty's time-step limit: (sqrt(1 + zeta^2) - zeta) / omega, half the stability
  /// limit of the damped oscillator, for omega = sqrt(k_n / m_a) (lightest body particle) and,
  /// for a load-driven body, sqrt(N k_n / M) (N: the particles across its width).
  double stable_dt() const;

  void save(checkpoint::Writer& w) const;
  void restore(checkpoint::Reader& r);

 private:
  struct Force {
    bool touch = false;
    Vec2 f = Vec2::Zero();      ///< on the particle
    Vec2 point = Vec2::Zero();  ///< the rectangle's nearest point c_a
    double xi_t = 0.0;          ///< the spring after the Coulomb cap (along t)
    Vec2 t = Vec2::Zero();      ///< tangent
  };
  Force force_on(const engine::ParticleData& d, int b, int a) const;
  Vec2 lo(int b) const { return bodies_[b].lo + state_[b].u; }
  Vec2 hi(int b) const { return bodies_[b].hi + state_[b].u; }

  std::vector<problem::RigidBody> bodies_;
  std::vector<RigidState> state_;
  std::vector<Vec2> xi_;     ///< tangential springs, [b * n_free + a]
  std::vector<char> touch_;  ///< in contact at the last compute, [b * n_free + a]
  std::vector<Vec2> f_;      ///< the forces of the last compute, [b * n_free + a]
  std::vector<Vec2> R_;      ///< per body: the reaction of the last compute
  int n_free_ = 0;
  double r_ = 0.0, k_n_ = 0.0, m_min_ = 0.0, dx_ = 0.0;
  Vec2 gravity_ = Vec2::Zero();
};

}  // namespace geo::particles::contact
