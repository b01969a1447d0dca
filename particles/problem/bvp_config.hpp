#pragma once
/// The boundary-value run file (docs/problems.md "Format handles", docs/interface.md
/// "Boundary-value run file"): bodies, walls, prescribed groups, gravity, damping, end,
/// output. Builds the problem (particles on the lattice) and checks its geometry. Every
/// error is an InputError naming the file and the JSON path.
#include <string>

#include "common/json_input.hpp"
#include "particles/run_config.hpp"

namespace geo::particles::problem {

/// Reads a file that has "bodies". The returned config's `problem` holds the particles.
RunConfig parse_bvp_config(const Json& json, const std::string& file);

}  // namespace geo::particles::problem
