// Stabilisation options (particles/stabilisation.hpp): Bonet–Lok kernel-gradient correction
// (first-order consistency at incomplete supports) and the Gray–Monaghan–Swift artificial
// stress (principal-axis form).
#include <catch2/catch.hpp>
#include <cmath>

#include "common/error.hpp"
#include "helpers.hpp"
#include "particles/kernel.hpp"
#include "particles/problem/bvp_config.hpp"
#include "particles/simulation.hpp"
#include "particles/stabilisation.hpp"

using namespace geo::particles;
using namespace geo::particles::test;

namespace {

const char* kBlock = R"({
  "schema_version": 1, "method": "sph", "kernel": "cubic_spline", "h_over_dx": 1.2,
  "dx": 0.1,
  "bodies": [ { "name": "block", "region": { "rectangle": [0.0, 0.0, 1.0, 0.6] },
                "material": { "model": "linear_elastic", "parameters": { "G": 10, "nu": 0.3 } },
                "density": 1.0 } ],
  "end": { "time": 1.0 } })";

RunConfig block(const std::string& patch) {
  geo::Json j = geo::parse_json_text(kBlock, "base");
  j.merge_patch(geo::parse_json_text(patch, "patch"));
  return problem::parse_bvp_config(j, test_file());
}

}  // namespace

TEST_CASE("Bonet-Lok correction makes SPH gradient weights exact for linear fields",
          "[stabilisation]") {
  // A corner particle: neighbours only in one quadrant (the worst incomplete support).
  const Kernel W(KernelKind::cubic_spline, 1.2);
  std::vector<double> rx, ry, g0, g1;
  for (int i = 0; i <= 2; ++i)
    for (int j = 0; j <= 2; ++j) {
      if (i == 0 && j == 0) continue;
      const double r = std::hypot(i, j);
      if (r >= W.support()) continue;
      double w, dw;
      W.value_and_derivative(r, w, dw);
      rx.push_back(i);
      ry.push_back(j);
      g0.push_back(-dw / r * i);  // unit volumes
      g1.push_back(-dw / r * j);
    }
  const int n = static_cast<int>(rx.size());
  auto gradient = [&](double cx, double cy) {
    Vec2 g = Vec2::Zero();
    for (int k = 0; k < n; ++k) g += (cx * rx[k] + cy * ry[k]) * Vec2(g0[k], g1[k]);
    return g;
  };
  const Vec2 raw = gradient(0.7, -1.3);
  CHECK((raw - Vec2(0.7, -1.3)).norm() > 0.1);  // plain SPH is far off here
  REQUIRE(correct_kernel_gradient(n, rx.data(), ry.data(), g0.data(), g1.data()));
  for (const Vec2& c : {Vec2(1, 0), Vec2(0, 1), Vec2(0.7, -1.3)})
    CHECK((gradient(c(0), c(1)) - c).norm() <= 1e-12 * c.norm());
}

TEST_CASE("kernel_correction: SPH velocity gradient exact at the corners of a free block",
          "[stabilisation]") {
  Mat2 A;
  A << 0.3, -0.2, 0.5, 0.1;
  for (bool corrected : {false, true}) {
    Simulation s(block(corrected ? R"({"options": {"kernel_correction": true}})" : "{}"));
    for (int p = 0; p < s.n_total(); ++p) {
      const Vec2 v = A * Vec2(s.x()[p], s.y()[p]);
      s.set_velocity(p, v(0), v(1));
    }
    double err = 0.0;
    for (int p = 0; p < s.n_free(); ++p)
      err = std::max(err, (s.velocity_gradient(p) - A).cwiseAbs().maxCoeff());
    INFO("corrected = " << corrected << ", max error " << err);
    if (corrected)
      CHECK(err <= 1e-12);
    else
      CHECK(err > 0.05);
  }
}

TEST_CASE("kernel_correction and artificial stress: option checks", "[stabilisation]") {
  try {
    block(R"({"method": "ssph", "options": {"kernel_correction": true}})");
    FAIL("no error");
  } catch (const geo::InputError& e) {
    CHECK(e.path() == "/options/kernel_correction");
  }
  try {
    block(R"({"options": {"divergence": "difference", "artificial_stress": {"epsilon": 0.3}}})");
    FAIL("no error");
  } catch (const geo::InputError& e) {
    CHECK(e.path() == "/options/artificial_stress");
  }
}

TEST_CASE("artificial stress: principal-axis form of Gray, Monaghan & Swift", "[stabilisation]") {
  const double eps = 0.3, rho = 2.0;
  // Uniaxial tension along x: R = diag(-eps s / rho^2, 0).
  Eigen::Matrix2d R = artificial_stress(5.0, 0.0, 0.0, rho, eps);
  CHECK(R(0, 0) == Approx(-eps * 5.0 / 4.0));
  CHECK(std::abs(R(1, 1)) < 1e-15);
  CHECK(std::abs(R(0, 1)) < 1e-15);
  // Compression: no artificial stress.
  R = artificial_stress(-5.0, -2.0, 1.0, rho, eps);
  CHECK(R.cwiseAbs().maxCoeff() == 0.0);
  // Pure shear tau: principal +tau along (1, 1)/sqrt2 -> R = -eps tau/(2 rho^2) [[1, 1], [1, 1]].
  R = artificial_stress(0.0, 0.0, 4.0, rho, eps);
  const double k = -eps * 4.0 / (2.0 * rho * rho);
  CHECK(R(0, 0) == Approx(k));
  CHECK(R(1, 1) == Approx(k));
  CHECK(R(0, 1) == Approx(k));
  // Objectivity: R(Q s Q^T) = Q R(s) Q^T.
  Eigen::Matrix2d S;
  S << 3.0, 1.5, 1.5, -1.0;
  const double a = 0.37;
  Eigen::Matrix2d Q;
  Q << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  const Eigen::Matrix2d Sr = Q * S * Q.transpose();
  const Eigen::Matrix2d R1 = artificial_stress(S(0, 0), S(1, 1), S(0, 1), rho, eps);
  const Eigen::Matrix2d R2 = artificial_stress(Sr(0, 0), Sr(1, 1), Sr(0, 1), rho, eps);
  CHECK((R2 - Q * R1 * Q.transpose()).cwiseAbs().maxCoeff() < 1e-14);
}
