#pragma once
/// Stress, strain and invariant control of a stage (docs/interface.md "Element test file",
/// "Extensions: laboratory paths"). Every named path fixes the kinematics (which components of
/// the velocity gradient L are prescribed and which are unknown) and the constraints the
/// unknowns must satisfy; the stage's control key chooses the quantity driven at rate +-1 per
/// unit pseudo-time:
///   strain keys  gamma (F_xy), eps_a (-ln F_yy);
///   stress keys  p (-tr sigma/3), q (signed deviator q_s = sigma'_a - sigma'_r, compression
///                positive: (sig_xx + sig_zz)/2 - sig_yy in the tension-positive output),
///                eta (q_s / p), tau (sig_xy).
/// Stress keys add a constraint on the MATERIAL rate of the Cauchy stress (linear for p, q, tau;
/// for eta the gradient of q_s/p at the current stress), solved inside the right-hand side by
/// algebraic elimination with the model's tangent (docs/elementtest.md §3.4 (a)).
#include <array>
#include <string>
#include <vector>

#include "elementtest/loading_path.hpp"

namespace geo::elementtest {

/// Control keys a path accepts; the first one is the default (strain) key.
const std::vector<std::string>& control_keys(PathKind path);
/// True for p, q, eta and tau.
bool is_stress_key(const std::string& key);
/// Current value of a control key (see the file comment).
double control_value(const std::string& key, const Mat3& stress, const Mat3& F);
/// Signed triaxial deviator q_s = (sig_xx + sig_zz)/2 - sig_yy (compression positive, axis y).
double signed_deviator(const Mat3& stress);

/// True when (path, key) is a prescribed constant velocity gradient (no unknowns).
bool prescribes_velocity_gradient(PathKind path, const std::string& key);

/// The `general` path: each plain component (xx yy zz xy yz zx) is strain controlled (a
/// stretching rate D_ij, tensor component) or stress controlled (a Cauchy stress rate), with
/// rates per unit pseudo-time already resolved from the stage's targets. No spin (L = D).
struct GeneralRates {
  std::array<bool, 6> stress{};  ///< true: component is stress controlled
  std::array<double, 6> rate{};  ///< D_ij' or sig_ij' per unit pseudo-time
};

/// Mixed control for (path, key) at rate `sign` of the controlled quantity.
MixedControl mixed_control(PathKind path, const std::string& key, double sign);
/// Mixed control of the general path.
MixedControl mixed_control(const GeneralRates& rates);

/// Plain component index (xx yy zz xy yz zx) -> (i, j).
std::array<int, 2> component_ij(int k);
/// "xx", "yy", "zz", "xy", "yz", "zx".
const std::vector<std::string>& component_names();

}  // namespace geo::elementtest
