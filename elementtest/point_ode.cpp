#include "elementtest/point_ode.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "common/output.hpp"

namespace geo::elementtest {

using models::Branch;
using models::Status;
using models::Vec6;

PointOde::PointOde(const models::Model& model, models::RateKind kind)
    : model_(model),
      kind_(kind),
      n_internal_(static_cast<int>(model.internal_variables().size())) {}

void PointOde::begin_stage(PathKind path, double sign, double t0, const Mat3& F0) {
  begin_stage(path, control_key(path), sign, t0, F0);
}

void PointOde::begin_stage(PathKind path, const std::string& key, double sign, double t0,
                           const Mat3& F0) {
  path_ = path;
  sign_ = sign;
  t0_ = t0;
  F0_ = F0;
  integrate_F_ = !prescribes_velocity_gradient(path, key);
  if (integrate_F_) {
    mixed_ = mixed_control(path, key, sign);
    L_.setZero();
  } else {
    L_ = prescribed_velocity_gradient(path, sign, F0);
  }
}

void PointOde::begin_general(const GeneralRates& rates, double t0, const Mat3& F0) {
  path_ = PathKind::general;
  sign_ = 1.0;
  t0_ = t0;
  F0_ = F0;
  integrate_F_ = true;
  mixed_ = mixed_control(rates);
  L_.setZero();
}

void PointOde::pack(const models::State& state, const Mat3& F, double* y) const {
  models::store_sym(state.stress, y);
  for (int i = 0; i < n_internal_; ++i) y[6 + i] = state.internal(i);
  if (integrate_F_)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) y[6 + n_internal_ + 3 * i + j] = F(i, j);
}

void PointOde::unpack(double t, const double* y, models::State& state, Mat3& F) const {
  state.stress = models::load_sym(y);
  state.internal.resize(n_internal_);
  for (int i = 0; i < n_internal_; ++i) state.internal(i) = y[6 + i];
  if (integrate_F_) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) F(i, j) = y[6 + n_internal_ + 3 * i + j];
  } else {
    F = deformation_gradient_at(L_, t - t0_, F0_);
  }
}

void PointOde::evaluate(double t, const double* y, Branch mode, Evaluation& ev,
                        bool material_rates) const {
  unpack(t, y, ev.state, ev.F);
  ev.message.clear();
  if (!ev.state.stress.allFinite() || !ev.state.internal.allFinite() || !ev.F.allFinite() ||
      !(ev.F.determinant() > 0.0)) {
    ev.status = Status::reduce_step;
    ev.message = "non-finite state or det F <= 0";
    return;
  }
  if (integrate_F_) {
    solve_mixed(ev, mode);
    if (ev.status != Status::ok) return;
  } else {
    ev.L = L_;
    ev.status = model_.rate(ev.state, models::sym(L_), mode, ev.rates, false);
    if (ev.status != Status::ok) {
      ev.message = ev.rates.message;
      return;
    }
  }
  if (!material_rates) return;
  models::material_rates(model_, kind_, ev.state, ev.L, ev.F, ev.rates);
  if (!ev.rates.stress_rate.allFinite() || !ev.rates.internal_rate.allFinite()) {
    ev.status = Status::reduce_step;
    ev.message = "non-finite rates";
  }
}

