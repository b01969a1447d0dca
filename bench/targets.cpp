#include "bench/targets.hpp"

#include <cmath>
#include <cstdio>
#include <functional>

namespace geo::bench {

namespace {

bool is_step(const BenchRow& r) { return r.method == "sph" || r.method == "ssph"; }

/// Rows of the particle-step benchmark at h = 1.2 dx (no "_h" suffix).
bool base_h(const BenchRow& r) { return r.case_name.find("_h") == std::string::npos; }

struct Target {
  const char* text;                           ///< what is required
  std::function<bool(const BenchRow&)> pick;  ///< the rows it applies to
  std::function<double(const BenchRow&)> value;
  double bound;
  bool at_least;  ///< value >= bound (else value <= bound)
  const char* unit;
};

}  // namespace

std::string target_summary(const std::vector<BenchRow>& rows) {
  const auto n1e5 = [](const BenchRow& r) {
    return r.n_particles >= 90000 && r.n_particles < 110000;
  };
  const auto n1e6 = [](const BenchRow& r) { return r.n_particles >= 900000; };
  const std::vector<Target> targets = {
      {"SPH, elastic, 1 thread, 1e5 particles: >= 2.0e6 particle-steps/s",
       [&](const BenchRow& r) {
         return r.case_name == "shear_elastic_paper" && r.method == "sph" && r.threads == 1 &&
                n1e5(r);
       },
       [](const BenchRow& r) { return r.particle_steps_per_s; }, 2.0e6, true, "p-steps/s"},
      {"SSPH, elastic, 1 thread, 1e5 particles: >= 1.0e6 particle-steps/s",
       [&](const BenchRow& r) {
         return r.case_name == "shear_elastic_paper" && r.method == "ssph" && r.threads == 1 &&
                n1e5(r);
       },
       [](const BenchRow& r) { return r.particle_steps_per_s; }, 1.0e6, true, "p-steps/s"},
      {"cost per particle-step at 1e6 <= 1.3 x that at 1e4 (1 thread)",
       [&](const BenchRow& r) { return is_step(r) && base_h(r) && r.threads == 1 && n1e6(r); },
       [](const BenchRow& r) { return r.cost_vs_1e4; }, 1.3, false, "x"},
      {"1e6-particle runs within 2 GB",
       [&](const BenchRow& r) { return is_step(r) && base_h(r) && n1e6(r); },
       [](const BenchRow& r) { return r.bytes_per_particle * r.n_particles / 1e9; }, 2.0, false,
       "GB"},
      {"2 threads >= 1.7 x 1 thread at 1e5 particles",
       [&](const BenchRow& r) { return is_step(r) && base_h(r) && r.threads == 2 && n1e5(r); },
       [](const BenchRow& r) { return r.speedup; }, 1.7, true, "x"},
  };
  std::string out;
  char line[512];
  for (const Target& t : targets) {
    out += t.text;
    out += "\n";
    bool any = false;
    for (const BenchRow& r : rows) {
      if (!t.pick(r)) continue;
      any = true;
      const double v = t.value(r);
      const bool met = std::isfinite(v) && (t.at_least ? v >= t.bound : v <= t.bound);
      std::snprintf(line, sizeof line, "  %-8s %-26s %-4s T=%d N=%-8ld %10.4g %s",
                    met ? "met" : "NOT met", r.case_name.c_str(), r.method.c_str(), r.threads,
                    r.n_particles, v, t.unit);
      out += line;
      if (r.threads > 1) {
        // The machine's own 2-thread speed-up on pure arithmetic in this case's rounds.
        for (const BenchRow& c : rows)
          if (c.method == "cpu_check" && c.case_name == r.case_name) {
            std::snprintf(line, sizeof line, "  (machine: compute-bound loop >= %.2f x)",
                          c.speedup);
            out += line;
            break;
          }
      }
      out += "\n";
    }
    if (!any) out += "  not measured in this run\n";
  }
  return out;
}

}  // namespace geo::bench
