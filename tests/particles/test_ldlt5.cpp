// The fixed-size LDL^T of the SSPH moment matrix (particles/ldlt5.hpp) against Eigen's LDLT:
// bit for bit, on random, graded, ill-conditioned and indefinite matrices and on moment
// matrices of cut (free-surface) stencils; the fallback decisions of ssph_gradient_weights
// are those of the Eigen path.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "helpers.hpp"
#include "particles/ldlt5.hpp"
#include "particles/simulation.hpp"
#include "particles/ssph_operator.hpp"

using namespace geo::particles;
using geo::particles::test::make_config;
using geo::particles::test::make_simulation;
using geo::particles::test::Stencil;

namespace {

using Mat52 = Eigen::Matrix<double, 5, 2>;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// Neighbours of a lattice particle (spacing 1, support radius R = 2.4, jitter j) that lie on
/// the side n . x <= c of a line through the support (free surface; c large: a full stencil),
/// with positive weights (1 - r/R)^3 (a compact kernel's shape).
Stencil cut_stencil(std::mt19937& rng, double angle, double c, double jitter) {
  std::uniform_real_distribution<double> u(-jitter, jitter);
  const double R = 2.4, nx = std::cos(angle), ny = std::sin(angle);
  Stencil s;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j) {
      if (i == 0 && j == 0) continue;
      const double x = i + u(rng), y = j + u(rng);
      const double r = std::hypot(x, y);
      if (r >= R || nx * x + ny * y > c) continue;
      s.rx.push_back(x);
      s.ry.push_back(y);
      s.w.push_back(std::pow(1.0 - r / R, 3));
    }
  return s;
}

/// Compares Ldlt5 with Eigen on K; returns whether the fixed-size path applied.
bool check_against_eigen(const Ldlt5::Mat5& K) {
  Ldlt5 f5;
  const bool ok = f5.factor(K);
  const Eigen::LDLT<Ldlt5::Mat5> f(K);
  if (!ok) {
    // Declined only where Eigen meets a zero pivot or a non-finite value.
    const bool degenerate = f.info() != Eigen::Success || !f.matrixLDLT().allFinite() ||
                            f.vectorD().cwiseAbs().minCoeff() == 0.0;
    CHECK(degenerate);
    return false;
  }
  REQUIRE(f.info() == Eigen::Success);
  const Ldlt5::Mat5& m = f.matrixLDLT();
  double lmax = 0.0;
  for (int j = 0; j < 5; ++j) {
    CHECK(same_bits(f5.abs_d(j), std::abs(f.vectorD()(j))));
    for (int i = j + 1; i < 5; ++i) lmax = std::max(lmax, std::abs(m(i, j)));
  }
  CHECK(same_bits(f5.max_abs_l(), lmax));
  const Mat52 Z = f5.solve_e12(), Ze = f.solve(Mat52::Identity());
  int differing = 0;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 5; ++i) differing += !same_bits(Z(i, j), Ze(i, j));
  CHECK(differing == 0);
  return true;
}

/// cut_stencil through a random line (angle uniform, offset -1.5..2.5: full to a few neighbours).
Stencil random_cut_stencil(std::mt19937& rng, double jitter) {
  std::uniform_real_distribution<double> ang(0.0, 2.0 * M_PI), cut(-1.5, 2.5);
  const double angle = ang(rng);
  return cut_stencil(rng, angle, cut(rng), jitter);
}

/// ssph_gradient_weights on stencil s with settings `fast` and `slow`: both results and
/// whether every weight has the same bits.
struct TwoSolves {
  SolveResult a, b;
  bool same_weights;
};
TwoSolves solve_twice(const Stencil& s, const SolveSettings& fast, const SolveSettings& slow) {
  const int n = s.n();
  std::vector<double> gx(n), gy(n), ex(n), ey(n);
  TwoSolves r;
  r.a = ssph_gradient_weights(n, s.rx.data(), s.ry.data(), s.w.data(), 1.2, fast, gx.data(),
                              gy.data());
  r.b = ssph_gradient_weights(n, s.rx.data(), s.ry.data(), s.w.data(), 1.2, slow, ex.data(),
                              ey.data());
  int differing = 0;
  for (int k = 0; k < n; ++k) differing += !same_bits(gx[k], ex[k]) || !same_bits(gy[k], ey[k]);
  r.same_weights = differing == 0;
  return r;
}

}  // namespace

