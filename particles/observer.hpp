#pragma once
/// What a particle run reports that is specific to its problem (the driver, driver.hpp, and the
/// output writer, run_output.hpp, do the rest): the history.csv columns and rows, which
/// per-particle fields the snapshots carry, the problem's meta.json keys and any extra final
/// file. One observer per problem type: shear_observer.hpp (the simple shear: gamma columns,
/// centre probe, ke_fluctuation), problem_observer.hpp (boundary-value problems: energies,
/// group forces, probes, final_particles.csv).
#include <string>
#include <vector>

#include "common/json_input.hpp"
#include "particles/simulation.hpp"

namespace geo::particles {

/// Appends sig_xx, sig_yy, sig_zz, sig_xy, p, q of `s` (tension positive) to a row.
inline void append_stress(std::vector<double>& row, const models::Mat3& s) {
  row.insert(row.end(),
             {s(0, 0), s(1, 1), s(2, 2), s(0, 1), models::mean_pressure(s), models::von_mises(s)});
}

/// Per-particle fields of a snapshot beyond the common ones (snapshot.hpp).
struct SnapshotFields {
  bool kinematics = false;     ///< F, det_F, velocity_gradient, spin_12
  bool model_outputs = false;  ///< the (first body's) model outputs
  bool lattice = false;        ///< free, lattice_i, lattice_j
  bool groups = false;         ///< body, kind, wall, prescribed, group, free_surface, lambda_min
  bool cond = false;           ///< cond_K (SSPH)
};

/// How a run with `threads: "auto"` used its threads (thread_tuner.hpp).
struct ThreadUse {
  bool tuned = false;                 ///< the tuner chose (auto and loops in parallel)
  int max = 1;                        ///< the threads it chose from: 1 or max
  long steps_max = 0, steps_one = 0;  ///< steps run on max threads / on one
  int probes = 0;
};

/// What the driver measured over the run (meta.json).
struct RunStats {
  Diagnostics initial;  ///< at the start
  double dt0 = 0.0, dt_min = 0.0, dt_max = 0.0;
  double cond_max = 0.0;    ///< SSPH: max condition number of K over the run
  long fallback_steps = 0;  ///< SSPH: particle-steps solved by a fallback
  std::string status;       ///< "running", "completed", "breakdown", "interrupted"
  std::string ended_by;     ///< "time" or "rest"
  ThreadUse threads;
};

class Observer {
 public:
  virtual ~Observer() = default;
  virtual std::vector<std::string> columns() const = 0;
  /// One history.csv row at the current state (columns() order).
  virtual std::vector<double> row(const Simulation& sim) const = 0;
  /// A breakdown's last row is kept when its first key_columns() values are finite.
  virtual std::size_t key_columns() const = 0;
  virtual SnapshotFields snapshot_fields() const = 0;
  /// Whether meta() reports RunStats::cond_max, the largest condition number over every step
  /// (SSPH): the driver then materialises the deferred estimates after each step, which costs
  /// about a third of an SSPH step; otherwise it counts only the fallbacks.
  virtual bool cond_over_run() const { return false; }
  /// Adds the problem's keys to meta.json `m` (which holds the common ones).
  virtual void meta(const Simulation& sim, const RunStats& stats, Json& m) const = 0;
  /// Writes the problem's final files into `dir` (after the run).
  virtual void finish(const Simulation& /*sim*/, const std::string& /*dir*/) const {}
};

}  // namespace geo::particles
