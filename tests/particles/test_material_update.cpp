// The particle driver's Green–Naghdi update with cached polar angles must reproduce
// models::objective_advance bit for bit (particles/material_update.hpp).
#include <catch2/catch.hpp>
#include <cstring>
#include <random>

#include "helpers.hpp"
#include "particles/deformation.hpp"
#include "particles/material_update.hpp"

using namespace geo::particles;
using geo::models::Mat3;
using geo::particles::test::make_config;
using geo::particles::test::make_simulation;

TEST_CASE("GreenNaghdiPlaneUpdate is bit-identical to objective_advance's plane branch",
          "[material_update]") {
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const char* material :
       {"../../data/materials/elastic_table1.json", "../../data/materials/sand_case1.json"}) {
    const RunFile cfg = make_config(std::string(R"({"material": ")") + material + R"("})");
    const geo::models::Model& model = *cfg.problem.bodies[0].material.model;
    const GreenNaghdiPlaneUpdate update(model);
    geo::models::State a = cfg.problem.bodies[0].material.initial, b = a;
    Mat2 F = Mat2::Identity();
    int compared = 0;
    for (int step = 0; step < 400; ++step) {
      // A random plane velocity gradient (shear-dominated, small volume change) and dt.
      Mat2 L;
      L << 0.05 * u(gen), 1.0 + 0.5 * u(gen), 0.3 * u(gen), 0.05 * u(gen);
      const double dt = 1e-3 * (1.0 + u(gen));
      const Mat2 F1 = (Mat2::Identity() + dt * L) * F;
      const auto ra =
          geo::models::objective_advance(model, geo::models::RateKind::green_naghdi, a,
                                         embed(L, 0.0), embed(F, 1.0), embed(F1, 1.0), dt);
      const auto rb =
          update.advance(b, geo::models::sym(embed(L, 0.0)), polar_angle(F), polar_angle(F1), dt);
      REQUIRE(ra.status == rb.status);
      if (ra.status != geo::models::Status::ok) break;
      // Bit for bit (== would let -0 equal +0).
      REQUIRE(std::memcmp(a.stress.data(), b.stress.data(), sizeof(double) * 9) == 0);
      REQUIRE(a.internal.size() == b.internal.size());
      REQUIRE(std::memcmp(a.internal.data(), b.internal.data(),
                          sizeof(double) * a.internal.size()) == 0);
      ++compared;
      F = F1;
    }
    CHECK(compared > 100);
    // Not a trivial comparison: the stress did change.
    CHECK(a.stress != cfg.problem.bodies[0].material.initial.stress);
  }
}
