// The closed loop of one law linearised about a pose at rest (issue 15,
// docs/analysis.md): its poles, their frequency and damping, and which
// states each one lives in.
//
// Continuous timing: x = [plant; law state], dx/dt = f(x) with the Jm = 0
// torque/speed loop solved as the simulation solves it
// (solve_motor_speed_loop); A = df/dx by central differences.
//
// Sampled timing: the state at a control tick's left limit,
//   z = [plant; law state; held torque; torques in the delay line;
//        previous encoder angle (backward-difference speed only)],
// mapped to the next tick as the simulation does: measure, compute, advance
// the law's state, push the torque through the delay line, then hold it over
// the tick. The plant's hold is the exact zero-order-hold discretisation of
// its linearisation, [Phi Gamma] = expm([[Ap Bp]; [0 0]] h), and the
// one-tick map's Jacobian by central differences is the transition matrix.
//
// Linearising at rest needs two modelling choices, both stated in the
// result and in docs/analysis.md:
//  - Coulomb friction is left out, in the plant and in the laws' models: at
//    rest it is not differentiable (sign(0), or a dead zone where the motor
//    sticks and its mode vanishes). Leaving it out is the small-signal
//    model of a motor that slips; viscous friction stays.
//  - Encoder quantisation is left out (it is not differentiable either).
#pragma once

#include <complex>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "flextune/scenario.hpp"

namespace flextune {

/// Where to linearise: a pose at rest, by default the move's goal.
struct LinearizationPoint {
  std::optional<JointVector> pose_rad;   ///< this pose (rad), one angle per joint
  std::optional<double> q2_rad;          ///< the goal with this elbow angle, joint 2's (rad)
  std::optional<double> move_time_s;     ///< the move's desired pose at this time (s), frozen at rest
};

/// A state's share of a pole (participation factor |v_i w_i|, the shares
/// of one pole summing to 1: unit-free, unlike the eigenvector).
struct StateShare {
  int state = 0;
  double share = 0;
};

struct Pole {
  std::complex<double> s;     ///< continuous-time pole (1/s); sampled: log(z) / h
  std::complex<double> z;     ///< sampled: the eigenvalue of the transition matrix; 0 when continuous
  bool at_origin = false;     ///< sampled: z = 0 exactly (a pure delay); s is then not defined and set to 0
  double frequency_Hz = 0;    ///< natural frequency |s| / (2 pi) (Hz)
  double damping_ratio = 0;   ///< -Re(s) / |s| (1 for a real stable pole, negative when unstable)
  bool stable = true;         ///< Re(s) < 0 (continuous) or |z| < 1 (sampled)
  std::vector<StateShare> dominant_states;  ///< the states with a share >= 0.1, largest first
};

struct LinearModel {
  std::string law_label;
  bool sampled = false;
  double tick_s = 0;           ///< sampled: the control tick (s); 0 when continuous
  JointVector pose_rad;        ///< the pose linearised about (rad), one per joint
  Eigen::MatrixXd matrix;      ///< continuous: A (dx/dt = A x); sampled: the one-tick transition matrix
  std::vector<std::string> state_names;  ///< with units, e.g. "qe1 (rad)"
  std::vector<Pole> poles;     ///< least stable first (largest Re(s), or |z|)
  bool stable = true;
  /// Continuous: the largest Re(s) (1/s). Sampled: the largest |z|.
  double stability_measure = 0;
  double equilibrium_residual = 0;  ///< |f(x0)| (continuous) or |x1 - x0| (sampled) at the pose: ~0 at rest
  std::vector<std::string> modelling;  ///< the choices the linearisation made, one sentence each
};

/// Linearises law `law_index` of `scenario` about `point`; throws
/// ValidationError for an out-of-range law or point. Each function below
/// has a twin taking a `Scenario`, which validates it first.
LinearModel linearize_law(const ValidatedScenario& scenario, size_t law_index, const LinearizationPoint& point = {});
LinearModel linearize_law(const Scenario& scenario, size_t law_index, const LinearizationPoint& point = {});

/// The closed loop with a torque input on joint `joint` (0-based, one of the arm's): an
/// additive motor torque d (N m) after the law and its delay line, and as
/// output z the torque the loop itself delivers there (N m, without d):
///   continuous: dx/dt = A x + B d,  z = C x + D d;
///   sampled:    x_next = Phi x + Gamma d (d held over the tick),  z = C x + D d.
/// The law's own model (MBC's spring model) still sees the torque it
/// computed. Broken there, the loop gain is L = -T / (1 + T) with T the
/// transfer from d to z (loop_response.hpp).
struct TorqueLoop {
  LinearModel model;               ///< A (or Phi), with its poles
  int joint = 0;
  Eigen::VectorXd input;           ///< B (or Gamma), per N m
  Eigen::RowVectorXd output;       ///< C
  double feedthrough = 0;          ///< D
};
TorqueLoop linearize_torque_loop(const ValidatedScenario& scenario, size_t law_index, int joint,
                                 const LinearizationPoint& point = {});
TorqueLoop linearize_torque_loop(const Scenario& scenario, size_t law_index, int joint,
                                 const LinearizationPoint& point = {});

/// linearize_law's stability measure alone (eigenvalues only: for maps):
/// the largest Re(s) (1/s) or, sampled, the largest |z|.
double linear_stability_measure(const ValidatedScenario& scenario, size_t law_index,
                                const LinearizationPoint& point = {});
double linear_stability_measure(const Scenario& scenario, size_t law_index, const LinearizationPoint& point = {});

/// True when linear_stability_measure is below the boundary (0, or 1 when
/// sampled); false too where the torque/speed loop has no solution next to
/// rest (no equilibrium to settle at).
bool linearly_stable(const ValidatedScenario& scenario, size_t law_index, const LinearizationPoint& point = {});
bool linearly_stable(const Scenario& scenario, size_t law_index, const LinearizationPoint& point = {});

/// True when the scenario simulates Coulomb friction (plant.dry_friction on
/// and some joint's Fs > 0): what the linearisation leaves out.
bool simulates_coulomb_friction(const Scenario& scenario);

/// Poles of a state or transition matrix, sorted least stable first, with
/// their participation factors (shared by linearize_law and its tests).
std::vector<Pole> poles_of(const Eigen::MatrixXd& matrix, bool sampled, double tick_s);

}  // namespace flextune
