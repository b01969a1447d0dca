// Column-collapse deposit measures (report/collapse_metrics.hpp) on synthetic deposits whose
// answers follow by hand.
#include <catch2/catch.hpp>
#include <cmath>

#include "report/collapse_metrics.hpp"

using namespace geo::report;

namespace {

/// Particles filling, cell-centred, rows_per_column[k] cells of column k (x in [k dx, (k+1) dx]);
/// reference positions equal to the current ones.
DepositParticles columns(double dx, const std::vector<int>& rows_per_column) {
  DepositParticles p;
  for (std::size_t k = 0; k < rows_per_column.size(); ++k)
    for (int j = 0; j < rows_per_column[k]; ++j) {
      p.x.push_back((k + 0.5) * dx);
      p.y.push_back((j + 0.5) * dx);
    }
  p.X = p.x;
  p.Y = p.y;
  return p;
}

}  // namespace

TEST_CASE("surface profile of a rectangular deposit is its height", "[report][collapse]") {
  const double dx = 0.002;
  const DepositParticles p = columns(dx, std::vector<int>(100, 50));  // 0.2 x 0.1
  for (double x : {0.0005, 0.05, 0.1, 0.1995}) CHECK(surface_height(p, dx, x) == Approx(0.1));
  CHECK(surface_height(p, dx, 0.2025) == 0.0);  // beyond the last cell: bare floor
  // Tip at 5 mm: between the last centre 0.199 (h = 0.1) and 0.201 (h = 0), linear.
  const double tip = runout_tip(p, dx, 0.0, 1.0, 0.005);
  CHECK(tip == Approx(0.199 + (0.1 - 0.005) / 0.1 * dx).epsilon(1e-12));
  CHECK(std::isnan(runout_tip(p, dx, 0.0, 0.15, 0.005)));  // never below within x_max
}

TEST_CASE("surface profile and tip of a stepped wedge", "[report][collapse]") {
  const double dx = 0.01;
  // Heights 5, 4, 3, 2, 1 cells: h = 0.05, 0.04, ... at the centres 0.005, 0.015, ...
  const DepositParticles p = columns(dx, {5, 4, 3, 2, 1});
  const auto h = surface_profile(p, dx, {0.005, 0.015, 0.025, 0.035, 0.045, 0.055});
  const std::vector<double> expect = {0.05, 0.04, 0.03, 0.02, 0.01, 0.0};
  for (std::size_t i = 0; i < h.size(); ++i) CHECK(h[i] == Approx(expect[i]).margin(1e-15));
  // First centre below 0.025: 0.035 (h = 0.02); interpolate from 0.025 (h = 0.03).
  CHECK(runout_tip(p, dx, 0.0, 1.0, 0.025) == Approx(0.025 + 0.5 * dx));
  CHECK(runout_tip(p, dx, 0.0, 1.0, 0.06) == Approx(0.005));  // below at the wall already
}

TEST_CASE("profile misfit P_d by hand", "[report][collapse]") {
  // sum (h_num - h_exp)^2 = 1, sum h_exp^2 = 1 + 4 + 16 = 21.
  CHECK(profile_misfit({1, 2, 3}, {1, 2, 4}) == Approx(std::sqrt(1.0 / 21.0)));
  CHECK(profile_misfit({1, 2, 4}, {1, 2, 4}) == 0.0);
  CHECK(std::isnan(profile_misfit({1, 2}, {1, 2, 4})));
  CHECK(std::isnan(profile_misfit({0, 0}, {0, 0})));
}

TEST_CASE("potential-energy ratio and failure line", "[report][collapse]") {
  const double dx = 0.01;
  // A 4 x 4 column spread into an 8 x 2 layer: mean y 0.01 against 0.02.
  DepositParticles p = columns(dx, {4, 4, 4, 4});
  const DepositParticles spread = columns(dx, {2, 2, 2, 2, 2, 2, 2, 2});
  p.x = spread.x;
  p.y = spread.y;
  CHECK(potential_energy_ratio(p) == Approx(0.5));
  // Failure line: particles with Y + X > 0.03 moved 5 mm, the rest stayed.
  DepositParticles q = columns(dx, {4, 4, 4, 4});
  for (std::size_t i = 0; i < q.x.size(); ++i)
    if (q.X[i] + q.Y[i] > 0.03 + 1e-12) q.x[i] += 0.005;
  // Column X = 0.005: undisturbed Y <= 0.025 -> highest centre 0.025; X = 0.025: 0.005;
  // X = 0.035: every particle moved (NaN).
  CHECK(failure_line_height(q, dx, 0.005, 0.001) == Approx(0.025));
  CHECK(failure_line_height(q, dx, 0.025, 0.001) == Approx(0.005));
  CHECK(std::isnan(failure_line_height(q, dx, 0.035, 0.001)));
}
