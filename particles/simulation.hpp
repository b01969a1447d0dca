#pragma once
/// The 2D plane-strain particle engine (SPH / SSPH / tlsph): the particles of a problem
/// (problem/problem.hpp) and the explicit step, composed of named stages (particles/engine/,
/// one class per file pair, docs/adding_a_method.md). The drivers and benchmarks drive it
/// through step(); it knows nothing of run files or of a particular problem.
///
/// Particles (engine/particle_data.hpp): body particles first (0..n_free-1), then dummy
/// particles (walls and prescribed groups with the wall treatment, n_free..n_dummy_end-1),
/// then prescribed particles that carry a homogeneous material state. The initial velocity
/// is the problem's reference field v = L x (zero without one) plus bodies[].initial_velocity.
///
/// Step n -> n+1 (leapfrog; v holds the half-step velocity), advance() in this order:
///  1. release the groups whose release time has come
///  2. forces: a^n from sigma^n with the operator at x^n (engine/pair_forces.hpp), and the
///     kick v^{n+1/2} = v^{n-1/2} + (dt_{n-1} + dt_n)/2 (a^n + g - alpha v^{n-1/2})
///     (engine/time_step.hpp)
///  3. walls: prescribed velocities, dummy velocities mirrored from the body (engine/walls.hpp)
///     Rigid bodies (engine/rigid_contact.hpp): contact forces at x^n, their kick.
///  4. kinematics: L_A = grad v^{n+1/2} at x^n; drift x^{n+1} = x^n + dt v^{n+1/2} (XSPH: +
///     the smoothed relative velocity, body only); prescribed particles on their lines; the
///     wall guard (engine/wall_guard.hpp: no body particle ends inside a wall); rigid bodies'
///     drift
///  5. operators: neighbours and weights at x^{n+1} (current configuration;
///     engine/operators.hpp)
///  6. state update: F^{n+1}, G = F^-T G0 (reference configuration), L = (L_A + L_B)/2,
///     rho^{n+1}, sigma^{n+1} (engine/state_update.hpp); homogeneous groups; every N steps
///     the stress regularisation (engine/stress_smoothing.hpp, options.stress_smoothing);
///     every N steps the particle shift (engine/particle_shifting.hpp,
///     options.particle_shifting: sigma, X corrected, x moved, the operator
///     rebuilt at the shifted positions)
///  7. close: densities, momentum stress, wave speeds, finiteness; dummy stress
///  8. checks: first failing particle, runaway kinetic energy (engine/checks.hpp)
///  9. reference reset (options.reference_update, engine/reference_reset.hpp): the reference
///     configuration becomes the current one, the table and G0 are rebuilt there
/// Every loop is a per-particle gather (no scatter), so results do not depend on the number
/// of OpenMP threads.
#include <string>
#include <vector>

#include "models/model.hpp"
#include "particles/engine/checks.hpp"
#include "particles/engine/kinematics.hpp"
#include "particles/engine/measures.hpp"
#include "particles/engine/momentum_stress.hpp"
#include "particles/engine/operators.hpp"
#include "particles/engine/pair_forces.hpp"
#include "particles/engine/particle_data.hpp"
#include "particles/engine/particle_shifting.hpp"
#include "particles/engine/phase_times.hpp"
#include "particles/engine/reference_reset.hpp"
#include "particles/engine/rigid_contact.hpp"
#include "particles/engine/state_update.hpp"
#include "particles/engine/stress_smoothing.hpp"
#include "particles/engine/time_step.hpp"
#include "particles/engine/wall_guard.hpp"
#include "particles/engine/walls.hpp"
#include "particles/kernel.hpp"
#include "particles/numerics.hpp"
#include "particles/problem/problem.hpp"
#include "particles/ssph_operator.hpp"

namespace geo::particles {

namespace checkpoint {
class Writer;
class Reader;
}  // namespace checkpoint

using checks::Breakdown;
using measures::Diagnostics;
using measures::Probe;

class Simulation {
 public:
  /// Sets up particles, initial state and operators. Throws InputError (at /h_over_dx) if
  /// the SSPH system is singular in the initial configuration and no fallback is chosen.
  Simulation(const Numerics& numerics, problem::Problem problem);

  const Numerics& config() const { return cfg_; }
  const models::Model& model() const { return *model_; }
  /// The model of body particle p (the first body's model for other particles).
  const models::Model& model_of(int p) const { return update_.model(d_, p); }
  const problem::Problem& problem() const { return pb_; }

