#include "flextune/linearization.hpp"

#include "flextune/law_registry.hpp"

#include <algorithm>
#include <iterator>
#include <limits>
#include <cmath>
#include <numeric>
#include <utility>

#include <unsupported/Eigen/MatrixFunctions>

#include "flextune/algebraic_loop.hpp"
#include "flextune/errors.hpp"
#include "flextune/prepared_law.hpp"

namespace flextune {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

/// Central-difference increments on every state (rad, rad/s, N m), tried in
/// turn. The friction-free closed loop is smooth and, at rest, nearly
/// linear, so the truncation error is negligible; the loop's Newton solve
/// (converged to 1e-12 relative) then limits the entries to about 1e-6
/// relative. Near the fold of MBC's Jm = 0 torque/speed loop (where an
/// eigenvalue of A^ kd / xi^ nears 1, issue 14 point 7) the loop has no
/// solution 1e-6 away from rest: the smaller increments stay inside it.
constexpr double kIncrements[] = {1e-6, 1e-8, 1e-10};
constexpr double kIncrement = kIncrements[0];
/// A state's share of a pole worth naming (participation factor).
constexpr double kNamedShare = 0.1;
/// The instant the law is evaluated at: its reference is a move of zero
/// length at the pose, constant at every time (s).
constexpr double kAnalysisTime_s = 1.0;

/// prefix + j + " (" + unit + ")" for j = 1..joints, appended to `names`: "qe1 (rad)", "qe2 (rad)".
void add_per_joint(std::vector<std::string>& names, const std::string& prefix, const std::string& unit, int joints) {
  for (int j = 1; j <= joints; ++j) names.push_back(prefix + std::to_string(j) + " (" + unit + ")");
}

std::vector<std::string> plant_state_names(bool reduced, int joints) {
  std::vector<std::string> names;
  add_per_joint(names, "qe", "rad", joints);
  add_per_joint(names, "dqe", "rad/s", joints);
  add_per_joint(names, "q", "rad", joints);
  if (!reduced) add_per_joint(names, "dq", "rad/s", joints);
  return names;
}

std::vector<std::string> law_state_names(LawKind kind, int size, int joints) {
  if (kind == LawKind::mbc) {
    std::vector<std::string> names;
    add_per_joint(names, "d^", "rad", joints);
    if (size == 2 * joints) add_per_joint(names, "previous G", "N m", joints);
    return names;
  }
  std::vector<std::string> names;
  for (int i = 0; i < size; ++i) names.push_back("law state " + std::to_string(i + 1));
  return names;
}

JointVector resolve_pose(const LinearizationPoint& point, const PointToPointMove& move) {
  const int given = int(point.pose_rad.has_value()) + int(point.q2_rad.has_value()) + int(point.move_time_s.has_value());
  if (given > 1) throw ValidationError("point", std::to_string(given) + " given", "give at most one of pose, q2 and time");
  const int joints = move.joint_count();
  if (point.pose_rad) {
    IssueCollector issues;
    issues.check_size("point.pose_rad", point.pose_rad->size(), joints);
    issues.throw_if_any();
    for (int i = 0; i < joints; ++i) {
      if (!std::isfinite((*point.pose_rad)(i)) || std::abs((*point.pose_rad)(i)) > 4 * kPi) {
        throw ValidationError("point.pose_rad[" + std::to_string(i) + "]", format_number((*point.pose_rad)(i)),
                              "must be a finite angle within +-4 pi rad");
      }
    }
    return *point.pose_rad;
  }
  if (point.q2_rad) {
    if (!std::isfinite(*point.q2_rad) || std::abs(*point.q2_rad) > 4 * kPi) {
      throw ValidationError("point.q2_rad", format_number(*point.q2_rad), "must be a finite angle within +-4 pi rad");
    }
    if (joints < 2) throw ValidationError("point.q2_rad", format_number(*point.q2_rad), "needs a second joint; give pose_rad");
    JointVector pose = move.goal();
    pose(1) = *point.q2_rad;  // the goal with this elbow angle
    return pose;
  }
  if (point.move_time_s) {
    const double t = *point.move_time_s;
    if (!std::isfinite(t) || t < 0 || t > move.end_time_s()) {
      throw ValidationError("point.move_time_s", format_number(t), "must lie within the move, 0 to " + format_number(move.end_time_s()) + " s");
    }
    return move.at(t).q_rad;
  }
  return move.goal();
}

/// Column j of the Jacobian of `map` at x0 by central differences.
template <class Map>
MatrixXd central_differences(const Map& map, const VectorXd& x0, double increment) {
  const auto n = x0.size();
  const VectorXd f0 = map(x0);
  MatrixXd jac(f0.size(), n);
  for (Eigen::Index j = 0; j < n; ++j) {
    VectorXd plus = x0, minus = x0;
    plus(j) += increment;
    minus(j) -= increment;
    jac.col(j) = (map(plus) - map(minus)) / (2 * increment);
  }
  return jac;
}

/// The law and the plant as linearised: the scenario without Coulomb
/// friction, and a law whose reference stands still at the pose.
struct AnalysedLaw {
  PreparedLaw prepared;
  JointVector pose;  ///< rad, one per joint
  std::unique_ptr<Controller> controller;
};

AnalysedLaw analysed_law(const Scenario& scenario, size_t law_index, const LinearizationPoint& point) {
  Scenario without_coulomb = scenario;
  without_coulomb.plant.dry_friction = false;
  AnalysedLaw a{prepare_law(without_coulomb, law_index), JointVector(), nullptr};
  a.pose = resolve_pose(point, a.prepared.move);
  const JointVector ones = JointVector::Ones(a.pose.size());
  const PointToPointMove still(a.pose, a.pose, ones, ones);
  const PreparedLaw& p = a.prepared;
  // Noise would make the rest state no equilibrium: the analysis is of the noise-free loop.
  std::vector<double> parameters = p.parameters;
  const auto specs = law_descriptor(p.law.kind).parameters;
  for (size_t i = 0; i < specs.size(); ++i) {
    if (specs[i].noise) parameters[i] = 0;
  }
  a.controller = build_law_controller(scenario, p.law, p.model, p.gains, still, p.deflection_rate, parameters);
  return a;
}

VectorXd rest_state(const FlexibleJointPlant& plant, const Controller& controller, const JointVector& pose) {
  const int np = plant.state_size();
  VectorXd x = VectorXd::Zero(np + controller.state_size());
  plant.pack(plant.at_rest(pose), std::span<double>(x.data(), static_cast<size_t>(np)));
  controller.start_state(std::span<double>(x.data() + np, static_cast<size_t>(controller.state_size())),
                         plant.arm().gravity_torque(pose));
  return x;
}

[[noreturn]] void no_loop_solution() {
  throw ValidationError("point", "the pose", "the law's torque/speed loop has no solution near the pose");
}

/// The closed loop's continuous right-hand side at x = [plant; law] (the
/// law's reference standing still), and the torque the law issues there.
VectorXd closed_loop_rhs(const FlexibleJointPlant& plant, const Controller& law, const VectorXd& x,
                         JointVector* torque = nullptr) {
  const int np = plant.state_size();
  const std::span<const double> y(x.data(), static_cast<size_t>(np));
  const std::span<const double> xc(x.data() + np, static_cast<size_t>(x.size() - np));
  const LoopSolution sol = evaluate_continuous_law(plant, law, kAnalysisTime_s, y, xc);
  if (!sol.converged) no_loop_solution();
  // Zero first: a law state without continuous dynamics (MBC's previous
  // torque, a sampled law's) is left alone by state_derivative.
  VectorXd out = VectorXd::Zero(x.size());
  plant.derivative(y, sol.output.torque_N_m, std::span<double>(out.data(), static_cast<size_t>(np)));
  law.state_derivative(sol.measurement, xc, sol.output.torque_N_m,
                       std::span<double>(out.data() + np, static_cast<size_t>(x.size() - np)));
  if (torque != nullptr) *torque = sol.output.torque_N_m;
  return out;
}

/// Where the loop rests at the pose: the rest state when the law holds the
/// links there exactly (every law without gravity, MBC on an exact model),
/// else the state it settles to near it under gravity (the rigid law's
/// links sag by about K^-1 g below the motors it reads), by Newton's method
/// on the closed loop's right-hand side from the rest state. The Jacobian of
/// a stable loop is regular there; where it is not (a law state without
/// continuous dynamics gives a zero row), where the continuous loop has no
/// solution, or where Newton does not improve, the best state found is kept
/// and equilibrium_residual says how far it is from rest.
VectorXd equilibrium_state(const FlexibleJointPlant& plant, const Controller& law, const JointVector& pose) {
  VectorXd x = rest_state(plant, law, pose);
  const auto rhs = [&](const VectorXd& at) { return closed_loop_rhs(plant, law, at); };
  VectorXd f;
  try {
    f = rhs(x);
  } catch (const ValidationError&) {
    return x;  // as before the search: the analysis reports what it can at rest
  }
  for (int iteration = 0; iteration < 8 && f.norm() > 1e-12; ++iteration) {
    try {
      const Eigen::ColPivHouseholderQR<MatrixXd> qr(central_differences(rhs, x, kIncrement));
      if (qr.rank() < x.size()) break;
      const VectorXd next = x - qr.solve(f);
      if (!next.allFinite()) break;
      const VectorXd f_next = rhs(next);
      if (!(f_next.norm() < f.norm())) break;
      x = next;
      f = f_next;
    } catch (const ValidationError&) {
      break;  // the loop has no solution at a trial state: keep the best one
    }
  }
  return x;
}

/// The law with a torque `extra` added to what it issues, as seen by the
/// plant (for the loop broken at a motor's torque): its own model still
/// sees the torque it computed.
class LawWithAddedTorque final : public Controller {
 public:
  LawWithAddedTorque(const Controller& law, const JointVector& extra) : law_(law), extra_(extra) {}
  [[nodiscard]] LawKind kind() const override { return law_.kind(); }
  [[nodiscard]] int joint_count() const override { return law_.joint_count(); }
  [[nodiscard]] JointVector dry_friction_feedback() const override { return law_.dry_friction_feedback(); }
  [[nodiscard]] int state_size() const override { return law_.state_size(); }
  void initial_state(std::span<double> state) const override { law_.initial_state(state); }
  void start_state(std::span<double> state, const JointVector& holding_torque) const override {
    law_.start_state(state, holding_torque);
  }
  [[nodiscard]] ControlOutput compute(const Measurement& m, std::span<const double> state) const override {
    ControlOutput out = law_.compute(m, state);
    out.torque_N_m += extra_;
    return out;
  }
  bool implicit_form(const Measurement& m, std::span<const double> state, const JointVector& w,
                     ImplicitLawEvaluation& out) const override {
    if (!law_.implicit_form(m, state, w, out)) return false;
    out.torque_N_m += extra_;
    return true;
  }
  void state_derivative(const Measurement& m, std::span<const double> state, const JointVector& torque,
                        std::span<double> dstate) const override {
    law_.state_derivative(m, state, torque - extra_, dstate);
  }

