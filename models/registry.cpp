#include "models/registry.hpp"

#include <sstream>

#include "models/drucker_prager.hpp"
#include "models/linear_elastic.hpp"
#include "models/sys_cam_clay.hpp"

namespace geo::models {

namespace {

template <class M>
ModelInfo info_of() {
  ModelInfo info;
  info.name = M::kName;
  info.summary = M::kSummary;
  info.parameters = M::parameter_specs();
  info.internal_variables = M::internal_variable_specs();
  info.output_variables = M::output_variable_specs();
  info.make = [](ObjectReader& params) -> ModelPtr {
    return std::make_shared<const M>(read_parameters(params, M::parameter_specs()), params);
  };
  return info;
}

std::vector<ModelInfo> register_builtin_models() {
  // A new model: one line here (see docs/adding_a_model.md).
  return {info_of<LinearElastic>(), info_of<SysCamClay>(), info_of<DruckerPrager>()};
}

}  // namespace

const std::vector<ModelInfo>& model_registry() {
  static const std::vector<ModelInfo> registry = register_builtin_models();
  return registry;
}

const ModelInfo& find_model(const std::string& name, const ObjectReader& where,
                            const std::string& key) {
  std::vector<std::string> names;
  for (const auto& m : model_registry()) {
    if (m.name == name) return m;
    names.push_back(m.name);
  }
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  std::string msg = "unknown model \"" + name + "\" (known: " + list + ")";
  const std::string hint = closest_match(name, names);
  if (!hint.empty()) msg += "; did you mean \"" + hint + "\"?";
  where.fail(key, msg);
}

std::string models_help() {
  std::ostringstream s;
  for (const auto& m : model_registry()) {
    s << "model \"" << m.name << "\": " << m.summary << "\n  parameters:\n";
    for (const auto& p : m.parameters) s << "  " << p.help_line() << "\n";
    s << "  internal variables:\n";
    for (const auto& v : m.internal_variables)
      s << "      " << v.name << " [" << v.unit << "]: " << v.doc << "\n";
    s << "  output columns:\n";
    for (const auto& v : m.output_variables)
      s << "      " << v.name << " [" << v.unit << "]: " << v.doc << "\n";
  }
  return s.str();
}

}  // namespace geo::models
