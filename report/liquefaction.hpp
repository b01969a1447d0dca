#pragma once
/// Liquefaction resistance from cyclic element tests (issue 12): for each run, the cyclic
/// stress ratio of its first cyclic stage and the number of cycles at which its stop condition
/// (double-amplitude strain) fired, read from meta.json and cycles.csv.
///   CSR = q_a / (2 p'_0)      cyclic triaxial (q_a: half the span of the two q targets)
///   CSR = tau_a / sigma'_v0   cyclic simple shear (sigma'_v0 = -sig_yy at the stage start)
#include <map>
#include <string>
#include <vector>

#include "report/report_spec.hpp"
#include "report/run_manager.hpp"

namespace geo::report {

struct LiquefactionPoint {
  std::string run;
  std::string test;  ///< "triaxial" or "simple_shear" ("" when the run has no cyclic stage)
  double csr = 0.0;
  double p0 = 0.0;           ///< p' (triaxial) or sigma'_v (simple shear) at the stage start
  bool reached = false;      ///< the stop condition fired
  double n_cycles = 0.0;     ///< cycles at the stop (meta.json stages[].stop.cycles), or NaN
  double cycles_run = 0.0;   ///< complete cycles run
  double da_max = 0.0;       ///< largest double amplitude (eps_a or gamma) over the cycles
  double p_min_ratio = 0.0;  ///< min p' / p'_0 over the cycles
  std::string criterion;     ///< the stop reason, or why there is no point
  std::string status;        ///< meta.json status
};

struct LiquefactionSeries {
  std::string label;
  std::vector<LiquefactionPoint> points;
};

struct LiquefactionResult {
  const StudySpec* spec = nullptr;
  std::vector<LiquefactionSeries> series;
};

LiquefactionResult analyse_liquefaction(const StudySpec& s, const ReportSpec& spec,
                                        const std::map<std::string, RunOutcome>& outcomes);

/// Measured points of a run's lab_data stage against the model (issue 12, lab-data overlay).
struct LabMisfit {
  std::string run, file, x;  ///< x: the measured file's first column
  std::string quantity;
  std::size_t points = 0;       ///< measured points inside the model's x range
  double rms = 0.0, max = 0.0;  ///< absolute misfit (units of the quantity)
  double scale = 0.0;           ///< max |measured| (for relative figures)
  int stage = 0;
};

/// One entry per measured quantity of every run that names lab_data. The model curve is the
/// run's response rows of that stage, linearly interpolated in x (first bracketing segment).
std::vector<LabMisfit> lab_misfits(const ReportSpec& spec,
                                   const std::map<std::string, RunOutcome>& outcomes);

}  // namespace geo::report
