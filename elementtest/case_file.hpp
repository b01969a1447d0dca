#pragma once
/// The element-test case file of docs/interface.md ("Element test file"):
///   { "schema_version": 1, "title": ..., "material": {...} or "file.json",
///     "objective_rate": "green_naghdi", "loading": [ {"path": ..., <end key>: ..., "outputs": n}
///     ], "integrator": { "rtol": 1e-8, "atol": 1e-10, ... }, "restart": {...} }
/// Extensions (documented in data/elementtest/README.md):
///  - "integrator": "max_steps", "max_step_fraction", "max_switches";
///  - "restart": start from a complete state {"stress": 3x3, "internal": {name: value}, "F": 3x3}
///    instead of the material's initial state (written by elementtest as replay.json on failure).
#include <string>
#include <vector>

#include "common/json_input.hpp"
#include "elementtest/loading_path.hpp"
#include "elementtest/stage_spec.hpp"
#include "models/material.hpp"
#include "models/objective_rate.hpp"

namespace geo::elementtest {

struct Stage {
  Stage() = default;
  Stage(PathKind p, double e, int n) : path(p), end(e), outputs(n) {}
  PathKind path = PathKind::simple_shear;
  double end = 0.0;   ///< absolute end value of the controlled quantity (gamma, eps_a or p)
  int outputs = 100;  ///< equally spaced output rows in the stage (per half-cycle if cyclic)
  // Extensions (elementtest/stage_spec.hpp, stage_reader.cpp):
  std::string control;          ///< control key; empty: control_key(path)
  std::vector<double> targets;  ///< cyclic stage: the two end values visited in turn
  int cycles = 0;               ///< cyclic stage: number of cycles (two half-cycles each)
  StopSpec stop;
  GeneralSpec general;   ///< path general: per-component control; `end` is the duration
  std::string lab_data;  ///< measured points to compare with (absolute path), or empty
  /// The control key in use.
  const std::string& key() const;
  bool cyclic() const { return !targets.empty(); }
};

struct IntegratorOptions {
  double rtol = 1e-8;        ///< CVODE relative tolerance
  double atol = 1e-10;       ///< absolute tolerance; stresses use atol * stress scale (see Case)
  long max_steps = 1000000;  ///< CVodeSetMaxNumSteps per output interval
  double max_step_fraction = 0.02;  ///< largest step as a fraction of the stage length
  int max_switches = 1000;          ///< elastic/plastic switches allowed per stage
  double max_strain = 1.0;  ///< stress-controlled stages end (exit 2) beyond this log strain
};

struct Case {
  std::string file;
  std::string title;
  models::Material material;
  models::RateKind rate = models::RateKind::green_naghdi;
  std::vector<Stage> stages;
  IntegratorOptions integrator;
  models::State initial;       ///< material initial state, or the restart state
  Mat3 F0 = Mat3::Identity();  ///< deformation gradient at the start (restart)
  bool restarted = false;
  Json resolved;  ///< the input with defaults filled in (for meta.json)
};

/// The options as they are accepted in a case file's "integrator" object.
Json integrator_json(const IntegratorOptions& options);
/// A 3x3 matrix as a JSON array of rows.
Json matrix_json(const Mat3& m);

/// Reads and validates a case file. Throws InputError naming the file and the JSON path.
Case read_case(const std::string& file);

/// The same from a parsed case (in-memory callers, e.g. the Python package): `file` names the
/// case in error messages, is the base for a relative material file name and gives the default
/// title (its stem). Throws InputError naming `file` and the JSON path.
Case read_case_json(const Json& root, const std::string& file);

}  // namespace geo::elementtest
