#pragma once
/// The loading paths of docs/interface.md ("Element test file"). Each stage drives one
/// controlled quantity (gamma, eps_a or p) at rate +-1 per unit pseudo-time, so the stage
/// length in pseudo-time is |end - start| and end values are absolute (cycles work).
///
/// Two kinds of path:
///  - prescribed velocity gradient (simple_shear, triaxial_undrained): L is constant over the
///    stage, so F(t) = exp(L (t - t0)) F0 is known in closed form (det F = 1 to round-off);
///  - mixed control (triaxial_drained, isotropic): D = D0 + sum_k u_k B_k, and the unknowns
///    u_k are solved inside the right-hand side from the model's tangent so that chosen
///    components of the MATERIAL stress rate take prescribed values (docs/elementtest.md §3.4,
///    algebraic elimination); the constrained stresses then stay fixed to round-off.
#include <string>
#include <vector>

#include "models/tensor.hpp"

namespace geo::elementtest {

using models::Mat3;

/// The first four are the original paths; the laboratory paths of elementtest/stage_control.hpp
/// follow (new values are appended so the old ones keep their numbers).
enum class PathKind {
  simple_shear,
  triaxial_undrained,
  triaxial_drained,
  isotropic,
  oedometer,                   ///< K0: D = diag(0, D_yy, 0)
  simple_shear_constant_load,  ///< drained simple shear, sig_yy held, D_xx = D_zz = 0
  plane_strain_compression,    ///< D_zz = 0, sig_xx held, eps_a driven
  general                      ///< per-component strain or stress control
};

/// "simple_shear", "triaxial_undrained", "triaxial_drained", "isotropic", "oedometer",
/// "simple_shear_constant_load", "plane_strain_compression", "general".
const std::vector<std::string>& path_names();
std::string to_string(PathKind path);
/// Throws std::invalid_argument for an unknown name.
PathKind path_from_string(const std::string& name);

/// Key of a stage's default end value: "gamma" (simple shear paths), "eps_a" (triaxial,
/// oedometer, plane strain), "p" (isotropic), "duration" (general).
std::string control_key(PathKind path);

/// Engineering shear gamma = F_xy (docs/interface.md, simple shear).
double shear_strain(const Mat3& F);
/// Logarithmic axial strain eps_a = -ln F_yy (compression positive).
double axial_strain(const Mat3& F);
/// Volumetric strain eps_v = -ln det F (compression positive).
double volumetric_strain(const Mat3& F);

/// Current value of the quantity a path controls.
double control_value(PathKind path, const Mat3& stress, const Mat3& F);

/// True for paths with a prescribed constant velocity gradient.
bool prescribes_velocity_gradient(PathKind path);

/// Constant L of a prescribed path, scaled so that the controlled quantity changes at rate
/// `sign` (+1 or -1) per unit pseudo-time, given F0 at the stage start:
///  simple_shear        L = (sign / F0_yy) e_x (x) e_y   (F_xy' = (L F)_xy = sign)
///  triaxial_undrained  L = sign diag(1/2, -1, 1/2)      (eps_a' = -L_yy = sign, tr L = 0)
///  oedometer           L = sign diag(0, -1, 0)          (eps_a' = sign, lateral strains zero)
Mat3 prescribed_velocity_gradient(PathKind path, double sign, const Mat3& F0);

/// F(t0 + tau) = exp(L tau) F0 for a constant L that is diagonal or nilpotent (L L = 0);
/// these are the only L prescribed_velocity_gradient returns.
Mat3 deformation_gradient_at(const Mat3& L, double tau, const Mat3& F0);

/// Mixed control of a stage: L = D (no spin) = D0 + sum_k u_k basis[k]; the Mandel
/// components `rows` of the material stress rate must equal `target`.
/// Extensions (elementtest/stage_control.hpp): D0 and the basis may be non-symmetric (then they
/// are velocity gradients L with spin, the model gets sym L); with `weights` non-empty the
/// constraint r is weights[r] . (Mandel material stress rate) = target[r] instead of a single
/// Mandel row; constraint `eta_row` uses the gradient of eta = q_s/p at the current stress;
/// `shear_by_F` != 0 sets L_xy = shear_by_F / F_yy (gamma' = shear_by_F when F_yy varies).
struct MixedControl {
  Mat3 D0 = Mat3::Zero();
  std::vector<Mat3> basis;
  std::vector<int> rows;
  std::vector<double> target;
  std::vector<models::Vec6> weights;
  int eta_row = -1;
  double shear_by_F = 0.0;
};

/// triaxial_drained: D_yy = -sign (eps_a' = sign), D_xx and D_zz solved so that the lateral
///   Cauchy stresses stay constant (material rates of sig_xx and sig_zz are zero);
/// isotropic: all six components of D solved so that the material stress rate is
///   -sign I (p' = sign, deviatoric stress constant).
MixedControl mixed_control(PathKind path, double sign);

}  // namespace geo::elementtest
