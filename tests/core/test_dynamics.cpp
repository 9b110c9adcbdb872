// Rigid-body dynamics: the mass matrix, the Coriolis matrix and their
// derivatives, checked against DESIGN.md section 1 and against the structure
// Lagrangian mechanics imposes (symmetry, positive definiteness, skew dA/dt - 2C).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "flextune/dynamics.hpp"
#include "paper_robot.hpp"

namespace flextune {
namespace {

using test::kI1;
using test::kI2;
using test::kL1;
using test::kLc1;
using test::kLc2;
using test::kM1;
using test::kM2;

InertialConstants paper_inertia() { return inertial_constants(test::paper_robot_parameters()); }

// DESIGN.md section 1, written out again here (not through the library).
Mat2 design_mass_matrix(double q2) {
  Mat2 a;
  a(0, 0) = kM1 * kLc1 * kLc1 + kI1 + kM2 * (kL1 * kL1 + kLc2 * kLc2 + 2 * kL1 * kLc2 * std::cos(q2)) + kI2;
  a(0, 1) = kM2 * (kLc2 * kLc2 + kL1 * kLc2 * std::cos(q2)) + kI2;
  a(1, 0) = a(0, 1);
  a(1, 1) = kM2 * kLc2 * kLc2 + kI2;
  return a;
}

Vec2 design_coriolis(double q2, const Vec2& dq) {
  const double h = kM2 * kL1 * kLc2 * std::sin(q2);
  return {-h * (2 * dq(0) * dq(1) + dq(1) * dq(1)), h * dq(0) * dq(0)};
}

TEST(Dynamics, MassMatrixAtExtendedArmByHand) {
  // a11(q2 = 0) = m1 Lc1^2 + I1 + m2 (L1 + Lc2)^2 + I2, with the numbers of
  // Table 2 typed in: 12 * 0.12^2 + 0.082 + 6.21 * (0.324489 + 0.225)^2 + 0.212.
  const double a11 = 12 * 0.0144 + 0.082 + 6.21 * (0.549489 * 0.549489) + 0.212;
  const Mat2 a = mass_matrix(paper_inertia(), 0.0);
  // Only rounding separates the two expressions: 1e-14 relative.
  EXPECT_NEAR(a(0, 0), a11, 1e-14 * a11);
  EXPECT_NEAR(a(0, 0), 2.34183598056, 1e-10);  // the same number, evaluated once by hand
  // a22 = m2 Lc2^2 + I2 = 6.21 * 0.050625 + 0.212.
  EXPECT_NEAR(a(1, 1), 6.21 * 0.050625 + 0.212, 1e-14);
}

TEST(Dynamics, MassMatrixSymmetricPositiveDefiniteOverWorkspace) {
  const InertialConstants c = paper_inertia();
  double smallest_eigenvalue = 1e300;
  for (int i = 0; i <= 720; ++i) {
    const double q2 = -kPi + 2 * kPi * i / 720.0;
    const Mat2 a = mass_matrix(c, q2);
    EXPECT_EQ(a(0, 1), a(1, 0)) << "q2 = " << q2;  // exactly symmetric by construction
    // Matches DESIGN.md's formulas up to rounding (1e-13 relative).
    EXPECT_LT((a - design_mass_matrix(q2)).norm(), 1e-13 * a.norm()) << "q2 = " << q2;
    const Eigen::SelfAdjointEigenSolver<Mat2> eig(a);
    smallest_eigenvalue = std::min(smallest_eigenvalue, eig.eigenvalues()(0));
    EXPECT_GT(eig.eigenvalues()(0), 0.0) << "q2 = " << q2;
    EXPECT_EQ(Eigen::LLT<Mat2>(a).info(), Eigen::Success) << "q2 = " << q2;
  }
  // det A = (alpha - delta) delta - beta^2 cos^2 q2 >= (alpha - delta) delta - beta^2 > 0:
  // the smallest eigenvalue over the workspace is bounded well away from zero
  // (0.098 kg m^2 for this arm, at q2 = 0; 0.05 leaves room without being vacuous).
  EXPECT_GT(smallest_eigenvalue, 0.05);
}

TEST(Dynamics, CoriolisTorqueMatchesDesignFormulaAndCMatrix) {
  const InertialConstants c = paper_inertia();
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> angle(-kPi, kPi), speed(-10.0, 10.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double q2 = angle(rng);
    const Vec2 dq{speed(rng), speed(rng)};
    const Vec2 expected = design_coriolis(q2, dq);
    const double scale = 1 + expected.norm();
    EXPECT_LT((coriolis_torque(c, q2, dq) - expected).norm(), 1e-13 * scale);
    EXPECT_LT((coriolis_matrix(c, q2, dq) * dq - expected).norm(), 1e-13 * scale);
  }
}

TEST(Dynamics, CoriolisTorqueFollowsFromLagrange) {
  // Independent of the closed forms: c_i = (dA/dt dq)_i - 1/2 dq' (dA/dq_i) dq,
  // with dA/dt and dA/dq2 from central differences of A alone.
  const InertialConstants c = paper_inertia();
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> angle(-kPi, kPi), speed(-10.0, 10.0);
  const double h = 1e-5;
  for (int trial = 0; trial < 200; ++trial) {
    const double q2 = angle(rng);
    const Vec2 dq{speed(rng), speed(rng)};
    const Mat2 da_dq2 = (mass_matrix(c, q2 + h) - mass_matrix(c, q2 - h)) / (2 * h);
    const Mat2 a_dot = da_dq2 * dq(1);
    const Vec2 lagrange{(a_dot * dq)(0), (a_dot * dq)(1) - 0.5 * dq.dot(da_dq2 * dq)};
    // Central difference: truncation ~h^2 |A'''| ~ 1e-10, round-off ~eps |A| / h ~ 1e-11,
    // times |dq|^2 <= 200: a bound of 1e-7 (relative to 1 + |c|) is safe and still
    // far below any real formula error (the terms are of order 1..100 N m).
    EXPECT_LT((coriolis_torque(c, q2, dq) - lagrange).norm(), 1e-7 * (1 + lagrange.norm()))
        << "q2 = " << q2 << " dq = " << dq.transpose();
  }
}

TEST(Dynamics, ADotMinusTwoCIsSkewSymmetric) {
  // dA/dt by central differences along the motion, A(q + h dq) - A(q - h dq)
  // over 2h: not the code path of coriolis_matrix or mass_matrix_derivative_q2.
  const InertialConstants c = paper_inertia();
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> angle(-kPi, kPi), speed(-10.0, 10.0);
  const double h = 1e-6;
  for (int trial = 0; trial < 500; ++trial) {
    const Vec2 q{angle(rng), angle(rng)};
    const Vec2 dq{speed(rng), speed(rng)};
    const Mat2 a_dot = (mass_matrix(c, q(1) + h * dq(1)) - mass_matrix(c, q(1) - h * dq(1))) / (2 * h);
    const Mat2 n = a_dot - 2 * coriolis_matrix(c, q(1), dq);
    const double scale = 1 + a_dot.norm() + coriolis_matrix(c, q(1), dq).norm();
    // Round-off of the difference ~eps |A| / h ~ 1e-10; 1e-8 relative separates
    // this from a wrong C (which breaks skewness at order 1).
    EXPECT_LT((n + n.transpose()).norm(), 1e-8 * scale) << "q = " << q.transpose() << " dq = " << dq.transpose();
    // Skewness implies dq' (dA/dt - 2C) dq = 0: the power identity behind energy conservation.
    EXPECT_LT(std::abs(dq.dot(n * dq)), 1e-8 * scale * dq.squaredNorm());
  }
}

TEST(Dynamics, DerivativesMatchFiniteDifferences) {
  const InertialConstants c = paper_inertia();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-kPi, kPi), speed(-10.0, 10.0);
  const double h = 1e-6;
  for (int trial = 0; trial < 100; ++trial) {
    const double q2 = angle(rng);
    const Vec2 dq{speed(rng), speed(rng)};
    // dA/dq2
    const Mat2 fd_a = (mass_matrix(c, q2 + h) - mass_matrix(c, q2 - h)) / (2 * h);
    EXPECT_LT((mass_matrix_derivative_q2(c, q2) - fd_a).norm(), 1e-8);
    // dc/dq2
    const Vec2 fd_c = (coriolis_torque(c, q2 + h, dq) - coriolis_torque(c, q2 - h, dq)) / (2 * h);
    EXPECT_LT((coriolis_torque_derivative_q2(c, q2, dq) - fd_c).norm(), 1e-7 * (1 + fd_c.norm()));
    // dc/d(dq): c is quadratic in dq, so central differences are exact up to round-off.
    Mat2 fd_v;
    for (int j = 0; j < 2; ++j) {
      Vec2 e = Vec2::Zero();
      e(j) = h;
      fd_v.col(j) = (coriolis_torque(c, q2, dq + e) - coriolis_torque(c, q2, dq - e)) / (2 * h);
    }
    EXPECT_LT((coriolis_torque_velocity_jacobian(c, q2, dq) - fd_v).norm(), 1e-7 * (1 + fd_v.norm()));
  }
}

TEST(Dynamics, KineticEnergyAndFriction) {
  const InertialConstants c = paper_inertia();
  const Vec2 dq{1.5, -2.0};
  const double q2 = 0.7;
  EXPECT_NEAR(link_kinetic_energy(c, q2, dq), 0.5 * dq.dot(design_mass_matrix(q2) * dq), 1e-13);
  // Exact sign with sign(0) = 0, and tanh regularisation.
  EXPECT_EQ(friction_sign(0.0, 0.0), 0.0);
  EXPECT_EQ(friction_sign(-1e-300, 0.0), -1.0);
  EXPECT_EQ(friction_sign(3.0, 0.0), 1.0);
  EXPECT_NEAR(friction_sign(1e-4, 1e-4), std::tanh(1.0), 1e-15);
  const Vec2 f = friction_torque({2.73, 3.61}, {23.12, 8.915}, {0.5, -0.25});
  EXPECT_NEAR(f(0), 2.73 + 23.12 * 0.5, 1e-14);
  EXPECT_NEAR(f(1), -3.61 - 8.915 * 0.25, 1e-14);
}

TEST(Dynamics, FrictionVelocityJacobian) {
  const Vec2 fs{2.73, 3.61}, fv{23.12, 8.915};
  const double h = 1e-7;
  // Exact sign: only the viscous slope (the jump at 0 is left out by design).
  for (const Vec2& dq : {Vec2{0.5, -0.25}, Vec2{0.0, 0.0}}) {
    const Mat2 j = friction_torque_velocity_jacobian(fs, fv, dq);
    EXPECT_LT((j - Mat2(fv.asDiagonal())).norm(), 1e-15);
  }
  // tanh(v / s): viscous plus Fs (1 - tanh^2) / s, against central differences
  // (scale 1e-3 rad/s, h = 1e-7: truncation ~(h / s)^2 ~ 1e-8 relative).
  const double scale = 1e-3;
  for (const Vec2& dq : {Vec2{3e-4, -1e-3}, Vec2{0.0, 2e-3}}) {
    Mat2 fd;
    for (int c = 0; c < 2; ++c) {
      Vec2 e = Vec2::Zero();
      e(c) = h;
      fd.col(c) = (friction_torque(fs, fv, dq + e, scale) - friction_torque(fs, fv, dq - e, scale)) / (2 * h);
    }
    EXPECT_LT((friction_torque_velocity_jacobian(fs, fv, dq, scale) - fd).norm(), 1e-6 * fd.norm()) << fd;
  }
}

TEST(Dynamics, CoriolisFromPrecomputedH) {
  const InertialConstants c = paper_inertia();
  const double q2 = -0.8;
  const Vec2 dq{1.3, -2.1};
  const double h = c.beta_kg_m2 * std::sin(q2);
  EXPECT_LT((coriolis_torque_from_h(h, dq) - design_coriolis(q2, dq)).norm(), 1e-13);
  EXPECT_LT((coriolis_torque_velocity_jacobian_from_h(h, dq) - coriolis_torque_velocity_jacobian(c, q2, dq)).norm(),
            1e-13);
}

}  // namespace
}  // namespace flextune
