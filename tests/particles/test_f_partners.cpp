// options.f_partners (particles/README.md, docs/particles.md §3.6): F and the hourglass pair
// errors over every table partner or over the partners that stick to the body. A stress-free
// SSPH block sliding rigidly along a free-slip base: the exact motion is the translation, F = I
// and no force. Over the sticking partners F stays I to round-off and the hourglass term exerts
// nothing, so the block keeps its speed; over every partner the base's fixed dummies read the
// slip as shear (F_xy != 0) and the hourglass term brakes the block (the gravity column with
// that setting: data/problems/README.md, "The gravity column's zero-energy mode").
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "common/error.hpp"
#include "common/json_input.hpp"
#include "helpers.hpp"
#include "particles/residual/load_run.hpp"
#include "particles/simulation.hpp"

using namespace geo::particles;
using geo::Json;
using geo::parse_json_text;

namespace {

/// A 0.4 x 0.2 m SSPH block (dx 0.05) on a free-slip base, moving at 1 m/s along it.
Json sliding_block(const std::string& options) {
  Json j = parse_json_text(R"({
    "schema_version": 1, "method": "ssph", "kernel": "cubic_spline", "h_over_dx": 1.2,
    "dx": 0.05, "gravity": [0.0, 0.0],
    "bodies": [ { "name": "block", "region": { "rectangle": [0.0, 0.0, 0.4, 0.2] },
                  "material": { "model": "linear_elastic", "parameters": { "G": 1e6, "nu": 0.3 } },
                  "density": 2000, "initial_velocity": [1.0, 0.0] } ],
    "walls": [ { "name": "base", "region": { "rectangle": [-0.6, -0.15, 1.0, 0.0] },
                 "contact": "free_slip" } ],
    "end": { "time": 1.0 } })",
                           "block");
  j.merge_patch(parse_json_text(R"({"options": )" + options + "}", "patch"));
  return j;
}

struct Slide {
  double max_f_error = 0.0;  ///< max |F - I| over the body particles at the end
  double min_vx = 1e300;     ///< slowest body particle's v_x at the end [m/s]
  double max_vy = 0.0;       ///< max |v_y| [m/s]
};

Slide slide(const std::string& options, int steps) {
  residual::LoadedRun r = residual::load_run(sliding_block(options), test::test_file());
  Simulation s(r.numerics, std::move(r.problem));
  const double dt = s.stable_dt();
  for (int k = 0; k < steps; ++k) REQUIRE(s.step(dt));
  Slide out;
  for (int a = 0; a < s.n_free(); ++a) {
    out.max_f_error =
        std::max(out.max_f_error, (s.F()[a] - Mat2::Identity()).cwiseAbs().maxCoeff());
    out.min_vx = std::min(out.min_vx, s.vx()[a]);
    out.max_vy = std::max(out.max_vy, std::abs(s.vy()[a]));
  }
  return out;
}

}  // namespace

TEST_CASE(
    "f_partners: a block sliding on a free-slip base keeps F = I and its speed over the "
    "sticking partners",
    "[f_partners][hourglass]") {
  const int steps = 200;  // 0.2 dx of slip at least (dt >= 5e-5 s at c_p = 42 m/s)
  // Without hourglass control the block's speed changes by about 2e-8 m/s over these steps
  // whatever the partners (the base's dummies at the block's moving ends); the bounds below
  // separate that from what the option changes (1e-3 and more).
  SECTION("sticking, hourglass 0.5: the translation") {
    const Slide s = slide(R"({"f_partners": "sticking", "hourglass": 0.5})", steps);
    CHECK(s.max_f_error < 1e-8);
    CHECK(s.min_vx > 1.0 - 1e-6);
    CHECK(s.max_vy < 1e-6);
  }
  SECTION("all partners: F reads the slip, the hourglass term brakes the block") {
    const Slide f = slide(R"({"hourglass": 0.0})", steps);
    CHECK(f.max_f_error > 1e-3);   // the base's fixed dummies in Eq. (11)
    CHECK(f.min_vx > 1.0 - 1e-6);  // no hourglass force: the slip is not resisted
    const Slide h = slide(R"({"hourglass": 0.5})", steps);
    CHECK(h.min_vx < 1.0 - 1e-3);
  }
}

TEST_CASE("f_partners: refused values", "[f_partners][input]") {
  auto load = [](const std::string& options, const std::string& method) {
    Json j = sliding_block(options);
    j["method"] = method;
    residual::load_run(j, test::test_file());
  };
  CHECK_THROWS_WITH(load(R"({"f_partners": "some"})", "ssph"),
                    Catch::Contains("/options/f_partners"));
  CHECK_THROWS_WITH(load(R"({"f_partners": "all"})", "tlsph"),
                    Catch::Contains("/options/f_partners"));
  CHECK_THROWS_WITH(
      load(R"({"f_partners": "sticking", "deformation_gradient": "incremental"})", "ssph"),
      Catch::Contains("/options/f_partners"));
  CHECK_NOTHROW(load(R"({"f_partners": "sticking"})", "tlsph"));
}
