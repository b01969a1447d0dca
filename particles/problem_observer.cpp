#include "particles/problem_observer.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>

#include "common/output.hpp"
#include "models/linear_elastic.hpp"
#include "particles/engine/measures.hpp"
#include "particles/free_surface.hpp"
#include "particles/rigid_history.hpp"

namespace geo::particles {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const char* kProbeQuantities[] = {"x", "y", "vx", "vy", "sig_xx", "sig_yy", "sig_xy", "p", "q"};

/// Union of the bodies' model output names, in order of appearance.
std::vector<std::string> output_names(const problem::Problem& pb) {
  std::vector<std::string> names;
  for (const auto& b : pb.bodies)
    for (const auto& v : b.material.model->output_variables())
      if (std::find(names.begin(), names.end(), v.name) == names.end()) names.push_back(v.name);
  return names;
}

/// Particle a's model outputs under `names` (NaN where its model has no such output).
std::vector<double> model_outputs_of(const Simulation& sim, int a,
                                     const std::vector<std::string>& names) {
  const models::Model& m = sim.model_of(a);
  const auto& outs = m.output_variables();
  std::vector<double> tmp(outs.size()), row;
  if (!outs.empty()) m.outputs(sim.states()[a], tmp.data());
  for (const std::string& nm : names) {
    double v = kNaN;
    for (std::size_t k = 0; k < outs.size(); ++k)
      if (outs[k].name == nm) v = tmp[k];
    row.push_back(v);
  }
  return row;
}

}  // namespace

ProblemObserver::ProblemObserver(const RunFile& run, const Simulation& sim)
    : output_names_(output_names(run.problem)),
      n_total_(static_cast<int>(run.problem.particles.size())),
      hencky_(run.numerics.options.elasticity == Elasticity::hencky) {
  const problem::Problem& pb = run.problem;
  // The engine's groups: the run file's, and the free-surface ghosts' (option free_surface).
  for (const auto& g : sim.problem().groups) group_names_.push_back(g.name);
  for (const auto& b : pb.bodies) elastic_models_.push_back(b.material.model.get());
  if (!std::all_of(elastic_models_.begin(), elastic_models_.end(), [](const models::Model* m) {
        return dynamic_cast<const models::LinearElastic*>(m) != nullptr;
      }))
    elastic_models_.clear();
  for (const auto& p : pb.probes) {
    const int a = problem::nearest_body_particle(sim.X(), sim.Y(), sim.n_free(), p.point);
    probes_.push_back(a);
    probe_names_.push_back(p.name);
    probe_meta_[p.name] = {{"point", {p.point(0), p.point(1)}},
                           {"particle", a},
                           {"reference_position", {sim.X()[a], sim.Y()[a]}},
                           {"body", pb.bodies[sim.body(a)].name}};
  }
  for (int a = sim.n_free(); a < sim.n_total(); ++a) {
    if (sim.problem().groups[sim.group(a)].contact == problem::Contact::traction_free)
      ++n_ghost_;
    else
      (sim.kind(a) == problem::Kind::wall ? n_wall_ : n_prescribed_)++;
  }
  for (int a = 0; a < sim.n_free(); ++a) body_mass_ += sim.mass(a);
  rigid_columns_ = rigid_columns(sim);
}

std::vector<std::string> ProblemObserver::columns() const {
  std::vector<std::string> h = {"t",         "kinetic_energy", "potential_energy",
                                "max_speed", "momentum_x",     "momentum_y"};
  for (const auto& g : group_names_) {
    h.push_back(g + "_fx");
    h.push_back(g + "_fy");
  }
  for (const std::string& c : rigid_columns_) h.push_back(c);
  for (const auto& p : probe_names_) {
    for (const char* q : kProbeQuantities) h.push_back(p + "_" + q);
    for (const std::string& o : output_names_) h.push_back(p + "_" + o);
  }
  for (const char* c : {"step", "dt", "cond_K_max", "n_fallback", "neighbors_min", "neighbors_max"})
    h.push_back(c);
  if (!elastic_models_.empty()) h.push_back("strain_energy");
  return h;
}

