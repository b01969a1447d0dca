#include "particles/engine/stress_fit.hpp"

namespace geo::particles::walls {

Stress4 StressFit::at(double x, double y, double xw, double yw) const {
  Stress4 s;
  for (int c = 0; c < 4; ++c) s[c] = value[c] + grad_x[c] * (x - xw) + grad_y[c] * (y - yw);
  return s;
}

Vec2 StressFit::velocity_at(double x, double y, double xw, double yw) const {
  Vec2 v = velocity + velocity_grad_x * (x - xw) + velocity_grad_y * (y - yw);
  if (quadratic) {
    const Vec2 r(x - xw, y - yw);
    const double nr = normal.dot(r), tr = tangent.dot(r);
    v += velocity_tt * (tr * tr) + velocity_nt * (nr * tr);
  }
  return v;
}

Vec2 StressFit::velocity_derivative_at(const Vec2& s, double x, double y, double xw,
                                       double yw) const {
  Vec2 dv = velocity_grad_x * s(0) + velocity_grad_y * s(1);
  if (quadratic) {
    // d/ds of v_tt T^2 + v_nt N T with N = n . r, T = t . r.
    const Vec2 r(x - xw, y - yw);
    const double nr = normal.dot(r), tr = tangent.dot(r), ns = normal.dot(s), ts = tangent.dot(s);
    dv += velocity_tt * (2.0 * tr * ts) + velocity_nt * (ns * tr + nr * ts);
  }
  return dv;
}

StressFit fit_body_stress(const engine::ParticleData& d, const operators::NeighbourTable& t, int w,
                          double h) {
  StressFit f;
  auto basis = [&](int b) {
    return Eigen::Vector3d(1.0, (d.x[b] - d.x[w]) / h, (d.y[b] - d.y[w]) / h);
  };
  // om: the value, d/dX and d/dY weights.
  f.ok = conditioned_body_fit<3>(d, t, w, basis, [&](int b, const Eigen::Vector3d& om) {
    const models::Mat3& sb = d.state[b].stress;
    const Stress4 sig{sb(0, 0), sb(1, 1), sb(2, 2), sb(0, 1)};
    for (int c = 0; c < 4; ++c) {
      f.value[c] += om(0) * sig[c];
      f.grad_x[c] += om(1) / h * sig[c];
      f.grad_y[c] += om(2) / h * sig[c];
    }
    const Vec2 vb(d.vx[b], d.vy[b]);
    f.velocity += om(0) * vb;
    f.velocity_grad_x += om(1) / h * vb;
    f.velocity_grad_y += om(2) / h * vb;
  });
  return f;
}

void fit_tangential_quadratic(const engine::ParticleData& d, const operators::NeighbourTable& t,
                              int w, double h, const Vec2& n, StressFit& f) {
  using Vec5 = Eigen::Matrix<double, 5, 1>;
  if (!f.ok || !(n.squaredNorm() > 0.0)) return;
  const Vec2 tw(-n(1), n(0));
  auto basis = [&](int b) {
    const Vec2 r((d.x[b] - d.x[w]) / h, (d.y[b] - d.y[w]) / h);
    const double N = n.dot(r), T = tw.dot(r);
    Vec5 p;
    p << 1.0, N, T, T * T, N * T;
    return p;
  };
  Vec2 c[5] = {Vec2::Zero(), Vec2::Zero(), Vec2::Zero(), Vec2::Zero(), Vec2::Zero()};
  const bool ok = conditioned_body_fit<5>(d, t, w, basis, [&](int b, const Vec5& om) {
    const Vec2 vb(d.vx[b], d.vy[b]);
    for (int i = 0; i < 5; ++i) c[i] += om(i) * vb;
  });
  if (!ok) return;
  // Back to x, y: grad = (c_N n^T + c_T t^T) / h per velocity component.
  f.velocity = c[0];
  f.velocity_grad_x = (c[1] * n(0) + c[2] * tw(0)) / h;
  f.velocity_grad_y = (c[1] * n(1) + c[2] * tw(1)) / h;
  f.velocity_tt = c[3] / (h * h);
  f.velocity_nt = c[4] / (h * h);
  f.normal = n;
  f.tangent = tw;
  f.quadratic = true;
}

}  // namespace geo::particles::walls
