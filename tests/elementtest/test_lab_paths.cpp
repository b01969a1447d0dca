// Laboratory paths and mixed control (issue 12; elementtest/stage_control.hpp): closed forms of
// docs/elementtest.md §4 under stress control, exactness of stress-controlled components,
// ill-posed stress targets (exit 2, no hang) and bad control specifications (exit 1).
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>

#include "helpers.hpp"

using namespace geo;
using namespace geo::elementtest::testing;

namespace {

// data/materials/mcc_check.json (see test_mcc_closed_forms.cpp for the v conventions).
constexpr double kLambda = 0.25, kKappa = 0.05, kM = 1.2, kNu = 0.3, kV0 = 2.0, kPi = 100.0;
constexpr double kLam = (kLambda - kKappa) / kLambda;

Json mcc_case(const Json& loading, const Json& material = material_file("mcc_check.json")) {
  // A single stage object (brace initialisation may collapse [ {...} ] to {...}) is wrapped.
  return {{"material", material},
          {"loading", loading.is_object() ? Json::array({loading}) : loading},
          {"integrator", {{"rtol", 1e-10}, {"atol", 1e-12}}}};
}

/// §4.2: eta_K0 is the root of eta kappa r/lambda + 2 eta Lambda/(M^2 - eta^2) = 2/3 with
/// r = 2(1 + nu)/(9(1 - 2 nu)); bisection on (0, M).
double eta_k0() {
  const double r = 2.0 * (1.0 + kNu) / (9.0 * (1.0 - 2.0 * kNu));
  auto f = [&](double e) {
    return e * kKappa * r / kLambda + 2.0 * e * kLam / (kM * kM - e * e) - 2.0 / 3.0;
  };
  double a = 0.0, b = kM - 1e-12;
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (a + b);
    (f(m) > 0.0 ? b : a) = m;
  }
  return 0.5 * (a + b);
}

/// Triaxial stress (tension positive, axis y) with mean p and deviator q = eta p.
Json triaxial_stress(double p, double q) {
  const double sa = p + 2.0 * q / 3.0, sr = p - q / 3.0;
  return Json::array({{-sr, 0.0, 0.0}, {0.0, -sa, 0.0}, {0.0, 0.0, -sr}});
}

}  // namespace

TEST_CASE("eta_K0 of the closed form matches the check value of docs/elementtest.md §4.2") {
  const double e = eta_k0();
  CHECK(e == Approx(0.460564).epsilon(2e-6));
  CHECK((3.0 - e) / (3.0 + 2.0 * e) == Approx(0.647629).epsilon(2e-6));
}

TEST_CASE("MCC K0 NC compression in the oedometer: eta_K0 and K0 constant (§4.2)") {
  const double e = eta_k0();
  // Start on the K0 line (NC: the state sits on the yield surface, p_c = p(1 + eta^2/M^2)).
  Json material = material_file("mcc_check.json");
  material["initial_state"].erase("p");
  material["initial_state"]["stress"] = triaxial_stress(kPi, e * kPi);
  const Run run = run_case_json(
      mcc_case({{{"path", "oedometer"}, {"eps_a", 0.2}, {"outputs", 200}}}, material), "k0_nc");
  const Csv& c = run.csv;
  double err_eta = 0.0, err_k0 = 0.0, err_p = 0.0, lateral = 0.0;
  const double v_i = run.meta["derived"]["v0"].get<double>();
  for (std::size_t i = 0; i < c.rows; ++i) {
    const double sa = -c["sig_yy"][i], sr = -c["sig_xx"][i], p = c["p"][i];
    err_eta = std::max(err_eta, std::abs((sa - sr) / p - e));
    err_k0 = std::max(err_k0, std::abs(sr / sa - (3.0 - e) / (3.0 + 2.0 * e)));
    // Along constant eta, Delta v = -lambda ln(p/p_i) (updated v) and eps_v = eps_a.
    const double v = v_i * std::exp(-c["eps_a"][i]);
    err_p = std::max(err_p, std::abs(p - kPi * std::exp((v_i - v) / kLambda)) / p);
    lateral = std::max({lateral, std::abs(c["F_xx"][i] - 1.0), std::abs(c["F_zz"][i] - 1.0)});
    CHECK(c["eps_v"][i] == Approx(c["eps_a"][i]).margin(1e-14));
  }
  INFO("eta error " << err_eta << ", K0 error " << err_k0 << ", p error " << err_p);
  CHECK(err_eta < 1e-6);
  CHECK(err_k0 < 1e-6);
  CHECK(err_p < 1e-6);
  CHECK(lateral == 0.0);
  CHECK(c["p"].back() > 2.0 * kPi);  // a sizeable compression
}

