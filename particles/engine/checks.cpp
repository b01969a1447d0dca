#include "particles/engine/checks.hpp"

#include <cmath>

#include "common/output.hpp"
#include "models/objective_rate.hpp"
#include "particles/engine/step_status.hpp"

namespace geo::particles::checks {

std::optional<Failure> first_failure(const engine::ParticleData& d, const operators::Operators& ops,
                                     const Options& options, const models::Model& model,
                                     models::RateKind rate, double dt) {
  const operators::NeighbourTable& t = ops.table();
  for (int a = 0; a < d.n_op; ++a) {
    switch (d.status[a]) {
      case engine::kOk:
        continue;
      case engine::kSingularK:
        ops.materialize_cond(d);  // a deferred condition number (the positions are the build's)
        return Failure{a, "K numerically singular (condition number " +
                              format_double(ops.cond()[a]) + " above the limit " +
                              format_double(options.cond_limit) + ", " +
                              std::to_string(t.count[a]) + " neighbours)"};
      case engine::kSingularF:
        return Failure{a,
                       std::string(options.f_operator == FOperator::eq11 ? "Eq. (11) moment matrix"
                                   : options.f_operator == FOperator::incremental
                                       ? "incremental F: I - dt/2 L"
                                       : "deformation-gradient moment matrix") +
                           " singular (" + std::to_string(t.count[a]) + " neighbours)"};
      case engine::kInvertedF:
        return Failure{a, "det F <= 0 (" + format_double(d.F[a].determinant()) + ")"};
      case engine::kMaterial: {
        // objective_advance left the state unchanged: repeat it for the message.
        models::State s = d.state[a];
        const models::StepResult r = models::objective_advance(
            model, rate, s, embed(d.L[a], 0.0), embed(d.F_new[a], 1.0), embed(d.F[a], 1.0), dt);
        return Failure{a, "material update failed: " + r.message};
      }
      case engine::kNonFinite:
        return Failure{a, "non-finite position, velocity or stress"};
    }
    return Failure{a, "unknown failure"};
  }
  return std::nullopt;
}

std::optional<std::string> runaway(const measures::Energies& e, const Options& options,
                                   bool has_reference_field) {
  if (!std::isfinite(e.kinetic_energy)) return "non-finite kinetic energy";
  if (!has_reference_field) {
    // No reference field: only the absolute limit ke_floor (if set) applies.
    if (options.ke_floor > 0.0 && e.kinetic_energy > options.ke_floor)
      return "runaway kinetic energy: " + format_double(e.kinetic_energy) + " above ke_floor (" +
             format_double(options.ke_floor) + ")";
    return std::nullopt;
  }
  if (e.ke_fluctuation > options.ke_limit * e.ke_homogeneous + options.ke_floor)
    return "runaway kinetic energy: the fluctuation about the homogeneous field is " +
           format_double(e.ke_fluctuation) + ", above ke_limit (" +
           format_double(options.ke_limit) + ") x the homogeneous " +
           format_double(e.ke_homogeneous);
  return std::nullopt;
}

}  // namespace geo::particles::checks
