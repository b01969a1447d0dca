// Drucker–Prager (Bui et al. 2008): fits, tangent against finite differences, consistency,
// the simple-shear closed form, the apex correction and input validation.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "common/error.hpp"
#include "models/drucker_prager.hpp"
#include "models/material.hpp"
#include "models/objective_rate.hpp"

using namespace geo::models;
using geo::InputError;
using geo::Json;
using geo::ObjectReader;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::shared_ptr<const DruckerPrager> make_dp(const Json& overrides = Json::object()) {
  Json p = {{"G", 1000.0}, {"nu", 0.3}, {"phi", 30.0}, {"psi", 10.0}, {"c", 5.0}};
  for (auto it = overrides.begin(); it != overrides.end(); ++it) p[it.key()] = it.value();
  ObjectReader r(p, "/material/parameters", "dp.json");
  return std::make_shared<const DruckerPrager>(read_parameters(r, DruckerPrager::parameter_specs()),
                                               r);
}

Mat3 random_sym(std::mt19937& g, double scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Mat3 a;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a(i, j) = u(g);
  return scale * sym(a);
}

/// A state on the cone: deviator of norm sqrt(2 J2) along a random direction, at pressure p.
State on_surface(const DruckerPrager& m, std::mt19937& g, double p) {
  Mat3 s = deviator(random_sym(g, 1.0));
  const double J = m.k_c() - m.alpha_phi() * (-3.0 * p);
  s *= J / std::sqrt(0.5 * ddot(s, s));
  State st;
  st.stress = s - p * Mat3::Identity();
  st.internal.setZero(1);
  return st;
}