TEST_CASE("MCC K0 compression from an isotropic state tends to eta_K0") {
  const Run run =
      run_case_json(mcc_case({{{"path", "oedometer"}, {"eps_a", 0.3}, {"outputs", 30}}}), "k0_iso");
  const Csv& c = run.csv;
  const double eta_end = (c["sig_xx"].back() - c["sig_yy"].back()) / c["p"].back();
  CHECK(std::abs(eta_end - eta_k0()) < 1e-3);
  CHECK(std::abs((c["sig_xx"][5] - c["sig_yy"][5]) / c["p"][5] - eta_k0()) > 1e-3);
}

TEST_CASE("MCC drained triaxial under stress control: eps_v against §4.5") {
  const Run run = run_case_json(
      mcc_case({{{"path", "triaxial_drained"}, {"q", 160.0}, {"outputs", 160}}}), "mcc_drained_q");
  const Csv& c = run.csv;
  REQUIRE(c.rows == 161);
  std::vector<double> ev_ref;
  double lateral = 0.0, qerr = 0.0;
  for (std::size_t i = 0; i < c.rows; ++i) {
    const double p = c["p"][i], q = c["q"][i], eta = q / p;
    const double pc = p * (1.0 + eta * eta / (kM * kM));
    const double dv = -kKappa * std::log(p / kPi) - (kLambda - kKappa) * std::log(pc / kPi);
    ev_ref.push_back(-std::log(1.0 + dv / kV0));
    lateral = std::max(
        {lateral, std::abs(c["sig_xx"][i] + kPi) / kPi, std::abs(c["sig_zz"][i] + kPi) / kPi});
    // q is the controlled quantity: q = pseudo-time exactly (up to the integration of a constant
    // rate).
    qerr = std::max(qerr, std::abs(q - c["pseudo_time"][i]) / 160.0);
  }
  INFO("eps_v relative error " << relative_error(c["eps_v"], ev_ref));
  CHECK(relative_error(c["eps_v"], ev_ref) < 1e-6);
  CHECK(lateral < 1e-9);
  CHECK(qerr < 1e-9);
  CHECK(c["q"].back() == Approx(160.0).epsilon(1e-9));
  CHECK(c["eps_v"].back() > 0.02);
}

TEST_CASE("MCC undrained triaxial under q and eta control follows §4.3") {
  for (const std::string key : {"q", "eta"}) {
    SECTION(key) {
      const double end = key == "q" ? 65.0 : 1.1;
      const Run run =
          run_case_json(mcc_case({{{"path", "triaxial_undrained"}, {key, end}, {"outputs", 100}}}),
                        "mcc_undrained_" + key);
      const Csv& c = run.csv;
      double err_p = 0.0;
      for (std::size_t i = 0; i < c.rows; ++i) {
        const double p = c["p"][i], eta = c["q"][i] / p;
        err_p = std::max(err_p,
                         std::abs(p - kPi * std::pow(kM * kM / (kM * kM + eta * eta), kLam)) / kPi);
        CHECK(std::abs(c["eps_v"][i]) < 1e-9);
      }
      CHECK(err_p < 1e-6);
      const double last = key == "q" ? c["q"].back() : c["q"].back() / c["p"].back();
      CHECK(last == Approx(end).epsilon(1e-8));
    }
  }
}

