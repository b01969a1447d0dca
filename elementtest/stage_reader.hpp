#pragma once
/// Reading and writing the control part of a loading stage (elementtest/stage_spec.hpp):
/// the control key and its end value (or two cyclic targets and "cycles"), "stop", the
/// `general` path's components, "lab_data". Errors name the file and the JSON path.
#include <string>
#include <vector>

#include "common/json_input.hpp"
#include "elementtest/case_file.hpp"

namespace geo::elementtest {

/// Reads the control keys of stage object `s` into `st` (st.path already set). `columns` are
/// the response.csv columns (for stop conditions on a column); `dir` the case file's folder.
void read_stage_control(ObjectReader& s, Stage& st, const std::vector<std::string>& columns,
                        const std::string& dir);

/// The stage as a case-file object (for meta.json's resolved input and replay.json).
Json stage_json(const Stage& st);

}  // namespace geo::elementtest