std::string input_error(const Json& overrides) {
  try {
    make_dp(overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("Drucker-Prager cone fits to Mohr-Coulomb", "[models][dp]") {
  const double phi = 19.8, c = 3.0, t = std::tan(phi * kPi / 180), s = std::sin(phi * kPi / 180);
  // Bui et al. (2008) Eq. (21), plane strain.
  auto ps = make_dp({{"phi", phi}, {"c", c}, {"psi", 0.0}});
  CHECK(ps->alpha_phi() == Approx(t / std::sqrt(9 + 12 * t * t)).epsilon(1e-14));
  CHECK(ps->k_c() == Approx(3 * c / std::sqrt(9 + 12 * t * t)).epsilon(1e-14));
  CHECK(ps->alpha_psi() == 0.0);
  // Outer cone: through the triaxial-compression corner. A compression state on the
  // Mohr–Coulomb envelope, sigma1 - sigma3 = 2c cos(phi) + (sigma1 + sigma3) sin(phi) in
  // compression-positive principal stresses, must lie on the cone.
  auto tc = make_dp({{"phi", phi}, {"c", c}, {"fit", "compression"}, {"psi", 0.0}});
  const double s3 = 40.0;
  const double s1 = (2 * c * std::cos(phi * kPi / 180) + s3 * (1 + s)) / (1 - s);
  State st;
  st.stress = Mat3::Zero();
  st.stress.diagonal() << -s3, -s1, -s3;  // compression about y
  st.internal.setZero(1);
  CHECK(tc->yield_function(st) == Approx(0.0).margin(1e-10 * s1));
  // Inner cone: through the extension corner (two major principal stresses equal).
  auto te = make_dp({{"phi", phi}, {"c", c}, {"fit", "extension"}, {"psi", 0.0}});
  st.stress.diagonal() << -s1, -s3, -s1;
  CHECK(te->yield_function(st) == Approx(0.0).margin(1e-10 * s1));
  // phi = 0: von Mises with sqrt(J2) = c in the plane-strain fit.
  auto vm = make_dp({{"phi", 0.0}, {"c", 2.0}, {"psi", 0.0}});
  CHECK(vm->alpha_phi() == 0.0);
  CHECK(vm->k_c() == Approx(2.0).epsilon(1e-15));
}

TEST_CASE("Drucker-Prager tangent equals finite differences of the rate", "[models][dp]") {
  auto m = make_dp();
  std::mt19937 g(7);
  for (int trial = 0; trial < 20; ++trial) {
    const State st = on_surface(*m, g, 50.0 + 10.0 * trial);
    const Mat3 D = random_sym(g, 1e-3);
    for (Branch b : {Branch::elastic, Branch::plastic}) {
      RateResult r;
      REQUIRE(m->rate(st, D, b, r, true) == Status::ok);
      Mat6 fd;
      for (int k = 0; k < 6; ++k) {
        Vec6 e = Vec6::Zero();
        const double h = 1e-6;
        e(k) = h;
        RateResult rp, rm;
        m->rate(st, D + from_mandel(e), b, rp, false);
        m->rate(st, D - from_mandel(e), b, rm, false);
        fd.col(k) = (to_mandel(rp.stress_rate) - to_mandel(rm.stress_rate)) / (2 * h);
      }
      CHECK((fd - r.tangent).norm() <= 1e-7 * r.tangent.norm());
    }
  }
}

TEST_CASE("Drucker-Prager plastic rate keeps the stress on the cone", "[models][dp]") {
  auto m = make_dp();
  std::mt19937 g(11);
  for (int trial = 0; trial < 20; ++trial) {
    const State st = on_surface(*m, g, 80.0);
    const Mat3 D = random_sym(g, 1e-3);
    RateResult r;
    m->rate(st, D, Branch::automatic, r, false);
    if (!r.plastic) continue;
    // df/dt = n : sigma_dot = 0 on the plastic branch (n = s/(2 sqrt J2) + alpha_phi I).
    const Mat3 s = deviator(st.stress);
    const double J = std::sqrt(0.5 * ddot(s, s));
    const Mat3 n = s / (2 * J) + m->alpha_phi() * Mat3::Identity();
    CHECK(std::abs(ddot(n, r.stress_rate)) <= 1e-10 * norm(r.stress_rate));
    CHECK(r.loading_indicator > 0.0);
    CHECK(r.internal_rate(0) > 0.0);
  }
  // Incremental form: after every step while yielding, f = 0 to round-off.
  State st = on_surface(*m, g, 80.0);
  const Mat3 D = random_sym(g, 1.0);
  for (int k = 0; k < 200; ++k) {
    REQUIRE(m->advance(st, D, 1e-4).status == Status::ok);
    CHECK(m->yield_function(st) <= 1e-12 * m->stress_scale(st));
    if (mean_pressure(st.stress) > 0.0 && m->yield_function(st) < 0.0) break;  // unloaded
  }
}

TEST_CASE("Drucker-Prager constant-volume simple shear: tau -> 3 alpha_phi p0 + k_c",
          "[models][dp]") {
  // psi = 0 and tr D = 0: p stays p0 and, in the unrotated frame of D, s has only xy
  // components, so on yielding tau = sqrt(J2) = k_c - alpha_phi I1 = k_c + 3 alpha_phi p0.
  const double p0 = 100.0;
  for (const char* fit : {"plane_strain", "compression", "extension"}) {
    auto m = make_dp({{"psi", 0.0}, {"fit", fit}, {"G", 1e5}});  // yields at gamma < 1e-3
    const double tau_y = 3.0 * m->alpha_phi() * p0 + m->k_c();
    State st;
    st.stress = -p0 * Mat3::Identity();
    st.internal.setZero(1);
    Mat3 L = Mat3::Zero();
    L(0, 1) = 1.0;  // gamma' = 1
    const double dt = 1e-5;
    for (int k = 0; k < 10000; ++k) REQUIRE(m->advance(st, sym(L), dt).status == Status::ok);
    CHECK(st.stress(0, 1) == Approx(tau_y).epsilon(1e-12));
    CHECK(mean_pressure(st.stress) == Approx(p0).epsilon(1e-14));
    // eps_p = plastic part of gamma / sqrt3: gamma = 0.1, elastic part tau_y / G.
    CHECK(st.internal(0) == Approx((0.1 - tau_y / m->shear_modulus()) / std::sqrt(3.0)));
    // With the Green–Naghdi rate at small gamma, tau differs by O(gamma^2).
    State gn;
    gn.stress = -p0 * Mat3::Identity();
    gn.internal.setZero(1);
    Mat3 F = Mat3::Identity();
    for (int k = 0; k < 5000; ++k) {  // gamma = 0.05
      Mat3 F1 = F;
      F1(0, 1) += dt;
      REQUIRE(objective_advance(*m, RateKind::green_naghdi, gn, L, F, F1, dt).status == Status::ok);
      F = F1;
    }
    CHECK(gn.stress(0, 1) == Approx(tau_y).epsilon(0.05 * 0.05));
    CHECK(m->yield_function(gn) == Approx(0.0).margin(1e-10 * tau_y));
  }
}

TEST_CASE("Drucker-Prager apex correction: never a mean stress above the apex", "[models][dp]") {
  for (double psi : {0.0, 10.0, 30.0}) {
    auto m = make_dp({{"psi", psi}});
    std::mt19937 g(3);
    State st;
    st.stress = -20.0 * Mat3::Identity();
    st.internal.setZero(1);
    for (int k = 0; k < 500; ++k) {
      // Random increments biased to tension (opening), large enough to pass the apex.
      Mat3 D = random_sym(g, 1.0) + 0.5 * Mat3::Identity();
      REQUIRE(m->advance(st, D, 0.05).status == Status::ok);
      const double I1 = st.stress.trace();
      CHECK(I1 <= m->apex_I1() * (1 + 1e-12) + 1e-12);
      CHECK(m->yield_function(st) <= 1e-10 * m->stress_scale(st));
    }
  }
  // Pure tension from a cohesionless state: the stress stays zero (the apex).
  auto sand = make_dp({{"c", 0.0}, {"psi", 0.0}});
  State st;
  st.stress = -10.0 * Mat3::Identity();
  st.internal.setZero(1);
  REQUIRE(sand->advance(st, Mat3::Identity(), 1.0).status == Status::ok);
  CHECK(st.stress.norm() == 0.0);
}

TEST_CASE("Drucker-Prager input validation names the JSON path", "[models][dp]") {
  CHECK_THAT(input_error({{"psi", 40.0}}),
             Catch::Contains("/material/parameters/psi") && Catch::Contains("phi"));
  CHECK_THAT(input_error({{"phi", 0.0}, {"c", 0.0}, {"psi", 0.0}}),
             Catch::Contains("/material/parameters/c"));
  CHECK_THAT(input_error({{"phi", 95.0}}), Catch::Contains("/material/parameters/phi"));
  CHECK_THAT(input_error({{"fit", "triaxial"}}), Catch::Contains("/material/parameters/fit"));
  // An initial stress outside the cone.
  Json block = {{"model", "drucker_prager"},
                {"parameters", {{"G", 100.0}, {"nu", 0.3}, {"phi", 30.0}, {"c", 0.0}}},
                {"initial_state", {{"stress", {{-1, 0, 5}, {0, -1, 0}, {5, 0, -1}}}}}};
  Json file = {{"material", block}};
  ObjectReader r(file, "", "case.json");
  try {
    load_material(r);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK_THAT(std::string(e.what()),
               Catch::Contains("/material/initial_state/stress") && Catch::Contains("outside"));
  }
}
