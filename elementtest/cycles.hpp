#pragma once
/// Cyclic stages and stop conditions (elementtest/stage_spec.hpp): per-half-cycle extremes,
/// the per-cycle records of cycles.csv and the stop test at every output row.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "common/output.hpp"
#include "elementtest/case_file.hpp"

namespace geo::elementtest {

/// One cycle (two half-cycles) of a cyclic stage, or the part of it run before a stop.
struct CycleRecord {
  int stage = 0, cycle = 0;  ///< 1-based
  bool complete = false;
  double t_end = 0.0;
  double q_max = 0.0, q_min = 0.0;  ///< signed triaxial deviator q_s (kPa)
  double tau_max = 0.0, tau_min = 0.0;
  double eps_a_max = 0.0, eps_a_min = 0.0, gamma_max = 0.0, gamma_min = 0.0;
  double p_min = 0.0;
  double p_reversal_1 = NAN, p_reversal_2 = NAN;  ///< p' at the end of each half-cycle
  double eps_v_end = 0.0;
};

/// Header of cycles.csv.
std::vector<std::string> cycles_header();
/// One cycles.csv row.
std::vector<double> cycle_row(const CycleRecord& r);

/// Tracks one stage: call begin_half at the start of each half-cycle (j = 0, 1, ...; a plain
/// stage is one half-cycle) with the state there, row at every output row; row returns a
/// non-empty description when a stop condition holds.
class CycleTracker {
 public:
  CycleTracker(int stage, const Stage& st, const std::vector<std::string>& header, double p0);
  void begin_half(int j, double t, const Mat3& stress, const Mat3& F);
  std::string row(double t, const Mat3& stress, const Mat3& F, const std::vector<double>& row);
  /// Closes the half-cycle at its reversal point.
  void end_half(double t, const Mat3& stress, const Mat3& F);
  /// Records of the cycles seen (the last one incomplete when stopped mid-cycle).
  const std::vector<CycleRecord>& records() const { return records_; }
  /// Double amplitudes over the last full cycle (current and previous half-cycle).
  double da_eps_a() const;
  double da_gamma() const;

 private:
  struct Range {
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    void add(double v) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  };
  void observe(double t, const Mat3& stress, const Mat3& F);

  int stage_;
  const Stage& st_;
  double p0_;
  std::vector<int> stop_columns_;  ///< header index of each column condition
  int half_ = -1;
  Range eps_cur_, eps_prev_, gam_cur_, gam_prev_;
  std::vector<CycleRecord> records_;
  bool fresh_cycle_ = true;
};

}  // namespace geo::elementtest
