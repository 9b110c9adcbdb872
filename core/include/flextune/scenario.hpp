// A scenario: robot, plant modelling choices, move, control timing,
// measurement, the laws to compare with their gains and model errors, and the
// integrator settings. Plain structs with documented defaults and units, as in
// ruckig's InputParameter; `validate_scenario` checks every range and names
// the field (using the JSON path of api/schemas/scenario.schema.json).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "flextune/controller.hpp"
#include "flextune/input_shaper.hpp"
#include "flextune/notch_filter.hpp"
#include "flextune/kinematics.hpp"
#include "flextune/plant.hpp"
#include "flextune/robot.hpp"

namespace flextune {

enum class MoveSpace { joint, cartesian };

/// Start and goal in joint space (rad, one entry per joint) or in Cartesian
/// space (m, the tip's x and y, with an elbow branch; two-link arms only).
/// Limits have one entry per joint; zero takes the robot's limit.
struct MoveSettings {
  MoveSpace space = MoveSpace::joint;
  JointVector start = JointVector::Zero(kJoints);  ///< rad (joint) or m (cartesian)
  JointVector goal = JointVector::Zero(kJoints);   ///< rad (joint) or m (cartesian)
  Elbow elbow = Elbow::negative;
  double start_time_s = 0;    ///< the move begins here (s)
  double duration_s = 0;      ///< 0: the shortest the limits allow (s)
  JointVector max_velocity_rad_per_s = JointVector::Zero(kJoints);       ///< 0: robot's limit
  JointVector max_acceleration_rad_per_s2 = JointVector::Zero(kJoints);  ///< 0: robot's limit
  MoveProfile profile = MoveProfile::quintic;
};

enum class TimingMode { continuous, sampled };

struct ControlTiming {
  TimingMode mode = TimingMode::sampled;
  double rate_Hz = 10000;   ///< control rate for sampled timing (Hz)
  int delay_samples = 0;    ///< whole samples between measurement and torque
};

enum class VelocityMeasurement {
  exact,                ///< the true motor speed at the tick
  backward_difference,  ///< (q_k - q_{k-1}) / h of the (quantised) encoder angle; sampled only
};

struct MeasurementSettings {
  double encoder_resolution_rad = 0;  ///< quantisation step of q; 0: none (rad)
  VelocityMeasurement velocity = VelocityMeasurement::exact;
};

/// Which integrator runs the plant (docs/model.md, "Integration").
enum class IntegrationMethod {
  automatic,   ///< fixed_step for sampled timing when the plant rule (sampled_integration.hpp) allows it, else cvode
  cvode,       ///< SUNDIALS CVODE (BDF), stopping at every control tick
  fixed_step,  ///< classical RK4 with substeps_per_tick sub-steps per control tick; sampled timing only
};

struct IntegratorSettings {
  IntegrationMethod method = IntegrationMethod::automatic;
  /// fixed_step: RK4 sub-steps per control tick; 0: from the plant's
  /// stiffness (sampled_integration.hpp). In [0, ScenarioLimits::kMaxSubstepsPerTick].
  int substeps_per_tick = 0;
  double relative_tolerance = 1e-8;   ///< CVODE only
  double absolute_tolerance = 1e-10;  ///< CVODE only: on every state (rad, rad/s)
  double max_step_s = 0;              ///< 0: no limit; fixed_step takes at least tick / max_step_s sub-steps (s)
  bool reinit_at_ticks = false;       ///< CVODE only: restart the BDF history at every control tick
  long max_steps = 2'000'000;         ///< total steps (CVODE) or sub-steps (RK4) before the run is declared diverged
};

/// How MBC obtains the deflection rate dd^/dt (see mbc_controller.hpp).
enum class MbcDeflectionRate {
  automatic,        ///< implicit with continuous timing, previous_torque when sampled
  implicit,         ///< from the torque being computed (algebraic loop)
  previous_torque,  ///< from the torque issued at the previous tick (sampled only)
};

/// One law to run. Gains come from `tr5_s` (eq. 9 or eq. 10) unless `gains` is set.
struct LawSettings {
  LawKind kind = LawKind::mbc;
  std::string label;                 ///< display name; defaults to the law's name
  std::optional<double> tr5_s;       ///< response time at 5 % (s)
  std::optional<Gains> gains;        ///< explicit gains (override tr5_s)
  std::optional<double> a11_kg_m2;   ///< eq. 10 override
  std::optional<double> c11_N_m_s;   ///< eq. 10 override
  std::optional<ModelErrorPercent> model_error;  ///< overrides the scenario's
  /// > 0: the controller's model uses this Lc in the coupling terms (m).
  double model_coupling_com_distance_m = 0;
  MbcDeflectionRate mbc_deflection_rate = MbcDeflectionRate::automatic;  ///< MBC only
  /// Input shaping of the law's reference (input_shaper.hpp); none by default.
  InputShaperSettings input_shaper;
  /// A notch filter on the law's torque (notch_filter.hpp); off where frequency_Hz is 0.
  NotchSettings notch;
  /// The law's own parameters by name (law_registry.hpp); absent ones take their defaults.
  std::map<std::string, double, std::less<>> parameters;
};

/// The law's label, or its JSON name when it has none.
std::string law_label(const LawSettings& law);

/// The law's parameters in its registry order, defaults filled in (validated
/// settings: unknown names are a validation error).
std::vector<double> resolve_law_parameters(const LawSettings& law);

struct Scenario {
  std::string name;
  std::string description;
  RobotParameters robot;
  PlantSettings plant;
  MoveSettings move;
  double duration_s = 2.0;            ///< simulated time (s)
  ControlTiming timing;
  MeasurementSettings measurement;
  ModelErrorPercent model_error;      ///< shared by every law unless it overrides
  std::vector<LawSettings> laws;
  double precision_band_m = 1e-6;     ///< tip precision band (m)
  /// Time-series and metrics sampling period (s). 1 ms is five times finer
  /// than the paper's laser tracker (5 ms) and resolves the 80 Hz mode.
  double output_period_s = 1e-3;
  double divergence_tip_error_m = 0.05;  ///< a tip error above this ends the run as diverged (m)
  double wall_clock_budget_s = 0;     ///< 0: none; otherwise a run over budget ends as diverged (s)
  IntegratorSettings integrator;
};

/// Limits enforced by validation; exposed for documentation and tests.
struct ScenarioLimits {
  static constexpr double kMaxDuration_s = 60.0;
  static constexpr double kMinOutputPeriod_s = 1e-5;
  static constexpr double kMaxSamples = 2e6;
  static constexpr double kMinRate_Hz = 10.0;
  static constexpr double kMaxRate_Hz = 1e6;
  static constexpr int kMaxDelaySamples = 1000;
  static constexpr double kMinErrorPercent = -90.0;
  static constexpr double kMaxErrorPercent = 200.0;
  static constexpr double kMinTr5_s = 1e-4;
  static constexpr double kMaxTr5_s = 100.0;
  static constexpr size_t kMaxLaws = 16;
  static constexpr int kMaxSubstepsPerTick = 10000;
  static constexpr double kMaxWallClockBudget_s = 3600.0;
};

/// Checks every range; throws ValidationError with every issue found.
void validate_scenario(const Scenario& scenario);

/// Throws ValidationError at `field` unless `law_index` names a law of `scenario`.
void check_law_index(const Scenario& scenario, size_t law_index, const std::string& field = "law");

/// How many times validate_scenario has run in this process: the tests count
/// the validations of one request with it (issue 14 point 1).
long scenario_validations();

/// A scenario that validate_scenario accepted. Only its constructor (which
/// validates) and with_wall_clock_budget (which checks the one field it sets)
/// make one, so whatever takes a ValidatedScenario (simulate, simulate_law,
/// resolve_law_gains) never validates again: a request validates its
/// scenario once, where it is parsed.
class ValidatedScenario {
 public:
  /// Validates `scenario`; throws ValidationError with every issue found.
  explicit ValidatedScenario(Scenario scenario);

