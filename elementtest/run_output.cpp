#include "elementtest/run_output.hpp"

#include <filesystem>

#include "common/output.hpp"
#include "elementtest/stage_reader.hpp"

namespace geo::elementtest {

namespace {

Json stats_json(const SolverStats& s) {
  return {{"steps", s.steps},
          {"rhs_evals", s.rhs_evals},
          {"rhs_evals_jacobian", s.rhs_evals_jacobian},
          {"jacobian_evals", s.jac_evals},
          {"nonlinear_iterations", s.nonlin_iters},
          {"nonlinear_convergence_failures", s.nonlin_conv_fails},
          {"error_test_failures", s.err_test_fails},
          {"root_function_evals", s.root_evals},
          {"switches", s.switches}};
}

Json variables_json(const std::vector<models::VariableSpec>& vars) {
  Json a = Json::array();
  for (const auto& v : vars) a.push_back({{"name", v.name}, {"unit", v.unit}, {"doc", v.doc}});
  return a;
}

/// Non-finite numbers are not JSON: write them as strings.
Json number(double x) { return std::isfinite(x) ? Json(x) : Json(format_double(x)); }

}  // namespace

Json state_json(const models::Model& model, const models::State& state, const Mat3& F) {
  Json internal = Json::object();
  const auto& vars = model.internal_variables();
  for (std::size_t i = 0; i < vars.size() && static_cast<int>(i) < state.internal.size(); ++i)
    internal[vars[i].name] = number(state.internal(static_cast<int>(i)));
  Json stress = Json::array(), f = Json::array();
  for (int i = 0; i < 3; ++i) {
    stress.push_back(
        {number(state.stress(i, 0)), number(state.stress(i, 1)), number(state.stress(i, 2))});
    f.push_back({number(F(i, 0)), number(F(i, 1)), number(F(i, 2))});
  }
  return {{"stress", stress}, {"internal", internal}, {"F", f}};
}

Json meta_json(const Case& c, const RunResult& r) {
  const models::Model& model = *c.material.model;
  Json conv = conventions();
  conv["stage_column"] = "0 for the initial state, then the 1-based stage index";
  conv["pseudo_time"] =
      "each stage drives its controlled quantity (gamma, eps_a or p) at rate +-1 per unit "
      "pseudo-time; pseudo_time accumulates |change| over the stages";
  conv["extras"] =
      "yield_F: model yield function (natural units, 0 for elastic models); loading_indicator: "
      "n:E:D in the current mode (> 0 plastic loading); plastic: 1 in plastic mode; F_ij: "
      "deformation gradient";
  Json derived = Json::object();
  const auto& vars = model.internal_variables();
  for (std::size_t i = 0; i < vars.size(); ++i)
    if (vars[i].name == "v0") derived["v0"] = c.initial.internal(static_cast<int>(i));
  Json stages = Json::array();
  for (const StageReport& s : r.stages) {
    const std::string key = s.control.empty() ? control_key(s.path) : s.control;
    stages.push_back({{"stage", s.index},
                      {"path", to_string(s.path)},
                      {"control", key},
                      {"start", s.start},
                      {"end", s.end},
                      {"pseudo_time", {s.t0, s.t1}},
                      {"outputs", s.outputs},
                      {"rows", s.rows},
                      {"skipped", s.skipped},
                      {"start_mode", s.start_mode},
                      {"solver", stats_json(s.stats)},
                      {"wall_time_s", s.wall_s}});
    if (s.half_cycles > 1) stages.back()["half_cycles"] = s.half_cycles;
    if (s.stopped)
      stages.back()["stop"] = {
          {"reason", s.stop_reason}, {"pseudo_time", s.stop_t}, {"cycles", s.stop_cycles}};
  }
  Json switches = Json::array();
  for (const SwitchEvent& e : r.switches)
    switches.push_back({{"stage", e.stage},
                        {"pseudo_time", e.t},
                        {"gamma", e.gamma},
                        {"eps_a", e.eps_a},
                        {"p", e.p},
                        {"q", e.q},
                        {"loading_indicator", e.indicator},
                        {"to", e.to},
                        {"stress", matrix_json(e.stress)}});
  Json meta = {{"schema_version", 1},
               {"program", "elementtest"},
               {"input_file", c.file},
               {"title", c.title},
               {"status", r.completed() ? "completed" : "failed"},
               {"message", r.completed() ? "all stages completed" : r.failure->message},
               {"input", c.resolved},
               {"build", build_info()},
               {"conventions", conv},
               {"model",
                {{"name", model.name()},
                 {"internal_variables", variables_json(model.internal_variables())},
                 {"output_variables", variables_json(model.output_variables())}}},
               {"initial_state", state_json(model, c.initial, c.F0)},
               {"derived", derived},
               {"material_warnings", c.material.warnings},
               {"warnings", r.warnings},
               {"solver",
                {{"method",
                  "SUNDIALS CVODE BDF, dense direct linear solver, difference-quotient Jacobian, "
                  "vector atol; elastic/plastic switches by root finding on the loading "
                  "indicator and CVodeReInit"},
                 {"totals", stats_json(r.totals)}}},
               {"stages", stages},
               {"switches", switches},
               {"rows", r.table.rows()},
               {"wall_time_s", r.wall_s},
               {"wall_time_rows_s", r.rows_s}};
  if (r.failure) {
    const Failure& f = *r.failure;
    meta["failure"] = {{"stage", f.stage},
                       {"pseudo_time", f.t},
                       {"gamma", number(f.gamma)},
                       {"eps_a", number(f.eps_a)},
                       {"eps_v", number(f.eps_v)},
                       {"p", number(f.p)},
                       {"q", number(f.q)},
                       {"mode", f.mode},
                       {"state", state_json(model, f.state, f.F)},
                       {"state_text", model.describe_state(f.state)},
                       {"message", f.message},
                       {"replay", "replay.json"}};
  }
  return meta;
}

Json replay_json(const Case& c, const RunResult& r) {
  const Failure& f = *r.failure;
  Json loading = Json::array();
  for (std::size_t k = static_cast<std::size_t>(f.stage - 1); k < c.stages.size(); ++k) {
    const Stage& s = c.stages[k];
    loading.push_back(stage_json(s));
  }
  const Json& m = c.material.resolved;
  return {{"schema_version", 1},
          {"title", "Replay of \"" + c.title + "\" from stage " + std::to_string(f.stage) +
                        " at pseudo-time " + format_double(f.t)},
          {"description", "written by elementtest after: " + f.message},
          {"material",
           {{"model", m.at("model")},
            {"parameters", m.at("parameters")},
            {"initial_state", m.at("initial_state")}}},
          {"objective_rate", models::to_string(c.rate)},
          {"loading", loading},
          {"integrator", integrator_json(c.integrator)},
          {"restart", state_json(*c.material.model, f.state, f.F)}};
}

std::vector<std::string> output_files() {
  return {"response.csv", "meta.json", "replay.json", "cycles.csv"};
}

void write_outputs(const Case& c, const RunResult& r, const std::string& dir) {
  namespace fs = std::filesystem;
  const auto path = [&](const char* name) { return (fs::path(dir) / name).string(); };
  r.table.write(path("response.csv"));
  if (!r.cycles.empty()) {
    CsvTable cycles(cycles_header());
    // A cycle cut by a stop has no second reversal: an empty cell (docs/interface.md).
    for (const CycleRecord& rec : r.cycles) cycles.add_row(cycle_row(rec), true);
    cycles.write(path("cycles.csv"));
  }
  if (r.failure) atomic_write(path("replay.json"), replay_json(c, r).dump(2) + "\n");
  atomic_write(path("meta.json"), meta_json(c, r).dump(2) + "\n");
}

}  // namespace geo::elementtest
