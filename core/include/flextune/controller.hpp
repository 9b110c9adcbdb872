// The controller interface shared by the three laws. A controller is a
// stateless object: its internal continuous state (MBC's spring-model
// deflection estimate) lives in a vector owned by the simulation, so the same
// object serves continuous-time integration (the state joins the CVODE
// vector) and sampled control (the state is advanced exactly over each hold).
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "flextune/arm_model.hpp"
#include "flextune/dynamics.hpp"
#include "flextune/robot.hpp"
#include "flextune/trajectory.hpp"

namespace flextune {

/// Model errors in percent: the controller's parameter = true * (1 + e/100).
struct ModelErrorPercent {
  double inertia = 0;    ///< all masses and inertias (%)
  double stiffness = 0;  ///< joint stiffness k (%)
  double damping = 0;    ///< joint damping xi (%)
  double friction = 0;   ///< dry and viscous friction Fs, Fv (%)
};

/// The controller's own model of the robot ("hat" quantities), one entry per
/// joint of its arm.
struct ControllerModel {
  /// The links as the law models them: A^(q), c^(q, dq) and their Jacobians.
  std::shared_ptr<const ArmModel> arm;
  JointVector stiffness;         ///< k^ (N m/rad)
  JointVector damping;           ///< xi^ (N m s/rad)
  JointVector dry_friction;      ///< Fs^ (N m)
  JointVector viscous_friction;  ///< Fv^ (N m s/rad)
  /// > 0: the friction compensation uses tanh(v / scale) instead of sign(v) (rad/s).
  double sign_velocity_scale = 0;

