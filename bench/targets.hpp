#pragma once
/// The targets of the performance issue (docs/performance.md), checked on bench.csv's rows.
#include <string>
#include <vector>

#include "bench/bench_row.hpp"

namespace geo::bench {

/// One line per target and matching row: "met" / "NOT met", the measured value and the
/// bound. Targets whose rows were not run (e.g. with --quick) are listed as "not measured".
std::string target_summary(const std::vector<BenchRow>& rows);

}  // namespace geo::bench