TEST_CASE("mixed control holds the stress-controlled components to 1e-9") {
  SECTION("general path: sig_xx ramped, sig_zz held, eps_yy and shears prescribed") {
    const Json st = {{"path", "general"},
                     {"duration", 2.0},
                     {"xx", {{"stress", -150.0}}},
                     {"yy", {{"strain", 0.05}}},
                     {"zz", {{"stress_rate", 0.0}}},
                     {"xy", {{"strain_rate", 0.01}}},
                     {"yz", {{"strain_rate", 0.0}}},
                     {"zx", {{"strain_rate", 0.0}}},
                     {"outputs", 50}};
    for (const std::string rate : {"green_naghdi", "jaumann", "logarithmic"}) {
      Json cj = mcc_case({st});
      cj["objective_rate"] = rate;
      const Run run = run_case_json(cj, "general_" + rate);
      const Csv& c = run.csv;
      double exx = 0.0, ezz = 0.0;
      for (std::size_t i = 0; i < c.rows; ++i) {
        const double t = c["pseudo_time"][i];
        exx = std::max(exx, std::abs(c["sig_xx"][i] - (-kPi - 25.0 * t)) / 150.0);
        ezz = std::max(ezz, std::abs(c["sig_zz"][i] + kPi) / kPi);
      }
      CHECK(exx < 1e-9);
      CHECK(ezz < 1e-9);
      CHECK(c["sig_xx"].back() == Approx(-150.0).epsilon(1e-9));
      CHECK(std::abs(c["sig_xy"].back()) > 1.0);  // the prescribed shear did load the sample
    }
  }
  SECTION("simple shear at constant vertical load, gamma and tau control") {
    for (const std::string key : {"gamma", "tau"}) {
      const double end = key == "gamma" ? 0.05 : 30.0;
      const Run run = run_case_json(
          mcc_case({{{"path", "simple_shear_constant_load"}, {key, end}, {"outputs", 50}}}),
          "sscl_" + key);
      const Csv& c = run.csv;
      double eyy = 0.0;
      for (std::size_t i = 0; i < c.rows; ++i)
        eyy = std::max(eyy, std::abs(c["sig_yy"][i] + kPi) / kPi);
      CHECK(eyy < 1e-9);
      CHECK(c["F_xx"].back() == 1.0);
      CHECK(c["F_yy"].back() < 1.0);  // drained: the NC sample compresses under shear
      if (key == "gamma") CHECK(c["gamma"].back() == Approx(end).epsilon(1e-8));
      if (key == "tau") CHECK(c["sig_xy"].back() == Approx(end).epsilon(1e-9));
    }
  }
  SECTION("plane strain compression: sig_xx held, F_zz = 1") {
    const Run run = run_case_json(
        mcc_case({{{"path", "plane_strain_compression"}, {"eps_a", 0.1}, {"outputs", 50}}}),
        "plane_strain");
    const Csv& c = run.csv;
    double exx = 0.0;
    for (std::size_t i = 0; i < c.rows; ++i)
      exx = std::max(exx, std::abs(c["sig_xx"][i] + kPi) / kPi);
    CHECK(exx < 1e-9);
    CHECK(c["F_zz"].back() == 1.0);
    CHECK(-c["sig_zz"].back() > kPi);  // the out-of-plane stress rises
    CHECK(c["eps_a"].back() == Approx(0.1).epsilon(1e-8));
  }
}

TEST_CASE("a stress target beyond failure ends the stage with exit 2, not a hang") {
  const auto t0 = std::chrono::steady_clock::now();
  // Drained MCC failure: q_f = 3 M p'_i/(3 - M) = 200 kPa (§4.5).
  const Run run = run_case_json(
      mcc_case({{{"path", "triaxial_drained"}, {"q", 250.0}, {"outputs", 50}}}), "beyond", 2);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(s < 20.0);
  CHECK(run.meta["status"] == "failed");
  const std::string msg = run.meta["message"];
  CHECK(msg.find("beyond failure") != std::string::npos);
  CHECK(run.process.err.find("beyond failure") != std::string::npos);
  // The rows up to the breakdown are kept and approach q_f from below.
  CHECK(run.csv.rows > 30);
  CHECK(run.csv["q"].back() < 200.0);
  CHECK(run.csv["q"].back() > 190.0);
  // Undrained: q_f = 68.92 kPa (§4.3).
  const Run u = run_case_json(
      mcc_case({{{"path", "triaxial_undrained"}, {"q", 80.0}, {"outputs", 50}}}), "beyond_u", 2);
  CHECK(u.meta["message"].get<std::string>().find("beyond failure") != std::string::npos);
}

