#pragma once
/// Extensions of a loading stage (docs/interface.md "Element test file", "Extensions:
/// laboratory paths"): control key, cyclic targets, stop conditions, the `general` path's
/// per-component control, a lab-data file to compare with.
#include <array>
#include <string>
#include <vector>

namespace geo::elementtest {

/// A stop condition on a response.csv column: stop when value > threshold (above) or < (below).
struct ColumnStop {
  std::string column;
  bool above = true;
  double value = 0.0;
};

/// Conditions checked at every output row of a stage; the first that holds ends the stage.
struct StopSpec {
  double da_eps_a = 0.0;  ///< > 0: double amplitude of eps_a over the last full cycle reaches it
  double da_gamma = 0.0;  ///< > 0: same for gamma
  double p_ratio = 0.0;   ///< > 0: p' below p_ratio * p' at the stage start
  std::vector<ColumnStop> columns;
  bool any() const { return da_eps_a > 0.0 || da_gamma > 0.0 || p_ratio > 0.0 || !columns.empty(); }
};

/// One component of a `general` stage.
struct ComponentSpec {
  enum Kind { stress, stress_rate, strain_increment, strain_rate };
  Kind kind = strain_rate;
  double value = 0.0;  ///< kPa, kPa per unit pseudo-time, or dimensionless
};

struct GeneralSpec {
  std::array<ComponentSpec, 6> components{};  ///< xx yy zz xy yz zx
};

}  // namespace geo::elementtest
