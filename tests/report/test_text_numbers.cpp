// Rounding of numbers in the report's prose (report/text_numbers.hpp).
#include <catch2/catch.hpp>

#include "report/text_numbers.hpp"

using geo::report::round_numbers;

TEST_CASE("round_numbers shortens long decimals to 4 significant digits", "[report][text]") {
  CHECK(round_numbers("the fluctuation is 0.00041163601142019525, gamma = 0.06169083580195312") ==
        "the fluctuation is 0.0004116, gamma = 0.06169");
  CHECK(round_numbers("det F <= 0 (-1.2345678901e-05)") == "det F <= 0 (-1.235e-05)");
  CHECK(round_numbers("gamma reached 2.5.") == "gamma reached 2.5.");
  CHECK(round_numbers("value 3.14159265358979.") == "value 3.142.");
}

TEST_CASE("round_numbers leaves integers, names and short numbers alone", "[report][text]") {
  const std::string keep =
      "step 123456789 at (3, 4), case1.json, v0.1.0, 1e6, 0.5, 12.25, rev 9b8cd9c1234, x_0.123456";
  CHECK(round_numbers(keep) == keep);
  CHECK(round_numbers("version 0.1.0123456 built") == "version 0.1.0123456 built");
  CHECK(round_numbers("") == "");
}

TEST_CASE("round_numbers keeps the value to the requested digits", "[report][text]") {
  const std::string out = round_numbers("x = 1.23456789e+300 and y = 9.87654321", 6);
  CHECK(out == "x = 1.23457e+300 and y = 9.87654");
}
