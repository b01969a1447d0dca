#pragma once
/// Runs an element-test case stage by stage and collects the response table, the solver
/// statistics, the located elastic/plastic switches and, on failure, where and why.
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "common/output.hpp"
#include "elementtest/case_file.hpp"
#include "elementtest/cvode_stage.hpp"
#include "elementtest/cycles.hpp"

namespace geo::elementtest {

/// A switch located in stage `stage` (1-based).
struct SwitchEvent {
  int stage = 0;
  double t = 0.0, gamma = 0.0, eps_a = 0.0, p = 0.0, q = 0.0, indicator = 0.0;
  std::string to;  ///< "elastic" or "plastic"
  Mat3 stress = Mat3::Zero();
};

struct StageReport {
  int index = 0;  ///< 1-based
  PathKind path = PathKind::simple_shear;
  double start = 0.0, end = 0.0;  ///< controlled quantity
  double t0 = 0.0, t1 = 0.0;      ///< pseudo-time
  int outputs = 0, rows = 0;
  bool skipped = false;    ///< zero-length stage
  std::string start_mode;  ///< "elastic", "plastic" or "elastic model"
  SolverStats stats;
  double wall_s = 0.0;
  // Extensions (cyclic stages, stop conditions):
  std::string control;       ///< control key
  int half_cycles = 0;       ///< half-cycles run (1 for a plain stage)
  bool stopped = false;      ///< a stop condition ended the stage
  std::string stop_reason;   ///< which one
  double stop_t = 0.0;       ///< pseudo-time of the stopping row
  double stop_cycles = 0.0;  ///< cycles at the stop: (completed half-cycles + fraction) / 2
};

struct Failure {
  int stage = 0;
  double t = 0.0, gamma = 0.0, eps_a = 0.0, eps_v = 0.0, p = 0.0, q = 0.0;
  models::State state;  ///< last successful state
  Mat3 F = Mat3::Identity();
  std::string mode;
  std::string message;
};

struct RunResult {
  explicit RunResult(std::vector<std::string> header) : table(std::move(header)) {}
  CsvTable table;
  std::vector<StageReport> stages;
  std::vector<SwitchEvent> switches;
  std::optional<Failure> failure;
  std::vector<std::string> warnings;
  SolverStats totals;
  std::vector<CycleRecord> cycles;  ///< cyclic stages, in order (cycles.csv)
  double wall_s = 0.0;  ///< computation (stages and rows), without reading and writing files
  double rows_s = 0.0;  ///< part of wall_s spent evaluating and formatting output rows
  models::State final_state;
  Mat3 final_F = Mat3::Identity();
  bool completed() const { return !failure; }
};

/// Columns of response.csv: docs/interface.md's list, the model's output variables, extras.
std::vector<std::string> response_header(const models::Model& model);

/// "5.43 ms" (three significant digits) for progress lines.
std::string format_ms(double seconds);

/// Runs every stage of `c`. A breakdown is a result (failure set), never an exception.
/// `progress` (may be null) gets one line per stage.
RunResult run_case(const Case& c, std::ostream* progress = nullptr);

}  // namespace geo::elementtest