  [[nodiscard]] int joint_count() const { return arm->joint_count(); }
  /// The closed forms' three constants, for what is written for the paper's
  /// two-link arm only (the flatness law's torque derivatives, the shaper's
  /// modes). Throws ValidationError ("model.arm") for any other arm.
  [[nodiscard]] const InertialConstants& two_link_inertia() const;
};

/// Builds the controller's model from the true robot and the errors.
/// `coupling_com_distance_m` > 0 replaces Lc2 in the model's coupling terms.
ControllerModel make_controller_model(const RobotModel& robot, const ModelErrorPercent& error,
                                      double coupling_com_distance_m = 0.0);

/// Throws ValidationError naming the first field of `model` whose size is
/// not the arm's joint count, or a null arm ("model.arm").
void check_controller_model(const ControllerModel& model);

/// Per-joint PD gains as a scenario gives them and a result reports them,
/// whatever the law: kp (1/s^2) and kd (1/s) for the computed-torque laws,
/// Kp (N m/rad) and Kd (N m s/rad) for feedforward + PD and its kin (the
/// law's GainRule says which). A controller takes one of the two typed
/// forms below, so its arithmetic cannot mistake one kind for the other.
struct Gains {
  JointVector kp = JointVector::Zero(kJoints);  ///< one entry per joint
  JointVector kd = JointVector::Zero(kJoints);  ///< one entry per joint
};

/// Gains on an acceleration, u = ddqd + kp e + kd de (eq. 9): MBC, rigid
/// computed torque, composite.
struct AccelerationGains {
  JointVector kp_per_s2;  ///< 1/s^2
  JointVector kd_per_s;   ///< 1/s
};

/// Gains on a torque, Gm = G_ff + Kp e + Kd de (eq. 10): feedforward + PD,
/// torque feedback, flatness.
struct TorqueGains {
  JointVector kp_N_m_per_rad;
  JointVector kd_N_m_s_per_rad;
};

/// What every law's constructor checks: a valid model (check_controller_model),
/// and gains and a move with one entry per joint of its arm ("gains.kp",
/// "gains.kd", "move.start").
void check_law_inputs(const ControllerModel& model, const JointVector& kp, const JointVector& kd,
                      const PointToPointMove& move);

/// The scenario's gains read as one kind; a law's factory picks the kind
/// its GainRule names.
inline AccelerationGains acceleration_gains(const Gains& g) { return {g.kp, g.kd}; }
inline TorqueGains torque_gains(const Gains& g) { return {g.kp, g.kd}; }

/// What the controller sees: time and motor-side measurements only, one
/// entry per joint (zero when built from a joint count).
struct Measurement {
  explicit Measurement(int joints)
      : q_rad(JointVector::Zero(joints)),
        dq_rad_per_s(JointVector::Zero(joints)),
        link_q_rad(JointVector::Zero(joints)),
        link_dq_rad_per_s(JointVector::Zero(joints)),
        joint_torque_N_m(JointVector::Zero(joints)) {}
  /// The motor side given; the link side and the joint torque zero.
  Measurement(double t, const JointVector& q, const JointVector& dq)
      : Measurement(static_cast<int>(q.size())) {
    t_s = t;
    q_rad = q;
    dq_rad_per_s = dq;
  }
  double t_s = 0;
  JointVector q_rad;
  JointVector dq_rad_per_s;
  /// Link side, for the laws that read it (LawSensors): the true link angle
  /// and speed, as link encoders would give them, without quantisation.
  JointVector link_q_rad;
  JointVector link_dq_rad_per_s;
  /// The spring torque k (q - qe) a joint torque sensor reads, noise-free (N m).
  JointVector joint_torque_N_m;
};

struct ControlOutput {
  explicit ControlOutput(int joints)
      : torque_N_m(JointVector::Zero(joints)),
        link_estimate_rad(JointVector::Zero(joints)),
        torque_speed_jacobian(JointMatrix::Zero(joints, joints)) {}
  JointVector torque_N_m;         ///< motor torque Gm (N m)
  JointVector link_estimate_rad;  ///< the link angle the law believes (rad)
  bool ok = true;  ///< false when an internal algebraic loop has no solution
  /// d torque / d measured speed (N m s/rad), without the jump of a dry-friction
  /// feedback Fs^ sign(dq): what the Jm = 0 torque/speed loop needs, as the
  /// matrix of its Newton iteration (its Coriolis part may be the arm's close
  /// newton_bias_torque_velocity_jacobian, arm_model.hpp).
  JointMatrix torque_speed_jacobian;
};

/// A law whose torque is defined implicitly through an internal unknown w
/// (MBC: w = Ge^, the elastic-torque estimate) written as residual(dq, w) = 0
/// and torque(dq, w). Solving w for a given dq can be singular where the
/// closed loop with the plant is not (MBC: where an eigenvalue of
/// A^ kd / xi^ equals 1), so the Jm = 0 loop solves (dq, w) together.
/// Every entry is assigned by the law's implicit_form; the Jacobians steer
/// the loop's Newton iteration, so their Coriolis parts may be close rather
/// than exact, as torque_speed_jacobian's.
struct ImplicitLawEvaluation {
  JointVector residual;
  JointMatrix residual_speed_jacobian;    ///< d residual / d dq
  JointMatrix residual_unknown_jacobian;  ///< d residual / d w
  JointVector torque_N_m;                 ///< torque(dq, w) (N m)
  JointMatrix torque_speed_jacobian;      ///< without the Fs^ sign(dq) jump
  JointMatrix torque_unknown_jacobian;
  JointVector link_estimate_rad;
};

/// The laws, in the order of kLawRegistry (law_registry.hpp).
enum class LawKind { mbc, rigid, feedforward_pd, composite, torque_feedback, flatness };

/// The JSON name of a law ("mbc", ...), from the registry.
const char* law_name(LawKind kind);

/// How a law's gains follow from t_r5% (the paper's eqs. 9 and 10).
enum class GainRule {
  computed_torque,  ///< eq. 9: kp = wd^2 (1/s^2), kd = 2 wd (1/s), on an acceleration
  feedforward,      ///< eq. 10: Kp = a11 wd^2 (N m/rad), Kd = 2 a11 wd - c11 (N m s/rad), on a torque
};

/// What a law reads from the robot besides time and its reference.
enum class LawSensors {
  motor,             ///< motor angle and speed (the encoders)
  motor_and_link,    ///< plus the link angle and speed (link-side encoders)
  motor_and_torque,  ///< plus the joint torque k (q - qe) (joint torque sensors)
};

/// One numeric parameter of a law, beyond its gains (JSON: laws[i].parameters).
struct LawParameterSpec {
  std::string_view name;         ///< JSON key
  std::string_view unit;         ///< "" for a ratio
  double default_value;
  double min;                    ///< inclusive
  double max;                    ///< inclusive
  std::string_view description;
  /// A noise level: a non-zero value needs sampled timing (a continuous-time
  /// right-hand side must be smooth), and the linear analysis sets it to 0.
  bool noise = false;
};

class Controller {
 public:
  virtual ~Controller() = default;
  [[nodiscard]] virtual LawKind kind() const = 0;
  /// The joints it controls: its model arm's.
  [[nodiscard]] virtual int joint_count() const = 0;

