// The flexible-joint plant: energy balance, analytic Jacobian, and the
// rigid limit of very stiff joints.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "flextune/arm_model.hpp"
#include "flextune/cvode_integrator.hpp"
#include "flextune/errors.hpp"
#include "flextune/plant.hpp"
#include "paper_robot.hpp"
#include "planar_arms.hpp"

namespace flextune {
namespace {

RobotParameters frictionless_robot(double damping) {
  RobotParameters p = test::paper_robot_parameters();
  for (auto& j : p.joints) {
    j.dry_friction_N_m = 0;
    j.viscous_friction_N_m_s_per_rad = 0;
    j.damping_N_m_s_per_rad = damping;
  }
  return p;
}

PlantState deflected_state() {
  PlantState s;
  s.qe = {0.3, 0.7};
  s.dqe = {0.5, -1.0};
  s.q = s.qe + Vec2{2e-3, -5e-3};  // deflections: 0.25 J and 0.15 J of spring energy
  s.dq = {0.2, 0.4};               // ignored by the reduced order
  return s;
}

/// Energy E(t) and dissipated work W(t) = integral of the friction and
/// damping power, for a plant under constant torque integrated by CVODE.
struct EnergyHistory {
  std::vector<double> t, energy, dissipated;
  bool ok = true;
};

EnergyHistory integrate_energy(const FlexibleJointPlant& plant, const PlantState& s0, double t_end, int samples,
                               double rtol, double atol) {
  const int np = plant.state_size(), joints = plant.joint_count();
  const JointDrives& drives = plant.drives();
  const JointVector &xi = drives.damping_N_m_s_per_rad, &fv = drives.viscous_friction_N_m_s_per_rad,
                    &fs = drives.dry_friction_N_m;
  const double vs = plant.settings().dry_friction_velocity_scale_rad_per_s;
  const JointVector torque = JointVector::Zero(joints);
  auto motor_speed = [&](std::span<const double> y) {
    return plant.reduced_order() ? plant.motor_speed(y, torque)
                                 : JointVector(Eigen::Map<const Eigen::VectorXd>(y.data() + 3 * joints, joints));
  };
  OdeSystem system;
  system.size = np + 1;
  system.rhs = [&, np](double, std::span<const double> y, std::span<double> dydt) {
    const auto yp = y.first(static_cast<size_t>(np));
    plant.derivative(yp, torque, dydt.first(static_cast<size_t>(np)));
    // Dissipated power, written out here: xi (dq - dqe)^2 + Fv dq^2 + Fs sign(dq) dq,
    // with the full order's tanh regularisation of sign.
    const PlantState s = plant.unpack(yp);
    const JointVector dq = motor_speed(yp);
    double power = 0;
    for (int i = 0; i < joints; ++i) {
      const double slip = dq(i) - s.dqe(i);
      const double sign = plant.reduced_order() ? (dq(i) > 0 ? 1.0 : (dq(i) < 0 ? -1.0 : 0.0)) : std::tanh(dq(i) / vs);
      power += xi(i) * slip * slip + fv(i) * dq(i) * dq(i) + fs(i) * sign * dq(i);
    }
    dydt[static_cast<size_t>(np)] = power;
    return 0;
  };
  std::vector<double> y0(static_cast<size_t>(np + 1), 0.0);
  plant.pack(s0, y0);
  CvodeSettings settings;
  settings.relative_tolerance = rtol;
  settings.absolute_tolerance = atol;
  CvodeIntegrator ode(system, y0, 0.0, settings);
  EnergyHistory h;
  auto record = [&](std::span<const double> y) {
    const auto yp = y.first(static_cast<size_t>(np));
    PlantState s = plant.unpack(yp);
    s.dq = motor_speed(yp);
    h.t.push_back(ode.time());
    h.energy.push_back(plant.energy(s));
    h.dissipated.push_back(y[static_cast<size_t>(np)]);
  };
  record(ode.state());
  for (int k = 1; k <= samples; ++k) {
    const double t = t_end * k / samples;
    if (!ode.advance(t, t_end)) {
      h.ok = false;
      ADD_FAILURE() << ode.error();
      return h;
    }
    record(ode.state());
  }
  return h;
}

/// Largest |E(t) - E(0)| / E(0) of a history.
double relative_energy_drift(const EnergyHistory& h) {
  const double e0 = h.energy.front();
  double worst = 0;
  for (double e : h.energy) worst = std::max(worst, std::abs(e - e0));
  return worst / e0;
}

/// The energy balance of a dissipating plant: E(t) non-increasing, up to the
/// integration error (1e-9 of E0); E0 - E(t) = W(t), the decay equals the
/// integrated dissipated power (asked: within 1 %; achieved: 1e-6 of E0, the
/// integration error); and the dissipation really acted (E ends below E0 / 2).
void expect_energy_lost_at_the_dissipated_power(const EnergyHistory& h) {
  const double e0 = h.energy.front();
  for (size_t k = 1; k < h.energy.size(); ++k) {
    EXPECT_LE(h.energy[k], h.energy[k - 1] + 1e-9 * e0) << "t = " << h.t[k];
    const double lost = e0 - h.energy[k];
    EXPECT_NEAR(lost, h.dissipated[k], std::max(0.01 * lost, 1e-6 * e0)) << "t = " << h.t[k];
  }
  EXPECT_LT(h.energy.back(), 0.5 * e0);
}

TEST(Plant, EnergyOfTheStateByHand) {
  const RobotModel robot(test::paper_robot_parameters());
  PlantSettings settings;
  settings.motor_inertia_kg_m2 = {1e-3, 2e-3};
  const FlexibleJointPlant plant(robot, settings);
  const PlantState s = deflected_state();
  const Mat2 a = plant.arm().mass_matrix(s.qe);
  const double expected = 0.5 * s.dqe.dot(a * s.dqe) + 0.5 * (1e-3 * 0.04 + 2e-3 * 0.16) +
                          0.5 * (test::kK1 * 4e-6 + test::kK2 * 25e-6);
  EXPECT_NEAR(plant.energy(s), expected, 1e-12 * expected);
}

TEST(Plant, EnergyConservedWithoutFrictionDampingOrTorque) {
  // Full order, Jm > 0. Validation requires xi > 0, so xi = 1e-12 N m s/rad:
  // with deflection rates of at most ~100 rad/s it dissipates < 1e-12 J over
  // the run, far below the tolerance, and the balance below checks it anyway.
  const RobotModel robot(frictionless_robot(1e-12));
  PlantSettings settings;
  settings.motor_inertia_kg_m2 = {1e-3, 1e-3};  // motor-spring modes 1.8 kHz and 0.55 kHz
  const FlexibleJointPlant plant(robot, settings);
  ASSERT_FALSE(plant.reduced_order());
  const double t_end = 0.2;  // ~350 periods of the fastest mode
  const EnergyHistory tight = integrate_energy(plant, deflected_state(), t_end, 200, 1e-11, 1e-13);
  const EnergyHistory loose = integrate_energy(plant, deflected_state(), t_end, 200, 1e-9, 1e-11);
  ASSERT_TRUE(tight.ok && loose.ok);
  const double e0 = tight.energy.front();
  // BDF is not symplectic: it dissipates numerically, in proportion to its
  // local tolerance (measured: 1.1e-4 at rtol 1e-9, 2.2e-6 at 1e-11, 5e-8 at
  // 1e-13). So the test asks for a small drift at rtol 1e-11 (1e-5 relative;
  // a wrong sign or factor in any term of the model gives order-1 changes
  // within one period) and for a drift that vanishes with the tolerance (at
  // least 10x smaller for 100x tighter), which a modelling error would not.
  EXPECT_LT(relative_energy_drift(tight), 1e-5);
  EXPECT_GT(relative_energy_drift(loose) / relative_energy_drift(tight), 10.0) << relative_energy_drift(loose) << " " << relative_energy_drift(tight);
  EXPECT_LT(tight.dissipated.back(), 1e-9);  // xi = 1e-12 really is negligible
  // The motion is not trivial: energy moves between springs and bodies.
  EXPECT_GT(e0, 0.3);
}

TEST(Plant, EnergyDecaysAtTheDissipatedPowerFullOrder) {
  RobotParameters p = test::paper_robot_parameters();
  for (auto& j : p.joints) j.dry_friction_N_m = 0;  // xi and Fv only
  const RobotModel robot(p);
  PlantSettings settings;
  settings.motor_inertia_kg_m2 = {1e-3, 1e-3};
  const FlexibleJointPlant plant(robot, settings);
  const EnergyHistory h = integrate_energy(plant, deflected_state(), 0.1, 1000, 1e-10, 1e-12);
  ASSERT_TRUE(h.ok);
  expect_energy_lost_at_the_dissipated_power(h);
}

TEST(Plant, EnergyDecaysAtTheDissipatedPowerReducedOrderWithDryFriction) {
  // Jm = 0: with xi -> 0 the algebraic motor speed dz(r) / (xi + Fv) is
  // degenerate, so conservation cannot be tested; the balance can, here with
  // the paper's xi, Fv and Fs (the dead zone dissipates Fs |dq|).
  const RobotModel robot(test::paper_robot_parameters());
  const FlexibleJointPlant plant(robot, PlantSettings{});
  ASSERT_TRUE(plant.reduced_order());
  const EnergyHistory h = integrate_energy(plant, deflected_state(), 0.1, 1000, 1e-10, 1e-12);
  ASSERT_TRUE(h.ok);
  expect_energy_lost_at_the_dissipated_power(h);
}

TEST(Plant, DeadZoneSwitchingFunctions) {
  // g = (r1 - Fs1, r1 + Fs1, r2 - Fs2, r2 + Fs2), r = Gm - k (q - qe) + xi dqe:
  // the motor of joint i sticks exactly when g_2i <= 0 <= g_2i+1.
  const RobotModel robot(test::paper_robot_parameters());
  const FlexibleJointPlant plant(robot, PlantSettings{});
  const PlantState s = deflected_state();
  std::vector<double> y(6);
  plant.pack(s, y);
  const Vec2 gm{300.0, 61.0};
  std::vector<double> g(4);
  plant.dead_zone_switching(y, gm, g);
  const double r1 = 300.0 - test::kK1 * 2e-3 + test::kXi1 * 0.5;     // 79.256 N m: slipping forward
  const double r2 = 61.0 - test::kK2 * (-5e-3) + test::kXi2 * (-1.0);  // 108.327 N m
  EXPECT_NEAR(g[0], r1 - test::kFs1, 1e-9);
  EXPECT_NEAR(g[1], r1 + test::kFs1, 1e-9);
  EXPECT_NEAR(g[2], r2 - test::kFs2, 1e-9);
  EXPECT_NEAR(g[3], r2 + test::kFs2, 1e-9);
  // Consistency with the motor speed: dz(r, Fs) / (xi + Fv).
  const Vec2 dq = plant.motor_speed(y, gm);
  EXPECT_NEAR(dq(0), (r1 - test::kFs1) / (test::kXi1 + test::kFv1), 1e-12);
  EXPECT_NEAR(dq(1), (r2 - test::kFs2) / (test::kXi2 + test::kFv2), 1e-12);
  // Inside the dead zone on joint 1: the motor sticks.
  const Vec2 stuck{test::kK1 * 2e-3 - test::kXi1 * 0.5 + 1.0, gm(1)};  // r1 = 1 N m < Fs1
  plant.dead_zone_switching(y, stuck, g);
  EXPECT_LT(g[0], 0.0);
  EXPECT_GT(g[1], 0.0);
  EXPECT_EQ(plant.motor_speed(y, stuck)(0), 0.0);
}

// ---- Jacobian against central differences of the derivative ----

/// Largest entry error of the analytic Jacobian, relative to its row's largest entry.
double jacobian_error(const FlexibleJointPlant& plant, const std::vector<double>& y, const JointVector& torque) {
  const int n = plant.state_size();
  std::vector<double> jac(static_cast<size_t>(n * n));
  plant.jacobian(y, torque, jac);
  std::vector<double> fd(static_cast<size_t>(n * n));
  std::vector<double> yp = y, ym = y, fp(static_cast<size_t>(n)), fm(static_cast<size_t>(n));
  for (int c = 0; c < n; ++c) {
    const double h = 1e-7 * std::max(1.0, std::abs(y[static_cast<size_t>(c)]));
    yp = y;
    ym = y;
    yp[static_cast<size_t>(c)] += h;
    ym[static_cast<size_t>(c)] -= h;
    plant.derivative(yp, torque, fp);
    plant.derivative(ym, torque, fm);
    for (int r = 0; r < n; ++r) fd[static_cast<size_t>(r * n + c)] = (fp[static_cast<size_t>(r)] - fm[static_cast<size_t>(r)]) / (2 * h);
  }
  double worst = 0;
  for (int r = 0; r < n; ++r) {
    double row_scale = 1.0;
    for (int c = 0; c < n; ++c) row_scale = std::max(row_scale, std::abs(jac[static_cast<size_t>(r * n + c)]));
    for (int c = 0; c < n; ++c) {
      const size_t i = static_cast<size_t>(r * n + c);
      worst = std::max(worst, std::abs(jac[i] - fd[i]) / row_scale);
    }
  }
  return worst;
}

// Central differences with h = 1e-7: truncation ~h^2 (trig and quadratic
// terms) ~1e-14, round-off ~eps |f| / h relative to the row scale ~1e-8.
// 1e-6 relative to the row's largest entry separates that from any wrong
// term (a missing entry is an order-1 error in its row).
constexpr double kJacobianTolerance = 1e-6;

TEST(Plant, JacobianMatchesFiniteDifferencesFullOrder) {
  const RobotModel robot(test::paper_robot_parameters());
  PlantSettings settings;
  settings.motor_inertia_kg_m2 = {1e-3, 5e-4};
  const FlexibleJointPlant plant(robot, settings);
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> angle(-kPi, kPi), speed(-3, 3), deflection(-2e-3, 2e-3),
      torque(-50, 50), motor_speed(0.05, 2.0), coin(0, 1);
  for (int trial = 0; trial < 50; ++trial) {
    PlantState s;
    s.qe = {angle(rng), angle(rng)};
    s.dqe = {speed(rng), speed(rng)};
    s.q = s.qe + Vec2{deflection(rng), deflection(rng)};
    // |dq| >= 0.05 rad/s = 500 v_s: away from the tanh kink of the friction.
    s.dq = {motor_speed(rng) * (coin(rng) < 0.5 ? -1 : 1), motor_speed(rng) * (coin(rng) < 0.5 ? -1 : 1)};
    std::vector<double> y(8);
    plant.pack(s, y);
    const Vec2 gm{torque(rng), torque(rng)};
    EXPECT_LT(jacobian_error(plant, y, gm), kJacobianTolerance) << "trial " << trial;
  }
  // Inside the tanh layer (|dq| ~ v_s) the friction slope Fs / v_s dominates;
  // its curvature is resolved by h = 1e-7 * max(1, |y|) only because the step
  // is 1e-7 << v_s = 1e-4 rad/s: the test then checks the tanh derivative too.
  PlantState slow = deflected_state();
  slow.dq = {3e-5, -5e-5};
  std::vector<double> y(8);
  plant.pack(slow, y);
  EXPECT_LT(jacobian_error(plant, y, {10.0, -5.0}), 1e-5);  // measured 1.2e-7
}

TEST(Plant, JacobianMatchesFiniteDifferencesReducedOrder) {
  const RobotModel robot(test::paper_robot_parameters());
  const FlexibleJointPlant plant(robot, PlantSettings{});
  ASSERT_TRUE(plant.reduced_order());
  const Vec2 k = robot.stiffness(), xi = robot.damping(), fs = robot.dry_friction();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-kPi, kPi), speed(-3, 3), deflection(-2e-3, 2e-3),
      margin(2.0, 20.0), coin(0, 1), inside(-0.6, 0.6);
  // Which joints are outside the dead zone: both, neither, and each alone.
  const std::vector<std::pair<bool, bool>> cases{{true, true}, {false, false}, {true, false}, {false, true}};
  for (const auto& [out1, out2] : cases) {
    for (int trial = 0; trial < 20; ++trial) {
      PlantState s;
      s.qe = {angle(rng), angle(rng)};
      s.dqe = {speed(rng), speed(rng)};
      s.q = s.qe + Vec2{deflection(rng), deflection(rng)};
      std::vector<double> y(6);
      plant.pack(s, y);
      // Torque chosen so that r = Gm - k (q - qe) + xi dqe is either clearly
      // outside the dead zone (|r| >= Fs + 2 N m) or clearly inside
      // (|r| <= 0.6 Fs). A step h = 1e-7 moves r by at most k h = 0.012 N m.
      Vec2 r;
      const bool outside[2] = {out1, out2};
      for (int i = 0; i < 2; ++i) {
        r(i) = outside[i] ? (coin(rng) < 0.5 ? -1 : 1) * (fs(i) + margin(rng)) : inside(rng) * fs(i);
      }
      const Vec2 gm = r + k.cwiseProduct(s.q - s.qe) - xi.cwiseProduct(s.dqe);
      const Vec2 dq = plant.motor_speed(y, gm);
      for (int i = 0; i < 2; ++i) EXPECT_EQ(dq(i) == 0.0, !outside[i]);  // the case is what it claims
      EXPECT_LT(jacobian_error(plant, y, gm), kJacobianTolerance) << out1 << out2 << " trial " << trial;
    }
  }
}

// ---- Very stiff joints reproduce the rigid robot ----

/// The rigid robot (q = qe), written out here with an RK4 loop:
///   (A(q) + Jm) ddq + c(q, dq) + Fv dq + Fs sign(dq) = tau.
/// `sign_at_rest` gives the direction of the first motion (sign(0) is
/// otherwise ambiguous); `vs` > 0 uses tanh(dq / vs).
std::vector<Vec2> rigid_trajectory(const RobotParameters& p, const Vec2& jm, const Vec2& q0, const Vec2& tau,
                                   double t_end, int samples, int steps_per_sample, const Vec2& sign_at_rest,
                                   double vs) {
  using namespace test;
  const double alpha = kM1 * kLc1 * kLc1 + kI1 + kM2 * (kL1 * kL1 + kLc2 * kLc2) + kI2;
  const double beta = kM2 * kL1 * kLc2, delta = kM2 * kLc2 * kLc2 + kI2;
  const Vec2 fs{p.joints[0].dry_friction_N_m, p.joints[1].dry_friction_N_m};
  const Vec2 fv{p.joints[0].viscous_friction_N_m_s_per_rad, p.joints[1].viscous_friction_N_m_s_per_rad};
  using State = Eigen::Matrix<double, 4, 1>;
  auto f = [&](const State& x) {
    const double c2 = std::cos(x(1)), s2 = std::sin(x(1));
    Mat2 a;
    a << alpha + 2 * beta * c2 + jm(0), delta + beta * c2, delta + beta * c2, delta + jm(1);
    const double h = beta * s2;
    const Vec2 dq{x(2), x(3)};
    const Vec2 cor{-h * (2 * dq(0) * dq(1) + dq(1) * dq(1)), h * dq(0) * dq(0)};
    Vec2 friction;
    for (int i = 0; i < 2; ++i) {
      const double sign = vs > 0 ? std::tanh(dq(i) / vs) : (dq(i) != 0 ? (dq(i) > 0 ? 1.0 : -1.0) : sign_at_rest(i));
      friction(i) = fs(i) * sign + fv(i) * dq(i);
    }
    const Vec2 ddq = a.inverse() * (tau - cor - friction);
    State dx;
    dx << dq, ddq;
    return dx;
  };
  State x;
  x << q0, Vec2::Zero();
  std::vector<Vec2> out{q0};
  const double h = t_end / samples / steps_per_sample;
  for (int k = 0; k < samples; ++k) {
    for (int m = 0; m < steps_per_sample; ++m) {
      const State k1 = f(x), k2 = f(x + h / 2 * k1), k3 = f(x + h / 2 * k2), k4 = f(x + h * k3);
      x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    EXPECT_GT(x(2), 0.0);  // no reversal: the sign chosen at rest stays valid
    EXPECT_GT(x(3), 0.0);
    out.emplace_back(x(0), x(1));
  }
  return out;
}

/// Largest |qe(t) - q_rigid(t)| of the flexible plant with stiffness scaled
/// by `stiffness_scale` and damping by its square root (same damping ratio).
double stiff_vs_rigid_error(RobotParameters p, double stiffness_scale, const Vec2& jm, const std::vector<Vec2>& rigid,
                            const Vec2& q0, const Vec2& tau, double t_end) {
  for (auto& j : p.joints) {
    j.stiffness_N_m_per_rad *= stiffness_scale;
    j.damping_N_m_s_per_rad *= std::sqrt(stiffness_scale);
  }
  const RobotModel robot(p);
  PlantSettings settings;
  settings.motor_inertia_kg_m2 = jm;
  const FlexibleJointPlant plant(robot, settings);
  OdeSystem system;
  system.size = plant.state_size();
  system.rhs = [&](double, std::span<const double> y, std::span<double> dydt) {
    plant.derivative(y, tau, dydt);
    return 0;
  };
  system.jacobian = [&](double, std::span<const double> y, std::span<double> jac) {
    plant.jacobian(y, tau, jac);
    return 0;
  };
  std::vector<double> y0(static_cast<size_t>(plant.state_size()));
  plant.pack(plant.at_rest(q0), y0);
  CvodeSettings cs;
  cs.relative_tolerance = 1e-11;
  cs.absolute_tolerance = 1e-13;
  CvodeIntegrator ode(system, y0, 0.0, cs);
  const int samples = static_cast<int>(rigid.size()) - 1;
  double worst = 0;
  for (int k = 1; k <= samples; ++k) {
    const double t = t_end * k / samples;
    if (!ode.advance(t, t_end)) {
      ADD_FAILURE() << ode.error();
      return 1e300;
    }
    const PlantState s = plant.unpack(ode.state());
    worst = std::max(worst, (s.qe - rigid[static_cast<size_t>(k)]).norm());
  }
  return worst;
}

TEST(Plant, VeryStiffJointsReproduceTheRigidRobotReducedOrder) {
  // Open-loop constant torque from rest, the paper's friction included. The
  // torque, A(q0) (4, 8) rad/s^2 + Fs, starts both joints forward and keeps them
  // moving forward (checked in rigid_trajectory). The
  // stiffness is scaled by 6400 (not 1e4: validation caps k at 1e9 N m/rad and
  // k1 = 124743) and the damping by 80 to keep the damping ratio.
  const Vec2 q0{0.3, -1.2}, tau{16.0, 11.0};
  const double t_end = 0.15;
  const RobotParameters p = test::paper_robot_parameters();
  const std::vector<Vec2> rigid = rigid_trajectory(p, Vec2::Zero(), q0, tau, t_end, 150, 100, {1.0, 1.0}, 0.0);
  const double moved = (rigid.back() - q0).norm();
  ASSERT_GT(moved, 0.05);  // a real motion (rad)
  const double stiff = stiff_vs_rigid_error(p, 6400.0, Vec2::Zero(), rigid, q0, tau, t_end);
  const double soft = stiff_vs_rigid_error(p, 64.0, Vec2::Zero(), rigid, q0, tau, t_end);
  const double nominal = stiff_vs_rigid_error(p, 1.0, Vec2::Zero(), rigid, q0, tau, t_end);
  // The link lags the rigid motion by the deflection tau_e / k (largest on
  // joint 2: 11 / (6400 * 12062) = 1.4e-7 rad), plus a start-up transient of
  // the same order: measured 4.3e-8 rad; bounded by 3 x the joint-2 deflection.
  const double deflection_scale = tau(1) / (6400.0 * test::kK2);
  EXPECT_LT(stiff, 3 * deflection_scale) << "soft " << soft << " nominal " << nominal;
  // Convergence as 1/k: 100x stiffer gives 100x smaller error (measured 100.0;
  // 50..200 accepted).
  EXPECT_GT(soft / stiff, 50.0) << soft << " " << stiff;
  EXPECT_LT(soft / stiff, 200.0) << soft << " " << stiff;
  EXPECT_GT(nominal, 10 * soft);
}

TEST(Plant, VeryStiffJointsReproduceTheRigidRobotFullOrder) {
  // With Jm > 0 the rigid equivalent carries Jm on the diagonal. Dry friction
  // is left out here: the full order's tanh(dq / v_s) layer is crossed at
  // ddq = tau / Jm by the flexible motor but at tau / (A + Jm) by the rigid
  // robot, a friction impulse difference ~Fs v_s / ddq that leaves a
  // k-independent offset of ~2e-6 rad after 0.15 s (measured). Viscous
  // friction is kept.
  const Vec2 q0{0.3, -1.2}, tau{16.0, 11.0}, jm{0.02, 0.01};
  const double t_end = 0.15;
  RobotParameters p = test::paper_robot_parameters();
  for (auto& j : p.joints) j.dry_friction_N_m = 0;
  const double vs = PlantSettings{}.dry_friction_velocity_scale_rad_per_s;
  const std::vector<Vec2> rigid = rigid_trajectory(p, jm, q0, tau, t_end, 150, 100, {1.0, 1.0}, vs);
  const double moved = (rigid.back() - q0).norm();
  ASSERT_GT(moved, 0.05);
  const double stiff = stiff_vs_rigid_error(p, 6400.0, jm, rigid, q0, tau, t_end);
  const double soft = stiff_vs_rigid_error(p, 64.0, jm, rigid, q0, tau, t_end);
  // Measured 5.9e-8 rad and a ratio of 100.0 (see the reduced-order test).
  EXPECT_LT(stiff, 3 * tau(1) / (6400.0 * test::kK2)) << "soft " << soft;
  EXPECT_GT(soft / stiff, 50.0) << soft << " " << stiff;
  EXPECT_LT(soft / stiff, 200.0) << soft << " " << stiff;
}


// ---- Any arm: the plant on ArmModel (issue 14 point 5) ----

using test::paper_chain;
using test::three_link_arm;
using test::three_link_drives;

PlantState three_link_deflected_state() {
  PlantState s;
  s.qe = {0.3, 0.7, -0.9};
  s.dqe = {0.5, -1.0, 1.5};
  s.q = s.qe + JointVector{2e-3, -4e-3, 6e-3};
  s.dq = {0.2, 0.4, -0.6};
  return s;
}

TEST(PlantOfAnyArm, ThePapersArmAsAChainOfLinksIsTheSamePlant) {
  // The closed forms (TwoLinkPlanarArm, the default) and the general chain
  // (Cholesky of A, Christoffel symbols) must give one plant.
  const RobotModel robot(test::paper_robot_parameters());
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> angle(-kPi, kPi), speed(-3, 3), deflection(-2e-3, 2e-3), torque(-80, 80);
  for (const bool full_order : {false, true}) {
    PlantSettings settings;
    if (full_order) settings.motor_inertia_kg_m2 = {1e-3, 5e-4};
    const FlexibleJointPlant closed(robot, settings);
    const FlexibleJointPlant chain(paper_chain(), joint_drives(robot), settings);
    ASSERT_EQ(chain.state_size(), closed.state_size());
    const int n = closed.state_size();
    for (int trial = 0; trial < 30; ++trial) {
      PlantState s;
      s.qe = {angle(rng), angle(rng)};
      s.dqe = {speed(rng), speed(rng)};
      s.q = s.qe + JointVector{deflection(rng), deflection(rng)};
      s.dq = {speed(rng), speed(rng)};
      std::vector<double> y(static_cast<size_t>(n)), a(y.size()), b(y.size());
      closed.pack(s, y);
      const JointVector gm{torque(rng), torque(rng)};
      closed.derivative(y, gm, a);
      chain.derivative(y, gm, b);
      for (int i = 0; i < n; ++i) {
        EXPECT_NEAR(b[static_cast<size_t>(i)], a[static_cast<size_t>(i)], 1e-9 * std::max(1.0, std::abs(a[static_cast<size_t>(i)])))
            << "state " << i << ", trial " << trial << (full_order ? ", full order" : ", reduced order");
      }
      EXPECT_NEAR(chain.energy(s), closed.energy(s), 1e-12 * closed.energy(s));
    }
  }
}

TEST(PlantOfAnyArm, AThreeLinkArmConservesEnergyWithoutFrictionDampingOrTorque) {
  // As EnergyConservedWithoutFrictionDampingOrTorque, for three links: full
  // order, xi = 1e-12 of the drives' (validation asks for xi > 0).
  PlantSettings settings;
  settings.motor_inertia_kg_m2 = {2e-3, 1e-3, 2e-4};
  const FlexibleJointPlant plant(three_link_arm(), three_link_drives(1e-12 / 30.0, false), settings);
  ASSERT_EQ(plant.state_size(), 12);
  const double t_end = 0.1;
  const EnergyHistory tight = integrate_energy(plant, three_link_deflected_state(), t_end, 100, 1e-11, 1e-13);
  const EnergyHistory loose = integrate_energy(plant, three_link_deflected_state(), t_end, 100, 1e-9, 1e-11);
  ASSERT_TRUE(tight.ok && loose.ok);
  const double e0 = tight.energy.front();
  EXPECT_LT(relative_energy_drift(tight), 1e-5);
  EXPECT_GT(relative_energy_drift(loose) / relative_energy_drift(tight), 10.0) << relative_energy_drift(loose) << " " << relative_energy_drift(tight);
  EXPECT_GT(e0, 0.1);  // springs 0.12 + 0.096 + 0.045 J, bodies moving
}

TEST(PlantOfAnyArm, AThreeLinkArmLosesEnergyAtTheDissipatedPower) {
  // Reduced order (Jm = 0) with dry and viscous friction and joint damping:
  // the dead zone, xi and Fv on three joints.
  const FlexibleJointPlant plant(three_link_arm(), three_link_drives(1.0, true), PlantSettings{JointVector::Zero(3)});
  ASSERT_TRUE(plant.reduced_order());
  ASSERT_EQ(plant.state_size(), 9);
  const EnergyHistory h = integrate_energy(plant, three_link_deflected_state(), 0.1, 1000, 1e-10, 1e-12);
  ASSERT_TRUE(h.ok);
  expect_energy_lost_at_the_dissipated_power(h);
}

TEST(PlantOfAnyArm, AThreeLinkJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> angle(-kPi, kPi), speed(-3, 3), deflection(-2e-3, 2e-3), torque(-60, 60),
      motor_speed(0.05, 2.0);
  for (const bool full_order : {false, true}) {
    PlantSettings settings{JointVector::Zero(3)};
    if (full_order) settings.motor_inertia_kg_m2 = {2e-3, 1e-3, 2e-4};
    // Without dry friction the reduced order has no dead zone to land a
    // difference quotient on its kink.
    const FlexibleJointPlant plant(three_link_arm(), three_link_drives(1.0, full_order), settings);
    for (int trial = 0; trial < 20; ++trial) {
      PlantState s;
      s.qe = {angle(rng), angle(rng), angle(rng)};
      s.dqe = {speed(rng), speed(rng), speed(rng)};
      s.q = s.qe + JointVector{deflection(rng), deflection(rng), deflection(rng)};
      s.dq = {motor_speed(rng), -motor_speed(rng), motor_speed(rng)};  // away from the tanh layer
      std::vector<double> y(static_cast<size_t>(plant.state_size()));
      plant.pack(s, y);
      const JointVector gm{torque(rng), torque(rng), torque(rng)};
      EXPECT_LT(jacobian_error(plant, y, gm), kJacobianTolerance)
          << "trial " << trial << (full_order ? ", full order" : ", reduced order");
    }
  }
}

TEST(PlantOfAnyArm, DrivesAndMotorInertiasOfTheWrongSizeOrSignAreRefusedByField) {
  JointDrives short_drives = three_link_drives(1.0, true);
  short_drives.stiffness_N_m_per_rad = {60000.0, 12000.0};
  try {
    const FlexibleJointPlant plant(three_link_arm(), short_drives, PlantSettings{JointVector::Zero(3)});
    ADD_FAILURE() << "two stiffnesses for three joints were accepted";
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("drives.stiffness_N_m_per_rad"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("one per joint (3)"), std::string::npos) << e.what();
  }
  JointDrives negative = three_link_drives(1.0, true);
  negative.dry_friction_N_m(2) = -1.0;
  EXPECT_THROW(FlexibleJointPlant(three_link_arm(), negative, PlantSettings{JointVector::Zero(3)}), ValidationError);
  try {
    const FlexibleJointPlant plant(three_link_arm(), three_link_drives(1.0, true), PlantSettings{});  // two entries
    ADD_FAILURE() << "two motor inertias for three joints were accepted";
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("plant.motor_inertia_kg_m2"), std::string::npos) << e.what();
  }
  try {
    const FlexibleJointPlant plant(three_link_arm(), three_link_drives(1.0, true), PlantSettings{{1e-3, 0.0, 1e-3}});
    ADD_FAILURE() << "a motor inertia on two joints of three was accepted";
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("every joint"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace flextune
