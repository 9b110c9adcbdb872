// Gravity on the links of a URDF's chain (issue 17 points 2 and 5), on the
// shipped six-axis PUMA 560 (presets/robots/urdf/puma560.urdf) and the
// three-axis articulated arm (articulated-3r.urdf), against known answers:
//  - g(q) of the PUMA's arm at the toolbox's zero pose against P. Corke's
//    Robotics Toolbox (p560.gravload(qz) = [0 37.4837 0.2489 0 0 0] N m,
//    its documentation's worked example), and the articulated arm's by hand;
//  - KDL's Coriolis and centrifugal torques against the Christoffel symbols
//    of KDL's own mass matrix, and the skew symmetry of dA/dt - 2 C;
//  - the plant's power balance with gravity's potential energy: dE/dt is
//    the motor's power less what friction and the joints' damping take;
//  - a pose held at rest by the torques g(q) through deflected springs.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string>

#include "flextune/kdl_chain_arm.hpp"
#include "flextune/plant.hpp"
#include "shipped_robots.hpp"

namespace flextune {
namespace {

using test::random_vector;
using test::shipped_urdf;

const KdlChainArm& puma() {
  static const KdlChainArm arm(shipped_urdf("puma560.urdf"), "base", "tool");
  return arm;
}

const KdlChainArm& articulated() {
  static const KdlChainArm arm(shipped_urdf("articulated-3r.urdf"), "base", "tool");
  return arm;
}

TEST(Gravity, ThePumasArmHoldsTheToolboxsTorquesAtItsZeroPose) {
  // The chain to DH frame 6 is the toolbox's arm without FlexTune's tool.
  const KdlChainArm arm(shipped_urdf("puma560.urdf"), "base", "dh6");
  const JointVector g = arm.gravity_torque(JointVector::Zero(6));
  const JointVector toolbox{0.0, 37.4837, 0.2489, 0.0, 0.0, 0.0};  // N m, 4 decimals
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(g(i), toolbox(i), 5e-5) << "joint " << i + 1;
  // The same torque is the part of bias_torque at rest.
  EXPECT_LT((arm.bias_torque(JointVector::Zero(6), JointVector::Zero(6)) - g).norm(), 1e-12);
  EXPECT_TRUE(arm.spatial());
}

TEST(Gravity, TheArticulatedArmsTorquesAndEnergyByHand) {
  // Stretched out along x: the shoulder holds 5 kg at 0.2 m and 2.5 kg at
  // 0.575 m, the elbow 2.5 kg at 0.175 m; the waist nothing.
  const double g0 = KdlChainArm::kGravity_m_per_s2;
  const JointVector g = articulated().gravity_torque(JointVector::Zero(3));
  EXPECT_NEAR(g(0), 0.0, 1e-12);
  EXPECT_NEAR(g(1), g0 * (5 * 0.2 + 2.5 * 0.575), 1e-12);
  EXPECT_NEAR(g(2), g0 * 2.5 * 0.175, 1e-12);
  // Centres of mass at 0.15 m (column) and 0.3 m (both arms) above the base.
  EXPECT_NEAR(articulated().potential_energy(JointVector::Zero(3)), g0 * (8 * 0.15 + 5 * 0.3 + 2.5 * 0.3), 1e-12);
  // Raised straight up (shoulder at +90 degrees): no torque, the arms' centres 0.2 and 0.575 m higher.
  const JointVector up{0.4, kPi / 2, 0.0};
  EXPECT_LT(articulated().gravity_torque(up).norm(), 1e-12);
  EXPECT_NEAR(articulated().potential_energy(up), g0 * (8 * 0.15 + 5 * 0.5 + 2.5 * 0.875), 1e-12);
  EXPECT_TRUE(articulated().spatial());
}

TEST(Gravity, PotentialEnergysGradientIsTheGravityTorque) {
  std::mt19937 rng(17);
  for (const KdlChainArm* arm : {&puma(), &articulated()}) {
    const int n = arm->joint_count();
    for (int trial = 0; trial < 50; ++trial) {
      const JointVector q = random_vector(rng, n, kPi);
      JointVector gradient(n);
      const double h = 1e-6;
      for (int k = 0; k < n; ++k) {
        JointVector e = JointVector::Zero(n);
        e(k) = h;
        gradient(k) = (arm->potential_energy(q + e) - arm->potential_energy(q - e)) / (2 * h);
      }
      EXPECT_LT((gradient - arm->gravity_torque(q)).norm(), 1e-7 * (1 + arm->gravity_torque(q).norm()));
    }
  }
}

TEST(Gravity, CoriolisTermsAreTheChristoffelSymbolsAndDaDtMinusTwoCIsSkew) {
  std::mt19937 rng(5);
  for (const KdlChainArm* arm : {&puma(), &articulated()}) {
    const int n = arm->joint_count();
    double worst_christoffel = 0, worst_skew = 0, worst_power = 0;
    for (int trial = 0; trial < 100; ++trial) {
      const JointVector q = random_vector(rng, n, kPi), dq = random_vector(rng, n, 3.0);
      std::vector<JointMatrix> da;
      for (int k = 0; k < n; ++k) da.push_back(arm->mass_matrix_derivative(q, k));
      JointMatrix a_dot = JointMatrix::Zero(n, n), c = JointMatrix::Zero(n, n);
      for (int k = 0; k < n; ++k) a_dot += dq(k) * da[static_cast<size_t>(k)];
      // C_ij = sum_k (dA_ij/dq_k + dA_ik/dq_j - dA_jk/dq_i) dq_k / 2.
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          for (int k = 0; k < n; ++k) {
            c(i, j) += 0.5 * dq(k) * (da[k](i, j) + da[j](i, k) - da[i](j, k));
          }
        }
      }
      const JointVector coriolis = arm->bias_torque(q, dq) - arm->gravity_torque(q);
      const double scale = 1e-3 + coriolis.norm();
      worst_christoffel = std::max(worst_christoffel, (c * dq - coriolis).norm() / scale);
      const JointMatrix skew = a_dot - 2 * c;
      worst_skew = std::max(worst_skew, (skew + skew.transpose()).norm() / (1e-3 + a_dot.norm()));
      // dq' (dA/dt - 2 C) dq = 0 with KDL's own c: its power is half the kinetic energy's change through A.
      worst_power = std::max(worst_power, std::abs(dq.dot(a_dot * dq) - 2 * dq.dot(coriolis)) / (1e-3 + std::abs(dq.dot(a_dot * dq))));
    }
    char worst[64];
    std::snprintf(worst, sizeof worst, "%.3g / %.3g / %.3g", worst_christoffel, worst_skew, worst_power);
    RecordProperty("worst_christoffel_skew_power_" + std::to_string(n) + "_joints", worst);
    EXPECT_LT(worst_christoffel, 1e-7);
    EXPECT_LT(worst_skew, 1e-12);
    EXPECT_LT(worst_power, 1e-7);
  }
}

