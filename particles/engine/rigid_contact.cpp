#include "particles/engine/rigid_contact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "particles/checkpoint.hpp"

namespace geo::particles::contact {

namespace {

double cross(const Vec2& a, const Vec2& b) { return a(0) * b(1) - a(1) * b(0); }

/// Outward normal and distance of the face of [lo, hi] nearest p (p inside or on it).
void nearest_face(const Vec2& p, const Vec2& lo, const Vec2& hi, Vec2& n, double& dist) {
  const double dd[4] = {p(0) - lo(0), hi(0) - p(0), p(1) - lo(1), hi(1) - p(1)};
  const Vec2 normals[4] = {Vec2(-1, 0), Vec2(1, 0), Vec2(0, -1), Vec2(0, 1)};
  int k = 0;
  for (int i = 1; i < 4; ++i)
    if (dd[i] < dd[k]) k = i;
  n = normals[k];
  dist = dd[k];
}

}  // namespace

RigidContact::RigidContact(const std::vector<problem::RigidBody>& bodies,
                           const engine::ParticleData& d, double dx, const Vec2& gravity)
    : bodies_(bodies),
      state_(bodies.size()),
      n_free_(d.n_free),
      r_(0.5 * dx),
      dx_(dx),
      gravity_(gravity) {
  if (bodies_.empty()) return;
  xi_.assign(bodies_.size() * static_cast<std::size_t>(n_free_), Vec2::Zero());
  touch_.assign(xi_.size(), 0);
  f_.assign(xi_.size(), Vec2::Zero());
  R_.assign(bodies_.size(), Vec2::Zero());
  double modulus = 0.0;
  m_min_ = std::numeric_limits<double>::infinity();
  for (int a = 0; a < n_free_; ++a) {
    const double m = d.rho[a] * d.c[a] * d.c[a];
    if (std::isfinite(m)) modulus = std::max(modulus, m);
    m_min_ = std::min(m_min_, d.m[a]);
  }
  k_n_ = modulus;  // times each body's kappa in force_on
  for (std::size_t b = 0; b < bodies_.size(); ++b)
    if (bodies_[b].drive == problem::RigidBody::Drive::velocity) state_[b].V = bodies_[b].velocity;
}

RigidContact::Force RigidContact::force_on(const engine::ParticleData& d, int b, int a) const {
  Force out;
  const Vec2 x(d.x[a], d.y[a]);
  const Vec2 L = lo(b), H = hi(b);
  if (x(0) < L(0) - r_ || x(0) > H(0) + r_ || x(1) < L(1) - r_ || x(1) > H(1) + r_) return out;
  Vec2 n;
  double dist;
  Vec2 c(std::clamp(x(0), L(0), H(0)), std::clamp(x(1), L(1), H(1)));
  if (c == x) {
    // The centre inside or on the rectangle: the nearest face (the guard keeps this rare).
    nearest_face(x, L, H, n, dist);
    c = x - dist * n;
    dist = -dist;
  } else {
    const Vec2 s = x - c;
    dist = s.norm();
    n = s / dist;
  }
  const double delta = r_ - dist;
  if (!(delta > 0.0)) return out;
  const problem::RigidBody& rb = bodies_[b];
  const double k = rb.stiffness_factor * k_n_;
  const Vec2 v_rel = Vec2(d.vx[a], d.vy[a]) - state_[b].V;
  const double c_n = 2.0 * rb.damping_ratio * std::sqrt(k * d.m[a]);
  const double fn = std::max(k * delta - c_n * v_rel.dot(n), 0.0);
  const Vec2 t(-n(1), n(0));
  double xi_t = xi_[static_cast<std::size_t>(b) * n_free_ + a].dot(t);
  double ft = -k * xi_t - c_n * v_rel.dot(t);
  if (rb.friction == 0.0) {
    ft = xi_t = 0.0;
  } else if (std::abs(ft) > rb.friction * fn) {
    ft = std::copysign(rb.friction * fn, ft);  // slip: the spring at the Coulomb limit
    xi_t = -ft / k;
  }
  out.touch = true;
  out.f = fn * n + ft * t;
  out.point = c;
  out.xi_t = xi_t;
  out.t = t;
  return out;
}

Reaction RigidContact::evaluate(const engine::ParticleData& d, int b) const {
  Reaction r;
  const Vec2 centre = 0.5 * (lo(b) + hi(b));
  for (int a = 0; a < n_free_; ++a) {
    const Force f = force_on(d, b, a);
    if (!f.touch) continue;
    r.force -= f.f;
    r.moment += cross(f.point - centre, -f.f);
    ++r.n_contact;
  }
  return r;
}

void RigidContact::compute(const engine::ParticleData& d) {
  // Serial, in particle order: the sums are the same for any thread count.
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    R_[b].setZero();
    for (int a = 0; a < n_free_; ++a) {
      const std::size_t i = b * n_free_ + a;
      const Force f = force_on(d, static_cast<int>(b), a);
      touch_[i] = f.touch;
      f_[i] = f.f;
      if (!f.touch) {
        xi_[i].setZero();
        continue;
      }
      xi_[i] = f.xi_t * f.t;
      R_[b] -= f.f;
    }
  }
}

