#include "particles/problem/boundary_value.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

#include "common/error.hpp"
#include "common/output.hpp"
#include "particles/input_checks.hpp"
#include "particles/kernel.hpp"
#include "particles/problem/initial_velocity.hpp"
#include "particles/problem/problem.hpp"
#include "particles/problem/region.hpp"
#include "particles/run_file.hpp"

namespace geo::particles::problem {

namespace {

/// The material's initial state rebuilt at a particle from its local (geostatic) stress: the
/// block's initial_state with "p" / "stress" / "v" replaced by the stress, through the
/// model's own initial_state (SYS Cam-clay: p0~ from the block's ocr, structure and zeta at the
/// local stress, v0 from the state relation; other models: the stress and their defaults).
models::State local_initial_state(const models::Material& m, const models::Mat3& sig,
                                  const std::string& file, const std::string& path,
                                  const Vec2& at) {
  Json init = m.resolved.value("initial_state", Json::object());
  if (!init.is_object()) init = Json::object();
  for (const char* k : {"p", "stress", "v"}) init.erase(k);
  init["stress"] = Json::array();
  for (int i = 0; i < 3; ++i) init["stress"].push_back({sig(i, 0), sig(i, 1), sig(i, 2)});
  try {
    ObjectReader r(init, path, file);
    std::vector<std::string> warnings;
    return m.model->initial_state(r, warnings);
  } catch (const InputError& e) {
    throw InputError(file, path,
                     "the model's initial state at the particle (" + format_double(at(0)) + ", " +
                         format_double(at(1)) + "), p = " + format_double(-sig.trace() / 3.0) +
                         ", fails: " + e.message() + " (raise p_min)");
  }
}

Vec2 vec2(ObjectReader& r, const std::string& key) {
  const std::vector<double> v = r.number_array(key);
  if (v.size() != 2 || !std::isfinite(v[0]) || !std::isfinite(v[1]))
    r.fail(key, "expected [x, y] (two finite numbers)");
  return Vec2(v[0], v[1]);
}

std::string name_of(ObjectReader& r, std::vector<std::string>& used) {
  const std::string n = r.string("name");
  if (n.empty() || n.find_first_of(",\" \t\n") != std::string::npos)
    r.fail("name", "must be non-empty without spaces, commas or quotes (it names CSV columns)");
  if (std::find(used.begin(), used.end(), n) != used.end())
    r.fail("name", "\"" + n + "\" is already used by another body or group");
  used.push_back(n);
  return n;
}

Contact read_contact(ObjectReader& r, double& mu, const std::string& fallback) {
  if (r.has("contact") && r.json().at("contact").is_object()) {
    ObjectReader c = r.object("contact");
    mu = c.number("friction");
    if (!(mu >= 0.0) || !std::isfinite(mu)) c.fail("friction", "must be >= 0");
    c.finish();
    return Contact::friction;
  }
  return pick<Contact>(r, "contact", {"no_slip", "free_slip"}, fallback);
}

struct PendingRegion {
  Region region;
  std::string path, label;
};

/// Progress guard (input_checks.hpp): end.time over the initial time step of the engine's
/// rule (dt = min(cfl h / max c_p, 0.25 sqrt(h / |g|), 1/alpha while damped, max_dt), c_p of each
/// body's material at its initial state; the initial velocities are left out, so the estimate
/// errs towards fewer steps) must not exceed max_steps: end.time = 4294967297 s is refused, at
/// the path of the limit that sets dt (/gravity, /damping/alpha, else /end/time).
void check_work(const Numerics& c, const Problem& pb, double end_time) {
  const double h = c.h_over_dx * pb.dx;
  double c_max = 0.0, rho_min = std::numeric_limits<double>::infinity();
  for (const Body& b : pb.bodies) {
    const double c_p = b.material.model->wave_speed(b.material.initial, b.density);
    if (std::isfinite(c_p)) c_max = std::max(c_max, c_p);
    rho_min = std::min(rho_min, b.density);
  }
  double dt = initial_dt(c, h, c_max, rho_min);
  // The limit that sets dt is named: an absurd gravity or damping is reported at its own path.
  std::string path = "/end/time", hint = "check end.time and cfl";
  if (pb.gravity.norm() > 0.0 && 0.25 * std::sqrt(h / pb.gravity.norm()) < dt) {
    dt = 0.25 * std::sqrt(h / pb.gravity.norm());
    path = "/gravity";
    hint = "|gravity| = " + format_double(pb.gravity.norm()) +
           " sets the time step 0.25 sqrt(h / |g|); check gravity and end.time";
  }
  if (pb.damping.alpha > 0.0 && pb.damping.until > 0.0 && 1.0 / pb.damping.alpha < dt) {
    dt = 1.0 / pb.damping.alpha;
    path = "/damping/alpha";
    hint = "damping.alpha = " + format_double(pb.damping.alpha) +
           " sets the time step 1 / alpha; check damping.alpha and end.time";
  }
  if (!std::isfinite(dt)) return;  // no stiffness, no load: nothing to estimate from
  check_step_count(c, end_time, dt, path, "end.time", hint);
}

}  // namespace

void read_boundary_value(ObjectReader& r, RunFile& run) {
  const Numerics& c = run.numerics;
  const std::string& file = c.file;
  Problem* pb = &run.problem;
  Schedule& sched = run.schedule;
  const Kernel kern(c.kernel, c.h_over_dx);  // in units of dx
  const double dx = positive(r, "dx");
  pb->dx = dx;
  const double support = kern.support() * dx;
  pb->gravity = r.has("gravity") ? vec2(r, "gravity") : Vec2(Vec2::Zero());

  std::vector<std::string> names;
  std::vector<PendingRegion> regions;  // every region so far (overlap check)
  Particles& P = pb->particles;
  // Fills a region, checks it is non-empty and overlaps no earlier region.
  double n_estimate = 0.0;  // particles of all regions so far, from their areas
  auto fill = [&](ObjectReader& o, const std::string& label) {
    Region g = read_region(o, "region", dx);
    const std::string path = o.child_path("region");
    n_estimate += g.area() / (dx * dx);  // checked before the lattice is filled
    const std::string too_many = memory_shortfall(n_estimate, kern.support());
    if (!too_many.empty())
      throw InputError(file, path, "with dx = " + format_double(dx) + ", " + too_many);
    std::vector<LatticePoint> pts = fill_region(g, dx);
    if (pts.empty())
      throw InputError(file, path,
                       "holds no particle: no cell centre of the dx = " + format_double(dx) +
                           " lattice lies inside it");
    for (const PendingRegion& q : regions)
      for (const LatticePoint& lp : pts)
        if (q.region.contains(lp.x, 1e-9 * dx))
          throw InputError(file, path,
                           "overlaps " + q.label + " (" + q.path + "): the particle at (" +
                               format_double(lp.x(0)) + ", " + format_double(lp.x(1)) +
                               ") lies inside both");
    regions.push_back({g, path, label});
    return std::make_pair(g, pts);
  };

  // Bodies.
  const Json& bodies = r.value("bodies");
  if (!bodies.is_array() || bodies.empty()) r.fail("bodies", "expected a non-empty array");
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const std::string path = "/bodies/" + std::to_string(k);
    if (!bodies[k].is_object()) throw InputError(file, path, "expected an object");
    ObjectReader b(bodies[k], path, file);
    Body body;
    body.name = name_of(b, names);
    body.label = "body '" + body.name + "'";
    body.material = models::load_material(b, "material");
    try {
      models::check_rate_supported(*body.material.model, c.rate);
    } catch (const std::invalid_argument& e) {
      r.fail("objective_rate", e.what());
    }
    body.density = positive(b, "density");
    bool geostatic = false;
    double K0 = 0.0, surface = 0.0, p_min = 0.0;
    std::string geostatic_path;
    if (b.has("initial_stress") && b.json().at("initial_stress").is_object()) {
      ObjectReader is = b.object("initial_stress");
      ObjectReader gs = is.object("geostatic");
      K0 = gs.number("K0");
      if (!(K0 >= 0.0) || !std::isfinite(K0)) gs.fail("K0", "must be >= 0");
      surface = gs.number("surface_y");
      p_min = gs.number("p_min", 0.0);
      if (!(p_min >= 0.0) || !std::isfinite(p_min)) gs.fail("p_min", "must be >= 0");
      geostatic_path = gs.path();
      gs.finish();
      is.finish();
      geostatic = true;
    } else {
      b.choice("initial_stress", {"zero"}, "zero");
    }
    const InitialVelocity iv = read_initial_velocity(b, "initial_velocity");
    std::optional<Region> clamp;  // bodies[].clamp: the body particles held at v = 0
    std::string clamp_path;
    if (b.has("clamp")) {
      ObjectReader cl = b.object("clamp");
      clamp = read_region(cl, "region", dx);
      clamp_path = cl.child_path("region");
      cl.finish();
    }
    auto [g, pts] = fill(b, "body '" + body.name + "'");
    std::size_t n_held = 0;
    const double area = g.area();
    // Rectangles: m = rho dx^2 (n dx^2 = area exactly); polygons: m = rho A / n, so that
    // the body's mass is rho times its exact area (particle volume A / n).
    const double vol = g.shape == Region::Shape::rectangle ? dx * dx : area / pts.size();
    for (const LatticePoint& lp : pts) {
      P.X.push_back(lp.x(0));
      P.Y.push_back(lp.x(1));
      P.kind.push_back(Kind::body);
      P.body.push_back(static_cast<int>(k));
      P.group.push_back(-1);
      P.li.push_back(lp.i);
      P.lj.push_back(lp.j);
      P.mass.push_back(body.density * vol);
      P.rho0.push_back(body.density);
      models::State s = body.material.initial;
      if (geostatic) {
        // sig_yy = rho g_y (surface - y) (tension positive: compressive below the surface
        // for g_y < 0), sig_xx = sig_zz = K0 sig_yy, zero above the surface; where the mean
        // pressure is below p_min, the stress of the same ratio K0 with p = p_min.
        const double syy = body.density * pb->gravity(1) * std::max(surface - lp.x(1), 0.0);
        models::Mat3 sig = models::Mat3::Zero();
        sig(0, 0) = sig(2, 2) = K0 * syy;
        sig(1, 1) = syy;
        const double p_loc = -sig.trace() / 3.0;
        if (p_loc < p_min) {
          sig.setZero();
          sig(0, 0) = sig(2, 2) = -3.0 * p_min * K0 / (1.0 + 2.0 * K0);
          sig(1, 1) = -3.0 * p_min / (1.0 + 2.0 * K0);
        }
        s = local_initial_state(body.material, sig, file, geostatic_path, lp.x);
      }
      P.initial.push_back(s);
      const bool held = clamp && clamp->contains(lp.x, 1e-9 * dx);
      n_held += held;
      P.held.push_back(held);
      const Vec2 v = held ? Vec2(Vec2::Zero()) : iv.at(lp.x);
      P.vx0.push_back(v(0));
      P.vy0.push_back(v(1));
    }
    if (clamp && n_held == 0)
      throw InputError(file, clamp_path, "holds no particle of " + body.label);
    b.finish();
    pb->bodies.push_back(std::move(body));
  }
  const double rho_default = pb->bodies[0].density;
  read_rigid_bodies(
      r, P, static_cast<int>(P.size()), [&](ObjectReader& o) { return name_of(o, names); },
      pb->rigid);