 private:
  const Controller& law_;
  JointVector extra_;  ///< N m, one per joint
};

/// The map to linearise, over [x; d] when a joint's torque is an input
/// (d, N m, added on that joint) and to [dx/dt or x_next; z] with z the
/// torque the loop delivers on that joint without d. Without an input joint
/// (-1) it is over x alone, to dx/dt or x_next.
struct Augmentation {
  int joint = -1;
  int joints = kJoints;  ///< the arm's
  [[nodiscard]] bool on() const { return joint >= 0; }
  /// The torque added on every joint (N m): d on the input joint, read from xa(n).
  [[nodiscard]] JointVector added(const VectorXd& xa, int n) const {
    JointVector d = JointVector::Zero(joints);
    if (on()) d(joint) = xa(n);
    return d;
  }
};

/// The Jacobian of `map` at x0, with the smaller increments tried where the
/// loop has no solution at the larger one.
template <class Map>
MatrixXd jacobian_with_retries(const Map& map, const VectorXd& x0) {
  for (const double increment : kIncrements) {
    try {
      return central_differences(map, x0, increment);
    } catch (const ValidationError&) {
      if (increment == kIncrements[std::size(kIncrements) - 1]) throw;
    }
  }
  return {};
}

MatrixXd linearize_continuous(const AnalysedLaw& a, LinearModel& model, Augmentation input) {
  const FlexibleJointPlant& plant = a.prepared.plant;
  const int np = plant.state_size();
  const int n = np + a.controller->state_size();
  const auto map = [&](const VectorXd& xa) {
    const JointVector extra = input.added(xa, n);
    const LawWithAddedTorque law(*a.controller, extra);
    JointVector torque;
    VectorXd out(xa.size());
    out.head(n) = closed_loop_rhs(plant, law, xa.head(n), &torque);
    if (input.on()) out(n) = torque(input.joint) - extra(input.joint);
    return out;
  };
  VectorXd x0 = VectorXd::Zero(n + (input.on() ? 1 : 0));
  x0.head(n) = equilibrium_state(plant, *a.controller, a.pose);
  model.equilibrium_residual = map(x0).head(n).norm();
  return jacobian_with_retries(map, x0);
}

/// Where each part of the sampled state z sits: plant, law, the held
/// torque, the delay line and the previous motor angle, the last three one
/// entry per joint each.
struct TickLayout {
  int plant = 0, law = 0, delay = 0;
  bool previous_q = false;
  int joints = kJoints;
  [[nodiscard]] int held() const { return plant + law; }
  [[nodiscard]] int delayed(int k) const { return held() + joints + joints * k; }
  [[nodiscard]] int previous() const { return delayed(delay); }
  [[nodiscard]] int size() const { return previous() + (previous_q ? joints : 0); }
};

MatrixXd linearize_sampled(const Scenario& s, const AnalysedLaw& a, LinearModel& model, Augmentation input) {
  const FlexibleJointPlant& plant = a.prepared.plant;
  const Controller& law = *a.controller;
  const double h = 1.0 / s.timing.rate_Hz;
  const int nj = plant.joint_count();
  const TickLayout at{plant.state_size(), law.state_size(), s.timing.delay_samples,
                      s.measurement.velocity == VelocityMeasurement::backward_difference, nj};
  const int np = at.plant;
  // At rest a sampled loop holds what the continuous one does (speeds zero,
  // the torque and the law's state constant), so the same equilibrium.
  const VectorXd rest = equilibrium_state(plant, law, a.pose);
  const VectorXd y0 = rest.head(np);
  const auto y_span = [np](const VectorXd& y) { return std::span<const double>(y.data(), static_cast<size_t>(np)); };
  const PlantState resting = plant.unpack(y_span(y0));  // with Jm = 0 the motor speed 0, as at rest

  // The torque at rest, then the plant linearised there and held over a tick.
  VectorXd z0 = VectorXd::Zero(at.size());
  z0.head(rest.size()) = rest;
  const Measurement m0 = plant.measurement(kAnalysisTime_s, resting);
  const ControlOutput out0 = law.compute(m0, std::span<const double>(rest.data() + np, static_cast<size_t>(at.law)));
  if (!out0.ok) no_loop_solution();
  const JointVector u0 = out0.torque_N_m;
  for (int k = 0; k <= at.delay; ++k) z0.segment(at.held() + nj * k, nj) = u0;
  // The motor angle at rest: ahead of the link pose by what holds it against gravity.
  if (at.previous_q) z0.segment(at.previous(), nj) = resting.q;

  // [Ap Bp] by central differences of the plant's right-hand side, not
  // plant.jacobian: exactly at rest the Jm = 0 dead zone's slope there is
  // that of a sticking motor (0) even without Coulomb friction, while a
  // perturbation of either sign slips (slope 1).
  const auto plant_rhs = [&](const VectorXd& yu) {
    VectorXd dy(np);
    plant.derivative(y_span(yu), JointVector(yu.tail(nj)), std::span<double>(dy.data(), static_cast<size_t>(np)));
    return dy;
  };
  VectorXd yu0(np + nj);
  yu0 << y0, u0;
  MatrixXd ab = MatrixXd::Zero(np + nj, np + nj);
  ab.topRows(np) = central_differences(plant_rhs, yu0, kIncrement);
  const MatrixXd hold = (ab * h).exp();
  const MatrixXd phi = hold.topLeftCorner(np, np);
  const MatrixXd gamma = hold.topRightCorner(np, nj);

  const int n = at.size();
  const auto tick = [&](const VectorXd& z) {
    const VectorXd y = z.head(np);
    std::vector<double> xc(z.data() + np, z.data() + np + at.law);
    const JointVector held = z.segment(at.held(), nj);
    PlantState ps = plant.unpack(y_span(y));
    if (plant.reduced_order()) ps.dq = plant.motor_speed(y_span(y), held);
    Measurement m = plant.measurement(kAnalysisTime_s, ps);
    if (at.previous_q) m.dq_rad_per_s = (ps.q - z.segment(at.previous(), nj)) / h;
    const ControlOutput out = law.compute(m, xc);
    if (!out.ok) no_loop_solution();
    law.advance_state(m, xc, out.torque_N_m, h);
    // The delay line: the oldest torque is applied now, the new one queues;
    // an input torque adds to it at the plant.
    const JointVector applied = at.delay > 0 ? JointVector(z.segment(at.delayed(0), nj)) : out.torque_N_m;
    const JointVector at_plant = applied + input.added(z, n);
    VectorXd next(z.size());
    next.head(np) = y0 + phi * (y - y0) + gamma * (at_plant - u0);
    for (int i = 0; i < at.law; ++i) next(np + i) = xc[static_cast<size_t>(i)];
    next.segment(at.held(), nj) = at_plant;
    for (int k = 0; k + 1 < at.delay; ++k) next.segment(at.delayed(k), nj) = z.segment(at.delayed(k + 1), nj);
    if (at.delay > 0) next.segment(at.delayed(at.delay - 1), nj) = out.torque_N_m;
    if (at.previous_q) next.segment(at.previous(), nj) = m.q_rad;
    if (input.on()) next(n) = applied(input.joint);
    return next;
  };
  VectorXd za = VectorXd::Zero(n + (input.on() ? 1 : 0));
  za.head(n) = z0;
  model.equilibrium_residual = (tick(za).head(n) - z0).norm();
  const MatrixXd jac = central_differences(tick, za, kIncrement);

  add_per_joint(model.state_names, "held G", "N m", nj);
  for (int k = 0; k < at.delay; ++k) {
    for (int j = 1; j <= nj; ++j) {
      model.state_names.push_back("G" + std::to_string(j) + " due in " + std::to_string(k + 1) + " ticks (N m)");
    }
  }
  if (at.previous_q) add_per_joint(model.state_names, "previous q", "rad", nj);
  return jac;
}

}  // namespace

