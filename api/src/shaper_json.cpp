#include "flextune/api/shaper_json.hpp"

#include "flextune/api/enum_names.hpp"
#include "flextune/api/json_writer.hpp"
#include "flextune/law_registry.hpp"

namespace flextune::api {
namespace {

nlohmann::json mode_json(const ShaperMode& mode) {
  return {{"frequency_Hz", number_or_null(mode.frequency_rad_per_s / (2 * kPi))},
          {"damping_ratio", number_or_null(mode.damping_ratio)}};
}

nlohmann::json law_json(const LawShaperReport& r) {
  nlohmann::json impulses = nlohmann::json::array();
  for (const auto& i : r.impulses) {
    impulses.push_back({{"amplitude", number_or_null(i.amplitude)}, {"delay_s", number_or_null(i.delay_s)}});
  }
  nlohmann::json modes = nlohmann::json::array();
  for (size_t i = 0; i < r.modes.size(); ++i) {
    const ShaperModeReport& m = r.modes[i];
    modes.push_back({{"mode", i + 1},
                     {"design", mode_json(m.design)},
                     {"plant", mode_json(m.plant)},
                     {"plant_frequency_ratio", number_or_null(m.plant_frequency_ratio)},
                     {"plant_vibration", number_or_null(m.plant_vibration)},
                     {"vibration", numbers(m.vibration)}});
  }
  return {{"index", r.law_index},
          {"label", r.label},
          {"law", std::string(law_descriptor(r.kind).name)},
          {"type", enum_to_name(kShaperKindNames, r.settings.kind)},
          {"modes", enum_to_name(kShaperModesNames, r.settings.modes)},
          {"vibration_tolerance", number_or_null(r.settings.vibration_tolerance)},
          {"pose", enum_to_name(kShaperPoseNames, r.settings.pose)},
          {"tuning_pose_rad", joint_json(r.tuning_pose_rad)},
          {"delay_s", number_or_null(r.delay_s)},
          {"impulses", std::move(impulses)},
          {"mode_reports", std::move(modes)}};
}

}  // namespace

nlohmann::json shaper_reports_to_json(const std::string& scenario_name, const std::vector<LawShaperReport>& reports) {
  nlohmann::json laws = nlohmann::json::array();
  for (const auto& r : reports) laws.push_back(law_json(r));
  return {{"scenario", scenario_name}, {"frequency_ratios", numbers(robustness_ratios())}, {"laws", std::move(laws)}};
}

}  // namespace flextune::api
