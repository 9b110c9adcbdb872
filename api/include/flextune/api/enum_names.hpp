// The JSON spelling of every enumeration of a scenario, in one table each, so
// the parser, the writer, the schemas (checked by a test) and the messages
// ("must be one of: ...") use the same words.
#pragma once

#include <array>
#include <optional>
#include <cstddef>
#include <string>
#include <string_view>

#include "flextune/law_registry.hpp"
#include "flextune/scenario.hpp"

namespace flextune::api {

template <class E>
struct EnumName {
  std::string_view name;
  E value;
};

inline constexpr std::array<EnumName<MoveProfile>, 2> kMoveProfileNames{{
    {"quintic", MoveProfile::quintic},
    {"septic", MoveProfile::septic},
}};
inline constexpr std::array<EnumName<MoveSpace>, 2> kMoveSpaceNames{{
    {"joint", MoveSpace::joint},
    {"cartesian", MoveSpace::cartesian},
}};
inline constexpr std::array<EnumName<Elbow>, 2> kElbowNames{{
    {"negative", Elbow::negative},
    {"positive", Elbow::positive},
}};
inline constexpr std::array<EnumName<TimingMode>, 2> kTimingModeNames{{
    {"continuous", TimingMode::continuous},
    {"sampled", TimingMode::sampled},
}};
inline constexpr std::array<EnumName<VelocityMeasurement>, 2> kVelocityMeasurementNames{{
    {"exact", VelocityMeasurement::exact},
    {"backward_difference", VelocityMeasurement::backward_difference},
}};
/// From the law registry: a law registered there is parsed and written.
inline constexpr auto kLawKindNames = [] {
  std::array<EnumName<LawKind>, kLawRegistry.size()> table{};
  for (std::size_t i = 0; i < kLawRegistry.size(); ++i) table[i] = {kLawRegistry[i].name, kLawRegistry[i].kind};
  return table;
}();
inline constexpr std::array<EnumName<MbcDeflectionRate>, 3> kMbcDeflectionRateNames{{
    {"automatic", MbcDeflectionRate::automatic},
    {"implicit", MbcDeflectionRate::implicit},
    {"previous_torque", MbcDeflectionRate::previous_torque},
}};

inline constexpr std::array<EnumName<ShaperKind>, 4> kShaperKindNames{{
    {"none", ShaperKind::none},
    {"zv", ShaperKind::zv},
    {"zvd", ShaperKind::zvd},
    {"ei", ShaperKind::ei},
}};
inline constexpr std::array<EnumName<ShaperPose>, 3> kShaperPoseNames{{
    {"start", ShaperPose::start},
    {"goal", ShaperPose::goal},
    {"scheduled", ShaperPose::scheduled},
}};
inline constexpr std::array<EnumName<ShaperModes>, 2> kShaperModesNames{{
    {"both", ShaperModes::both},
    {"first", ShaperModes::first},
}};

inline constexpr std::array<EnumName<IntegrationMethod>, 3> kIntegrationMethodNames{{
    {"automatic", IntegrationMethod::automatic},
    {"cvode", IntegrationMethod::cvode},
    {"fixed_step", IntegrationMethod::fixed_step},
}};

/// The JSON name of `value`; empty when the table lacks it (a programming error).
template <class E, std::size_t N>
std::string_view enum_to_name(const std::array<EnumName<E>, N>& table, E value) {
  for (const auto& entry : table) {
    if (entry.value == value) return entry.name;
  }
  return {};
}

template <class E, std::size_t N>
std::optional<E> enum_from_name(const std::array<EnumName<E>, N>& table, std::string_view name) {
  for (const auto& entry : table) {
    if (entry.name == name) return entry.value;
  }
  return std::nullopt;
}

/// "a, b, c": the names of a table, for messages and documentation.
template <class E, std::size_t N>
std::string enum_name_list(const std::array<EnumName<E>, N>& table) {
  std::string text;
  for (const auto& entry : table) {
    if (!text.empty()) text += ", ";
    text += entry.name;
  }
  return text;
}

}  // namespace flextune::api