std::vector<Pole> poles_of(const MatrixXd& matrix, bool sampled, double tick_s) {
  const Eigen::ComplexEigenSolver<MatrixXd> eigen(matrix);
  if (eigen.info() != Eigen::Success) {
    throw ValidationError("matrix", std::to_string(matrix.rows()) + " states", "its eigenvalues did not converge");
  }
  const Eigen::VectorXcd& values = eigen.eigenvalues();
  const Eigen::MatrixXcd& vectors = eigen.eigenvectors();
  const auto n = values.size();
  // Participation factors need the left eigenvectors (rows of V^-1); a
  // defective matrix (a delay line's Jordan block) has no inverse, and then
  // the right eigenvector's squared moduli stand in.
  const Eigen::FullPivLU<Eigen::MatrixXcd> lu(vectors);
  const bool invertible = lu.isInvertible() && lu.rcond() > 1e-12;
  const Eigen::MatrixXcd left = invertible ? Eigen::MatrixXcd(lu.inverse()) : Eigen::MatrixXcd();

  std::vector<Pole> poles;
  for (Eigen::Index j = 0; j < n; ++j) {
    // Real eigenvalues come out of the complex solver with round-off
    // imaginary parts (1e-14 of a 1e6 1/s pole): make them real.
    std::complex<double> value = values(j);
    if (std::abs(value.imag()) <= 1e-12 * std::abs(value)) value = {value.real(), 0.0};
    Pole p;
    if (sampled) {
      p.z = value;
      p.stable = std::abs(p.z) < 1;
      p.at_origin = std::abs(p.z) == 0;
      p.s = p.at_origin ? std::complex<double>(0, 0) : std::log(p.z) / tick_s;
    } else {
      p.s = value;
      p.stable = p.s.real() < 0;
    }
    const double magnitude = std::abs(p.s);
    p.frequency_Hz = magnitude / (2 * kPi);
    p.damping_ratio = magnitude > 0 ? -p.s.real() / magnitude : 1.0;
    std::vector<double> shares(static_cast<size_t>(n));
    for (Eigen::Index i = 0; i < n; ++i) {
      shares[static_cast<size_t>(i)] = invertible ? std::abs(vectors(i, j) * left(j, i)) : std::norm(vectors(i, j));
    }
    const double total = std::accumulate(shares.begin(), shares.end(), 0.0);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double share = total > 0 ? shares[static_cast<size_t>(i)] / total : 0;
      if (share >= kNamedShare) p.dominant_states.push_back({static_cast<int>(i), share});
    }
    std::sort(p.dominant_states.begin(), p.dominant_states.end(),
              [](const StateShare& a, const StateShare& b) { return a.share > b.share; });
    poles.push_back(std::move(p));
  }
  const auto measure = [sampled](const Pole& p) { return sampled ? std::abs(p.z) : p.s.real(); };
  // A conjugate pair's measures differ in the last bits: rounded to 40 bits
  // of mantissa (about 1e-12 relative) they tie, and the pole with the
  // positive imaginary part comes first.
  const auto key = [&](const Pole& p) {
    const double m = measure(p);
    if (m == 0 || !std::isfinite(m)) return m;
    int exponent = 0;
    (void)std::frexp(m, &exponent);
    const double quantum = std::ldexp(1.0, exponent - 40);
    return std::round(m / quantum) * quantum;
  };
  std::stable_sort(poles.begin(), poles.end(), [&](const Pole& a, const Pole& b) {
    if (key(a) != key(b)) return key(a) > key(b);
    return a.s.imag() > b.s.imag();
  });
  return poles;
}

