#pragma once
/// Rounding of the numbers quoted inside narrative text (claim evidence, breakdown messages
/// copied from meta.json), so that the report's prose does not print 17-digit values. Tables
/// and metrics.csv keep full precision; only prose goes through this.
#include <string>
#include <string_view>

namespace geo::report {

/// `text` with every decimal number that has more than `significant` significant digits
/// rewritten with `significant` digits (printf %g). A number is a token of digits with a
/// decimal point or an exponent (`0.06169083580195312`, `4.1163601142019525e-4`), optionally
/// signed, not glued to a letter, digit, `_` or `.` on either side: integers (`step 1234`),
/// names (`case1.json`, `v0.1.0`) and short numbers (`0.5`, `1e6`) are left as they are.
std::string round_numbers(std::string_view text, int significant = 4);

}  // namespace geo::report
