// POST /api/v1/shapers as a plain function: a shaper's modes, impulses, delay
// and residual vibration against known answers (Singer and Seering's closed
// forms), the frequency error a model error makes, and the request's validation.
#include <cmath>

#include <gtest/gtest.h>

#include "flextune/server/router.hpp"
#include "flextune/types.hpp"
#include "test_support.hpp"

namespace flextune::server::test {
namespace {

using nlohmann::json;
using http::status;
using http::verb;

/// The paper's move with one feedforward + PD law shaped by `shaper`.
json one_shaped_law(const json& shaper, const json& model_error = json()) {
  json s = {{"name", "shaper-test"},
            {"robot", "scara-s600"},
            {"move", {{"space", "joint"}, {"start", {1.5707963267948966, -1.5707963267948966}}, {"goal", {2.356, -1.0}}}},
            {"duration_s", 1.0},
            {"timing", {{"mode", "continuous"}}},
            {"laws",
             {{{"law", "rigid"}, {"label", "unshaped"}, {"tr5_s", 0.1}},
              {{"law", "feedforward_pd"}, {"label", "shaped"}, {"tr5_s", 0.103}, {"input_shaper", shaper}}}}};
  if (!model_error.is_null()) s["model_error_percent"] = model_error;
  return s;
}

class Shapers : public ::testing::Test {
 protected:
  Shapers() : context_(test_settings(data_.path())) {}
  Response post(const json& body) { return handle_request(make_request(verb::post, "/api/v1/shapers", body.dump()), context_); }
  json law_of(const json& body) {
    const Response r = post(body);
    EXPECT_EQ(r.result(), status::ok) << r.body();
    const json out = body_json(r);
    EXPECT_EQ(out["laws"].size(), 1u) << "only the shaped law is answered";
    return out["laws"][0];
  }
  TemporaryDirectory data_;
  Context context_;
};

/// The damped period (s) of a reported mode.
double damped_period_s(const json& mode) {
  const double f = mode["frequency_Hz"].get<double>(), z = mode["damping_ratio"].get<double>();
  return 1 / (f * std::sqrt(1 - z * z));
}

TEST_F(Shapers, OneModeZvWaitsHalfADampedPeriodAndCancelsItsMode) {
  const Response r = post(one_shaped_law({{"type", "zv"}, {"modes", "first"}}));
  ASSERT_EQ(r.result(), status::ok) << r.body();
  const json body = body_json(r);
  const json& ratios = body["frequency_ratios"];
  ASSERT_EQ(ratios.size(), 101u);
  EXPECT_DOUBLE_EQ(ratios.front().get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(ratios.back().get<double>(), 1.5);
  EXPECT_NEAR(ratios[50].get<double>(), 1.0, 1e-12);
  const json& law = body["laws"][0];
  EXPECT_EQ(law["index"], 1);
  EXPECT_EQ(law["label"], "shaped");
  EXPECT_EQ(law["law"], "feedforward_pd");
  EXPECT_EQ(law["type"], "zv");
  EXPECT_EQ(law["modes"], "first");
  const json& mode1 = law["mode_reports"][0];
  const double td = damped_period_s(mode1["design"]);
  EXPECT_NEAR(law["delay_s"].get<double>(), td / 2, 1e-12 * td);
  ASSERT_EQ(law["impulses"].size(), 2u);
  EXPECT_NEAR(law["impulses"][1]["delay_s"].get<double>(), td / 2, 1e-12 * td);
  // ZV's amplitudes: 1 / (1 + K) and K / (1 + K), K = exp(-zeta pi / sqrt(1 - zeta^2)).
  const double zeta = mode1["design"]["damping_ratio"].get<double>();
  const double k = std::exp(-zeta * kPi / std::sqrt(1 - zeta * zeta));
  EXPECT_NEAR(law["impulses"][0]["amplitude"].get<double>(), 1 / (1 + k), 1e-12);
  EXPECT_NEAR(law["impulses"][1]["amplitude"].get<double>(), k / (1 + k), 1e-12);

  const json& v = mode1["vibration"];
  ASSERT_EQ(v.size(), 101u);
  EXPECT_NEAR(v[50].get<double>(), 0, 1e-12);  // no vibration at the design frequency
  // At ratio r the mode is r w with the same zeta; the second impulse comes half a
  // design period late, a phase of r pi: V = |A1 e^(-zeta r pi / sqrt(1 - zeta^2)) + A2 e^(i r pi)|.
  for (const size_t at : {size_t{10}, size_t{70}, size_t{100}}) {
    const double ratio = ratios[at].get<double>();
    const double decay = std::exp(-zeta * ratio * kPi / std::sqrt(1 - zeta * zeta));
    const double closed_form = std::hypot(decay / (1 + k) + k / (1 + k) * std::cos(ratio * kPi), k / (1 + k) * std::sin(ratio * kPi));
    EXPECT_NEAR(v[at].get<double>(), closed_form, 1e-12) << "ratio " << ratio;
  }
  // The exact model: the plant's modes are the design's, and V there is zero.
  EXPECT_NEAR(mode1["plant_frequency_ratio"].get<double>(), 1, 1e-12);
  EXPECT_NEAR(mode1["plant"]["frequency_Hz"].get<double>(), mode1["design"]["frequency_Hz"].get<double>(), 1e-9);
  EXPECT_NEAR(mode1["plant_vibration"].get<double>(), 0, 1e-12);
  // The second mode is not shaped for: V there is that of ZV's two impulses at the second mode, not zero.
  EXPECT_GT(law["mode_reports"][1]["plant_vibration"].get<double>(), 0.05);
}

TEST_F(Shapers, TwoModeZvdWaitsBothPeriodsAndCancelsBoth) {
  const json law = law_of(one_shaped_law({{"type", "zvd"}}));
  const json& modes = law["mode_reports"];
  ASSERT_EQ(law["impulses"].size(), 9u);
  EXPECT_NEAR(law["delay_s"].get<double>(), damped_period_s(modes[0]["design"]) + damped_period_s(modes[1]["design"]), 1e-12);
  double sum = 0;
  for (const json& i : law["impulses"]) sum += i["amplitude"].get<double>();
  EXPECT_NEAR(sum, 1, 1e-12);
  for (const json& m : modes) EXPECT_NEAR(m["vibration"][50].get<double>(), 0, 1e-12) << m["mode"];
  EXPECT_LT(modes[0]["design"]["frequency_Hz"].get<double>(), modes[1]["design"]["frequency_Hz"].get<double>());
  // ZVD is flat at its design frequency: V grows as the square of the error, slower than ZV's.
  const json zv = law_of(one_shaped_law({{"type", "zv"}}));
  EXPECT_LT(modes[0]["vibration"][55].get<double>(), zv["mode_reports"][0]["vibration"][55].get<double>());
}

TEST_F(Shapers, AStiffnessOrInertiaErrorIsTheFrequencyErrorItImplies) {
  // k^ = 1.1 k: the model's frequencies are sqrt(1.1) times the plant's.
  const json stiff = law_of(one_shaped_law({{"type", "zv"}}, {{"stiffness", 10}}));
  // A^ = 1.12 A: the model's frequencies are 1 / sqrt(1.12) times the plant's.
  const json heavy = law_of(one_shaped_law({{"type", "zv"}}, {{"inertia", 12}}));
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(stiff["mode_reports"][i]["plant_frequency_ratio"].get<double>(), 1 / std::sqrt(1.1), 1e-9) << i;
    EXPECT_NEAR(heavy["mode_reports"][i]["plant_frequency_ratio"].get<double>(), std::sqrt(1.12), 1e-9) << i;
    EXPECT_GT(stiff["mode_reports"][i]["plant_vibration"].get<double>(), 0.01) << i;  // exact: ~1e-16
  }
  // The damping ratio changes too (zeta ~ xi / sqrt(k)): the plant's V is that of its own mode.
  const json exact = law_of(one_shaped_law({{"type", "zv"}}));
  EXPECT_NEAR(stiff["mode_reports"][0]["plant"]["frequency_Hz"].get<double>(),
              exact["mode_reports"][0]["design"]["frequency_Hz"].get<double>(), 1e-9);
}

TEST_F(Shapers, ThePlantsVibrationIsZvsClosedFormOnThePlantsMode) {
  // One-mode ZV timed on a model 10 % too stiff: on the plant's mode (w_p, zeta_p) the second
  // impulse at t2 leaves V = |A1 e^(-zeta_p w_p t2) + A2 e^(i w_p sqrt(1 - zeta_p^2) t2)|.
  const json law = law_of(one_shaped_law({{"type", "zv"}, {"modes", "first"}}, {{"stiffness", 10}}));
  const json& plant = law["mode_reports"][0]["plant"];
  const double w = 2 * kPi * plant["frequency_Hz"].get<double>(), zeta = plant["damping_ratio"].get<double>();
  const double a1 = law["impulses"][0]["amplitude"].get<double>(), a2 = law["impulses"][1]["amplitude"].get<double>();
  const double t2 = law["impulses"][1]["delay_s"].get<double>(), wd = w * std::sqrt(1 - zeta * zeta);
  const double closed_form = std::hypot(a1 * std::exp(-zeta * w * t2) + a2 * std::cos(wd * t2), a2 * std::sin(wd * t2));
  EXPECT_NEAR(law["mode_reports"][0]["plant_vibration"].get<double>(), closed_form, 1e-12);
  EXPECT_GT(closed_form, 0.05);  // a 4.7 % frequency error is beyond ZV's 5 % band (+-3.2 %)
}

TEST_F(Shapers, ALawsOwnErrorsTimeItsShaper) {
  json s = one_shaped_law({{"type", "ei"}});
  s["laws"][1]["model_error_percent"] = {{"stiffness", -10}};
  const json law = law_of(s);
  EXPECT_NEAR(law["mode_reports"][0]["plant_frequency_ratio"].get<double>(), 1 / std::sqrt(0.9), 1e-9);
  EXPECT_EQ(law["type"], "ei");
  EXPECT_NEAR(law["vibration_tolerance"].get<double>(), 0.05, 1e-15);
}

TEST_F(Shapers, AScenarioWithoutShapersAnswersNoLaws) {
  json s = one_shaped_law({{"type", "none"}});
  const Response r = post(s);
  ASSERT_EQ(r.result(), status::ok) << r.body();
  EXPECT_TRUE(body_json(r)["laws"].empty());
  EXPECT_EQ(body_json(r)["frequency_ratios"].size(), 101u);
}

TEST_F(Shapers, BadInputNamesItsFieldValueAndLimit) {
  const Response bad_type = post(one_shaped_law({{"type", "zz"}}));
  ASSERT_EQ(bad_type.result(), status::unprocessable_entity) << bad_type.body();
  EXPECT_TRUE(has_error_field(body_json(bad_type), "laws[1].input_shaper.type")) << bad_type.body();

  const Response bad_tolerance = post(one_shaped_law({{"type", "ei"}, {"vibration_tolerance", 0.5}}));
  ASSERT_EQ(bad_tolerance.result(), status::unprocessable_entity) << bad_tolerance.body();
  const json error = body_json(bad_tolerance)["errors"][0];
  EXPECT_EQ(error["field"], "laws[1].input_shaper.vibration_tolerance");
  EXPECT_EQ(error["value"], "0.5");
  EXPECT_NE(error["limit"].get<std::string>().find("0.2"), std::string::npos) << error.dump();

  const Response not_json = handle_request(make_request(verb::post, "/api/v1/shapers", "{"), context_);
  EXPECT_EQ(not_json.result(), status::bad_request) << not_json.body();
  const Response get = handle_request(make_request(verb::get, "/api/v1/shapers"), context_);
  EXPECT_EQ(get.result(), status::method_not_allowed);
  EXPECT_EQ(get[http::field::allow], "POST");
}

}  // namespace
}  // namespace flextune::server::test
