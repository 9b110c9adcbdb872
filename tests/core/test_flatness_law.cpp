// De Luca's flatness-based feedforward (flatness_controller.hpp) and the
// rigid inverse dynamics' time derivatives it needs, against known answers:
// finite differences of the torque along the move, exact tracking on an exact
// model, and the same linearised loop as feedforward + PD at rest.
#include <gtest/gtest.h>

#include <algorithm>

#include "flextune/flatness_controller.hpp"
#include "flextune/linearization.hpp"
#include "flextune/rigid_torque_derivatives.hpp"
#include "flextune/simulation.hpp"
#include "paper_robot.hpp"

namespace flextune {
namespace {

double max_tip_error_m(const LawResult& r) { return std::max(r.metrics.max_abs_ex_m, r.metrics.max_abs_ey_m); }

PointToPointMove paper_move(MoveProfile profile) {
  return PointToPointMove(test::paper_start(), test::paper_goal(), {test::kVmax1, test::kVmax2},
                          {test::kAmax1, test::kAmax2}, 0.0, 0.0, profile);
}

TEST(RigidTorqueDerivatives, AreTheTimeDerivativesOfTheInverseDynamics) {
  const InertialConstants inertia = inertial_constants(test::paper_robot_parameters());
  const PointToPointMove move = paper_move(MoveProfile::septic);
  const double h = 1e-5;
  for (int i = 1; i < 40; ++i) {
    const double t = move.duration_s() * i / 40.0;
    const auto g = rigid_torque_derivatives(inertia, move.at(t));
    const auto gp = rigid_torque_derivatives(inertia, move.at(t + h));
    const auto gm = rigid_torque_derivatives(inertia, move.at(t - h));
    // G itself is A ddq + c.
    const JointReference r = move.at(t);
    EXPECT_LT((g.torque_N_m - mass_matrix(inertia, r.q_rad(1)) * r.ddq_rad_per_s2 -
               coriolis_torque(inertia, r.q_rad(1), r.dq_rad_per_s))
                  .norm(),
              1e-12);
    // Central differences: truncation h^2 |G'''| / 6 ~ 1e-7 N m/s here.
    EXPECT_LT(((gp.torque_N_m - gm.torque_N_m) / (2 * h) - g.rate_N_m_per_s).norm(), 1e-5 * (1 + g.rate_N_m_per_s.norm()));
    EXPECT_LT(((gp.rate_N_m_per_s - gm.rate_N_m_per_s) / (2 * h) - g.second_rate_N_m_per_s2).norm(),
              1e-5 * (1 + g.second_rate_N_m_per_s2.norm()));
  }
}

Scenario flatness_scenario(MoveProfile profile) {
  Scenario s = test::paper_scenario(LawKind::flatness, 0.103);
  s.move.profile = profile;
  s.plant.dry_friction = false;
  s.timing.mode = TimingMode::continuous;
  LawSettings ff;
  ff.kind = LawKind::feedforward_pd;
  ff.tr5_s = 0.103;
  s.laws.push_back(ff);
  return s;
}

TEST(FlatnessLaw, TracksExactlyOnAnExactModelWithTheSepticMove) {
  const Scenario s = flatness_scenario(MoveProfile::septic);
  const LawResult flat = simulate_law(s, 0, {false, {}});
  const LawResult ff = simulate_law(s, 1, {false, {}});
  ASSERT_EQ(flat.status, RunStatus::ok);
  ASSERT_EQ(ff.status, RunStatus::ok);
  // Feedforward + PD lags by 0.24 mm; the flatness law follows to 17 nm
  // (run: flextune simulate on this scenario). That floor is the series cut:
  // the septic's snap jumps to 840 / T^4 at the start, so the term
  // tau^2 Ge'' / k of the deflection reference steps by 7.5e-8 rad on joint
  // 2 (tau = xi2 / k2 = 1.08 ms), 20 nm at the tip, where the true deflection
  // is continuous.
  EXPECT_LT(max_tip_error_m(flat), 3e-8);
  EXPECT_GT(max_tip_error_m(ff), 1e-4);
  EXPECT_LT(flat.metrics.final_tip_error_m, 1e-12);
}

TEST(FlatnessLaw, TheQuinticsJerkJumpCostsMicrometres) {
  // The quintic's jerk jumps at both ends, so Ge' and the motor reference's
  // speed jump: about 2 um of tracking error instead of 17 nm.
  const LawResult quintic = simulate_law(flatness_scenario(MoveProfile::quintic), 0, {false, {}});
  const LawResult septic = simulate_law(flatness_scenario(MoveProfile::septic), 0, {false, {}});
  ASSERT_EQ(quintic.status, RunStatus::ok);
  EXPECT_GT(max_tip_error_m(quintic), 1e-6);
  EXPECT_LT(max_tip_error_m(quintic), 1e-5);
  EXPECT_GT(max_tip_error_m(quintic), 50 * max_tip_error_m(septic));
}

TEST(FlatnessLaw, MotorInertiaTermNeedsTheFourthDerivativeAndMakesTheFullOrderPlantExact) {
  Scenario s = flatness_scenario(MoveProfile::septic);
  s.plant.motor_inertia_kg_m2 = Vec2::Constant(0.05);
  s.laws[1] = s.laws[0];
  s.laws[0].parameters["motor_inertia_kg_m2"] = 0.05;
  s.laws[0].label = "knows Jm";
  s.laws[1].label = "assumes Jm = 0";
  const LawResult known = simulate_law(s, 0, {false, {}});
  const LawResult unknown = simulate_law(s, 1, {false, {}});
  ASSERT_EQ(known.status, RunStatus::ok);
  ASSERT_EQ(unknown.status, RunStatus::ok);
  // Measured: 13 nm with Jm^ = Jm, 50 um with Jm^ = 0.
  EXPECT_LT(max_tip_error_m(known), 3e-8);
  EXPECT_GT(max_tip_error_m(unknown), 1e-5);
}

TEST(FlatnessLaw, MotorReferenceIsTheLinkReferencePlusTheStaticDeflectionAtRestAndMidMove) {
  const RobotParameters robot = test::paper_robot_parameters();
  const ControllerModel model = make_controller_model(RobotModel(robot), {});
  const PointToPointMove move = paper_move(MoveProfile::septic);
  const FlatnessController law(model, TorqueGains{Vec2::Zero(), Vec2::Zero()}, move, 0.0);
  // At rest: no torque, no deflection.
  const FlatnessReference rest = law.reference_at(-1);
  EXPECT_LT((rest.motor_rad - test::paper_start()).norm(), 1e-15);
  EXPECT_EQ(rest.torque_N_m.norm(), 0.0);
  // Mid-move, xi^ d_d' + k^ d_d = Ge_d holds exactly (the pair is consistent).
  const double t = 0.3 * move.duration_s();
  const FlatnessReference ref = law.reference_at(t);
  const JointReference r = move.at(t);
  const Vec2 d = ref.motor_rad - r.q_rad, dd = ref.motor_rad_per_s - r.dq_rad_per_s;
  const Vec2 ge = rigid_torque_derivatives(model.two_link_inertia(), r).torque_N_m;
  EXPECT_LT((model.damping.cwiseProduct(dd) + model.stiffness.cwiseProduct(d) - ge).norm(), 1e-10 * ge.norm());
}

TEST(FlatnessLaw, LinearisedAtRestItIsFeedforwardPlusPd) {
  // At rest the feedforward is zero and both laws are the same motor PD.
  Scenario s = flatness_scenario(MoveProfile::septic);
  const LinearModel flat = linearize_law(s, 0);
  const LinearModel ff = linearize_law(s, 1);
  ASSERT_EQ(flat.matrix.rows(), ff.matrix.rows());
  EXPECT_LT((flat.matrix - ff.matrix).norm(), 1e-9 * ff.matrix.norm());
  EXPECT_EQ(flat.stable, ff.stable);
}

}  // namespace
}  // namespace flextune
