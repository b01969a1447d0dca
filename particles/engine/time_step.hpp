#pragma once
/// Time-step control and the leapfrog kick: the stable dt (CFL on the signal speed, the
/// viscous, gravity and damping limits, max_dt) and the damped velocity kick.
#include <cmath>

#include "particles/engine/particle_data.hpp"
#include "particles/numerics.hpp"
#include "particles/problem/problem.hpp"

namespace geo::particles::time_step {

/// One velocity component's kick v += kick (a - alpha v) with, if local > 0, Cundall's local
/// non-viscous damping a -> a - local |a| sign(v) (Cundall 1987; the damping force opposes the
/// motion with a fraction `local` of the unbalanced force; sign from v^{n-1/2}). With
/// local = 0 the arithmetic is that of the undamped / viscous kick.
inline void damped_kick(double& v, double a, double kick, double damp, double local) {
  if (local > 0.0) a -= local * std::abs(a) * static_cast<double>((v > 0.0) - (v < 0.0));
  if (damp > 0.0)
    v += kick * (a - damp * v);
  else
    v += kick * a;
}

/// s if finite, else 0 (the signal-speed maximum skips non-finite particles).
inline double finite_or_zero(double s) { return std::isfinite(s) ? s : 0.0; }

/// Particle p's signal speed c_p + |v_p| (0 if not finite) [length/time].
inline double signal_speed(const engine::ParticleData& d, int p) {
  return finite_or_zero(d.c[p] + std::hypot(d.vx[p], d.vy[p]));
}

class TimeStep {
 public:
  TimeStep(const Numerics& numerics, double h, const Vec2& gravity,
           const problem::Damping& damping);

  /// min(cfl h / max_a (c_a + |v_a|), cfl rho_min h^2 / (2 eta)) (the second with the
  /// numerical viscosity eta only), the gravity and damping limits, capped by max_dt.
  double stable_dt(const engine::ParticleData& d, double time, bool parallel) const;
  /// The signal speed max (c + |v|) is stale (a velocity or wave speed changed).
  void invalidate() { signal_speed_valid_ = false; }
  /// The signal speed max computed by the step's last pass.
  void set_signal_speed(double s) {
    signal_speed_max_ = s;
    signal_speed_valid_ = true;
  }

  /// Checkpoints: the cached signal speed max, -1 when stale; and its restore.
  double signal_speed_cache() const { return signal_speed_valid_ ? signal_speed_max_ : -1.0; }
  void restore_signal_speed_cache(double s) {
    if (s >= 0.0)
      set_signal_speed(s);
    else
      invalidate();
  }

  /// The kick of body particle a with acceleration (d.ax, d.ay): kick = (dt_{n-1} + dt_n)/2
  /// (dt/2 at the first step), the problem's damping while time < damping.until.
  struct Kick {
    double kick, damp, local;
  };
  Kick kick(long steps, double dt_prev, double dt, double time) const;
  /// A held body particle (ParticleData::held) keeps v = 0.
  static void apply(engine::ParticleData& d, int a, const Kick& k) {
    if (!d.held.empty() && d.held[a]) {
      d.vx[a] = d.vy[a] = 0.0;
      return;
    }
    damped_kick(d.vx[a], d.ax[a], k.kick, k.damp, k.local);
    damped_kick(d.vy[a], d.ay[a], k.kick, k.damp, k.local);
  }

 private:
  double cfl_, max_dt_, viscosity_, h_;
  Vec2 gravity_;
  bool has_gravity_;
  problem::Damping damping_;
  /// max_p (c_p + |v_p|) over the finite values, valid unless a velocity or c changed since.
  mutable double signal_speed_max_ = 0.0;
  mutable bool signal_speed_valid_ = false;
};

}  // namespace geo::particles::time_step
