// Cyclic stages and stop conditions (issue 12; elementtest/cycles.hpp): stress-controlled
// elastic cycles return to the start, cycles.csv records the peaks and reversals, and a stop
// condition fires within one output step of its exact crossing.
#include <catch2/catch.hpp>
#include <cmath>

#include "helpers.hpp"

using namespace geo;
using namespace geo::elementtest::testing;

namespace {

constexpr double kG = 2000.0, kNu = 0.3, kP = 100.0;

Json elastic_case(const Json& loading) {
  return {{"material",
           {{"model", "linear_elastic"},
            {"parameters", {{"G", kG}, {"nu", kNu}}},
            {"initial_state", {{"p", kP}}}}},
          {"loading", loading},
          {"integrator", {{"rtol", 1e-10}, {"atol", 1e-12}}}};
}

}  // namespace

TEST_CASE("stress-controlled elastic cycles return exactly to the start") {
  for (const std::string path : {"triaxial_drained", "triaxial_undrained"}) {
    SECTION(path) {
      const Json loading =
          Json::array({{{"path", path}, {"q", {30.0, -30.0}}, {"cycles", 5}, {"outputs", 20}},
                       {{"path", path}, {"q", 0.0}, {"outputs", 10}}});
      const Run run = run_case_json(elastic_case(loading), "elastic_cycles_" + path);
      const Csv& c = run.csv;
      REQUIRE(c.rows == 1 + 5 * 2 * 20 + 10);
      // Back at q = 0: stress and deformation are those of the start (hypoelasticity along a
      // coaxial path without rotation is path independent). The controlled stresses hold to
      // round-off; F is integrated, so it returns to I to the accumulated solver tolerance
      // (rtol 1e-10 over 11 half-cycles: measured 7e-9).
      for (const char* s : {"sig_xx", "sig_yy", "sig_zz"})
        CHECK(std::abs(c[s].back() + kP) < 1e-9 * kP);
      for (const char* f : {"F_xx", "F_yy", "F_zz"}) CHECK(std::abs(c[f].back() - 1.0) < 3e-8);
      const Csv cy = read_csv(run.dir + "/cycles.csv");
      REQUIRE(cy.rows == 5);
      const double eps_peak = path == "triaxial_undrained"
                                  ? 30.0 / (3.0 * kG)  // isochoric: q_s' = 3G eps_a' exactly
                                  : 0.0;
      for (std::size_t i = 0; i < cy.rows; ++i) {
        CHECK(cy["cycle"][i] == double(i + 1));
        CHECK(cy["complete"][i] == 1.0);
        CHECK(cy["q_max"][i] == Approx(30.0).epsilon(1e-9));
        CHECK(cy["q_min"][i] == Approx(-30.0).epsilon(1e-9));
        // Reversals: drained p' = p'_0 + q/3; undrained elastic p' = p'_0.
        const double dp = path == "triaxial_drained" ? 10.0 : 0.0;
        CHECK(cy["p_reversal_1"][i] == Approx(kP + dp).epsilon(1e-9));
        CHECK(cy["p_reversal_2"][i] == Approx(kP - dp).epsilon(1e-9));
        if (eps_peak > 0.0) {
          // Logarithmic axial strain: eps_a = q_s/(3G) for the isochoric elastic path (F is
          // integrated: the solver error accumulates, measured 1e-9 per cycle).
          CHECK(cy["eps_a_max"][i] == Approx(eps_peak).epsilon(1e-6));
          CHECK(cy["da_eps_a"][i] == Approx(2.0 * eps_peak).epsilon(1e-6));
        }
      }
      CHECK(run.meta["stages"][0]["half_cycles"] == 10);
    }
  }
}

TEST_CASE("cyclic simple shear under tau control: peaks and the return to the start") {
  const Json loading = Json::array(
      {{{"path", "simple_shear"}, {"tau", {20.0, -20.0}}, {"cycles", 3}, {"outputs", 20}},
       {{"path", "simple_shear"}, {"tau", 0.0}, {"outputs", 10}}});
  const Run run = run_case_json(elastic_case(loading), "elastic_tau_cycles");
  const Csv cy = read_csv(run.dir + "/cycles.csv");
  REQUIRE(cy.rows == 3);
  CHECK(cy["tau_max"][0] == Approx(20.0).epsilon(1e-9));
  CHECK(cy["tau_min"][2] == Approx(-20.0).epsilon(1e-9));
  CHECK(cy["gamma_max"][0] > 0.0);
  // The shear is recovered at tau = 0 only up to the finite-rotation terms of the rate
  // (gamma ~ 0.01, their size is gamma^2): a loose check.
  CHECK(std::abs(run.csv["gamma"].back()) < 1e-3);
  CHECK(std::abs(run.csv["sig_xy"].back()) < 1e-9 * kP);
}

