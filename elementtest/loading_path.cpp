#include "elementtest/loading_path.hpp"

#include <cmath>
#include <stdexcept>

namespace geo::elementtest {

using models::Vec3;

const std::vector<std::string>& path_names() {
  static const std::vector<std::string> names = {
      "simple_shear", "triaxial_undrained",         "triaxial_drained",         "isotropic",
      "oedometer",    "simple_shear_constant_load", "plane_strain_compression", "general"};
  return names;
}

std::string to_string(PathKind path) { return path_names()[static_cast<int>(path)]; }

PathKind path_from_string(const std::string& name) {
  const auto& n = path_names();
  for (std::size_t i = 0; i < n.size(); ++i)
    if (n[i] == name) return static_cast<PathKind>(i);
  throw std::invalid_argument("unknown loading path \"" + name + "\"");
}

std::string control_key(PathKind path) {
  switch (path) {
    case PathKind::simple_shear:
    case PathKind::simple_shear_constant_load:
      return "gamma";
    case PathKind::triaxial_undrained:
    case PathKind::triaxial_drained:
    case PathKind::oedometer:
    case PathKind::plane_strain_compression:
      return "eps_a";
    case PathKind::isotropic:
      return "p";
    case PathKind::general:
      return "duration";
  }
  return "";
}

double shear_strain(const Mat3& F) { return F(0, 1); }
double axial_strain(const Mat3& F) { return 0.0 - std::log(F(1, 1)); }  // no -0
double volumetric_strain(const Mat3& F) { return 0.0 - std::log(F.determinant()); }

double control_value(PathKind path, const Mat3& stress, const Mat3& F) {
  switch (path) {
    case PathKind::simple_shear:
    case PathKind::simple_shear_constant_load:
      return shear_strain(F);
    case PathKind::triaxial_undrained:
    case PathKind::triaxial_drained:
    case PathKind::oedometer:
    case PathKind::plane_strain_compression:
      return axial_strain(F);
    case PathKind::isotropic:
      return models::mean_pressure(stress);
    case PathKind::general:
      return 0.0;  // a general stage runs for its duration
  }
  return 0.0;
}

bool prescribes_velocity_gradient(PathKind path) {
  return path == PathKind::simple_shear || path == PathKind::triaxial_undrained ||
         path == PathKind::oedometer;
}

Mat3 prescribed_velocity_gradient(PathKind path, double sign, const Mat3& F0) {
  Mat3 L = Mat3::Zero();
  switch (path) {
    case PathKind::simple_shear:
      // (L F)_xy = L_xy F_yy, and F_yy is constant under this L.
      L(0, 1) = sign / F0(1, 1);
      break;
    case PathKind::triaxial_undrained:
      // Isochoric axisymmetric about y (docs/sys_camclay.md §3.3 with y as the axis).
      L(0, 0) = 0.5 * sign;
      L(1, 1) = -sign;
      L(2, 2) = 0.5 * sign;
      break;
    case PathKind::oedometer:
      L(1, 1) = -sign;  // K0: lateral strains zero (elementtest/stage_control.hpp)
      break;
    default:
      throw std::invalid_argument(to_string(path) + " has no prescribed velocity gradient");
  }
  return L;
}

Mat3 deformation_gradient_at(const Mat3& L, double tau, const Mat3& F0) {
  const bool diagonal = L(0, 1) == 0.0 && L(0, 2) == 0.0 && L(1, 0) == 0.0 && L(1, 2) == 0.0 &&
                        L(2, 0) == 0.0 && L(2, 1) == 0.0;
  if (diagonal) {
    const Vec3 e(std::exp(L(0, 0) * tau), std::exp(L(1, 1) * tau), std::exp(L(2, 2) * tau));
    return e.asDiagonal() * F0;
  }
  if ((L * L).cwiseAbs().maxCoeff() != 0.0)
    throw std::invalid_argument("deformation_gradient_at: L is neither diagonal nor nilpotent");
  return (Mat3::Identity() + tau * L) * F0;  // exp(L tau) = I + L tau when L L = 0
}

MixedControl mixed_control(PathKind path, double sign) {
  MixedControl mc;
  switch (path) {
    case PathKind::triaxial_drained: {
      mc.D0(1, 1) = -sign;
      Mat3 bx = Mat3::Zero(), bz = Mat3::Zero();
      bx(0, 0) = 1.0;
      bz(2, 2) = 1.0;
      mc.basis = {bx, bz};
      mc.rows = {0, 2};  // Mandel xx, zz
      mc.target = {0.0, 0.0};
      break;
    }
    case PathKind::isotropic: {
      for (int k = 0; k < 6; ++k) {
        models::Vec6 e = models::Vec6::Zero();
        e(k) = 1.0;
        mc.basis.push_back(models::from_mandel(e));
        mc.rows.push_back(k);
        mc.target.push_back(k < 3 ? -sign : 0.0);
      }
      break;
    }
    case PathKind::plane_strain_compression: {
      mc.D0(1, 1) = -sign;  // D_zz = 0 (plane strain), sig_xx held
      Mat3 bx = Mat3::Zero();
      bx(0, 0) = 1.0;
      mc.basis = {bx};
      mc.rows = {0};
      mc.target = {0.0};
      break;
    }
    case PathKind::simple_shear_constant_load: {
      mc.shear_by_F = sign;  // gamma' = F_xy' = L_xy F_yy = sign; sig_yy held by D_yy
      Mat3 by = Mat3::Zero();
      by(1, 1) = 1.0;
      mc.basis = {by};
      mc.rows = {1};
      mc.target = {0.0};
      break;
    }
    default:
      throw std::invalid_argument(to_string(path) + " is not a mixed-control path");
  }
  return mc;
}

}  // namespace geo::elementtest
