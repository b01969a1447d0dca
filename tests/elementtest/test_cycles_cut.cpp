// A cycle cut by a stop: cycles.csv marks it incomplete and leaves the reversal it did not
// reach empty (no "nan" in the outputs of an exit-0 run; found by the fuzz short run).
#include <catch2/catch.hpp>

#include "tests/elementtest/helpers.hpp"

using namespace geo::elementtest::testing;

TEST_CASE("elementtest: a cut cycle has an empty second reversal, never nan",
          "[elementtest][cycles]") {
  const Run r =
      run_case_file(source_path("data/elementtest/case1_cyclic_simple_shear.json"), "cut_cycle");
  const std::string text = read_text(r.dir + "/cycles.csv");
  CHECK(text.find("nan") == std::string::npos);
  // The last row is the cut cycle: complete = 0 and an empty p_reversal_2 cell (",," before
  // the last column eps_v).
  const std::size_t last = text.rfind('\n', text.size() - 2) + 1;
  const std::string row = text.substr(last);
  CHECK(row.rfind("1,", 0) == 0);
  CHECK(row.find(",0,") != std::string::npos);
  CHECK(row.find(",,") != std::string::npos);
  CHECK(r.meta["stages"][0]["stop"]["reason"].get<std::string>().find("double amplitude") !=
        std::string::npos);
}
