#pragma once
// Reading metrics.csv (docs/interface.md, "metrics.csv") in the report tests; the files these
// tests write have no quoted cells, so a cell is whatever stands between two commas.
#include <catch2/catch.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "test_util.hpp"

namespace geo::report::test {

/// metrics.csv: its header line and the cells of each data row.
struct MetricsCsv {
  std::string header;
  std::vector<std::vector<std::string>> rows;
};

/// Reads metrics.csv at `path`: REQUIREs the header to start with `header_prefix` (when not
/// empty) and every data row to have the 17 columns of docs/interface.md.
inline MetricsCsv read_metrics_csv(const std::string& path, const std::string& header_prefix = "") {
  MetricsCsv csv;
  std::istringstream in(read_file(path));
  std::getline(in, csv.header);
  if (!header_prefix.empty()) REQUIRE(csv.header.rfind(header_prefix, 0) == 0);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string>& cells = csv.rows.emplace_back();
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    REQUIRE(cells.size() == 17);
  }
  return csv;
}

}  // namespace geo::report::test
