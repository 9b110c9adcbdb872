// The law registry and the laws beyond the paper (issue 16): the registry's
// consistency, every registered law on the paper's move with both timings,
// and each new law against a known answer.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <set>
#include <utility>
#include <string>

#include "flextune/errors.hpp"
#include "flextune/gains.hpp"
#include "flextune/input_shaper.hpp"
#include "flextune/modal.hpp"
#include "flextune/notch_filter.hpp"
#include "flextune/prepared_law.hpp"
#include "flextune/law_registry.hpp"
#include "flextune/linearization.hpp"
#include "flextune/scenario.hpp"
#include "flextune/simulation.hpp"
#include "paper_robot.hpp"

namespace flextune {
namespace {

double max_tip_error(const LawResult& r) { return std::max(r.metrics.max_abs_ex_m, r.metrics.max_abs_ey_m); }

using test::paper_move;

TEST(LawRegistry, NamesKindsAndParametersAreConsistent) {
  std::set<std::string> names, labels;
  for (size_t i = 0; i < kLawRegistry.size(); ++i) {
    const LawDescriptor& law = kLawRegistry[i];
    EXPECT_EQ(static_cast<size_t>(law.kind), i);
    EXPECT_TRUE(names.insert(std::string(law.name)).second) << law.name;
    EXPECT_TRUE(labels.insert(std::string(law.label)).second) << law.label;
    EXPECT_EQ(find_law(law.name), &law);
    EXPECT_EQ(std::string(law_name(law.kind)), law.name);
    EXPECT_FALSE(law.summary.empty());
    EXPECT_FALSE(law.source.empty());
    std::set<std::string> parameters;
    for (const auto& p : law.parameters) {
      EXPECT_TRUE(parameters.insert(std::string(p.name)).second) << p.name;
      EXPECT_LE(p.min, p.default_value) << p.name;
      EXPECT_LE(p.default_value, p.max) << p.name;
      EXPECT_FALSE(p.description.empty()) << p.name;
    }
  }
  EXPECT_EQ(find_law("no_such_law"), nullptr);
}

/// Sampled control needs a plant each law's class is stable on (DESIGN.md
/// 6.2): with Jm = 0 a law feeding the motor speed back with a gain above
/// xi + Fv is unstable at any rate (rigid, feedforward + PD, torque
/// feedback at their usual gains), and MBC's spring model assumes Jm = 0.
/// A law added to the registry must say here where it runs.
double sampled_motor_inertia_kg_m2(LawKind kind) {
  switch (kind) {
    case LawKind::mbc:
    case LawKind::composite: return 0;
    case LawKind::rigid:
    case LawKind::feedforward_pd:
    case LawKind::torque_feedback:
    case LawKind::flatness: return 0.05;
  }
  return -1;
}

TEST(LawRegistry, EveryLawSettlesOnThePaperMoveWithBothTimings) {
  for (const auto& law : kLawRegistry) {
    for (const TimingMode mode : {TimingMode::continuous, TimingMode::sampled}) {
      // Computed-torque gains rigid control settles with on either plant.
      Scenario s = test::paper_scenario(law.kind, law.gain_rule == GainRule::computed_torque ? 0.05 : 0.103);
      s.plant.dry_friction = false;
      s.timing.mode = mode;
      if (mode == TimingMode::sampled) {
        const double jm = sampled_motor_inertia_kg_m2(law.kind);
        ASSERT_GE(jm, 0) << law.name << ": say in sampled_motor_inertia_kg_m2 where it runs sampled";
        s.plant.motor_inertia_kg_m2 = Vec2::Constant(jm);
      }
      const LawResult r = simulate_law(s, 0, {false, {}});
      ASSERT_EQ(r.status, RunStatus::ok) << law.name << " " << r.diverged_reason;
      // Settled at the goal: the paper's 1 um band at the tip.
      EXPECT_LT(r.metrics.final_tip_error_m, 1e-6) << law.name;
      EXPECT_EQ(r.label, law.name);
    }
  }
}

TEST(LawRegistry, ParametersAreValidatedByName) {
  Scenario s = test::paper_scenario(LawKind::composite, 0.0143);
  s.laws[0].parameters["no_such_parameter"] = 1;
  s.laws.push_back(s.laws[0]);
  s.laws[1].parameters = {{"deflection_damping_ratio", -1}};
  LawSettings mbc;
  mbc.kind = LawKind::mbc;
  mbc.tr5_s = 0.0143;
  mbc.parameters["torque_gain"] = 2;
  s.laws.push_back(mbc);
  LawSettings noisy;
  noisy.kind = LawKind::torque_feedback;
  noisy.tr5_s = 0.103;
  noisy.parameters["torque_noise_N_m"] = 0.1;
  s.laws.push_back(noisy);
  s.timing.mode = TimingMode::continuous;
  try {
    validate_scenario(s);
    FAIL() << "accepted";
  } catch (const ValidationError& e) {
    std::map<std::string, std::string> by_field;
    for (const auto& issue : e.issues()) by_field[issue.field] = issue.value + " " + issue.limit;
    ASSERT_EQ(by_field.size(), 4u);
    EXPECT_NE(by_field["laws[0].parameters.no_such_parameter"].find("it has: deflection_damping_ratio"),
              std::string::npos);
    EXPECT_NE(by_field["laws[1].parameters.deflection_damping_ratio"].find("-1"), std::string::npos);
    EXPECT_NE(by_field["laws[2].parameters.torque_gain"].find("(it has none)"), std::string::npos);
    EXPECT_NE(by_field["laws[3].parameters.torque_noise_N_m"].find("timing.mode = sampled"), std::string::npos);
  }
  s.timing.mode = TimingMode::sampled;
  s.laws = {noisy};
  EXPECT_NO_THROW(validate_scenario(s));
  EXPECT_EQ(resolve_law_parameters(s.laws[0]), (std::vector<double>{2.0, 0.1, 1.0}));  // defaults filled in
}

TEST(CompositeLaw, IsComputedTorqueOnTheLinkPlusDeflectionRateDamping) {
  const RobotModel robot(test::paper_robot_parameters());
  const ControllerModel model = make_controller_model(robot, {});
  const PointToPointMove move = paper_move();
  const Gains g = computed_torque_gains(0.05);
  const double lambda = 3;
  const auto law = make_controller(LawKind::composite, model, g, move, DeflectionRate::implicit, std::vector<double>{lambda});
  Measurement m{0.3, {1.9, -1.3}, {1.2, 0.4}};
  m.link_q_rad = {1.899, -1.302};
  m.link_dq_rad_per_s = {1.1, 0.45};
  const JointReference r = move.at(0.3);
  const Vec2 v = r.ddq_rad_per_s2 + g.kp.cwiseProduct(r.q_rad - m.link_q_rad) +
                 g.kd.cwiseProduct(r.dq_rad_per_s - m.link_dq_rad_per_s);
  const Vec2 expected = mass_matrix(model.two_link_inertia(), m.link_q_rad(1)) * v +
                        coriolis_torque(model.two_link_inertia(), m.link_q_rad(1), m.link_dq_rad_per_s) +
                        model.dry_friction.cwiseProduct(Vec2(1, 1)) + model.viscous_friction.cwiseProduct(m.dq_rad_per_s) -
                        lambda * model.damping.cwiseProduct(m.dq_rad_per_s - m.link_dq_rad_per_s);
  const ControlOutput out = law->compute(m, {});
  EXPECT_LT((out.torque_N_m - expected).norm(), 1e-9 * expected.norm());
  // The torque/speed Jacobian the Jm = 0 loop uses: Fv^ - Kv, without the Fs^ jump.
  const Mat2 expected_jacobian = Mat2(model.viscous_friction.asDiagonal()) - lambda * Mat2(model.damping.asDiagonal());
  EXPECT_LT((out.torque_speed_jacobian - expected_jacobian).norm(), 1e-12);
}

TEST(CompositeLaw, WithoutTheFastTermTracksExactlyWhenTheMotorHasNoInertia) {
  // With Jm = 0 the motor passes its torque (less friction) straight to the
  // link, so computed torque on the measured link angles is an exact
  // linearisation: the only error is the integrator's (as for exact MBC).
  Scenario s = test::paper_scenario(LawKind::composite, 0.0143);
  for (auto& j : s.robot.joints) j.dry_friction_N_m = 0;
  s.timing.mode = TimingMode::continuous;
  s.duration_s = 1.2;
  s.integrator.relative_tolerance = 1e-10;
  s.integrator.absolute_tolerance = 1e-12;
  s.laws[0].parameters["deflection_damping_ratio"] = 0;
  const LawResult exact = simulate_law(s, 0, {false, {}});
  ASSERT_EQ(exact.status, RunStatus::ok) << exact.diverged_reason;
  EXPECT_LT(max_tip_error(exact), 1e-8);
  // The fast term then only perturbs the exact loop: the error grows with lambda.
  s.laws[0].parameters["deflection_damping_ratio"] = 1;
  const LawResult damped = simulate_law(s, 0, {false, {}});
  ASSERT_EQ(damped.status, RunStatus::ok) << damped.diverged_reason;
  EXPECT_GT(max_tip_error(damped), 100 * max_tip_error(exact));
}

TEST(TorqueFeedbackLaw, IsTheTorqueLoopAroundAMotorPd) {
  const RobotModel robot(test::paper_robot_parameters());
  const ControllerModel model = make_controller_model(robot, {});
  const PointToPointMove move = paper_move();
  const Gains g{{4000, 900}, {180, 40}};
  const double kt = 4;
  const auto law = make_controller(LawKind::torque_feedback, model, g, move, DeflectionRate::implicit, std::vector<double>{kt, 0, 1});
  Measurement m{0.3, {1.9, -1.3}, {1.2, 0.4}};
  m.joint_torque_N_m = {35, -12};
  const JointReference r = move.at(0.3);
  const Vec2 tau_ff = mass_matrix(model.two_link_inertia(), r.q_rad(1)) * r.ddq_rad_per_s2 +
                      coriolis_torque(model.two_link_inertia(), r.q_rad(1), r.dq_rad_per_s);
  const Vec2 theta_d = r.q_rad + tau_ff.cwiseQuotient(model.stiffness);
  const Vec2 u = tau_ff + g.kp.cwiseProduct(theta_d - m.q_rad) + g.kd.cwiseProduct(r.dq_rad_per_s - m.dq_rad_per_s);
  const Vec2 sign_dqd{r.dq_rad_per_s(0) > 0 ? 1.0 : -1.0, r.dq_rad_per_s(1) > 0 ? 1.0 : -1.0};
  const Vec2 expected = u + kt * (u - m.joint_torque_N_m) + model.dry_friction.cwiseProduct(sign_dqd) +
                        model.viscous_friction.cwiseProduct(r.dq_rad_per_s);
  const ControlOutput out = law->compute(m, {});
  EXPECT_LT((out.torque_N_m - expected).norm(), 1e-9 * expected.norm());
  EXPECT_LT((out.torque_speed_jacobian + (1 + kt) * Mat2(g.kd.asDiagonal())).norm(), 1e-12);
}

TEST(TorqueFeedbackLaw, SensorNoiseIsStandardNormalOverManySeeds) {
  // 200 seeds x 500 ticks x 2 joints: mean 0 and variance 1 within a few
  // standard errors, no correlation between the joints or between ticks.
  const int seeds = 200, ticks = 500;
  double sum = 0, sum2 = 0, cross = 0, lag = 0;
  long n = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    double previous = 0;
    for (int k = 0; k < ticks; ++k) {
      const double t = k * 1e-4;
      const double a = sensor_noise(static_cast<std::uint64_t>(seed), t, 0);
      const double b = sensor_noise(static_cast<std::uint64_t>(seed), t, 1);
      sum += a + b;
      sum2 += a * a + b * b;
      cross += a * b;
      if (k > 0) lag += a * previous;
      previous = a;
      n += 2;
    }
  }
  const double mean = sum / double(n), variance = sum2 / double(n) - mean * mean;
  const double pairs = double(n) / 2;
  EXPECT_LT(std::abs(mean), 4 / std::sqrt(double(n)));
  EXPECT_LT(std::abs(variance - 1), 4 * std::sqrt(2.0 / double(n)));
  EXPECT_LT(std::abs(cross / pairs), 4 / std::sqrt(pairs));
  EXPECT_LT(std::abs(lag / (pairs - seeds)), 4 / std::sqrt(pairs - seeds));
  EXPECT_EQ(sensor_noise(7, 0.25, 1), sensor_noise(7, 0.25, 1));  // a pure function of its arguments
}

TEST(TorqueFeedbackLaw, TheSameSeedGivesTheSameRun) {
  Scenario s = test::paper_scenario(LawKind::torque_feedback, 0.103);
  s.duration_s = 1.0;
  s.plant.motor_inertia_kg_m2 = Vec2::Constant(0.05);  // see sampled_motor_inertia_kg_m2
  s.laws[0].parameters = {{"torque_noise_N_m", 0.5}, {"noise_seed", 11}};
  s.laws.push_back(s.laws[0]);
  s.laws.push_back(s.laws[0]);
  s.laws[2].parameters["noise_seed"] = 12;
  s.laws.push_back(s.laws[0]);
  s.laws[3].parameters = {};
  const SimulationResult r = simulate(s, {false, {}});
  for (const auto& law : r.laws) ASSERT_EQ(law.status, RunStatus::ok) << law.diverged_reason;
  EXPECT_EQ(r.laws[0].metrics.max_abs_ex_m, r.laws[1].metrics.max_abs_ex_m);
  EXPECT_EQ(r.laws[0].metrics.final_tip_error_m, r.laws[1].metrics.final_tip_error_m);
  EXPECT_NE(r.laws[0].metrics.final_tip_error_m, r.laws[2].metrics.final_tip_error_m);
  EXPECT_NE(r.laws[0].metrics.final_tip_error_m, r.laws[3].metrics.final_tip_error_m);  // the noise shows
}

// ---- input shaping ----

TEST(InputShaper, ZvAndZvdImpulsesForAGivenFrequencyAndDamping) {
  // Singer and Seering: w = 2 pi 20 rad/s, zeta = 0.1 -> K = exp(-0.1 pi / sqrt(0.99)) = 0.72925,
  // damped period 2 pi / (w sqrt(1 - zeta^2)) = 0.050252 s.
  const ShaperMode mode{2 * kPi * 20, 0.1};
  const double k = std::exp(-0.1 * kPi / std::sqrt(0.99)), td = 1 / (20 * std::sqrt(0.99));
  EXPECT_NEAR(k, 0.72925, 5e-6);
  const auto zv = design_shaper(ShaperKind::zv, mode);
  ASSERT_EQ(zv.size(), 2u);
  EXPECT_NEAR(zv[0].amplitude, 1 / (1 + k), 1e-15);
  EXPECT_NEAR(zv[1].amplitude, k / (1 + k), 1e-15);
  EXPECT_NEAR(zv[1].delay_s, td / 2, 1e-15);
  const auto zvd = design_shaper(ShaperKind::zvd, mode);
  ASSERT_EQ(zvd.size(), 3u);
  EXPECT_NEAR(zvd[1].amplitude, 2 * k / ((1 + k) * (1 + k)), 1e-15);
  EXPECT_NEAR(zvd[2].delay_s, td, 1e-15);
  // Zero residual vibration at the design frequency; ZVD also flat there.
  EXPECT_LT(residual_vibration(zv, mode), 1e-12);
  EXPECT_LT(residual_vibration(zvd, mode), 1e-12);
  const auto at = [&](const std::vector<ShaperImpulse>& s, double ratio) {
    return residual_vibration(s, {mode.frequency_rad_per_s * ratio, mode.damping_ratio});
  };
  const double slope_zvd = (at(zvd, 1.001) - at(zvd, 0.999)) / 0.002;
  EXPECT_LT(std::abs(slope_zvd), 1e-3);
  // Robustness: at a 20 % frequency error ZVD leaves less vibration than ZV.
  EXPECT_LT(at(zvd, 1.2), at(zv, 1.2));
  EXPECT_LT(at(zvd, 0.8), at(zv, 0.8));
  EXPECT_NEAR(residual_vibration({}, mode), 1.0, 0);  // an unshaped step: all the vibration
}

TEST(InputShaper, ExtraInsensitiveMeetsItsToleranceOverItsRange) {
  // EI: vibration about V at the design frequency and below V over a band
  // wider than ZVD's, for damping ratios up to those of this robot's model (0.06, 0.18 at q2 = 0).
  for (const double zeta : {0.0, 0.02, 0.1, 0.2}) {
    for (const double v : {0.02, 0.05, 0.1}) {
      const ShaperMode mode{2 * kPi * 30, zeta};
      const auto ei = design_shaper(ShaperKind::ei, mode, v);
      double sum = 0;
      for (const auto& i : ei) sum += i.amplitude;
      EXPECT_NEAR(sum, 1.0, 1e-12);
      EXPECT_NEAR(residual_vibration(ei, mode), v, 0.01) << zeta << " " << v;
      for (const double ratio : {0.9, 0.95, 1.05, 1.1}) {
        EXPECT_LE(residual_vibration(ei, {mode.frequency_rad_per_s * ratio, zeta}), v + 0.01) << ratio;
      }
    }
  }
}

TEST(InputShaper, TwoModesConvolveAndTheReferenceSumsShiftedMoves) {
  const auto a = design_shaper(ShaperKind::zv, {2 * kPi * 20, 0.05});
  const auto b = design_shaper(ShaperKind::zv, {2 * kPi * 80, 0.02});
  const auto both = convolve(a, b);
  ASSERT_EQ(both.size(), 4u);
  EXPECT_NEAR(shaper_delay_s(both), a[1].delay_s + b[1].delay_s, 1e-15);
  EXPECT_LT(residual_vibration(both, {2 * kPi * 20, 0.05}), 1e-12);
  EXPECT_LT(residual_vibration(both, {2 * kPi * 80, 0.02}), 1e-12);
  const PointToPointMove move = paper_move();
  const PointToPointMove shaped = move.shaped(both);
  EXPECT_NEAR(shaped.end_time_s(), move.end_time_s() + shaper_delay_s(both), 1e-15);
  for (const double t : {0.0, 0.1, 0.4, 0.83, 2.0}) {
    Vec2 q = Vec2::Zero();
    for (const auto& i : both) q += i.amplitude * move.at(t - i.delay_s).q_rad;
    EXPECT_LT((shaped.at(t).q_rad - q).norm(), 1e-14) << t;
  }
  EXPECT_LT((shaped.at(shaped.end_time_s()).q_rad - move.goal()).norm(), 1e-14);
}

TEST(InputShaper, ModelModesAreThoseOfEquation4WithModalDamping) {
  // The robot file's measured modes at q2 = 0: 20.33 and 81.96 Hz, damping
  // ratios 0.0951 and 0.0218 (paper Table 1); the identified model gives
  // 20.66 and 91.1 Hz (test_modal.cpp), so the same frequencies here.
  const RobotModel robot(test::paper_robot_parameters());
  const ControllerModel model = make_controller_model(robot, {});
  const auto modes = model_modes(model, {0, 0});
  const ModalResult modal = natural_frequencies(model.two_link_inertia(), model.stiffness, 0);
  EXPECT_NEAR(modes[0].frequency_rad_per_s / (2 * kPi), modal.frequencies_Hz[0], 1e-12);
  EXPECT_NEAR(modes[1].frequency_rad_per_s / (2 * kPi), modal.frequencies_Hz[1], 1e-12);
  EXPECT_NEAR(modes[0].frequency_rad_per_s / (2 * kPi), 20.33, 0.02 * 20.33);
  std::cout << "model damping ratios at q2 = 0: " << modes[0].damping_ratio << ", " << modes[1].damping_ratio << "\n";
  for (const auto& m : modes) {
    EXPECT_GT(m.damping_ratio, 0.005);
    EXPECT_LT(m.damping_ratio, 0.2);
  }
}

TEST(InputShaper, ShapingAFastMoveCutsTheDeflection) {
  // On a 0.106 s move (limits 20 rad/s, 400 rad/s^2) feedforward + PD at the
  // paper's gains excites the 20 Hz mode; shaping the reference on the
  // model's modes lowers the peak deflection, ZVD more than ZV. (On the
  // paper's own 0.82 s move the quintic excites the modes little and the
  // shapers change the errors by under 1 %: docs/model.md section 4.)
  Scenario s = test::paper_scenario(LawKind::feedforward_pd, 0.103);
  s.plant.dry_friction = false;
  s.timing.mode = TimingMode::continuous;
  s.move.max_velocity_rad_per_s = {20, 20};
  s.move.max_acceleration_rad_per_s2 = {400, 400};
  s.laws.push_back(s.laws[0]);
  s.laws.push_back(s.laws[0]);
  s.laws[1].label = "zv";
  s.laws[1].input_shaper.kind = ShaperKind::zv;
  s.laws[2].label = "zvd";
  s.laws[2].input_shaper.kind = ShaperKind::zvd;
  const SimulationResult r = simulate(s, {false, {}});
  for (const auto& law : r.laws) ASSERT_EQ(law.status, RunStatus::ok) << law.label << " " << law.diverged_reason;
  const auto peak = [&](size_t i) { return r.laws[i].metrics.peak_deflection_rad.maxCoeff(); };
  std::cout << "peak deflection (mrad): unshaped " << 1e3 * peak(0) << ", zv " << 1e3 * peak(1) << ", zvd "
            << 1e3 * peak(2) << "\n";
  EXPECT_LT(peak(1), 0.9 * peak(0));
  EXPECT_LT(peak(2), 0.75 * peak(0));
  EXPECT_LT(peak(2), peak(1));
  for (const auto& law : r.laws) EXPECT_LT(law.metrics.final_tip_error_m, 1e-6) << law.label;
}

// ---- notch filter ----

/// A law whose torque is a sine of `f_Hz` on both joints, for driving the filter alone.
class SineTorque final : public Controller {
 public:
  explicit SineTorque(double f_Hz) : w_(2 * kPi * f_Hz) {}
  [[nodiscard]] LawKind kind() const override { return LawKind::rigid; }
  [[nodiscard]] int joint_count() const override { return 2; }
  [[nodiscard]] ControlOutput compute(const Measurement& m, std::span<const double>) const override {
    ControlOutput out(2);
    out.torque_N_m = Vec2::Constant(std::sin(w_ * m.t_s));
    return out;
  }

