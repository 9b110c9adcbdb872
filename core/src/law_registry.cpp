#include "flextune/law_registry.hpp"

#include <stdexcept>
#include <vector>

namespace flextune {
namespace {

constexpr bool registry_in_kind_order() {
  for (size_t i = 0; i < kLawRegistry.size(); ++i) {
    if (static_cast<size_t>(kLawRegistry[i].kind) != i) return false;
  }
  return true;
}
static_assert(registry_in_kind_order(), "kLawRegistry must list the laws in LawKind order");

}  // namespace

const LawDescriptor& law_descriptor(LawKind kind) {
  const auto i = static_cast<size_t>(kind);
  if (i >= kLawRegistry.size()) throw std::invalid_argument("unknown control law");
  return kLawRegistry[i];
}

const LawDescriptor* find_law(std::string_view name) {
  for (const auto& law : kLawRegistry) {
    if (law.name == name) return &law;
  }
  return nullptr;
}

std::string law_name_list() {
  std::string names;
  for (const auto& law : kLawRegistry) names += (names.empty() ? "" : ", ") + std::string(law.name);
  return names;
}

const char* law_name(LawKind kind) { return law_descriptor(kind).name.data(); }

std::unique_ptr<Controller> make_controller(LawKind kind, const ControllerModel& model, const Gains& gains,
                                            const PointToPointMove& move, DeflectionRate deflection_rate,
                                            std::span<const double> parameters) {
  const LawDescriptor& law = law_descriptor(kind);
  std::vector<double> defaults;
  if (parameters.empty() && !law.parameters.empty()) {
    for (const auto& p : law.parameters) defaults.push_back(p.default_value);
    parameters = defaults;
  }
  if (parameters.size() != law.parameters.size()) throw std::invalid_argument("wrong number of law parameters");
  return law.make(LawInputs{model, gains, move, deflection_rate, parameters});
}

}  // namespace flextune
