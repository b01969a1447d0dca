#include "elementtest/stage_control.hpp"

#include <cmath>
#include <stdexcept>

namespace geo::elementtest {

using models::Vec6;

namespace {

/// Mandel weights of the signed deviator q_s = (s_xx + s_zz)/2 - s_yy and of p = -tr s/3
/// (normal components only, so Mandel and plain weights coincide).
Vec6 q_weights() { return (Vec6() << 0.5, -1.0, 0.5, 0.0, 0.0, 0.0).finished(); }
Vec6 p_weights() { return Vec6(-1.0 / 3.0, -1.0 / 3.0, -1.0 / 3.0, 0.0, 0.0, 0.0); }
/// tau = sig_xy: the Mandel component is sqrt(2) sig_xy.
Vec6 tau_weights() {
  Vec6 w = Vec6::Zero();
  w(3) = 1.0 / std::sqrt(2.0);
  return w;
}
Vec6 unit(int k) {
  Vec6 w = Vec6::Zero();
  w(k) = 1.0;
  return w;
}
Mat3 e(int i, int j) {
  Mat3 m = Mat3::Zero();
  m(i, j) = 1.0;
  return m;
}

/// Appends the stress constraint of `key` (rate `sign`) to mc.
void add_stress_constraint(MixedControl& mc, const std::string& key, double sign) {
  if (key == "q") {
    mc.weights.push_back(q_weights());
  } else if (key == "p") {
    mc.weights.push_back(p_weights());
  } else if (key == "tau") {
    mc.weights.push_back(tau_weights());
  } else if (key == "eta") {
    mc.eta_row = static_cast<int>(mc.weights.size());
    mc.weights.push_back(Vec6::Zero());  // set from the stress in the right-hand side
  } else {
    throw std::invalid_argument("no stress constraint for control key " + key);
  }
  mc.target.push_back(sign);
}

/// Converts the row constraints of `mc` to weight constraints (same equations).
void rows_to_weights(MixedControl& mc) {
  for (int r : mc.rows) mc.weights.push_back(unit(r));
  mc.rows.clear();
}

}  // namespace

const std::vector<std::string>& component_names() {
  static const std::vector<std::string> n = {"xx", "yy", "zz", "xy", "yz", "zx"};
  return n;
}

std::array<int, 2> component_ij(int k) {
  static const int ij[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 2}, {2, 0}};
  return {ij[k][0], ij[k][1]};
}

const std::vector<std::string>& control_keys(PathKind path) {
  static const std::vector<std::string> shear = {"gamma", "tau"};
  static const std::vector<std::string> undrained = {"eps_a", "q", "eta"};
  static const std::vector<std::string> drained = {"eps_a", "q", "p", "eta"};
  static const std::vector<std::string> oedo = {"eps_a", "p"};
  static const std::vector<std::string> plane = {"eps_a"};
  static const std::vector<std::string> iso = {"p"};
  static const std::vector<std::string> general = {"duration"};
  switch (path) {
    case PathKind::simple_shear:
    case PathKind::simple_shear_constant_load:
      return shear;
    case PathKind::triaxial_undrained:
      return undrained;
    case PathKind::triaxial_drained:
      return drained;
    case PathKind::oedometer:
      return oedo;
    case PathKind::plane_strain_compression:
      return plane;
    case PathKind::isotropic:
      return iso;
    case PathKind::general:
      return general;
  }
  return general;
}

bool is_stress_key(const std::string& key) {
  return key == "p" || key == "q" || key == "eta" || key == "tau";
}

double signed_deviator(const Mat3& s) { return 0.5 * (s(0, 0) + s(2, 2)) - s(1, 1); }

double control_value(const std::string& key, const Mat3& stress, const Mat3& F) {
  if (key == "gamma") return shear_strain(F);
  if (key == "eps_a") return axial_strain(F);
  if (key == "p") return models::mean_pressure(stress);
  if (key == "q") return signed_deviator(stress);
  if (key == "eta") return signed_deviator(stress) / models::mean_pressure(stress);
  if (key == "tau") return stress(0, 1);
  return 0.0;  // duration (general stages start at 0)
}

bool prescribes_velocity_gradient(PathKind path, const std::string& key) {
  return prescribes_velocity_gradient(path) && key == control_key(path);
}

MixedControl mixed_control(PathKind path, const std::string& key, double sign) {
  if (key == control_key(path)) return mixed_control(path, sign);  // the original paths
  MixedControl mc;
  switch (path) {
    case PathKind::simple_shear:  // constant volume: L = u e_x (x) e_y
      mc.basis = {e(0, 1)};
      break;
    case PathKind::simple_shear_constant_load:  // D_yy and L_xy unknown, sig_yy held
      mc.basis = {e(1, 1), e(0, 1)};
      mc.weights = {unit(1)};
      mc.target = {0.0};
      break;
    case PathKind::triaxial_undrained:  // isochoric axisymmetric: D = u diag(1/2, -1, 1/2)
      mc.basis = {Mat3(Eigen::Vector3d(0.5, -1.0, 0.5).asDiagonal())};
      break;
    case PathKind::triaxial_drained:  // D = diag(u_x, u_y, u_z), lateral stresses held
      mc.basis = {e(0, 0), e(1, 1), e(2, 2)};
      mc.rows = {0, 2};
      mc.target = {0.0, 0.0};
      rows_to_weights(mc);
      break;
    case PathKind::oedometer:  // D = u e_y (x) e_y
      mc.basis = {e(1, 1)};
      break;
    default:
      throw std::invalid_argument(to_string(path) + " has no control key " + key);
  }
  add_stress_constraint(mc, key, sign);
  return mc;
}

MixedControl mixed_control(const GeneralRates& g) {
  MixedControl mc;
  for (int k = 0; k < 6; ++k) {
    const auto [i, j] = component_ij(k);
    Mat3 b = Mat3::Zero();
    b(i, j) = 1.0;
    b(j, i) = 1.0;
    if (i == j) b(i, i) = 1.0;
    if (g.stress[k]) {
      mc.basis.push_back(b);
      mc.weights.push_back(k < 3 ? unit(k) : Vec6(unit(k) / std::sqrt(2.0)));
      mc.target.push_back(g.rate[k]);
    } else {
      mc.D0 += g.rate[k] * b;  // D_ij = D_ji = rate (tensor component)
    }
  }
  return mc;
}

}  // namespace geo::elementtest