  [[nodiscard]] const Scenario& get() const { return scenario_; }
  const Scenario& operator*() const { return scenario_; }
  const Scenario* operator->() const { return &scenario_; }
  /// Read-only, it is a scenario: an overload taking `const Scenario&` (which
  /// validates) loses to one taking `const ValidatedScenario&` (which does not).
  operator const Scenario&() const { return scenario_; }  // NOLINT(google-explicit-constructor)

  /// The same scenario with wall_clock_budget_s = `budget_s` (s, in [0, kMaxWallClockBudget_s];
  /// ValidationError otherwise): what a server sets after parsing.
  [[nodiscard]] ValidatedScenario with_wall_clock_budget(double budget_s) const;

  /// The same scenario with law `law_index` alone (ValidationError "law" when
  /// out of range): each law is validated on its own, so one law of a valid
  /// scenario is a valid scenario.
  [[nodiscard]] ValidatedScenario with_only_law(size_t law_index) const;

  /// The same scenario with law `law_index`'s gains from tr5_s = `tr5_s`
  /// (s; ValidationError "laws[i].tr5_s" outside [kMinTr5_s, kMaxTr5_s]):
  /// what a search over tr5 sets at every evaluation.
  [[nodiscard]] ValidatedScenario with_law_tr5(size_t law_index, double tr5_s) const;

 private:
  struct Checked {};
  ValidatedScenario(Scenario scenario, Checked) : scenario_(std::move(scenario)) {}
  Scenario scenario_;
};

/// The joint-space move of a scenario (Cartesian goals through inverse
/// kinematics); throws ValidationError when a point is out of reach.
PointToPointMove resolve_move(const Scenario& scenario, const RobotModel& robot);

/// The gains a law will use (explicit, or from tr5 with eq. 9 / eq. 10).
/// `field` names the law in errors (e.g. "laws[2]").
Gains resolve_gains(const LawSettings& law, const ControllerModel& model, const PointToPointMove& move,
                    const std::string& field = "laws[0]");

/// The model errors a law will use.
ModelErrorPercent resolve_model_error(const Scenario& scenario, const LawSettings& law);

}  // namespace flextune