  /// The dry-friction compensation Fs^ that the law adds as Fs^ sign(measured
  /// dq) (N m); zero for laws that do not feed the measured speed's sign back.
  /// With Jm = 0 and continuous timing, the simulation folds this term into
  /// the plant's dead zone so the torque/speed loop stays solvable at rest.
  [[nodiscard]] virtual JointVector dry_friction_feedback() const { return JointVector::Zero(joint_count()); }

  /// Size of the internal continuous state (0, or a multiple of the joint count).
  [[nodiscard]] virtual int state_size() const { return 0; }
  /// Internal state at rest, consistent with zero deflection.
  virtual void initial_state(std::span<double> /*state*/) const {}
  /// Internal state at the run's start, at rest, where the motors held the
  /// links with `holding_torque` until then (N m: gravity's g(q0), zero for
  /// vertical axes): a law that filters its own torque starts with the
  /// filter settled on it. By default initial_state.
  virtual void start_state(std::span<double> state, const JointVector& /*holding_torque*/) const {
    initial_state(state);
  }

  /// Torque from the measurement and internal state.
  [[nodiscard]] virtual ControlOutput compute(const Measurement& m, std::span<const double> state) const = 0;

  /// True, with the evaluation filled, for laws with an internal unknown (see
  /// ImplicitLawEvaluation); `w` is the unknown's trial value.
  virtual bool implicit_form(const Measurement& /*m*/, std::span<const double> /*state*/, const JointVector& /*w*/,
                             ImplicitLawEvaluation& /*out*/) const {
    return false;
  }

  /// Continuous-time derivative of the internal state given the torque issued.
  virtual void state_derivative(const Measurement& /*m*/, std::span<const double> /*state*/,
                                const JointVector& /*torque*/, std::span<double> /*dstate*/) const {}

  /// Advances the internal state exactly over a hold of `h_s` seconds with the
  /// torque and measurement of the tick held constant (zero-order hold).
  virtual void advance_state(const Measurement& /*m*/, std::span<double> /*state*/, const JointVector& /*torque*/,
                             double /*h_s*/) const {}
};

/// How MBC obtains the spring model's deflection rate dd^/dt, as a run uses
/// it (the scenario's setting `mbc_deflection_rate` may also say automatic,
/// which resolve_deflection_rate turns into one of these; mbc_controller.hpp):
/// implicit from the torque being computed (an algebraic loop), or from the
/// torque issued at the previous tick (sampled timing only).
enum class DeflectionRate { implicit, previous_torque };

/// What a law's factory receives (law_registry.hpp).
struct LawInputs {
  const ControllerModel& model;
  const Gains& gains;
  const PointToPointMove& move;
  /// MBC's dd^/dt; the other laws ignore it.
  DeflectionRate deflection_rate = DeflectionRate::implicit;
  /// The law's parameters in the order of its LawParameterSpec list, validated.
  std::span<const double> parameters = {};
};

/// The law `kind` built by its registered factory, with its default
/// parameters unless `parameters` are given.
std::unique_ptr<Controller> make_controller(LawKind kind, const ControllerModel& model, const Gains& gains,
                                            const PointToPointMove& move,
                                            DeflectionRate deflection_rate = DeflectionRate::implicit,
                                            std::span<const double> parameters = {});

}  // namespace flextune
