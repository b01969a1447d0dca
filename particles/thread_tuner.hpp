#pragma once
/// The thread count of a run chosen while it runs (`options.threads: "auto"`, the default;
/// docs/performance.md, "Threads that help on this machine"). Results do not depend on the
/// number of threads (docs/interface.md), only the wall time does: on a machine whose cores
/// are all free, N threads are faster; while another process keeps a core busy, N threads
/// wait for each other at every barrier and run slower than one. The tuner times a few steps
/// with each, runs on with the faster, and looks again every `period_s` of wall time or at
/// once when the N-thread steps slow down.
#include <vector>

namespace geo::particles {

class ThreadTuner {
 public:
  struct Settings {
    int probe_steps = 8;    ///< timed steps per candidate (after one untimed warm-up step)
    double period_s = 5.0;  ///< wall time [s] between two probes
    double margin = 1.05;   ///< N threads are kept only when this much faster than one
    double slowdown = 1.5;  ///< on N threads: re-probe when the recent median exceeds this x
                            ///< the probe's median
  };
  /// `max_threads` <= 1: inactive (threads() is 1 and record() does nothing).
  explicit ThreadTuner(int max_threads) : ThreadTuner(max_threads, Settings{}) {}
  ThreadTuner(int max_threads, const Settings& s);

  bool active() const { return max_ > 1; }
  /// The threads for the next step.
  int threads() const { return threads_; }
  /// Records the wall time [s] of the step just run on threads().
  void record(double step_seconds);

  long steps_on_max() const { return steps_max_; }
  long steps_on_one() const { return steps_one_; }
  int probes() const { return probes_; }

 private:
  enum class Phase { probe_max, probe_one, run };
  void start_probe();
  void switch_to(int n);
  static double median(std::vector<double> v);

  Settings s_;
  int max_ = 1;
  int threads_ = 1;
  Phase phase_ = Phase::probe_max;
  bool warm_ = false;            ///< the warm-up step after a switch is done
  std::vector<double> samples_;  ///< this probe's step times [s]
  std::vector<double> recent_;   ///< the last probe_steps step times of the run phase [s]
  std::size_t recent_next_ = 0;
  double median_max_ = 0.0, median_one_ = 0.0;
  double run_elapsed_ = 0.0;  ///< wall time [s] since the last decision
  long steps_max_ = 0, steps_one_ = 0;
  int probes_ = 0;
};

}  // namespace geo::particles
