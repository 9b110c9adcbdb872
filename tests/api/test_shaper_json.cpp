// The shapers' report as JSON (POST /api/v1/shapers): every field of a
// hand-made report where it belongs, in the units its name says, and null
// (never NaN) where a mode is not underdamped.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "flextune/api/shaper_json.hpp"
#include "flextune/types.hpp"

namespace flextune::api::test {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

LawShaperReport hand_made_report() {
  LawShaperReport r;
  r.law_index = 2;
  r.label = "ZV on both";
  r.kind = LawKind::feedforward_pd;
  r.settings.kind = ShaperKind::zv;
  r.settings.modes = ShaperModes::first;
  r.tuning_pose_rad = Vec2(0.5, -1.0);
  r.impulses = {{0.6, 0}, {0.4, 0.01}};
  r.delay_s = 0.01;
  r.modes.resize(2);
  r.modes[0] = {{2 * kPi * 50, 0.02}, {2 * kPi * 55, 0.021}, 1.1, 0.15, std::vector<double>(101, 0.25)};
  // An overdamped plant mode: no damped period, so no V.
  r.modes[1] = {{2 * kPi * 80, 0.05}, {2 * kPi * 80, 1.5}, 1.0, kNaN, std::vector<double>(101, kNaN)};
  return r;
}

TEST(ShaperJson, WritesEveryFieldInItsUnits) {
  const nlohmann::json j = shaper_reports_to_json("s", {hand_made_report()});
  EXPECT_EQ(j["scenario"], "s");
  ASSERT_EQ(j["frequency_ratios"].size(), 101u);
  EXPECT_DOUBLE_EQ(j["frequency_ratios"][0].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j["frequency_ratios"][100].get<double>(), 1.5);
  ASSERT_EQ(j["laws"].size(), 1u);
  const nlohmann::json& law = j["laws"][0];
  EXPECT_EQ(law["index"], 2);
  EXPECT_EQ(law["label"], "ZV on both");
  EXPECT_EQ(law["law"], "feedforward_pd");
  EXPECT_EQ(law["type"], "zv");
  EXPECT_EQ(law["modes"], "first");
  EXPECT_DOUBLE_EQ(law["vibration_tolerance"].get<double>(), 0.05);
  EXPECT_EQ(law["tuning_pose_rad"], nlohmann::json::array({0.5, -1.0}));
  EXPECT_EQ(law["pose"], "start");
  EXPECT_DOUBLE_EQ(law["delay_s"].get<double>(), 0.01);
  ASSERT_EQ(law["impulses"].size(), 2u);
  EXPECT_DOUBLE_EQ(law["impulses"][1]["amplitude"].get<double>(), 0.4);
  EXPECT_DOUBLE_EQ(law["impulses"][1]["delay_s"].get<double>(), 0.01);
  const nlohmann::json& m1 = law["mode_reports"][0];
  EXPECT_EQ(m1["mode"], 1);
  EXPECT_NEAR(m1["design"]["frequency_Hz"].get<double>(), 50, 1e-12);  // written in Hz, held in rad/s
  EXPECT_DOUBLE_EQ(m1["design"]["damping_ratio"].get<double>(), 0.02);
  EXPECT_NEAR(m1["plant"]["frequency_Hz"].get<double>(), 55, 1e-12);
  EXPECT_DOUBLE_EQ(m1["plant_frequency_ratio"].get<double>(), 1.1);
  EXPECT_DOUBLE_EQ(m1["plant_vibration"].get<double>(), 0.15);
  ASSERT_EQ(m1["vibration"].size(), 101u);
  EXPECT_DOUBLE_EQ(m1["vibration"][7].get<double>(), 0.25);
}

TEST(ShaperJson, WritesNullWhereAModeIsNotUnderdamped) {
  const nlohmann::json m2 = shaper_reports_to_json("s", {hand_made_report()})["laws"][0]["mode_reports"][1];
  EXPECT_EQ(m2["mode"], 2);
  EXPECT_TRUE(m2["plant_vibration"].is_null());
  ASSERT_EQ(m2["vibration"].size(), 101u);
  for (const auto& v : m2["vibration"]) EXPECT_TRUE(v.is_null());
  EXPECT_DOUBLE_EQ(m2["plant"]["damping_ratio"].get<double>(), 1.5);
}

TEST(ShaperJson, AnswersNoLawsWhenNoneIsShaped) {
  const nlohmann::json j = shaper_reports_to_json("plain", {});
  EXPECT_TRUE(j["laws"].is_array());
  EXPECT_TRUE(j["laws"].empty());
  EXPECT_EQ(j["frequency_ratios"].size(), 101u);
}

}  // namespace
}  // namespace flextune::api::test