TEST_CASE("Ldlt5 equals Eigen's LDLT bit for bit on random symmetric matrices", "[ssph][ldlt5]") {
  std::mt19937 rng(20261221);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> e(-8.0, 8.0);
  int applied = 0, total = 0;
  for (int t = 0; t < 20000; ++t) {
    Eigen::Matrix<double, 5, 5> B;
    for (int i = 0; i < 25; ++i) B(i) = g(rng);
    Ldlt5::Mat5 K;
    switch (t % 4) {
      case 0:  // SPD, well conditioned
        K = B * B.transpose() + Ldlt5::Mat5::Identity();
        break;
      case 1: {  // SPD, graded: row/column scales 10^-8 .. 10^8 (cond up to ~1e32)
        Eigen::Matrix<double, 5, 1> s;
        for (int i = 0; i < 5; ++i) s(i) = std::pow(10.0, e(rng));
        K = s.asDiagonal() * (B * B.transpose()) * s.asDiagonal();
        break;
      }
      case 2: {  // nearly singular SPD: rank 4 plus 1e-14 I
        Eigen::Matrix<double, 5, 4> C = B.leftCols<4>();
        K = C * C.transpose() + 1e-14 * Ldlt5::Mat5::Identity();
        break;
      }
      default:  // symmetric indefinite
        K = B + B.transpose();
    }
    applied += check_against_eigen(K);
    ++total;
  }
  CHECK(applied == total);  // none of these meets an exactly zero pivot
}

TEST_CASE("Ldlt5 declines exactly singular and non-finite cases (Eigen's path handles them)",
          "[ssph][ldlt5]") {
  Ldlt5 f;
  CHECK_FALSE(f.factor(Ldlt5::Mat5::Zero()));
  Ldlt5::Mat5 K = Ldlt5::Mat5::Identity();
  K(4, 4) = 0.0;
  CHECK_FALSE(f.factor(K));
  K(4, 4) = 1.0;
  K(3, 1) = std::numeric_limits<double>::infinity();
  CHECK_FALSE(f.factor(K));
  K(3, 1) = 1e300;
  K(1, 1) = K(3, 3) = 1e-300;  // overflows in the Schur complement
  CHECK_FALSE(f.factor(K));
}

TEST_CASE("Ldlt5 solves the moment matrices of full and free-surface stencils as Eigen does",
          "[ssph][ldlt5]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ang(0.0, 2.0 * M_PI), cut(-1.5, 3.0);
  int applied = 0, total = 0;
  for (int t = 0; t < 5000; ++t) {
    const double jitter = t % 3 == 0 ? 0.0 : 0.3;
    const Stencil s = cut_stencil(rng, ang(rng), t % 5 == 0 ? 10.0 : cut(rng), jitter);
    if (s.n() == 0) continue;
    applied += check_against_eigen(
        ssph_moment_matrix_lower(s.n(), s.rx.data(), s.ry.data(), s.w.data(), 1.2));
    ++total;
  }
  CHECK(applied > total / 2);
}

TEST_CASE(
    "ssph_gradient_weights: the fixed-size path keeps every fallback decision and weight of the "
    "Eigen path on free-surface stencils",
    "[ssph][ldlt5]") {
  std::mt19937 rng(11);
  for (const double fallback_cond : {20.0, 1e6}) {
    for (const IllConditioned ill : {IllConditioned::sph, IllConditioned::first_order}) {
      SolveSettings fast;  // defer_cond: the fixed-size path where the bound allows it
      fast.ill = ill;
      fast.fallback_cond = fallback_cond;
      fast.defer_cond = true;
      SolveSettings eigen = fast;  // the exact condition estimate and Eigen's solve everywhere
      eigen.defer_cond = false;
      int second_order = 0, fallbacks = 0, deferred = 0;
      for (int t = 0; t < 3000; ++t) {
        const Stencil s = random_cut_stencil(rng, t % 2 == 0 ? 0.0 : 0.25);
        const int n = s.n();
        if (n == 0) continue;
        const TwoSolves two = solve_twice(s, fast, eigen);
        const SolveResult &a = two.a, &b = two.b;
        REQUIRE(a.mode == b.mode);
        if (a.cond_deferred) {
          ++deferred;
          // Decided from the factors: by a rigorous bound (solved) or the pivot ratio (not).
          CHECK((b.cond <= fallback_cond) == (a.mode == kSolveSecondOrder));
          CHECK(
              same_bits(ssph_condition_ldlt(n, s.rx.data(), s.ry.data(), s.w.data(), 1.2), b.cond));
        } else {
          CHECK(same_bits(a.cond, b.cond));
        }
        CHECK(two.same_weights);
        (a.mode == kSolveSecondOrder ? second_order : fallbacks) += 1;
      }
      // Both branches are exercised.
      CHECK(second_order > 100);
      CHECK(fallbacks > 100);
      // The factors decide most rows at 1e6 (the bound of ssph_operator.cpp) and at the
      // columns' 20 (the explicit-inverse bound, the pivot ratio).
      CHECK(deferred > 1000);
    }
  }
}