 private:
  double w_;
};

/// The torque that held the links before the start, issued for ever (N m).
class ConstantTorque final : public Controller {
 public:
  explicit ConstantTorque(Vec2 torque) : torque_(std::move(torque)) {}
  [[nodiscard]] LawKind kind() const override { return LawKind::rigid; }
  [[nodiscard]] int joint_count() const override { return 2; }
  [[nodiscard]] ControlOutput compute(const Measurement&, std::span<const double>) const override {
    ControlOutput out(2);
    out.torque_N_m = torque_;
    return out;
  }

 private:
  Vec2 torque_;
};

TEST(NotchFilter, StartsSettledOnTheTorqueThatHeldTheLinks) {
  // Gravity's holding torque passes the notch from the first instant, with
  // no transient: continuous (x1 = u / w^2, x2 = 0) and sampled (the
  // biquad's steady state); started on zero torque it rang (its state
  // moved at once).
  const Vec2 holding(23.9, -4.3);
  NotchSettings notch;
  notch.frequency_Hz = {20, 50};
  for (const double h : {1e-4, 0.0}) {
    const auto law = with_notch(std::make_unique<ConstantTorque>(holding), notch, h);
    std::vector<double> state(static_cast<size_t>(law->state_size()));
    law->start_state(state, holding);
    const std::vector<double> settled = state;
    Measurement m(2);
    double worst = 0;
    for (int k = 0; k < 100; ++k) {
      m.t_s = k * 1e-4;
      const ControlOutput out = law->compute(m, state);
      worst = std::max(worst, (out.torque_N_m - holding).cwiseAbs().maxCoeff());
      if (h > 0) {
        law->advance_state(m, state, out.torque_N_m, h);
      } else {
        std::vector<double> rate(state.size());
        law->state_derivative(m, state, out.torque_N_m, rate);
        for (const double r : rate) worst = std::max(worst, std::abs(r));  // at rest: no state moves
      }
    }
    EXPECT_LT(worst, 1e-12) << (h > 0 ? "sampled" : "continuous");
    for (size_t i = 0; i < state.size(); ++i) EXPECT_NEAR(state[i], settled[i], 1e-12);
    // The old start, on zero torque, is not at rest.
    std::vector<double> cold(state.size());
    law->initial_state(cold);
    const ControlOutput first = law->compute(m, cold);
    if (h > 0) {
      // y = b0 u + s1 with s1 = 0: short of u by (1 - b0) u.
      EXPECT_GT((first.torque_N_m - holding).cwiseAbs().maxCoeff(), 0.1);
    } else {
      std::vector<double> rate(cold.size());
      law->state_derivative(m, cold, first.torque_N_m, rate);
      EXPECT_GT(std::abs(rate[1]), 1.0);
    }
  }
}

TEST(NotchFilter, GainAtTheCentreIsTheDepthAndOneFarFromIt) {
  for (const double depth : {-6.0, -20.0, -40.0}) {
    EXPECT_NEAR(notch_gain(25, depth, 0.5, 25), std::pow(10.0, depth / 20), 1e-12);
    EXPECT_NEAR(notch_gain(25, depth, 0.5, 0), 1.0, 1e-12);
    EXPECT_NEAR(notch_gain(25, depth, 0.5, 1e6), 1.0, 1e-6);
    // Prewarped: the biquad keeps the centre gain exactly, even with the
    // centre at a fifth of the rate (200 Hz at 1 kHz, 2 kHz at 10 kHz).
    for (const auto& [f, h] : {std::pair{25.0, 1e-4}, std::pair{200.0, 1e-3}, std::pair{2000.0, 1e-4}}) {
      const BiquadCoefficients c = notch_biquad(f, depth, 0.5, h);
      EXPECT_NEAR(biquad_gain(c, f, h), std::pow(10.0, depth / 20), 1e-9) << f;
      EXPECT_NEAR(biquad_gain(c, 0, h), 1.0, 1e-12);
    }
  }
}

TEST(NotchFilter, AttenuatesASineAtItsCentreInBothTimings) {
  const double f = 30, depth = -20;
  NotchSettings notch;
  notch.frequency_Hz = {f, 0};  // joint 2 unfiltered
  notch.depth_dB = depth;
  // Sampled at 10 kHz: steady-state amplitude over the last 0.2 s of 2 s.
  {
    const double h = 1e-4;
    const auto law = with_notch(std::make_unique<SineTorque>(f), notch, h);
    std::vector<double> state(static_cast<size_t>(law->state_size()));
    law->initial_state(state);
    Vec2 peak = Vec2::Zero();
    for (int k = 0; k < 20000; ++k) {
      Measurement m(2);
      m.t_s = k * h;
      const ControlOutput out = law->compute(m, state);
      law->advance_state(m, state, out.torque_N_m, h);
      if (k >= 18000) peak = peak.cwiseMax(out.torque_N_m.cwiseAbs());
    }
    EXPECT_NEAR(peak(0), std::pow(10.0, depth / 20), 2e-3);
    EXPECT_NEAR(peak(1), 1.0, 1e-6);
  }
  // Continuous: the filter's state equations integrated by RK4 at 10 us.
  {
    const auto law = with_notch(std::make_unique<SineTorque>(f), notch, 0);
    const size_t n = static_cast<size_t>(law->state_size());
    std::vector<double> x(n);
    law->initial_state(x);
    const auto rate = [&](double t, const std::vector<double>& s) {
      Measurement m(2);
      m.t_s = t;
      std::vector<double> d(n);
      law->state_derivative(m, s, law->compute(m, s).torque_N_m, d);
      return d;
    };
    const double h = 1e-5;
    double peak = 0;
    for (int k = 0; k < 200000; ++k) {
      const double t = k * h;
      const auto k1 = rate(t, x);
      std::vector<double> y(n);
      for (size_t i = 0; i < n; ++i) y[i] = x[i] + h / 2 * k1[i];
      const auto k2 = rate(t + h / 2, y);
      for (size_t i = 0; i < n; ++i) y[i] = x[i] + h / 2 * k2[i];
      const auto k3 = rate(t + h / 2, y);
      for (size_t i = 0; i < n; ++i) y[i] = x[i] + h * k3[i];
      const auto k4 = rate(t + h, y);
      for (size_t i = 0; i < n; ++i) x[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
      Measurement m(2);
      m.t_s = t + h;
      if (k >= 180000) peak = std::max(peak, std::abs(law->compute(m, x).torque_N_m(0)));
    }
    EXPECT_NEAR(peak, std::pow(10.0, depth / 20), 2e-3);
  }
}

TEST(NotchFilter, ALawBehindANotchSettlesAndAgreesAcrossTimings) {
  // Rigid computed torque on a plant with motor inertia (where it runs
  // sampled too, see sampled_motor_inertia_kg_m2) behind a notch at either
  // mode of the model at the goal: it settles, and continuous and sampled
  // timing reach 1 um within a few ticks' worth of each other. (With Jm = 0,
  // MBC's torque/speed loop is algebraic and any filter in it diverges: see
  // docs/model.md section 4.)
  const RobotModel robot(test::paper_robot_parameters());
  const auto modes = model_modes(make_controller_model(robot, {}), test::paper_goal());
  for (const auto& mode : modes) {
    std::array<double, 2> reached{};
    for (const TimingMode timing : {TimingMode::continuous, TimingMode::sampled}) {
      Scenario s = test::paper_scenario(LawKind::rigid, 0.05);
      s.plant.dry_friction = false;
      s.plant.motor_inertia_kg_m2 = Vec2::Constant(0.05);
      s.timing.mode = timing;
      s.laws[0].notch.frequency_Hz = Vec2::Constant(mode.frequency_rad_per_s / (2 * kPi));
      const LawResult r = simulate_law(s, 0, {false, {}});
      ASSERT_EQ(r.status, RunStatus::ok) << r.diverged_reason;
      EXPECT_LT(r.metrics.final_tip_error_m, 1e-6);
      ASSERT_TRUE(r.metrics.time_to_goal_precision_s.has_value());
      reached[timing == TimingMode::sampled] = *r.metrics.time_to_goal_precision_s;
    }
    EXPECT_NEAR(reached[0], reached[1], 0.05) << mode.frequency_rad_per_s;
  }
  Scenario bad = test::paper_scenario(LawKind::mbc, 0.05);
  bad.laws[0].notch.frequency_Hz = {6000, 0};  // above half of 10 kHz
  bad.laws[0].notch.depth_dB = 3;
  try {
    validate_scenario(bad);
    FAIL() << "accepted";
  } catch (const ValidationError& e) {
    ASSERT_EQ(e.issues().size(), 2u);
    EXPECT_EQ(e.issues()[0].field, "laws[0].notch.frequency_Hz[0]");
    EXPECT_NE(e.issues()[0].limit.find("5000 Hz"), std::string::npos);
    EXPECT_EQ(e.issues()[1].field, "laws[0].notch.depth_dB");
  }
}

TEST(LawRegistry, EveryLawLinearisesAndTheLinearVerdictIsTheSimulations) {
  // At rest at the goal the linear model's stability must match what the
  // run does: every law settles on the reduced-order plant with continuous
  // timing, and the motor-speed-feedback laws diverge sampled with Jm = 0
  // (DESIGN.md 6.2) while MBC and the composite law settle.
  for (const auto& law : kLawRegistry) {
    for (const TimingMode mode : {TimingMode::continuous, TimingMode::sampled}) {
      Scenario s = test::paper_scenario(law.kind, law.gain_rule == GainRule::computed_torque ? 0.05 : 0.103);
      s.plant.dry_friction = false;
      s.timing.mode = mode;
      const LinearModel linear = linearize_law(s, 0);
      const LawResult run = simulate_law(s, 0, {false, {}});
      const bool settled = run.status == RunStatus::ok && run.metrics.final_tip_error_m < 1e-6;
      EXPECT_EQ(linear.stable, settled) << law.name << (mode == TimingMode::sampled ? " sampled" : " continuous")
                                        << ": largest " << linear.stability_measure;
      if (mode == TimingMode::continuous) {
        EXPECT_TRUE(linear.stable) << law.name;
      }
    }
  }
}

TEST(NotchFilter, AddsTwoStatesPerJointToTheLinearModel) {
  Scenario s = test::paper_scenario(LawKind::rigid, 0.05);
  s.plant.dry_friction = false;
  s.plant.motor_inertia_kg_m2 = Vec2::Constant(0.05);
  s.timing.mode = TimingMode::continuous;
  const LinearModel plain = linearize_law(s, 0);
  s.laws[0].notch.frequency_Hz = {22.8, 62.2};
  const LinearModel notched = linearize_law(s, 0);
  EXPECT_EQ(notched.matrix.rows(), plain.matrix.rows() + 4);
  EXPECT_EQ(notched.state_names.size(), plain.state_names.size() + 4);
  EXPECT_TRUE(plain.stable);
  // And its verdict is the run's: this loop settles behind the notch.
  EXPECT_TRUE(notched.stable);
  const LawResult run = simulate_law(s, 0, {false, {}});
  EXPECT_EQ(run.status, RunStatus::ok);
  EXPECT_LT(run.metrics.final_tip_error_m, 1e-6);
}

TEST(InputShaper, TunedAtTheGoalCancelsTheGoalsModesWhereTheStartsDoNot) {
  // The paper's move goes from q2 = -90 deg to -57.3 deg, and the modes move
  // with q2: a ZV shaper is exact only at the pose it is tuned at.
  Scenario s = test::paper_scenario(LawKind::feedforward_pd, 0.103);
  s.laws[0].input_shaper.kind = ShaperKind::zv;
  s.laws.push_back(s.laws[0]);
  s.laws[1].input_shaper.pose = ShaperPose::goal;
  const PreparedLaw at_start = prepare_law(s, 0);
  const PreparedLaw at_goal = prepare_law(s, 1);
  const auto goal_modes = model_modes(at_goal.model, test::paper_goal());
  const auto start_modes = model_modes(at_start.model, test::paper_start());
  EXPECT_EQ(shaper_tuning_pose(s.laws[1].input_shaper, at_goal.move), test::paper_goal());
  for (size_t m = 0; m < 2; ++m) {
    EXPECT_LT(residual_vibration(at_goal.move.shaper(), goal_modes[m]), 1e-12) << m;
    EXPECT_LT(residual_vibration(at_start.move.shaper(), start_modes[m]), 1e-12) << m;
    std::cout << "mode " << m + 1 << ": " << start_modes[m].frequency_rad_per_s / (2 * kPi) << " Hz at the start, "
              << goal_modes[m].frequency_rad_per_s / (2 * kPi) << " Hz at the goal; the start's ZV leaves V = "
              << residual_vibration(at_start.move.shaper(), goal_modes[m]) << " there\n";
  }
  // The start-tuned shaper leaves vibration at the goal's modes.
  EXPECT_GT(residual_vibration(at_start.move.shaper(), goal_modes[0]) +
                residual_vibration(at_start.move.shaper(), goal_modes[1]),
            0.05);
}

}  // namespace
}  // namespace flextune
