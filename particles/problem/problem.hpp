#pragma once
/// A particle problem: the particles (reference positions, kind, body, group, mass, initial
/// state), the bodies' materials, the wall / prescribed groups and the loads. Everything
/// here is read from a run file (problem/boundary_value.hpp) or built from the simple-shear
/// specimen (simple_shear.hpp); the engine (simulation.hpp) knows nothing about regions.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "models/material.hpp"
#include "particles/deformation.hpp"
#include "particles/problem/rigid_body.hpp"

namespace geo::particles::problem {

/// What a particle is. Bodies carry material and move by the momentum equation; walls are
/// fixed dummy particles; prescribed particles move with a given velocity field.
enum class Kind : signed char { body = 0, wall = 1, prescribed = 2 };

/// Contact condition of a dummy-particle group (walls, and prescribed groups with the wall
/// treatment): the dummy velocity and shear stress (particles/README.md, "Walls").
/// traction_free: the ghosts beyond a free surface (free_surface_ghosts.hpp), not a wall.
enum class Contact { no_slip, free_slip, friction, traction_free };

/// Stress carried by a non-body group. homogeneous: one material point integrated along
/// the group's affine deformation F = I + t L (the simple-shear ring); dummy: extrapolated
/// from the neighbouring body particles each step (Adami, Hu & Adams 2012).
enum class GroupStress { homogeneous, dummy };

struct Body {
  std::string name;
  std::string label;  ///< in messages: "body 'name'" ("free" for the simple-shear specimen)
  models::Material material;
  double density = 0.0;  ///< rho0 [mass/length^3]
};

struct Group {
  std::string name;
  std::string label;  ///< in messages: "group 'name'" ("prescribed" for the simple-shear ring)
  Kind kind = Kind::wall;
  Contact contact = Contact::no_slip;
  double friction = 0.0;  ///< Coulomb coefficient mu (contact friction)
  GroupStress stress = GroupStress::dummy;
  int material_body = -1;  ///< homogeneous: the body whose material the group carries
  /// Prescribed velocity v = v0 + L (X - x0), evaluated at the reference position X (each
  /// particle moves on a straight line: x = X + t v); zero for walls.
  Vec2 v0 = Vec2::Zero();
  Mat2 L = Mat2::Zero();
  Vec2 x0 = Vec2::Zero();
  /// Time at which the group is removed (a gate); infinity: never.
  double release_time = std::numeric_limits<double>::infinity();
  double density = 0.0;  ///< dummy particles' density (mass = density dx^2)
  /// The group's region is an axis-aligned rectangle: its faces have the normals +-e_x,
  /// +-e_y, and a wall's dummy normal is the face the body touches (engine/walls.hpp).
  bool rectangle = false;
  Vec2 box_lo = Vec2::Zero(), box_hi = Vec2::Zero();  ///< the rectangle (rectangle groups)
  std::string json_path;                              ///< for messages
};

/// Structure of arrays, one entry per particle. Order: body particles first (body by body),
/// then wall particles, then prescribed particles (those released earliest last).
struct Particles {
  std::vector<double> X, Y;
  std::vector<Kind> kind;
  std::vector<int> body;     ///< body index (-1 for wall / prescribed)
  std::vector<int> group;    ///< group index (-1 for body particles)
  std::vector<int> li, lj;   ///< lattice indices within the region (labels only)
  std::vector<double> mass;  ///< per unit thickness
  std::vector<double> rho0;
  std::vector<models::State> initial;
  /// Initial velocity (bodies[].initial_velocity); empty: zero for body particles.
  std::vector<double> vx0, vy0;
  /// Body particles held at zero velocity (bodies[].clamp: a clamp made of the body's own
  /// particles, so every pair with it is a body pair); empty: none.
  std::vector<char> held;
  std::size_t size() const { return X.size(); }
};

/// A named reference point whose nearest body particle (in the reference configuration)
/// is reported in history.csv.
struct Probe {
  std::string name;
  Vec2 point = Vec2::Zero();
};

/// Damping of the body particles while t < until: mass-proportional viscous a -= alpha v,
/// and/or Cundall's local non-viscous damping a -= local |a| sign(v) per component.
struct Damping {
  double alpha = 0.0;  ///< [1/time]
  double local = 0.0;  ///< Cundall coefficient in [0, 1) (FLAC's default 0.8)
  double until = std::numeric_limits<double>::infinity();
};

/// The run's progress variable, value = scale * t: "t" (scale 1) for boundary-value problems,
/// "gamma" = shear_rate * t for the simple shear. Named in breakdown reasons and progress lines.
struct Progress {
  std::string name = "t";
  double scale = 1.0;
  double at(double t) const { return scale * t; }
};

struct Problem {
  double dx = 0.0;
  std::vector<Body> bodies;
  std::vector<Group> groups;
  std::vector<RigidBody> rigid;  ///< rigid bodies in contact (no particles; rigid_body.hpp)
  Particles particles;
  Vec2 gravity = Vec2::Zero();
  Damping damping;
  std::vector<Probe> probes;
  /// An affine reference velocity field v = L x (the simple shear's homogeneous field,
  /// L = [[0, rate], [0, 0]]): the initial velocity of every particle, and the field whose
  /// fluctuation the runaway check compares with its own kinetic energy (options.ke_limit).
  /// Absent: the initial velocity is zero (plus bodies[].initial_velocity) and only the
  /// absolute limit options.ke_floor (if > 0) applies.
  std::optional<Mat2> reference_field;
  Progress progress;
  // When outputs are written and the run ends: the run file's Schedule (particles/schedule.hpp).
  int n_body() const;
};

/// The body particle nearest `point` among the first n_body positions (X, Y) (body particles
/// come first, in the problem as in the engine): a probe's particle. -1 when n_body is 0.
int nearest_body_particle(const std::vector<double>& X, const std::vector<double>& Y, int n_body,
                          const Vec2& point);

}  // namespace geo::particles::problem
