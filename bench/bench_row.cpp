#include "bench/bench_row.hpp"

#include <cmath>

#include "common/output.hpp"

namespace geo::bench {

namespace {

/// Empty cell for a quantity that was not measured.
std::string optional(double v) { return std::isnan(v) ? std::string() : format_double(v); }

}  // namespace

std::string bench_csv(const std::vector<BenchRow>& rows) {
  std::string s =
      "case,method,model,n_particles,threads,steps,seconds,particle_steps_per_s,"
      "pair_loop_ratio,bytes_per_particle,ns_per_call,speedup,cost_vs_1e4\n";
  for (const auto& r : rows) {
    s += r.case_name + "," + r.method + "," + r.model + "," + std::to_string(r.n_particles) + "," +
         std::to_string(r.threads) + "," + std::to_string(r.steps) + "," +
         format_double(r.seconds) + "," + format_double(r.particle_steps_per_s) + "," +
         format_double(r.pair_loop_ratio) + "," + format_double(r.bytes_per_particle) + "," +
         format_double(r.ns_per_call) + "," + optional(r.speedup) + "," + optional(r.cost_vs_1e4) +
         "\n";
  }
  return s;
}

}  // namespace geo::bench