  // Walls and prescribed groups: their particles, in group order (sorted below).
  struct GroupPts {
    std::vector<LatticePoint> pts;
    double vol;
  };
  std::vector<GroupPts> gpts;
  auto read_groups = [&](const std::string& key, Kind kind) {
    if (!r.has(key)) return;
    const Json& arr = r.value(key);
    if (!arr.is_array()) r.fail(key, "expected an array");
    for (std::size_t k = 0; k < arr.size(); ++k) {
      const std::string path = "/" + key + "/" + std::to_string(k);
      if (!arr[k].is_object()) throw InputError(file, path, "expected an object");
      ObjectReader o(arr[k], path, file);
      Group g;
      g.kind = kind;
      g.json_path = path;
      g.name = name_of(o, names);
      g.label = "group '" + g.name + "'";
      g.contact = read_contact(o, g.friction, "no_slip");
      g.density = positive(o, "density", rho_default);
      if (kind == Kind::prescribed) {
        const Json& v = o.value("velocity");
        if (v.is_array()) {
          g.v0 = vec2(o, "velocity");
        } else if (v.is_object()) {
          ObjectReader vo = o.object("velocity");
          g.v0 = vo.has("v0") ? vec2(vo, "v0") : Vec2(Vec2::Zero());
          g.x0 = vo.has("x0") ? vec2(vo, "x0") : Vec2(Vec2::Zero());
          const Json& L = vo.value("L");
          if (!L.is_array() || L.size() != 2 || !L[0].is_array() || !L[1].is_array() ||
              L[0].size() != 2 || L[1].size() != 2)
            vo.fail("L", "expected [[L_xx, L_xy], [L_yx, L_yy]]");
          for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j) {
              if (!L[i][j].is_number()) vo.fail("L", "expected numbers");
              g.L(i, j) = L[i][j].get<double>();
            }
          vo.finish();
        } else {
          o.fail("velocity", "expected [vx, vy] or {\"v0\", \"L\", \"x0\"}");
        }
        if (o.has("release_time")) {
          g.release_time = o.number("release_time");
          if (!(g.release_time >= 0.0)) o.fail("release_time", "must be >= 0");
        }
      }
      auto [reg, pts] = fill(o, (kind == Kind::wall ? "wall '" : "group '") + g.name + "'");
      if (kind == Kind::wall && reg.shape == Region::Shape::rectangle &&
          reg.thickness() + 1e-9 * dx < support - 0.5 * dx)
        throw InputError(file, path + "/region",
                         "wall thinner than the kernel support: " + format_double(reg.thickness()) +
                             " < kappa h - dx/2 = " + format_double(support - 0.5 * dx) +
                             " (the dummy layers must cover the support of the body particle "
                             "next to the wall)");
      g.rectangle = reg.shape == Region::Shape::rectangle;
      if (g.rectangle) {
        g.box_lo = reg.points[0];
        g.box_hi = reg.points[1];
      }
      o.finish();
      pb->groups.push_back(g);
      gpts.push_back({pts, dx * dx});
    }
  };
  read_groups("walls", Kind::wall);
  read_groups("prescribed", Kind::prescribed);
  // Dummy groups ordered by release time, latest first (never released first), so that a
  // release removes the last particles.
  std::vector<int> order(pb->groups.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return pb->groups[a].release_time > pb->groups[b].release_time;
  });
  for (int gi : order) {
    const Group& g = pb->groups[gi];
    for (const LatticePoint& lp : gpts[gi].pts) {
      P.X.push_back(lp.x(0));
      P.Y.push_back(lp.x(1));
      P.kind.push_back(g.kind);
      P.body.push_back(-1);
      P.group.push_back(gi);
      P.li.push_back(lp.i);
      P.lj.push_back(lp.j);
      P.mass.push_back(g.density * gpts[gi].vol);
      P.rho0.push_back(g.density);
      P.initial.push_back(pb->bodies[0].material.initial);
      P.initial.back().stress.setZero();
    }
  }

  if (r.has("damping")) {
    ObjectReader d = r.object("damping");
    const std::string type = d.choice("type", {"mass_proportional", "local"}, "mass_proportional");
    if (type == "local") {
      // Cundall's local non-viscous damping (particles/README.md, "Boundary-value problems").
      pb->damping.local = d.number("coefficient");
      if (!(pb->damping.local >= 0.0) || !(pb->damping.local < 1.0))
        d.fail("coefficient", "must lie in [0, 1) (0.8 is usual)");
    } else {
      pb->damping.alpha = d.number("alpha");
      if (!(pb->damping.alpha >= 0.0) || !std::isfinite(pb->damping.alpha))
        d.fail("alpha", "must be >= 0 [1/time]");
    }
    pb->damping.until = d.number("until", pb->damping.until);
    d.finish();
  }
  {
    ObjectReader e = r.object("end");
    sched.end = positive(e, "time");
    if (e.has("rest")) {
      ObjectReader rs = e.object("rest");
      Rest& rest = sched.rest;
      rest.max_speed = rs.number("max_speed", 0.0);
      rest.ke_ratio = rs.number("ke_ratio", 0.0);
      rest.after = rs.number("after", 0.0);
      if (rest.max_speed < 0.0) rs.fail("max_speed", "must be >= 0");
      if (rest.ke_ratio < 0.0) rs.fail("ke_ratio", "must be >= 0");
      if (!rest.on()) rs.fail("max_speed", "give max_speed or ke_ratio (> 0)");
      rs.finish();
    }
    e.finish();
  }
  {
    ObjectReader o = optional_object(r, "output");
    sched.every = positive(o, "every_time", sched.end / 100.0);
    sched.checkpoint_every_s = checkpoint_every_s(o);
    if (o.has("snapshots")) sched.snapshots = o.number_array("snapshots");
    for (std::size_t i = 0; i < sched.snapshots.size(); ++i)
      if (!(sched.snapshots[i] >= 0.0) || sched.snapshots[i] > sched.end)
        throw InputError(file, "/output/snapshots/" + std::to_string(i),
                         "must lie between 0 and end.time");
    std::sort(sched.snapshots.begin(), sched.snapshots.end());
    if (o.has("probes")) {
      ObjectReader pr = o.object("probes");
      for (auto it = pr.json().begin(); it != pr.json().end(); ++it) {
        Probe p;
        p.name = it.key();
        if (p.name.empty() || p.name.find_first_of(",\" \t\n") != std::string::npos)
          pr.fail(it.key(), "probe names must be non-empty without spaces, commas or quotes");
        p.point = vec2(pr, it.key());
        // The probe reports its nearest body particle: one farther than dx from every body
        // particle would report a point the user did not ask for.
        const problem::Particles& P = pb->particles;
        const int a = nearest_body_particle(P.X, P.Y, pb->n_body(), p.point);
        if (a < 0 || !((Vec2(P.X[a], P.Y[a]) - p.point).squaredNorm() <= pb->dx * pb->dx))
          pr.fail(it.key(), "no body particle within dx = " + format_double(pb->dx) +
                                " of the point (" + format_double(p.point(0)) + ", " +
                                format_double(p.point(1)) +
                                "): a probe reports the nearest body particle in the reference "
                                "configuration, so the point must lie in or on a body");
        pb->probes.push_back(p);
      }
      pr.finish();
    }
    o.finish();
  }
  {
    bool release = false;
    for (const Group& g : pb->groups) release |= std::isfinite(g.release_time);
    if (release && c.options.configuration == Configuration::reference)
      throw InputError(file, "/options/configuration",
                       "\"reference\" cannot be combined with a prescribed release_time");
  }
  check_work(c, *pb, sched.end);
  r.finish();
  // The bvp's own keys as given; the numerics and the materials resolved.
  // Time-based progress: s = t; tolerances relative to end.time.
  sched.snapshot_abs = 1e-12 * sched.end;
  sched.progress_tolerance = 1e-12 * sched.end;
  Json numerics = std::move(run.resolved);
  run.resolved = r.json();
  run.resolved.update(numerics);
  for (std::size_t k = 0; k < pb->bodies.size(); ++k) {
    run.resolved["bodies"][k]["material"] = pb->bodies[k].material.resolved;
    const auto& w = pb->bodies[k].material.warnings;
    run.warnings.insert(run.warnings.end(), w.begin(), w.end());
  }
}

}  // namespace geo::particles::problem
