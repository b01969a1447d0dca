#include "particles/engine/particle_data.hpp"

#include <algorithm>

#include "particles/engine/affine_field.hpp"
#include "particles/engine/step_status.hpp"

namespace geo::particles::engine {

ParticleData make_particle_data(const problem::Problem& pb, BoundaryState boundary_state) {
  const problem::Particles& P = pb.particles;
  ParticleData d;
  d.n_total = static_cast<int>(P.size());
  for (int p = 0; p < d.n_total; ++p) {
    if (P.kind[p] == problem::Kind::body) d.n_free = p + 1;
    const int g = P.group[p];
    if (g >= 0 && pb.groups[g].stress == problem::GroupStress::dummy) d.n_dummy_end = p + 1;
  }
  d.n_dummy_end = std::max(d.n_dummy_end, d.n_free);
  d.n_op = boundary_state == BoundaryState::computed ? d.n_total : d.n_dummy_end;
  d.li = P.li;
  d.lj = P.lj;
  d.kind = P.kind;
  d.body = P.body;
  d.group = P.group;
  d.m = P.mass;
  d.rho0 = P.rho0;
  d.mat.resize(d.n_total);
  for (int p = 0; p < d.n_total; ++p) {
    const int g = d.group[p];
    d.mat[p] = d.body[p] >= 0
                   ? d.body[p]
                   : (g >= 0 && pb.groups[g].material_body >= 0 ? pb.groups[g].material_body : 0);
  }
  d.sticks.resize(d.n_total);
  for (int p = 0; p < d.n_total; ++p) {
    const int g = d.group[p];
    d.sticks[p] = p < d.n_free || (g >= 0 && pb.groups[g].contact == problem::Contact::no_slip);
  }
  if (std::any_of(P.held.begin(), P.held.end(), [](char h) { return h != 0; })) d.held = P.held;
  const std::size_t n = d.n_total;
  d.X = P.X;
  d.Y = P.Y;
  d.x = d.X;
  d.y = d.Y;
  // Initial velocity: the reference field (absent: zero), plus bodies[].initial_velocity for
  // the body particles (they come first); groups: their prescribed velocity.
  const Mat2 Lref = pb.reference_field ? *pb.reference_field : Mat2::Zero();
  d.vx.resize(n);
  d.vy.resize(n);
  for (int p = 0; p < d.n_free; ++p) {
    const Vec2 v = affine_velocity(Lref, d.X[p], d.Y[p]);
    d.vx[p] = v(0);
    d.vy[p] = v(1);
  }
  if (!P.vx0.empty())
    for (int p = 0; p < d.n_free; ++p) {
      d.vx[p] += P.vx0[p];
      d.vy[p] += P.vy0[p];
    }
  for (std::size_t p = d.n_free; p < n; ++p) {
    const Vec2 v = group_velocity(pb.groups[d.group[p]], d.X[p], d.Y[p]);
    d.vx[p] = v(0);
    d.vy[p] = v(1);
  }
  d.ax.assign(n, 0.0);
  d.ay.assign(n, 0.0);
  d.rho = d.rho0;
  d.rho_next = d.rho0;
  d.c.assign(n, 0.0);
  d.state = P.initial;
  d.F.assign(n, Mat2::Identity());
  d.floor_resets.assign(n, 0);
  d.dilation_caps.assign(n, 0);
  d.F_new = d.F;
  d.theta.assign(n, polar_angle(Mat2::Identity()));
  d.L_A.assign(n, Mat2::Zero());
  // Initial velocity gradient: the reference field's (enters the viscous stress only).
  d.L.assign(n, Lref);
  d.spin.assign(n, 0.0);
  d.status.assign(n, kOk);
  return d;
}

}  // namespace geo::particles::engine
