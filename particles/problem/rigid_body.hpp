#pragma once
/// Rigid bodies of a boundary-value run file ("rigid", docs/interface.md): a rectangle that
/// translates as one body, driven by a velocity or by a load, in contact with the body
/// particles by a penalty law (engine/rigid_contact.hpp; particles/README.md, "Rigid bodies").
/// It carries no particles: the soil sees it as a traction on its surface, never as kernel
/// neighbours.
#include <algorithm>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "common/json_input.hpp"
#include "particles/deformation.hpp"

namespace geo::particles::problem {

struct Particles;

struct RigidBody {
  std::string name;
  std::string label;                          ///< in messages: "rigid 'name'"
  std::string json_path;                      ///< for messages
  Vec2 lo = Vec2::Zero(), hi = Vec2::Zero();  ///< the rectangle at t = 0 [length]
  /// velocity: the body moves at `velocity` throughout; load: its motion follows from
  /// M dV/dt = R + M g + P(t) - alpha M V with R the contact reaction and P = (0, -min(rate t,
  /// force)).
  enum class Drive { velocity, load } drive = Drive::velocity;
  Vec2 velocity = Vec2::Zero();  ///< velocity drive [length/time]
  double mass = 0.0;             ///< load drive: M per unit thickness [mass/length]
  double force = 0.0;            ///< load drive: target downward force (>= 0) [force/length]
  double rate = 0.0;     ///< load drive: ramp dP/dt [force/length/time]; infinity: applied at once
  bool fixed_x = true;   ///< load drive: horizontal motion suppressed (V_x = 0)
  double damping = 0.0;  ///< load drive: mass-proportional damping -alpha M V [1/time]
  /// Coulomb coefficient of the contact: 0 smooth, infinity rough (no slip).
  double friction = std::numeric_limits<double>::infinity();
  double stiffness_factor = 1.0;  ///< kappa: k_n = kappa * max_a(rho_a c_a^2) [force/length^2]
  double damping_ratio = 0.5;     ///< zeta: c_n = 2 zeta sqrt(k_n m_a)
  /// Downward force of the load drive at time t (>= 0).
  double applied(double t) const { return std::min(force, rate * t); }
};

/// Reads the optional "rigid" array of the top-level object `r` into `out`: each entry's
/// rectangle must be a proper box and contain no body particle of `P` (the first n_body);
/// `name_of` reads and checks an entry's "name". Throws InputError naming the file and the
/// JSON path.
void read_rigid_bodies(ObjectReader& r, const Particles& P, int n_body,
                       const std::function<std::string(ObjectReader&)>& name_of,
                       std::vector<RigidBody>& out);

}  // namespace geo::particles::problem
