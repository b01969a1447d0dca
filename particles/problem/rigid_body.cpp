#include "particles/problem/rigid_body.hpp"

#include <cmath>

#include "common/error.hpp"
#include "common/output.hpp"
#include "particles/input_checks.hpp"
#include "particles/problem/problem.hpp"

namespace geo::particles::problem {

namespace {

/// Coulomb coefficient of "contact": "rough" (infinity), "smooth" (0) or {"friction": mu}.
double read_friction(ObjectReader& o) {
  if (o.has("contact") && o.json().at("contact").is_object()) {
    ObjectReader c = o.object("contact");
    const double mu = c.number("friction");
    if (!(mu >= 0.0) || !std::isfinite(mu)) c.fail("friction", "must be a finite number >= 0");
    c.finish();
    return mu;
  }
  const std::string k = o.choice("contact", {"rough", "smooth"}, "rough");
  return k == "rough" ? std::numeric_limits<double>::infinity() : 0.0;
}

void read_rectangle(ObjectReader& o, RigidBody& b) {
  ObjectReader reg = o.object("region");
  const std::vector<double> v = reg.number_array("rectangle");
  if (v.size() != 4 || !std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); }))
    reg.fail("rectangle", "expected [x0, y0, x1, y1] (four finite numbers)");
  if (!(v[2] > v[0]) || !(v[3] > v[1]))
    reg.fail("rectangle", "expected x1 > x0 and y1 > y0 (a rigid body is a rectangle)");
  reg.finish();
  b.lo = Vec2(v[0], v[1]);
  b.hi = Vec2(v[2], v[3]);
}

void read_drive(ObjectReader& o, RigidBody& b) {
  const bool vel = o.has("velocity"), load = o.has("load");
  if (vel == load)
    o.fail(vel ? "load" : "",
           "give exactly one drive: \"velocity\": [vx, vy] or \"load\": {\"mass\", \"force\", "
           "\"rate\"}");
  if (vel) {
    const std::vector<double> v = o.number_array("velocity");
    if (v.size() != 2 || !std::isfinite(v[0]) || !std::isfinite(v[1]))
      o.fail("velocity", "expected [vx, vy] (two finite numbers)");
    b.velocity = Vec2(v[0], v[1]);
    return;
  }
  b.drive = RigidBody::Drive::load;
  ObjectReader l = o.object("load");
  b.mass = positive(l, "mass");
  b.force = l.number("force", 0.0);
  if (!(b.force >= 0.0) || !std::isfinite(b.force))
    l.fail("force", "must be a finite number >= 0 (the downward force per unit thickness)");
  b.rate = l.number("rate", std::numeric_limits<double>::infinity());
  if (!(b.rate > 0.0)) l.fail("rate", "must be > 0 [force/length/time]");
  b.fixed_x = l.choice("horizontal", {"fixed", "free"}, "fixed") == "fixed";
  b.damping = l.number("damping", 0.0);
  if (!(b.damping >= 0.0) || !std::isfinite(b.damping)) l.fail("damping", "must be >= 0 [1/time]");
  l.finish();
}

}  // namespace

void read_rigid_bodies(ObjectReader& r, const Particles& P, int n_body,
                       const std::function<std::string(ObjectReader&)>& name_of,
                       std::vector<RigidBody>& out) {
  if (!r.has("rigid")) return;
  const Json& arr = r.value("rigid");
  if (!arr.is_array()) r.fail("rigid", "expected an array");
  for (std::size_t k = 0; k < arr.size(); ++k) {
    const std::string path = "/rigid/" + std::to_string(k);
    if (!arr[k].is_object()) throw InputError(r.file(), path, "expected an object");
    ObjectReader o(arr[k], path, r.file());
    RigidBody b;
    b.json_path = path;
    b.name = name_of(o);
    b.label = "rigid '" + b.name + "'";
    read_rectangle(o, b);
    read_drive(o, b);
    b.friction = read_friction(o);
    if (o.has("penalty")) {
      ObjectReader p = o.object("penalty");
      b.stiffness_factor = positive(p, "stiffness_factor", b.stiffness_factor);
      b.damping_ratio = p.number("damping_ratio", b.damping_ratio);
      if (!(b.damping_ratio >= 0.0) || !(b.damping_ratio <= 2.0))
        p.fail("damping_ratio", "must lie in [0, 2]");
      p.finish();
    }
    o.finish();
    for (int a = 0; a < n_body; ++a)
      if (P.X[a] > b.lo(0) && P.X[a] < b.hi(0) && P.Y[a] > b.lo(1) && P.Y[a] < b.hi(1))
        throw InputError(r.file(), path + "/region",
                         "overlaps a body: the body particle at (" + format_double(P.X[a]) + ", " +
                             format_double(P.Y[a]) + ") lies inside the rigid rectangle");
    for (const RigidBody& q : out)
      if (b.lo(0) < q.hi(0) && q.lo(0) < b.hi(0) && b.lo(1) < q.hi(1) && q.lo(1) < b.hi(1))
        throw InputError(r.file(), path + "/region",
                         "overlaps " + q.label + " (" + q.json_path + ")");
    out.push_back(b);
  }
}

}  // namespace geo::particles::problem
