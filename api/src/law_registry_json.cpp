#include "flextune/api/law_registry_json.hpp"

#include <string>

#include "flextune/law_registry.hpp"

namespace flextune::api {
namespace {

const char* gain_rule_name(GainRule rule) { return rule == GainRule::computed_torque ? "eq9" : "eq10"; }

nlohmann::json gain_units(GainRule rule) {
  if (rule == GainRule::computed_torque) return {{"kp", "1/s^2"}, {"kd", "1/s"}};
  return {{"kp", "N m/rad"}, {"kd", "N m s/rad"}};
}

const char* sensors_name(LawSensors sensors) {
  switch (sensors) {
    case LawSensors::motor: return "motor";
    case LawSensors::motor_and_link: return "motor_and_link";
    case LawSensors::motor_and_torque: return "motor_and_torque";
  }
  return "motor";
}

}  // namespace

nlohmann::json law_registry_to_json() {
  nlohmann::json laws = nlohmann::json::array();
  for (const auto& law : kLawRegistry) {
    nlohmann::json parameters = nlohmann::json::array();
    for (const auto& p : law.parameters) {
      parameters.push_back({{"name", std::string(p.name)},
                            {"unit", std::string(p.unit)},
                            {"default", p.default_value},
                            {"min", p.min},
                            {"max", p.max},
                            {"description", std::string(p.description)},
                            {"noise", p.noise}});
    }
    laws.push_back({{"name", std::string(law.name)},
                    {"label", std::string(law.label)},
                    {"summary", std::string(law.summary)},
                    {"source", std::string(law.source)},
                    {"gain_rule", gain_rule_name(law.gain_rule)},
                    {"gain_units", gain_units(law.gain_rule)},
                    {"sensors", sensors_name(law.sensors)},
                    {"parameters", std::move(parameters)}});
  }
  return {{"laws", std::move(laws)}};
}

}  // namespace flextune::api
