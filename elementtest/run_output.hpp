#pragma once
/// The files elementtest writes (docs/interface.md): response.csv, meta.json and, when the
/// run failed, replay.json (a case that restarts from the last good state). Every file is
/// written to a temporary name and renamed (geo::atomic_write).
#include <string>
#include <vector>

#include "elementtest/driver.hpp"

namespace geo::elementtest {

/// The state of a material point as JSON: stress (3x3), internal variables by name, F.
Json state_json(const models::Model& model, const models::State& state, const Mat3& F);

/// meta.json: resolved input, build and conventions, model variables, derived initial values,
/// warnings, per-stage solver statistics, switches, wall time, status and failure details.
Json meta_json(const Case& c, const RunResult& r);

/// replay.json: the failed stage and the ones after it, starting from the last good state.
Json replay_json(const Case& c, const RunResult& r);

/// Names of the files write_outputs may write (cleared from the folder by --overwrite).
std::vector<std::string> output_files();

/// Writes the files into `dir` (which must exist). Throws IoError.
void write_outputs(const Case& c, const RunResult& r, const std::string& dir);

}  // namespace geo::elementtest