  /// min(cfl * h / max_a (c_a + |v_a|), cfl * rho_min h^2 / (2 eta)) (the second with the
  /// numerical viscosity eta only), capped by time_step.max_dt; with rigid bodies also the
  /// contact's limit (RigidContact::stable_dt).
  double stable_dt() const;
  /// Advances by dt. Returns false on breakdown (then see breakdown(); the state is the one
  /// reached in the failing step).
  bool step(double dt);
  /// The same, ending exactly at time t_new (> time()).
  bool step_to(double t_new);

  double time() const { return time_; }
  long steps() const { return steps_; }
  double last_dt() const { return dt_prev_; }
  const Breakdown& breakdown() const { return breakdown_; }

  int n_free() const { return d_.n_free; }
  int n_total() const { return d_.n_total; }
  int n_boundary() const { return d_.n_total - d_.n_free; }
  int n_dummy_end() const { return d_.n_dummy_end; }
  problem::Kind kind(int p) const { return d_.kind[p]; }
  int body(int p) const { return d_.body[p]; }
  int group(int p) const { return d_.group[p]; }
  /// Particle mass per unit thickness.
  double mass(int p) const { return d_.m[p]; }
  /// Force the body particles exert on each group (walls, prescribed), per unit thickness:
  /// minus the sum over body particles of m_a times the part of a_a from that group's
  /// particles (stress, artificial viscosity and hourglass terms) at the current state.
  std::vector<Vec2> group_forces() const;
  /// Sum over body particles of -m g . x (zero at y = 0 for g = (0, -g)).
  double potential_energy() const;
  /// Sum over body particles of 1/2 m |v|^2 (per unit thickness; the kinetic energy of
  /// diagnostics(), without the rest of its pass).
  double kinetic_energy() const;
  /// Material updates replaced by the options.stress_floor reset so far (all body particles).
  long stress_floor_resets() const;
  /// options.max_dilation: particle-steps whose dilation was stopped so far, and the body
  /// particles stopped at least once.
  long dilation_capped_steps() const;
  int dilation_capped_particles() const;
  double max_body_speed() const;
  /// Sum over body particles of m v (per unit thickness).
  Vec2 body_momentum() const;
  double dx() const { return dx_; }
  double h() const { return kernel_.h(); }
  double mass() const { return mass_; }
  const Kernel& kernel() const { return kernel_; }
  /// OpenMP loops are used (n_total >= 2048); otherwise the step runs serially.
  bool parallel() const { return parallel_; }

  Probe probe() const;
  const std::vector<int>& probe_particles() const { return probe_; }
  Diagnostics diagnostics() const;
  /// SSPH: Diagnostics::n_fallback alone (no condition numbers materialised).
  int n_fallback() const { return measures::fallback_count(ops_.mode(), d_.n_free); }

  // Per-particle data (index 0..n_total-1).
  const std::vector<double>& x() const { return d_.x; }
  const std::vector<double>& y() const { return d_.y; }
  const std::vector<double>& X() const { return d_.X; }
  const std::vector<double>& Y() const { return d_.Y; }
  const std::vector<double>& vx() const { return d_.vx; }
  const std::vector<double>& vy() const { return d_.vy; }
  const std::vector<double>& ax() const { return d_.ax; }
  const std::vector<double>& ay() const { return d_.ay; }
  const std::vector<double>& density() const { return d_.rho; }
  const std::vector<models::State>& states() const { return d_.state; }
  const std::vector<Mat2>& F() const { return d_.F; }
  const std::vector<Mat2>& L() const { return d_.L; }
  const std::vector<double>& cond() const {
    ops_.materialize_cond(d_);
    return ops_.cond();
  }
  const std::vector<signed char>& solve_mode() const { return ops_.mode(); }
  const std::vector<double>& spin_12() const { return d_.spin; }
  const std::vector<Vec2>& dummy_normal() const { return walls_.normals(); }
  /// Rigid bodies in contact (their state, reaction) and the wall guard's counters.
  const contact::RigidContact& rigid_contact() const { return contact_; }
  const walls::WallGuard& wall_guard() const { return guard_; }
  int lattice_i(int p) const { return d_.li[p]; }
  int lattice_j(int p) const { return d_.lj[p]; }
  bool is_free(int p) const { return p < d_.n_free; }
  int neighbor_count(int p) const { return p < d_.n_op ? ops_.table().count[p] : 0; }
  /// Neighbour p's k-th neighbour index and gradient weight G (for tests).
  int neighbor(int p, int k) const { return ops_.table().idx[ops_.table().row(p) + k]; }
  Vec2 gradient_weight(int p, int k) const {
    const operators::NeighbourTable& t = ops_.table();
    return Vec2(t.gx[t.row(p) + k], t.gy[t.row(p) + k]);
  }
  /// The engine's stages' data (for tests and tools).
  const engine::ParticleData& particle_data() const { return d_; }
  const operators::NeighbourTable& neighbour_table() const { return ops_.table(); }
  /// The particle shifting stage (options.particle_shifting; its last shifts, for tests).
  const shifting::ParticleShifting& particle_shifting() const { return shift_; }
  /// Applies one particle shift now with time step dt (what a due step does after its state
  /// update, there with sigma^{n+1}; here with the current stress),
  /// and rebuilds the operator at the shifted positions (a test hook).
  void shift_particles(double dt);
  /// Rebuilds of the current configuration's skin lists so far (skin_list.hpp).
  long neighbour_rebuilds() const { return ops_.skin_rebuilds(); }
  /// Reference resets so far (options.reference_update; 0 without).
  long reference_resets() const { return reset_.resets(); }
  /// The operator's reference positions (the initial X, Y until the first reset).
  const std::vector<double>& reference_x() const { return d_.ref_X(); }
  const std::vector<double>& reference_y() const { return d_.ref_Y(); }
  /// Resets the reference configuration to the current one now (what a step does when the
  /// reset is due; a test hook). False (and breakdown()) if a rebuilt row is singular.
  bool reset_reference();

