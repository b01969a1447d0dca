#include "particles/rigid_history.hpp"

#include <cmath>

namespace geo::particles {

std::vector<std::string> rigid_columns(const Simulation& sim) {
  std::vector<std::string> h;
  const contact::RigidContact& rc = sim.rigid_contact();
  if (!rc.active()) return h;
  for (const problem::RigidBody& b : rc.bodies())
    for (const char* q : {"_fx", "_fy", "_mz", "_ux", "_uy", "_vx", "_vy", "_load", "_contacts"})
      h.push_back(b.name + q);
  h.push_back("wall_guard");
  return h;
}

void append_rigid_row(const Simulation& sim, std::vector<double>& row) {
  const contact::RigidContact& rc = sim.rigid_contact();
  if (!rc.active()) return;
  for (std::size_t b = 0; b < rc.bodies().size(); ++b) {
    const contact::Reaction r = rc.evaluate(sim.particle_data(), static_cast<int>(b));
    const contact::RigidState& s = rc.state(static_cast<int>(b));
    const problem::RigidBody& rb = rc.bodies()[b];
    const double load = rb.drive == problem::RigidBody::Drive::load ? rb.applied(sim.time()) : 0.0;
    row.insert(row.end(), {r.force(0), r.force(1), r.moment, s.u(0), s.u(1), s.V(0), s.V(1), load,
                           static_cast<double>(r.n_contact)});
  }
  row.push_back(static_cast<double>(sim.wall_guard().corrections()));
}

void rigid_meta(const Simulation& sim, Json& m) {
  const walls::WallGuard& g = sim.wall_guard();
  m["wall_guard"] = {{"corrections", g.corrections()},
                     {"impulse", {g.impulse()(0), g.impulse()(1)}},
                     {"rule",
                      "after each drift a body particle that entered a rectangular wall is put "
                      "back on the face it entered through and loses its velocity into the wall; "
                      "impulse: the sum of the impulses the walls gave the particles"}};
  const contact::RigidContact& rc = sim.rigid_contact();
  if (!rc.active()) return;
  Json& out = m["rigid"];
  for (std::size_t b = 0; b < rc.bodies().size(); ++b) {
    const problem::RigidBody& rb = rc.bodies()[b];
    Json j;
    j["drive"] = rb.drive == problem::RigidBody::Drive::load ? "load" : "velocity";
    j["friction"] = std::isfinite(rb.friction) ? Json(rb.friction) : Json("rough (no slip)");
    j["normal_stiffness"] = rb.stiffness_factor * rc.normal_stiffness();
    j["damping_ratio"] = rb.damping_ratio;
    j["guard_corrections"] = rc.state(static_cast<int>(b)).guard_corrections;
    out[rb.name] = j;
  }
  m["time_step"]["contact_limit"] = rc.stable_dt();
}

}  // namespace geo::particles
