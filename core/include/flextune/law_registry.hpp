// The one list of control laws. A law is one controller file in core/ (its
// equations, its parameters with units, defaults and limits, and its
// factory) plus one entry here: its JSON name, label, sources, gain rule and
// sensors. The scenario parser and validation, the schemas (checked by a
// test), the REST API (GET /api/v1/laws), the CLI, the comparison tables and
// the page's law boxes all read this table.
#pragma once

#include <array>
#include <span>
#include <string>
#include <string_view>

#include "flextune/composite_controller.hpp"
#include "flextune/controller.hpp"
#include "flextune/feedforward_pd_controller.hpp"
#include "flextune/flatness_controller.hpp"
#include "flextune/mbc_controller.hpp"
#include "flextune/rigid_controller.hpp"
#include "flextune/torque_feedback_controller.hpp"

namespace flextune {

struct LawDescriptor {
  LawKind kind;
  std::string_view name;     ///< JSON spelling
  std::string_view label;    ///< display name
  std::string_view summary;  ///< the law in one sentence
  std::string_view source;   ///< where it comes from
  GainRule gain_rule;
  LawSensors sensors;
  std::span<const LawParameterSpec> parameters;
  std::unique_ptr<Controller> (*make)(const LawInputs& inputs);
};

/// Every law, in LawKind order (a static_assert in law_registry.cpp checks it).
inline constexpr std::array<LawDescriptor, 6> kLawRegistry{{
    {LawKind::mbc, "mbc", "MBC",
     "Computed torque on the link angles estimated from the motor encoders through the spring model",
     "Farah et al., eqs. 7, 8, 11, 12", GainRule::computed_torque, LawSensors::motor, {}, make_mbc_law},
    {LawKind::rigid, "rigid", "Rigid",
     "Computed torque on the motor angles, as if the joints were rigid", "Farah et al., Fig. 13",
     GainRule::computed_torque, LawSensors::motor, {}, make_rigid_law},
    {LawKind::feedforward_pd, "feedforward_pd", "Feedforward + PD",
     "Rigid inverse model on the reference plus a PD on the motor angles", "Farah et al., Fig. 14",
     GainRule::feedforward, LawSensors::motor, {}, make_feedforward_pd_law},
    {LawKind::composite, "composite", "Composite",
     "Rigid computed torque on the measured link angles plus a fast damping term on the deflection rate",
     "Spong 1987, singular-perturbation composite control", GainRule::computed_torque, LawSensors::motor_and_link,
     kCompositeParameters, make_composite_law},
    {LawKind::torque_feedback, "torque_feedback", "Torque feedback",
     "Motor PD on the deflection-compensated reference with joint-torque feedback",
     "Albu-Schaeffer, Ott and Hirzinger 2007 (DLR)", GainRule::feedforward, LawSensors::motor_and_torque,
     kTorqueFeedbackParameters, make_torque_feedback_law},
    {LawKind::flatness, "flatness", "Flatness",
     "Link reference and its derivatives up to the fourth give the motor reference and torque; plus a motor PD",
     "De Luca 1998, 2000 (flatness-based feedforward for elastic joints)", GainRule::feedforward, LawSensors::motor,
     kFlatnessParameters, make_flatness_law},
}};

const LawDescriptor& law_descriptor(LawKind kind);
/// nullptr when no law has this JSON name.
const LawDescriptor* find_law(std::string_view name);
/// "mbc, rigid, ...": every law's JSON name, for help texts and messages.
std::string law_name_list();

}  // namespace flextune
