// Drucker–Prager through the element test (the rate form under CVODE): the constant-volume
// simple-shear plateau tau = 3 alpha_phi p0 + k_c, the yield point, unloading and re-yielding.
#include <catch2/catch.hpp>
#include <cmath>

#include "tests/elementtest/helpers.hpp"

using namespace geo::elementtest::testing;

TEST_CASE("elementtest: Drucker-Prager simple shear reaches the closed-form plateau",
          "[elementtest][dp]") {
  const Run r = run_case_file(source_path("data/elementtest/dp_simple_shear.json"), "dp_ss");
  // data/materials/dp_bui2008.json: phi = 19.8 deg, c = 0, G = 0.84e6 / 2.6 Pa, p0 = 1000 Pa.
  const double t = std::tan(19.8 * 3.14159265358979323846 / 180.0);
  const double alpha = t / std::sqrt(9.0 + 12.0 * t * t);  // Bui et al. (2008) Eq. (21)
  const double G = 0.84e6 / 2.6, p0 = 1000.0, tau_y = 3.0 * alpha * p0;
  const auto& g = r.csv["gamma"];
  const auto& tau = r.csv["sig_xy"];
  const auto& p = r.csv["p"];
  const auto& stage = r.csv["stage"];
  REQUIRE(r.csv.rows == 401);
  double max_tau = 0.0, min_tau = 0.0;
  for (std::size_t i = 0; i < r.csv.rows; ++i) {
    CHECK(p[i] == Approx(p0).epsilon(1e-9));  // psi = 0 and isochoric: p stays p0
    max_tau = std::max(max_tau, tau[i]);
    min_tau = std::min(min_tau, tau[i]);
    // Loading: elastic G gamma below the yield strain, the plateau above (to O(gamma^2) of
    // the Green–Naghdi rotation, gamma <= 0.01).
    if (stage[i] == 1 && g[i] < 0.9 * tau_y / G) CHECK(tau[i] == Approx(G * g[i]).epsilon(1e-6));
    if (stage[i] == 1 && g[i] > 1.1 * tau_y / G) CHECK(tau[i] == Approx(tau_y).epsilon(1e-4));
  }
  CHECK(max_tau == Approx(tau_y).epsilon(1e-4));
  // Reversal: elastic unloading over 2 tau_y / G, then the plateau at -tau_y.
  CHECK(min_tau == Approx(-tau_y).epsilon(1e-4));
  CHECK(r.csv["eps_p"].back() > r.csv["eps_p"][200]);
}