JointDrives drives_of(int n, double stiffness, double damping, double dry, double viscous) {
  return {JointVector::Constant(n, stiffness), JointVector::Constant(n, damping), JointVector::Constant(n, dry),
          JointVector::Constant(n, viscous)};
}

TEST(Gravity, ThePlantsEnergyChangesByThePowerInLessWhatFrictionAndDampingTake) {
  std::mt19937 rng(11);
  for (const KdlChainArm* arm : {&puma(), &articulated()}) {
    const int n = arm->joint_count();
    const JointDrives d = drives_of(n, 3000, 2.0, 0.5, 0.3);
    PlantSettings settings;
    settings.motor_inertia_kg_m2 = JointVector::Constant(n, 0.2);
    const FlexibleJointPlant plant(std::shared_ptr<const ArmModel>(arm, [](const ArmModel*) {}), d, settings);
    const int ns = plant.state_size();
    for (int trial = 0; trial < 30; ++trial) {
      std::vector<double> y(static_cast<size_t>(ns)), dydt(static_cast<size_t>(ns));
      PlantState s{random_vector(rng, n, kPi), random_vector(rng, n, 2.0), JointVector(), random_vector(rng, n, 2.0)};
      s.q = s.qe + random_vector(rng, n, 0.01);
      plant.pack(s, y);
      const JointVector torque = random_vector(rng, n, 50.0);
      plant.derivative(y, torque, dydt);
      // dE/dt along the flow. E's gradient in the speeds and the motor angles is
      // A dqe, Jm dq and K (q - qe); in the link angles, where gravity and A(qe)
      // act, by central differences (E is smooth there, and dqe/dt is dqe, small).
      const PlantState rate = plant.unpack(dydt);  // its dqe is ddqe, its dq ddq
      const JointVector deflection = s.q - s.qe;
      double de_dt = s.dqe.dot(arm->mass_matrix(s.qe) * rate.dqe) +
                     s.dq.dot(settings.motor_inertia_kg_m2.cwiseProduct(rate.dq)) +
                     deflection.dot(d.stiffness_N_m_per_rad.cwiseProduct(s.dq));
      for (int k = 0; k < n; ++k) {
        std::vector<double> up = y, down = y;
        const double h = 1e-6;
        up[static_cast<size_t>(k)] += h;
        down[static_cast<size_t>(k)] -= h;
        de_dt += (plant.energy(plant.unpack(up)) - plant.energy(plant.unpack(down))) / (2 * h) * dydt[static_cast<size_t>(k)];
      }
      const JointVector slip = s.dq - s.dqe;
      const double vs = settings.dry_friction_velocity_scale_rad_per_s;
      double power = torque.dot(s.dq), lost = 0;
      for (int i = 0; i < n; ++i) {
        lost += d.damping_N_m_s_per_rad(i) * slip(i) * slip(i) + d.viscous_friction_N_m_s_per_rad(i) * s.dq(i) * s.dq(i) +
                d.dry_friction_N_m(i) * std::tanh(s.dq(i) / vs) * s.dq(i);
      }
      EXPECT_NEAR(de_dt, power - lost, 1e-6 * (std::abs(power) + lost + 1)) << n << " joints, trial " << trial;
    }
  }
}