TEST_CASE("a stop condition fires within one output step of the exact crossing") {
  // Elastic undrained triaxial: q_s = 3 G eps_a exactly (logarithmic strain, no rotation), and
  // q is the pseudo-time along each half-cycle.
  SECTION("column condition on eps_a, monotonic stage") {
    const double x = 0.004, t_exact = 3.0 * kG * x;  // q at the crossing = 24 kPa
    const int outputs = 37;
    const double dt = 50.0 / outputs;
    const Json loading =
        Json::array({{{"path", "triaxial_undrained"},
                      {"q", 50.0},
                      {"outputs", outputs},
                      {"stop", {{"conditions", {{{"column", "eps_a"}, {"above", x}}}}}}},
                     {{"path", "triaxial_undrained"}, {"q", 0.0}, {"outputs", 5}}});
    const Run run = run_case_json(elastic_case(loading), "stop_column");
    const Json& st = run.meta["stages"][0];
    REQUIRE(st.contains("stop"));
    const double t = st["stop"]["pseudo_time"];
    CHECK(t >= t_exact);
    CHECK(t < t_exact + dt);
    CHECK(st["rows"] == static_cast<int>(std::ceil(t_exact / dt)));
    // The next stage starts where the stop left the sample.
    CHECK(run.meta["stages"][1]["start"].get<double>() == Approx(t).epsilon(1e-9));
  }
  SECTION("double amplitude in a cyclic stage") {
    // Targets +-a: DA over the last full cycle reaches 1.5 a/(3G) at q = -a/2 of the second
    // half-cycle, i.e. at pseudo-time a + 1.5 a; cycles at the stop (1 + 0.75)/2.
    const double a = 30.0, da = 1.5 * a / (3.0 * kG);
    const int outputs = 40;
    const double dt = 2.0 * a / outputs;  // output spacing in the second half-cycle
    const Json loading = Json::array({{{"path", "triaxial_undrained"},
                                       {"q", {a, -a}},
                                       {"cycles", 10},
                                       {"outputs", outputs},
                                       {"stop", {{"da_eps_a", da}}}}});
    const Run run = run_case_json(elastic_case(loading), "stop_da");
    const Json& st = run.meta["stages"][0];
    REQUIRE(st.contains("stop"));
    const double t = st["stop"]["pseudo_time"], t_exact = 2.5 * a;
    CHECK(t >= t_exact - 1e-9);
    CHECK(t < t_exact + dt);
    CHECK(st["stop"]["cycles"].get<double>() == Approx(0.875).margin(dt / (4.0 * a)));
    const Csv cy = read_csv(run.dir + "/cycles.csv");
    REQUIRE(cy.rows == 1);
    CHECK(cy["complete"][0] == 0.0);  // stopped inside the first cycle
  }
  SECTION("p' ratio with a non-elastic model: MCC undrained extension-compression cycles") {
    const Json loading = Json::array({{{"path", "triaxial_undrained"},
                                       {"q", {40.0, -40.0}},
                                       {"cycles", 50},
                                       {"outputs", 50},
                                       {"stop", {{"p_ratio", 0.8}}}}});
    const Json c = {{"material", material_file("mcc_check.json")},
                    {"loading", loading},
                    {"integrator", {{"rtol", 1e-10}, {"atol", 1e-12}}}};
    const Run run = run_case_json(c, "stop_p");
    const Json& st = run.meta["stages"][0];
    REQUIRE(st.contains("stop"));
    // The stopping row is the first below 0.8 p'_0; the row before is above.
    const Csv& r = run.csv;
    CHECK(r["p"].back() < 80.0);
    CHECK(r["p"][r.rows - 2] >= 80.0);
  }
}