void RigidContact::kick(engine::ParticleData& d, double kick, double t) {
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    for (int a = 0; a < n_free_; ++a) {
      const std::size_t i = b * n_free_ + a;
      if (!touch_[i]) continue;
      d.vx[a] += kick * f_[i](0) / d.m[a];
      d.vy[a] += kick * f_[i](1) / d.m[a];
    }
    const problem::RigidBody& rb = bodies_[b];
    RigidState& s = state_[b];
    if (rb.drive == problem::RigidBody::Drive::velocity) {
      s.V = rb.velocity;
      continue;
    }
    const Vec2 load(0.0, -rb.applied(t));
    s.V += kick * ((R_[b] + load) / rb.mass + gravity_ - rb.damping * s.V);
    if (rb.fixed_x) s.V(0) = 0.0;
  }
}

void RigidContact::drift(engine::ParticleData& d, double dt) {
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    RigidState& s = state_[b];
    s.u += dt * s.V;
    for (int a = 0; a < n_free_; ++a) {
      const std::size_t i = b * n_free_ + a;
      if (touch_[i]) xi_[i] += dt * (Vec2(d.vx[a], d.vy[a]) - s.V);
    }
    // Guard: no particle centre ends inside the rectangle.
    const Vec2 L = lo(static_cast<int>(b)), H = hi(static_cast<int>(b));
    for (int a = 0; a < n_free_; ++a) {
      const Vec2 x(d.x[a], d.y[a]);
      if (!(x(0) > L(0) && x(0) < H(0) && x(1) > L(1) && x(1) < H(1))) continue;
      Vec2 n;
      double dist;
      nearest_face(x, L, H, n, dist);
      d.x[a] += dist * n(0);
      d.y[a] += dist * n(1);
      const double vn = (Vec2(d.vx[a], d.vy[a]) - s.V).dot(n);
      if (vn < 0.0) {
        d.vx[a] -= vn * n(0);
        d.vy[a] -= vn * n(1);
      }
      ++s.guard_corrections;
    }
  }
}

double RigidContact::stable_dt() const {
  double dt = std::numeric_limits<double>::infinity();
  for (const problem::RigidBody& rb : bodies_) {
    const double z = rb.damping_ratio, k = rb.stiffness_factor * k_n_;
    const double f = std::sqrt(1.0 + z * z) - z;
    dt = std::min(dt, f / std::sqrt(k / m_min_));
    if (rb.drive == problem::RigidBody::Drive::load) {
      const double n = std::floor((rb.hi(0) - rb.lo(0)) / dx_) + 1.0;
      dt = std::min(dt, f / std::sqrt(n * k / rb.mass));
      if (rb.damping > 0.0) dt = std::min(dt, 1.0 / rb.damping);
    }
  }
  return dt;
}

void RigidContact::save(checkpoint::Writer& w) const {
  w.section("rigid_contact");
  for (const RigidState& s : state_) {
    for (double v : {s.u(0), s.u(1), s.V(0), s.V(1)}) w.f64(v);
    w.i64(s.guard_corrections);
  }
  std::vector<double> xi;
  xi.reserve(2 * xi_.size());
  for (const Vec2& v : xi_) xi.insert(xi.end(), {v(0), v(1)});
  w.f64s(xi);
}

void RigidContact::restore(checkpoint::Reader& r) {
  r.section("rigid_contact");
  for (RigidState& s : state_) {
    s.u(0) = r.f64();
    s.u(1) = r.f64();
    s.V(0) = r.f64();
    s.V(1) = r.f64();
    s.guard_corrections = r.i64();
  }
  const std::vector<double> xi = r.f64s();
  if (xi.size() != 2 * xi_.size()) throw checkpoint::Error("rigid contact springs of another size");
  for (std::size_t i = 0; i < xi_.size(); ++i) xi_[i] = Vec2(xi[2 * i], xi[2 * i + 1]);
}

}  // namespace geo::particles::contact
