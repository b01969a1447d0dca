#include "particles/thread_tuner.hpp"

#include <algorithm>

namespace geo::particles {

ThreadTuner::ThreadTuner(int max_threads, const Settings& s)
    : s_(s), max_(std::max(1, max_threads)) {
  if (active()) start_probe();
}

double ThreadTuner::median(std::vector<double> v) {
  const std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(m), v.end());
  return v[m];
}

void ThreadTuner::switch_to(int n) {
  threads_ = n;
  warm_ = false;
  samples_.clear();
}

void ThreadTuner::start_probe() {
  ++probes_;
  phase_ = Phase::probe_max;
  switch_to(max_);
}

void ThreadTuner::record(double step_seconds) {
  if (!active()) return;
  (threads_ == max_ ? steps_max_ : steps_one_) += 1;
  if (phase_ != Phase::run) {
    if (!warm_) {  // the first step after a switch wakes or parks threads: not timed
      warm_ = true;
      return;
    }
    samples_.push_back(step_seconds);
    if (static_cast<int>(samples_.size()) < s_.probe_steps) return;
    if (phase_ == Phase::probe_max) {
      median_max_ = median(samples_);
      phase_ = Phase::probe_one;
      switch_to(1);
      return;
    }
    median_one_ = median(samples_);
    const bool many = median_max_ * s_.margin < median_one_;
    phase_ = Phase::run;
    switch_to(many ? max_ : 1);
    warm_ = true;  // the run phase is not a probe
    run_elapsed_ = 0.0;
    recent_.clear();
    recent_next_ = 0;
    return;
  }
  run_elapsed_ += step_seconds;
  if (threads_ == max_) {
    const std::size_t n = static_cast<std::size_t>(s_.probe_steps);
    if (recent_.size() < n) {
      recent_.push_back(step_seconds);
    } else {
      recent_[recent_next_] = step_seconds;
      recent_next_ = (recent_next_ + 1) % n;
    }
    if (recent_.size() == n && median(recent_) > s_.slowdown * median_max_) {
      start_probe();
      return;
    }
  }
  if (run_elapsed_ >= s_.period_s) start_probe();
}

}  // namespace geo::particles
