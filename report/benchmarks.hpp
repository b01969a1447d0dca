#pragma once
/// Boundary-value benchmarks of docs/problems.md measured from the runs' own outputs
/// (history.csv, final_particles.csv, meta.json) and the run inputs:
///   strip_footing      q/s_u = |<group>_fy| / (B s_u) against settlement / B = |v| t / B;
///                      mean and oscillation max |q - mean| / mean over the window, against
///                      Prandtl's 2 + pi (problems.md §3)
///   gravity_column     sigma_yy, sigma_xx (fractions of rho g H) and u_y (of max |u_y|) at every
///                      body particle against the closed form of problems.md §1, also for the
///                      top row and the wall-adjacent columns
///   oscillating_plate  the probe's period (mean spacing of upward zero crossings of y - y0)
///                      against thin-plate theory (problems.md §2), amplitude ratio last/first
///   column_collapse    report/collapse_metrics against the experiment (problems.md §4)
///   column_runout      run-out, height at the wall and PE ratio (problems.md §5, no reference)
/// Each benchmark also states its aims (the targets) with a verdict from the numbers,
/// and compares SSPH with SPH at the finest spacing both have.
#include <map>
#include <string>
#include <vector>

#include "report/report_spec.hpp"
#include "report/run_manager.hpp"

namespace geo::report {

struct BenchmarkValue {
  std::string key;    ///< metrics column (benchmarks.csv)
  std::string label;  ///< table header
  double value = 0.0;
};

struct BenchmarkRow {
  std::string run, label, series, method, status;
  double dx = 0.0;  ///< the run's lattice spacing
  std::vector<BenchmarkValue> values;
  std::string note;                            ///< why values are missing
  double value(const std::string& key) const;  ///< NaN when absent
};

struct BenchmarkAim {
  std::string text;      ///< what is aimed at
  std::string verdict;   ///< MET | NOT MET | NOT TESTED
  std::string evidence;  ///< the numbers
  std::string claim;     ///< for an "SSPH more accurate" aim: the quantity compared; else empty
  std::string other;     ///< for such an aim: the method SSPH is compared with
};

struct BenchmarkResult {
  const BenchmarkSpec* spec = nullptr;
  std::vector<BenchmarkRow> rows;
  std::vector<BenchmarkAim> aims;
  std::string reference;  ///< the exact answer or experiment, in words
  Json figure;            ///< plot-plan entry (kind and data; file name added by figures.cpp)
  std::string caption;
};

/// "SSPH" / "SPH" / "TLSPH" for the input's method string.
std::string method_name(const std::string& method);

/// `out_dir`: the report folder (figure data paths are relative to it).
std::vector<BenchmarkResult> analyse_benchmarks(const ReportSpec& spec,
                                                const std::map<std::string, RunOutcome>& outcomes,
                                                const std::string& out_dir);

/// The "Benchmarks" section of report.md.
std::string benchmarks_markdown(const std::vector<BenchmarkResult>& results);

/// benchmarks.csv: benchmark, series, run, method, status, dx, quantity, value.
std::string benchmarks_csv(const std::vector<BenchmarkResult>& results);

}  // namespace geo::report