  /// Checkpoints (simulation_checkpoint.cpp): everything the next step reads, between two
  /// steps of a healthy run; restore_state on a Simulation built from the same input continues
  /// it bit-identically (operators rebuilt, not stored).
  void save_state(checkpoint::Writer& w) const;
  /// Throws checkpoint::Error when the data do not fit this simulation.
  void restore_state(checkpoint::Reader& r);

  // Test and benchmark hooks.
  /// Accumulates each stage's wall-clock seconds into *times from now on (nullptr: off, the
  /// default; engine::PhaseTimes::operators then includes the neighbour search, which is
  /// also counted alone in neighbours).
  void set_phase_times(engine::PhaseTimes* times);
  /// Overwrites a particle's current position (rebuild_operators() afterwards).
  void set_position(int p, double x, double y);
  void set_velocity(int p, double vx, double vy);
  /// Overwrites a particle's density (rebuild_operators() afterwards).
  void set_density(int p, double rho) { d_.rho[p] = rho; }
  /// Overwrites a particle's stress (tension positive).
  void set_stress(int p, const models::Mat3& s);
  /// Recomputes neighbours, weights and F (at the free particles) from the current
  /// positions (current configuration) or F and the mapped weights (reference).
  void rebuild_operators();
  /// Computes ax(), ay() at the free particles from the current stresses.
  void compute_accelerations();
  /// Dummy particles' velocities and stresses re-derived from the body's current ones (what
  /// a step does after the stress update; for a field set with set_stress/set_velocity).
  void refresh_boundary();
  /// Velocity gradient at particle p from the current velocities and weights.
  Mat2 velocity_gradient(int p) const;
  /// XSPH drift correction of body particle p (options xsph > 0; stabilisation.hpp) from the
  /// current positions and velocities: x advances with v_p + xsph_correction(p).
  Vec2 xsph_correction(int p) const;

 private:
  // The stages of advance(), in order.
  void release_due_groups();
  void forces_and_kick(double dt);
  void prescribe_and_mirror_velocities();
  void velocity_gradient_and_drift(double dt, double t1);
  void operator_at_new_positions();
  void update_state(double dt, double t1);
  void close_step(double dt, double t1);
  bool check_step(double dt);
  bool reset_reference_if_due();

  /// Removes the groups whose release time has come (they are the last particles).
  void release_groups(double t);
  void fail(int particle, const std::string& reason);
  bool advance(double dt, double t1);

  Numerics cfg_;
  problem::Problem pb_;
  models::ModelPtr model_;
  Kernel kernel_;
  double dx_ = 0.0, mass_ = 0.0, rho0_ = 0.0;
  Vec2 gravity_ = Vec2::Zero();
  bool parallel_ = false;

  engine::ParticleData d_;
  operators::Operators ops_;
  kinematics::Kinematics kin_;
  forces::MomentumStress ms_;
  forces::PairForces forces_;
  walls::Walls walls_;
  walls::WallGuard guard_;
  contact::RigidContact contact_;
  time_step::TimeStep ts_;
  state_update::StateUpdate update_;
  smoothing::StressSmoothing smooth_;
  shifting::ParticleShifting shift_;
  reference_reset::ReferenceReset reset_;

  std::vector<double> xsph_dv_;  ///< XSPH drift corrections of the body (scratch, x/y pairs)
  std::vector<int> probe_;
  engine::PhaseTimes* phases_ = nullptr;  ///< optional stage timers (bench)
  double time_ = 0.0, dt_prev_ = 0.0;
  long steps_ = 0;
  Breakdown breakdown_;
};

}  // namespace geo::particles