TEST_CASE(
    "ssph_gradient_weights: the fixed-size path keeps the decision and the weights at every "
    "particle of a specimen with free edges and corners (no boundary layers)",
    "[ssph][ldlt5]") {
  const Simulation s =
      make_simulation(make_config(R"({"method": "ssph", "specimen": {"boundary_layers": 0}})"));
  const double h = s.kernel().h();
  for (const double threshold : {20.0, 1e3, 1e12}) {
    SolveSettings fast;
    fast.ill = IllConditioned::sph;
    fast.fallback_cond = threshold;
    fast.defer_cond = true;
    SolveSettings eigen = fast;
    eigen.defer_cond = false;
    int fallbacks = 0;
    for (int p = 0; p < s.n_free(); ++p) {
      const Stencil st = geo::particles::test::stencil(s, p);
      const std::vector<double>&rx = st.rx, &ry = st.ry, &w = st.w;
      const int n = st.n();
      std::vector<double> gx(n), gy(n), ex(n), ey(n);
      const SolveResult a =
          ssph_gradient_weights(n, rx.data(), ry.data(), w.data(), h, fast, gx.data(), gy.data());
      const SolveResult b =
          ssph_gradient_weights(n, rx.data(), ry.data(), w.data(), h, eigen, ex.data(), ey.data());
      REQUIRE(a.mode == b.mode);
      fallbacks += a.mode != kSolveSecondOrder;
      for (int k = 0; k < n; ++k) {
        CHECK(same_bits(gx[k], ex[k]));
        CHECK(same_bits(gy[k], ey[k]));
      }
    }
    if (threshold == 20.0) CHECK(fallbacks > 0);  // the edges and corners fall back at 20
  }
}

TEST_CASE(
    "ssph_gradient_weights: deciding from the fixed-size factors keeps Eigen's decision at "
    "thresholds across the free-surface condition numbers, also right at the threshold",
    "[ssph][ldlt5]") {
  std::mt19937 rng(23);
  std::vector<Stencil> stencils;
  std::vector<double> conds;  // Eigen's condition number of each
  SolveSettings eigen;
  eigen.ill = IllConditioned::sph;
  eigen.defer_cond = false;
  for (int t = 0; t < 4000; ++t) {
    Stencil s = random_cut_stencil(rng, t % 2 == 0 ? 0.0 : 0.3);
    if (s.n() == 0) continue;
    std::vector<double> gx(s.n()), gy(s.n());
    conds.push_back(ssph_gradient_weights(s.n(), s.rx.data(), s.ry.data(), s.w.data(), 1.2, eigen,
                                          gx.data(), gy.data())
                        .cond);
    stencils.push_back(std::move(s));
  }
  // Thresholds spread over the range, and some equal to a stencil's condition number (the
  // decision cond <= threshold then hinges on the last bit).
  std::vector<double> thresholds = {3.0, 8.0, 20.0, 60.0, 200.0, 1e3, 1e5};
  for (std::size_t k = 0; k < conds.size() && thresholds.size() < 17; k += 397)
    if (std::isfinite(conds[k])) thresholds.push_back(conds[k]);
  int deferred = 0, estimated = 0, accepted = 0, rejected = 0, deferred20 = 0, estimated20 = 0;
  for (const double threshold : thresholds) {
    SolveSettings fast = eigen;
    fast.defer_cond = true;
    fast.fallback_cond = threshold;
    SolveSettings slow = eigen;
    slow.fallback_cond = threshold;
    for (std::size_t k = 0; k < stencils.size(); ++k) {
      const TwoSolves two = solve_twice(stencils[k], fast, slow);
      const SolveResult &a = two.a, &b = two.b;
      REQUIRE(a.mode == b.mode);
      CHECK((b.mode == kSolveSecondOrder) == (conds[k] <= threshold));
      (a.cond_deferred ? deferred : estimated) += 1;
      if (threshold == 20.0) (a.cond_deferred ? deferred20 : estimated20) += 1;
      (a.mode == kSolveSecondOrder ? accepted : rejected) += 1;
      if (!a.cond_deferred) CHECK(same_bits(a.cond, b.cond));
      CHECK(two.same_weights);
    }
  }
  // The factors decide most rows (random cut stencils: 85 % at the columns' fallback_cond 20,
  // where the column runs' profile shows Eigen's path almost never taken) ...
  CHECK(deferred20 > 4 * estimated20);
  CHECK(deferred > 4 * estimated);
  CHECK(estimated > 0);  // ... and leave the ones at the threshold to the estimate
  CHECK(accepted > 1000);
  CHECK(rejected > 1000);
}
