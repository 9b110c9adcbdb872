// The keys each JSON object of the scenario and robot formats accepts. The
// parser rejects any other key (a typo must not be silently ignored), and a
// test compares these lists with the properties of api/schemas/*.schema.json
// so the parser and the schemas cannot drift apart.
#pragma once

#include <array>
#include <span>
#include <string_view>

namespace flextune::api {

// ---- robot.schema.json ----
inline constexpr std::array<std::string_view, 6> kRobotKeys{"id", "name", "source", "urdf", "joints", "measured_modes"};
inline constexpr std::array<std::string_view, 3> kUrdfKeys{"file", "base_link", "tip_link"};
inline constexpr std::array<std::string_view, 12> kJointKeys{
    "length_m",        "mass_kg",           "com_distance_m",        "inertia_kg_m2",
    "dry_friction_N_m", "viscous_friction_N_m_s_per_rad", "stiffness_N_m_per_rad", "damping_N_m_s_per_rad",
    "max_velocity_rad_per_s", "max_acceleration_rad_per_s2",
    // The same limits in degrees (datasheets, the paper), read and converted.
    "max_velocity_deg_per_s", "max_acceleration_deg_per_s2"};
inline constexpr std::array<std::string_view, 3> kMeasuredModesKeys{"q2_deg", "frequencies_Hz", "damping_ratios"};

// ---- scenario.schema.json ----
inline constexpr std::array<std::string_view, 15> kScenarioKeys{
    "name",   "description",      "robot",           "plant",           "move",
    "duration_s", "timing",       "measurement",     "model_error_percent", "laws",
    "precision_band_m", "output_period_s", "divergence_tip_error_m", "wall_clock_budget_s", "integrator"};
inline constexpr std::array<std::string_view, 3> kPlantKeys{"motor_inertia_kg_m2",
                                                             "dry_friction_velocity_scale_rad_per_s", "dry_friction"};
inline constexpr std::array<std::string_view, 9> kMoveKeys{"space",        "start",      "goal",
                                                            "elbow",        "start_time_s", "duration_s",
                                                            "max_velocity_rad_per_s", "max_acceleration_rad_per_s2",
                                                            "profile"};
inline constexpr std::array<std::string_view, 3> kTimingKeys{"mode", "rate_Hz", "delay_samples"};
inline constexpr std::array<std::string_view, 2> kMeasurementKeys{"encoder_resolution_rad", "velocity"};
inline constexpr std::array<std::string_view, 4> kModelErrorKeys{"inertia", "stiffness", "damping", "friction"};
inline constexpr std::array<std::string_view, 12> kLawKeys{"law",       "label",     "tr5_s",
                                                            "gains",     "a11_kg_m2", "c11_N_m_s",
                                                            "model_error_percent", "model_coupling_com_distance_m",
                                                            "mbc_deflection_rate", "parameters", "input_shaper",
                                                            "notch"};
inline constexpr std::array<std::string_view, 3> kNotchKeys{"frequency_Hz", "depth_dB", "width"};
inline constexpr std::array<std::string_view, 4> kInputShaperKeys{"type", "modes", "vibration_tolerance", "pose"};
inline constexpr std::array<std::string_view, 2> kGainsKeys{"kp", "kd"};
inline constexpr std::array<std::string_view, 7> kIntegratorKeys{"method",           "substeps_per_tick",
                                                                  "relative_tolerance", "absolute_tolerance",
                                                                  "max_step_s",       "reinit_at_ticks",
                                                                  "max_steps"};

/// The keys of the object found at `location` in a document. Locations are
/// written like the fields of validation messages with "[]" for "any
/// element": "" is the document itself, then "move", "laws[]",
/// "laws[].gains", "joints[]".
struct ObjectKeys {
  std::string_view location;
  std::span<const std::string_view> keys;
};

inline constexpr std::array<ObjectKeys, 4> kRobotObjects{{
    {"", kRobotKeys},
    {"urdf", kUrdfKeys},
    {"joints[]", kJointKeys},
    {"measured_modes[]", kMeasuredModesKeys},
}};

/// An inline robot ("robot": {...}) uses kRobotObjects below "robot".
inline constexpr std::array<ObjectKeys, 12> kScenarioObjects{{
    {"", kScenarioKeys},
    {"plant", kPlantKeys},
    {"move", kMoveKeys},
    {"timing", kTimingKeys},
    {"measurement", kMeasurementKeys},
    {"model_error_percent", kModelErrorKeys},
    {"laws[]", kLawKeys},
    {"laws[].gains", kGainsKeys},
    {"laws[].model_error_percent", kModelErrorKeys},
    {"laws[].input_shaper", kInputShaperKeys},
    {"laws[].notch", kNotchKeys},
    {"integrator", kIntegratorKeys},
}};

}  // namespace flextune::api
