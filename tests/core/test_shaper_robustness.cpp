// A shaper's robustness to a frequency error (shaper_robustness.hpp) against
// closed forms: undamped ZV has V = |cos(r pi / 2)| and ZVD V = cos^2(r pi / 2)
// at the frequency ratio r, so V <= tol on |r - 1| <= (2 / pi) asin(tol) and
// (2 / pi) asin(sqrt(tol)).
#include <cmath>

#include <gtest/gtest.h>

#include "flextune/shaper_robustness.hpp"

namespace flextune {
namespace {

const ShaperMode kUndamped{2 * kPi * 10, 0};

TEST(ShaperRobustness, TheGridRunsFromHalfToOneAndAHalfThroughOne) {
  const auto r = robustness_ratios();
  ASSERT_EQ(r.size(), static_cast<size_t>(RobustnessGrid::kPoints));
  EXPECT_DOUBLE_EQ(r.front(), 0.5);
  EXPECT_DOUBLE_EQ(r.back(), 1.5);
  EXPECT_NEAR(r[50], 1, 1e-15);
  for (size_t k = 1; k < r.size(); ++k) EXPECT_NEAR(r[k] - r[k - 1], 0.01, 1e-12);
}

TEST(ShaperRobustness, UndampedZvAndZvdCurvesAreTheClosedForms) {
  const auto zv = design_shaper(ShaperKind::zv, kUndamped);
  const auto zvd = design_shaper(ShaperKind::zvd, kUndamped);
  const auto ratios = robustness_ratios();
  const auto v_zv = vibration_curve(zv, kUndamped, ratios);
  const auto v_zvd = vibration_curve(zvd, kUndamped, ratios);
  for (size_t k = 0; k < ratios.size(); ++k) {
    const double c = std::cos(ratios[k] * kPi / 2);
    EXPECT_NEAR(v_zv[k], std::abs(c), 1e-12) << ratios[k];
    EXPECT_NEAR(v_zvd[k], c * c, 1e-12) << ratios[k];
  }
}

TEST(ShaperRobustness, TheInsensitiveBandIsWhereVCrossesTheTolerance) {
  const double tol = 0.05;
  const auto zv = insensitive_band(design_shaper(ShaperKind::zv, kUndamped), kUndamped, tol);
  ASSERT_TRUE(zv);
  const double zv_half = 2 / kPi * std::asin(tol);
  EXPECT_NEAR((*zv)[0], 1 - zv_half, 1e-8);
  EXPECT_NEAR((*zv)[1], 1 + zv_half, 1e-8);
  const auto zvd = insensitive_band(design_shaper(ShaperKind::zvd, kUndamped), kUndamped, tol);
  ASSERT_TRUE(zvd);
  const double zvd_half = 2 / kPi * std::asin(std::sqrt(tol));
  EXPECT_NEAR((*zvd)[0], 1 - zvd_half, 1e-8);
  EXPECT_NEAR((*zvd)[1], 1 + zvd_half, 1e-8);
  // EI is wider than ZVD for the same tolerance (Singhose et al.'s point).
  const auto ei = insensitive_band(design_shaper(ShaperKind::ei, kUndamped, tol), kUndamped, tol);
  ASSERT_TRUE(ei);
  EXPECT_GT((*ei)[1] - (*ei)[0], 2 * zvd_half);
}

TEST(ShaperRobustness, NoBandWhenTheDesignFrequencyIsAlreadyAboveTheTolerance) {
  // One impulse (no shaping) leaves V = 1 everywhere; a band that reaches the grid's end stops there.
  EXPECT_FALSE(insensitive_band({{1, 0}}, kUndamped, 0.05));
  const auto everywhere = insensitive_band({{1, 0}}, kUndamped, 1.0);
  ASSERT_TRUE(everywhere);
  EXPECT_DOUBLE_EQ((*everywhere)[0], RobustnessGrid::kFromRatio);
  EXPECT_DOUBLE_EQ((*everywhere)[1], RobustnessGrid::kToRatio);
}

TEST(ShaperRobustness, AModeThatIsNotUnderdampedHasNoVibration) {
  const auto zv = design_shaper(ShaperKind::zv, kUndamped);
  EXPECT_TRUE(std::isnan(residual_vibration_or_nan(zv, {2 * kPi * 10, 1.0})));
  EXPECT_TRUE(std::isnan(residual_vibration_or_nan(zv, {2 * kPi * 10, -0.1})));
  EXPECT_TRUE(std::isnan(residual_vibration_or_nan(zv, {0, 0.01})));
  EXPECT_NEAR(residual_vibration_or_nan(zv, kUndamped), 0, 1e-12);
}

}  // namespace
}  // namespace flextune