namespace {

/// The closed loop's model (without its poles) and the Jacobian of its map,
/// augmented with the input and output of `input`'s joint when it has one.
struct Linearized {
  LinearModel model;
  MatrixXd augmented;
};

Linearized linearize(const ValidatedScenario& validated, size_t law_index, const LinearizationPoint& point,
                     Augmentation input) {
  const Scenario& scenario = *validated;
  check_law_index(scenario, law_index);
  const int joints = static_cast<int>(scenario.robot.joints.size());
  if (input.on() && (input.joint < 0 || input.joint >= joints)) {
    throw ValidationError("joint", std::to_string(input.joint + 1), "must be 1 to " + std::to_string(joints));
  }
  input.joints = joints;
  const AnalysedLaw a = analysed_law(scenario, law_index, point);
  const FlexibleJointPlant& plant = a.prepared.plant;
  Linearized out;
  LinearModel& model = out.model;
  model.law_label = a.prepared.label;
  model.pose_rad = a.pose;
  model.sampled = scenario.timing.mode == TimingMode::sampled;
  model.tick_s = model.sampled ? 1.0 / scenario.timing.rate_Hz : 0.0;
  model.state_names = plant_state_names(plant.reduced_order(), joints);
  const auto law_names = law_state_names(a.prepared.law.kind, a.controller->state_size(), joints);
  model.state_names.insert(model.state_names.end(), law_names.begin(), law_names.end());
  out.augmented = model.sampled ? linearize_sampled(scenario, a, model, input) : linearize_continuous(a, model, input);
  if (!out.augmented.allFinite()) no_loop_solution();
  const auto n = static_cast<Eigen::Index>(model.state_names.size());
  model.matrix = out.augmented.topLeftCorner(n, n);
  return out;
}

void describe(const Scenario& scenario, LinearModel& model) {
  model.poles = poles_of(model.matrix, model.sampled, model.tick_s);
  model.stable = std::all_of(model.poles.begin(), model.poles.end(), [](const Pole& p) { return p.stable; });
  model.stability_measure = model.poles.empty() ? 0.0
                            : model.sampled     ? std::abs(model.poles.front().z)
                                                : model.poles.front().s.real();
  const bool coulomb = simulates_coulomb_friction(scenario);
  model.modelling.push_back(coulomb ? "Coulomb friction left out, in the plant and in the law's model: at rest it "
                                      "has no derivative (the small-signal model of motors that slip)"
                                    : "no Coulomb friction (the scenario's choice)");
  if (model.sampled) {
    model.modelling.push_back("zero-order hold: the plant linearised at the pose and discretised exactly over a "
                              "tick (matrix exponential)");
  }
  if (scenario.measurement.encoder_resolution_rad > 0) model.modelling.push_back("encoder quantisation left out");
}

}  // namespace