TEST(Gravity, TheTorquesGOfQHoldAPoseAtRestThroughDeflectedSprings) {
  std::mt19937 rng(3);
  for (const KdlChainArm* arm : {&puma(), &articulated()}) {
    const int n = arm->joint_count();
    for (const bool reduced : {false, true}) {
      PlantSettings settings;
      settings.motor_inertia_kg_m2 = JointVector::Constant(n, reduced ? 0.0 : 0.2);
      const JointDrives d = drives_of(n, 5000, 3.0, 1.0, 0.5);
      const FlexibleJointPlant plant(std::shared_ptr<const ArmModel>(arm, [](const ArmModel*) {}), d, settings);
      for (int trial = 0; trial < 20; ++trial) {
        const JointVector q = random_vector(rng, n, kPi);
        const PlantState rest = plant.at_rest(q);
        const JointVector g = arm->gravity_torque(q);
        EXPECT_LT((d.stiffness_N_m_per_rad.cwiseProduct(rest.q - rest.qe) - g).norm(), 1e-12 * (1 + g.norm()));
        std::vector<double> y(static_cast<size_t>(plant.state_size())), dydt(y.size());
        plant.pack(rest, y);
        plant.derivative(y, g, dydt);
        double worst = 0;
        for (const double v : dydt) worst = std::max(worst, std::abs(v));
        EXPECT_LT(worst, 1e-9) << n << " joints";
        // Without the holding torques the links start to fall.
        if (g.norm() > 1) {
          plant.derivative(y, JointVector::Zero(n), dydt);
          worst = 0;
          for (const double v : dydt) worst = std::max(worst, std::abs(v));
          EXPECT_GT(worst, 1.0);
        }
      }
    }
  }
}

}  // namespace
}  // namespace flextune