/// Mixed control (docs/elementtest.md §3.4 (a)): the material stress rate is linear in D for a
/// fixed branch, s'(D) = T : D + C(D), with T the model's Mandel tangent and C the spin or
/// Truesdell terms of models::material_rate (linear in L = D). Newton on the unknowns u_k of
/// D = D0 + sum u_k B_k; for rate-linear models the second evaluation already satisfies the
/// constraints to round-off (residual below 1e-13 of the stress rate) and ends the loop.
void PointOde::solve_mixed(Evaluation& ev, Branch mode) const {
  const int n = static_cast<int>(mixed_.basis.size());
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd A(n, n);
  Eigen::VectorXd res(n);
  // Constraint weights (extensions of elementtest/stage_control.hpp); empty: Mandel rows.
  const bool weighted = !mixed_.weights.empty();
  std::vector<Vec6> w = mixed_.weights;
  if (mixed_.eta_row >= 0) {
    // d eta = (d q_s - eta d p) / p with q_s = (s_xx + s_zz)/2 - s_yy, p = -tr s / 3.
    const double p = models::mean_pressure(ev.state.stress);
    if (!(p > 0.0)) {
      ev.status = Status::reduce_step;
      ev.message = "eta control needs p' > 0";
      return;
    }
    const double eta = signed_deviator(ev.state.stress) / p;
    Vec6 g = Vec6::Zero();
    g << 0.5 + eta / 3.0, -1.0 + eta / 3.0, 0.5 + eta / 3.0, 0.0, 0.0, 0.0;
    w[mixed_.eta_row] = g / p;
  }
  Mat3 D0 = mixed_.D0;
  if (mixed_.shear_by_F != 0.0) D0(0, 1) = mixed_.shear_by_F / ev.F(1, 1);
  const bool spin = (D0 - D0.transpose()).cwiseAbs().maxCoeff() > 0.0 ||
                    std::any_of(mixed_.basis.begin(), mixed_.basis.end(), [](const Mat3& B) {
                      return (B - B.transpose()).cwiseAbs().maxCoeff() > 0.0;
                    });
  for (int iter = 0; iter < 8; ++iter) {
    Mat3 D = D0;
    for (int k = 0; k < n; ++k) D += u(k) * mixed_.basis[k];
    ev.L = D;  // a velocity gradient (with spin when D0 or the basis are not symmetric)
    ev.status = model_.rate(ev.state, spin ? models::sym(D) : D, mode, ev.rates, true);
    if (ev.status != Status::ok) {
      ev.message = ev.rates.message;
      return;
    }
    const Vec6 m = models::to_mandel(
        models::material_rate(kind_, ev.state.stress, ev.rates.stress_rate, D, ev.F));
    double scale = m.norm();
    for (int r = 0; r < n; ++r) {
      res(r) = (weighted ? w[r].dot(m) : m(mixed_.rows[r])) - mixed_.target[r];
      scale += std::abs(mixed_.target[r]);
    }
    if (res.norm() <= 1e-13 * scale) return;  // constraints hold to round-off
    for (int k = 0; k < n; ++k) {
      const Mat3& B = mixed_.basis[k];
      const Vec6 col =
          ev.rates.tangent * models::to_mandel(spin ? models::sym(B) : B) +
          models::to_mandel(models::material_rate(kind_, ev.state.stress, Mat3::Zero(), B, ev.F));
      for (int r = 0; r < n; ++r) A(r, k) = weighted ? w[r].dot(col) : col(mixed_.rows[r]);
    }
    Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
    const double rc = lu.rcond();
    if (!(rc > 1e-13)) {
      ev.status = Status::reduce_step;
      ev.message = "mixed-control system is singular (rcond " + format_double(rc) + ") on " +
                   to_string(path_);
      return;
    }
    const Eigen::VectorXd du = -lu.solve(res);
    if (!du.allFinite()) {
      ev.status = Status::reduce_step;
      ev.message = "mixed-control solve gave non-finite stretchings";
      return;
    }
    // Round-off level: the correction is below 1e-12 of the stretching.
    if (du.norm() <= 1e-12 * (D0.norm() + u.norm())) return;
    u += du;
  }
  ev.status = Status::reduce_step;
  ev.message = "mixed-control Newton loop did not converge on " + to_string(path_);
}

void PointOde::rates_to_vector(const Evaluation& ev, double* ydot) const {
  models::store_sym(ev.rates.stress_rate, ydot);
  for (int i = 0; i < n_internal_; ++i)
    ydot[6 + i] = i < ev.rates.internal_rate.size() ? ev.rates.internal_rate(i) : 0.0;
  if (integrate_F_) {
    const Mat3 Fdot = ev.L * ev.F;  // F' = L F
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) ydot[6 + n_internal_ + 3 * i + j] = Fdot(i, j);
  }
}

}  // namespace geo::elementtest