namespace {

void expect_bad_stage(const std::string& name, const Json& stage,
                      const std::vector<std::string>& expect) {
  const Run run = run_case_json(mcc_case({stage}), "bad_" + name, 1);
  INFO(run.process.err);
  for (const auto& e : expect) CHECK(run.process.err.find(e) != std::string::npos);
  CHECK(run.process.err.find("case.json") != std::string::npos);
}

}  // namespace

TEST_CASE("bad control specifications give exit 1 with the JSON path") {
  expect_bad_stage("both", {{"path", "triaxial_drained"}, {"eps_a", 0.1}, {"q", 50.0}},
                   {"/loading/0/q", "both a stress and a strain target"});
  expect_bad_stage("not_a_control", {{"path", "triaxial_undrained"}, {"p", 50.0}},
                   {"/loading/0/eps_a", "p is not a control of triaxial_undrained"});
  expect_bad_stage("wrong_sign_p", {{"path", "triaxial_drained"}, {"p", -50.0}},
                   {"/loading/0/p", "must be > 0"});
  expect_bad_stage("wrong_sign_eta", {{"path", "triaxial_drained"}, {"eta", 3.5}},
                   {"/loading/0/eta", "(-1.5, 3)"});
  const Json general = {{"path", "general"},        {"xx", {{"stress", -150.0}}},
                        {"yy", {{"strain", 0.05}}}, {"zz", {{"stress_rate", 0.0}}},
                        {"xy", {{"strain", 0.0}}},  {"yz", {{"strain", 0.0}}},
                        {"zx", {{"strain", 0.0}}}};
  Json missing = general;
  missing.erase("zz");
  expect_bad_stage("missing_component", missing, {"/loading/0/zz", "missing component"});
  Json both = general;
  both["xx"]["strain"] = 0.01;
  expect_bad_stage("both_component", both, {"/loading/0/xx/strain", "both a stress and a strain"});
  Json tension = general;
  tension["xx"] = {{"stress", 20.0}};
  expect_bad_stage("tension", tension, {"/loading/0/xx/stress", "must be <= 0"});
  expect_bad_stage("cyclic_no_cycles", {{"path", "triaxial_undrained"}, {"q", {20.0, -20.0}}},
                   {"/loading/0/cycles", "missing required key"});
  expect_bad_stage("stop_column",
                   {{"path", "triaxial_undrained"},
                    {"q", {20.0, -20.0}},
                    {"cycles", 2},
                    {"stop", {{"conditions", {{{"column", "eps_aa"}, {"above", 0.1}}}}}}},
                   {"/loading/0/stop/conditions/0/column", "\"eps_a\""});
}

TEST_CASE("drained eta and p targets and an oedometer p target reach their states") {
  const Run run = run_case_json(
      mcc_case(Json::array({{{"path", "triaxial_drained"}, {"eta", 0.9}, {"outputs", 10}},
                            {{"path", "triaxial_drained"}, {"p", 150.0}, {"outputs", 10}},
                            {{"path", "oedometer"}, {"p", 300.0}, {"outputs", 10}}})),
      "drained_eta_p");
  const Csv& c = run.csv;
  REQUIRE(c.rows == 31);
  // sigma'_r = 100 held: eta = q/(sigma'_r + q/3) gives q = 3 eta sigma'_r/(3 - eta).
  CHECK(c["q"][10] == Approx(3.0 * 0.9 * kPi / 2.1).epsilon(1e-8));
  CHECK(c["q"][10] / c["p"][10] == Approx(0.9).epsilon(1e-8));  // nonlinear: solver tolerance
  CHECK(c["p"][20] == Approx(150.0).epsilon(1e-12));            // linear: round-off
  CHECK(c["sig_xx"][20] == Approx(-kPi).epsilon(1e-12));
  CHECK(c["p"][30] == Approx(300.0).epsilon(1e-12));
  CHECK(c["F_xx"][30] == Approx(c["F_xx"][20]).epsilon(1e-15));  // no lateral strain
}