LinearModel linearize_law(const ValidatedScenario& scenario, size_t law_index, const LinearizationPoint& point) {
  Linearized l = linearize(scenario, law_index, point, Augmentation{});
  describe(scenario, l.model);
  return std::move(l.model);
}

LinearModel linearize_law(const Scenario& scenario, size_t law_index, const LinearizationPoint& point) {
  return linearize_law(ValidatedScenario(scenario), law_index, point);
}

TorqueLoop linearize_torque_loop(const ValidatedScenario& scenario, size_t law_index, int joint,
                                 const LinearizationPoint& point) {
  Linearized l = linearize(scenario, law_index, point, Augmentation{joint});
  const auto n = l.model.matrix.rows();
  TorqueLoop loop;
  loop.joint = joint;
  loop.input = l.augmented.block(0, n, n, 1);
  loop.output = l.augmented.block(n, 0, 1, n);
  loop.feedthrough = l.augmented(n, n);
  describe(scenario, l.model);
  loop.model = std::move(l.model);
  return loop;
}

TorqueLoop linearize_torque_loop(const Scenario& scenario, size_t law_index, int joint,
                                 const LinearizationPoint& point) {
  return linearize_torque_loop(ValidatedScenario(scenario), law_index, joint, point);
}

double linear_stability_measure(const ValidatedScenario& scenario, size_t law_index, const LinearizationPoint& point) {
  const Linearized l = linearize(scenario, law_index, point, Augmentation{});
  const Eigen::EigenSolver<MatrixXd> eigen(l.model.matrix, false);
  if (eigen.info() != Eigen::Success) {
    throw ValidationError("matrix", std::to_string(l.model.matrix.rows()) + " states", "its eigenvalues did not converge");
  }
  double worst = -std::numeric_limits<double>::infinity();
  for (const auto& v : eigen.eigenvalues()) worst = std::max(worst, l.model.sampled ? std::abs(v) : v.real());
  return worst;
}

double linear_stability_measure(const Scenario& scenario, size_t law_index, const LinearizationPoint& point) {
  return linear_stability_measure(ValidatedScenario(scenario), law_index, point);
}

bool linearly_stable(const ValidatedScenario& scenario, size_t law_index, const LinearizationPoint& point) {
  try {
    const double measure = linear_stability_measure(scenario, law_index, point);
    return scenario->timing.mode == TimingMode::sampled ? measure < 1 : measure < 0;
  } catch (const ValidationError&) {
    return false;
  }
}

bool linearly_stable(const Scenario& scenario, size_t law_index, const LinearizationPoint& point) {
  try {
    return linearly_stable(ValidatedScenario(scenario), law_index, point);
  } catch (const ValidationError&) {
    return false;
  }
}

bool simulates_coulomb_friction(const Scenario& scenario) {
  return scenario.plant.dry_friction && std::any_of(scenario.robot.joints.begin(), scenario.robot.joints.end(),
                                                    [](const JointParameters& j) { return j.dry_friction_N_m > 0; });
}

}  // namespace flextune
