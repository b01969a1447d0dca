#include "elementtest/cycles.hpp"

#include <algorithm>
#include <cmath>

#include "elementtest/stage_control.hpp"

namespace geo::elementtest {

std::vector<std::string> cycles_header() {
  return {"stage",    "cycle",    "complete",  "pseudo_time",  "q_max",        "q_min",
          "tau_max",  "tau_min",  "eps_a_max", "eps_a_min",    "gamma_max",    "gamma_min",
          "da_eps_a", "da_gamma", "p_min",     "p_reversal_1", "p_reversal_2", "eps_v"};
}

std::vector<double> cycle_row(const CycleRecord& r) {
  std::vector<double> row = {static_cast<double>(r.stage),
                             static_cast<double>(r.cycle),
                             r.complete ? 1.0 : 0.0,
                             r.t_end,
                             r.q_max,
                             r.q_min,
                             r.tau_max,
                             r.tau_min,
                             r.eps_a_max,
                             r.eps_a_min,
                             r.gamma_max,
                             r.gamma_min,
                             r.eps_a_max - r.eps_a_min,
                             r.gamma_max - r.gamma_min,
                             r.p_min,
                             r.p_reversal_1,
                             r.p_reversal_2,
                             r.eps_v_end};
  for (double& v : row) v += 0.0;  // -0 -> 0
  return row;
}

CycleTracker::CycleTracker(int stage, const Stage& st, const std::vector<std::string>& header,
                           double p0)
    : stage_(stage), st_(st), p0_(p0) {
  for (const ColumnStop& c : st.stop.columns)
    stop_columns_.push_back(
        static_cast<int>(std::find(header.begin(), header.end(), c.column) - header.begin()));
}

void CycleTracker::observe(double t, const Mat3& s, const Mat3& F) {
  CycleRecord& r = records_.back();
  const double q = signed_deviator(s), tau = s(0, 1), ea = axial_strain(F), g = shear_strain(F);
  const double p = models::mean_pressure(s);
  if (fresh_cycle_) {
    r.q_max = r.q_min = q;
    r.tau_max = r.tau_min = tau;
    r.eps_a_max = r.eps_a_min = ea;
    r.gamma_max = r.gamma_min = g;
    r.p_min = p;
    fresh_cycle_ = false;
  }
  r.q_max = std::max(r.q_max, q);
  r.q_min = std::min(r.q_min, q);
  r.tau_max = std::max(r.tau_max, tau);
  r.tau_min = std::min(r.tau_min, tau);
  r.eps_a_max = std::max(r.eps_a_max, ea);
  r.eps_a_min = std::min(r.eps_a_min, ea);
  r.gamma_max = std::max(r.gamma_max, g);
  r.gamma_min = std::min(r.gamma_min, g);
  r.p_min = std::min(r.p_min, p);
  r.t_end = t;
  r.eps_v_end = volumetric_strain(F);
  eps_cur_.add(ea);
  gam_cur_.add(g);
}

void CycleTracker::begin_half(int j, double t, const Mat3& stress, const Mat3& F) {
  half_ = j;
  eps_prev_ = eps_cur_;
  gam_prev_ = gam_cur_;
  eps_cur_ = Range();
  gam_cur_ = Range();
  if (j % 2 == 0) {
    CycleRecord r;
    r.stage = stage_;
    r.cycle = j / 2 + 1;
    records_.push_back(r);
    fresh_cycle_ = true;
  }
  observe(t, stress, F);
}

void CycleTracker::end_half(double t, const Mat3& stress, const Mat3& F) {
  observe(t, stress, F);
  CycleRecord& r = records_.back();
  const double p = models::mean_pressure(stress);
  if (half_ % 2 == 0) {
    r.p_reversal_1 = p;
  } else {
    r.p_reversal_2 = p;
    r.complete = true;
  }
}

double CycleTracker::da_eps_a() const {
  return std::max(eps_cur_.hi, eps_prev_.hi) - std::min(eps_cur_.lo, eps_prev_.lo);
}
double CycleTracker::da_gamma() const {
  return std::max(gam_cur_.hi, gam_prev_.hi) - std::min(gam_cur_.lo, gam_prev_.lo);
}

std::string CycleTracker::row(double t, const Mat3& stress, const Mat3& F,
                              const std::vector<double>& row) {
  observe(t, stress, F);
  const StopSpec& s = st_.stop;
  if (s.da_eps_a > 0.0 && da_eps_a() >= s.da_eps_a)
    return "double amplitude of eps_a " + format_double(da_eps_a()) +
           " >= " + format_double(s.da_eps_a);
  if (s.da_gamma > 0.0 && da_gamma() >= s.da_gamma)
    return "double amplitude of gamma " + format_double(da_gamma()) +
           " >= " + format_double(s.da_gamma);
  const double p = models::mean_pressure(stress);
  if (s.p_ratio > 0.0 && p < s.p_ratio * p0_)
    return "p' = " + format_double(p) + " < " + format_double(s.p_ratio) +
           " p'0 (p'0 = " + format_double(p0_) + ")";
  for (std::size_t i = 0; i < s.columns.size(); ++i) {
    const ColumnStop& c = s.columns[i];
    const double v = row[stop_columns_[i]];
    if (c.above ? v > c.value : v < c.value)
      return c.column + " = " + format_double(v) + (c.above ? " > " : " < ") +
             format_double(c.value);
  }
  return "";
}

}  // namespace geo::elementtest
