#include "particles/engine/momentum_stress.hpp"

#include "particles/stabilisation.hpp"

namespace geo::particles::forces {

MomentumStress::MomentumStress(const Options& options)
    : eta_(options.viscosity),
      as_epsilon_(options.stab.as_epsilon),
      as_on_(options.stab.as_epsilon > 0.0) {}

void MomentumStress::allocate(int n) {
  sxx.resize(n);
  syy.resize(n);
  sxy.resize(n);
  for (auto* v : {&qxx, &qyy, &qxy}) v->resize(n);
  if (as_on_)
    for (auto* v : {&as_xx, &as_yy, &as_xy}) v->assign(n, 0.0);
}

void MomentumStress::refresh(int p, const models::Mat3& s, const Mat2& L, double rho) {
  const double eta = eta_;
  sxx[p] = s(0, 0) + 2.0 * eta * L(0, 0);
  syy[p] = s(1, 1) + 2.0 * eta * L(1, 1);
  sxy[p] = s(0, 1) + eta * (L(0, 1) + L(1, 0));
  refresh_over_rho(p, rho);
  if (as_on_) {
    const Mat2 R = particles::artificial_stress(s(0, 0), s(1, 1), s(0, 1), rho, as_epsilon_);
    as_xx[p] = R(0, 0);
    as_yy[p] = R(1, 1);
    as_xy[p] = R(0, 1);
  }
}

}  // namespace geo::particles::forces