std::vector<double> ProblemObserver::row(const Simulation& sim) const {
  const Diagnostics d = sim.diagnostics();
  const Vec2 p = sim.body_momentum();
  std::vector<double> row = {
      sim.time(), d.kinetic_energy, sim.potential_energy(), sim.max_body_speed(), p(0), p(1)};
  for (const Vec2& f : sim.group_forces()) {
    row.push_back(f(0));
    row.push_back(f(1));
  }
  append_rigid_row(sim, row);
  for (int p : probes_) {
    const models::Mat3& s = sim.states()[p].stress;
    row.insert(row.end(), {sim.x()[p], sim.y()[p], sim.vx()[p], sim.vy()[p], s(0, 0), s(1, 1),
                           s(0, 1), models::mean_pressure(s), models::von_mises(s)});
    const std::vector<double> outs = model_outputs_of(sim, p, output_names_);
    row.insert(row.end(), outs.begin(), outs.end());
  }
  row.insert(row.end(),
             {static_cast<double>(sim.steps()), sim.steps() ? sim.last_dt() : 0.0, d.cond_max,
              static_cast<double>(d.n_fallback), static_cast<double>(d.neighbors_min),
              static_cast<double>(d.neighbors_max)});
  if (!elastic_models_.empty())
    row.push_back(measures::strain_energy(sim.particle_data(), elastic_models_, hencky_));
  return row;
}

SnapshotFields ProblemObserver::snapshot_fields() const {
  SnapshotFields f;
  f.groups = true;
  return f;
}

void ProblemObserver::meta(const Simulation& sim, const RunStats& stats, Json& m) const {
  m["problem"] = "boundary_value";
  if (stats.status == "completed") m["ended_by"] = stats.ended_by;
  if (sim.config().options.stress_floor > 0.0) m["stress_floor_resets"] = sim.stress_floor_resets();
  if (sim.config().options.reference_update.on()) m["reference_resets"] = sim.reference_resets();
  if (sim.dilation_capped_steps() > 0) {
    m["dilation_capped_steps"] = sim.dilation_capped_steps();
    m["dilation_capped_particles"] = sim.dilation_capped_particles();
  }
  Json& conv = m["conventions"];
  conv["plane_strain"] =
      "2D plane strain: D_zz = 0, sig_zz kept; masses, energies and forces per unit thickness";
  conv["group_forces"] =
      "<group>_fx, <group>_fy: force the body particles exert on the group (minus the sum "
      "over body particles of m_a times the part of a_a from the group's particles)";
  conv["potential_energy"] = "sum over body particles of -m g . x (zero at the origin)";
  if (!elastic_models_.empty())
    conv["strain_energy"] =
        "linear elastic bodies: sum over body particles of V_a w(sig_a), V_a = m_a/rho_a, "
        "w = s:s/(4G) + p^2/(2K) [J/m]; kinetic_energy + strain_energy is the total energy" +
        std::string(hencky_ ? "; elasticity hencky: sum of V0_a w(J_a sig_a), V0_a = m_a/rho0_a, "
                              "J_a = rho0_a/rho_a (the hyperelastic energy)"
                            : "");
  conv["probes"] = "nearest body particle to the point in the reference configuration";
  m["probes"] = probe_meta_;
  Json& particles = m["particles"];
  particles["body"] = sim.n_free();
  particles["wall"] = n_wall_;
  particles["prescribed"] = n_prescribed_;
  particles["total"] = n_total_;
  if (n_ghost_ > 0) particles["free_surface_ghosts"] = n_ghost_;  // not in total
  particles["body_mass"] = body_mass_;
  m["time_step"]["rule"] =
      "dt = min(cfl h / max(c_p + |v|), 0.25 sqrt(h/|g|), 1/alpha_damping, max_dt), recomputed "
      "every step";
  m["outputs"]["final_particles"] = "final_particles.csv";
  rigid_meta(sim, m);
}

void ProblemObserver::finish(const Simulation& sim, const std::string& dir) const {
  std::vector<std::string> cols = {"body",   "x",      "y",      "X",      "Y", "vx", "vy",
                                   "sig_xx", "sig_yy", "sig_zz", "sig_xy", "p", "q"};
  cols.insert(cols.end(), output_names_.begin(), output_names_.end());
  cols.push_back("free_surface");
  const std::vector<int> free_surface = free_surface_flags(renormalisation_lambda_min(sim));
  CsvTable t(cols);
  for (int a = 0; a < sim.n_free(); ++a) {
    std::vector<double> row = {static_cast<double>(sim.body(a)),
                               sim.x()[a],
                               sim.y()[a],
                               sim.X()[a],
                               sim.Y()[a],
                               sim.vx()[a],
                               sim.vy()[a]};
    append_stress(row, sim.states()[a].stress);
    const std::vector<double> outs = model_outputs_of(sim, a, output_names_);
    row.insert(row.end(), outs.begin(), outs.end());
    row.push_back(free_surface[a]);
    t.add_row(row);
  }
  t.write((std::filesystem::path(dir) / "final_particles.csv").string());
}

std::unique_ptr<Observer> make_problem_observer(const RunFile& run, const Simulation& sim) {
  return std::make_unique<ProblemObserver>(run, sim);
}

}  // namespace geo::particles
