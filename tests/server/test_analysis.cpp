// POST /api/v1/analysis as a plain function: the poles of each law, the
// loop broken at each joint with its margins, a stability map and a root
// locus, and the request's validation (docs/analysis.md).
#include <gtest/gtest.h>

#include "flextune/server/router.hpp"
#include "test_support.hpp"

namespace flextune::server::test {
namespace {

using nlohmann::json;
using http::status;
using http::verb;

class Analysis : public ::testing::Test {
 protected:
  Analysis() : context_(test_settings(data_.path())) {}
  Response post(const json& body) {
    return handle_request(make_request(verb::post, "/api/v1/analysis", body.dump()), context_);
  }
  json problem_field(const json& body) {
    const Response r = post(body);
    EXPECT_EQ(r.result(), status::unprocessable_entity) << r.body();
    return body_json(r)["errors"][0];
  }
  TemporaryDirectory data_;
  Context context_;
};

TEST_F(Analysis, GivesEveryLawsVerdictOnThePapersFirstScreen) {
  const Response r = post({{"scenario", "paper-claim"}});
  ASSERT_EQ(r.result(), status::ok) << r.body();
  const json body = body_json(r);
  ASSERT_EQ(body["laws"].size(), 4u);
  const std::vector<bool> stable{true, false, true, false};  // MBC, Rigid, Rigid at 0.3846 s, Feedforward
  for (size_t i = 0; i < 4; ++i) {
    const json& law = body["laws"][i];
    EXPECT_EQ(law["stable"].get<bool>(), stable[i]) << law["law"];
    EXPECT_EQ(law["timing"], "sampled");
    EXPECT_EQ(law["states"].size(), law["poles"].size()) << law["law"];
    EXPECT_TRUE(law["loops"].empty());
    EXPECT_FALSE(law.contains("matrix"));
  }
  EXPECT_FALSE(body.contains("map"));
}

TEST_F(Analysis, BreaksTheLoopAtEachJointWithItsMargins) {
  const Response r = post({{"scenario", "paper-claim"}, {"law", "Rigid, tr5 0.3846 s"},
                           {"frequency_response", {{"points", 100}}}, {"matrix", true}});
  ASSERT_EQ(r.result(), status::ok) << r.body();
  const json law = body_json(r)["laws"][0];
  ASSERT_EQ(law["loops"].size(), 2u);
  EXPECT_EQ(law["matrix"].size(), law["states"].size());
  for (const json& loop : law["loops"]) {
    ASSERT_EQ(loop["frequencies_Hz"].size(), 100u);
    EXPECT_NEAR(loop["frequencies_Hz"].back().get<double>(), 5000, 1e-9);  // Nyquist at 10 kHz
    const json& m = loop["margins"];
    EXPECT_TRUE(m["closed_loop_stable"].get<bool>());
    ASSERT_TRUE(m["gain_margin_dB"].is_number()) << m.dump();
    EXPECT_GT(m["gain_margin_dB"].get<double>(), 0);
    ASSERT_TRUE(m["phase_margin_deg"].is_number()) << m.dump();
    EXPECT_GT(m["phase_margin_deg"].get<double>(), 30);
    ASSERT_TRUE(m["disk_margin"].is_number());
    EXPECT_GT(m["disk_margin"].get<double>(), 0);
  }
}

TEST_F(Analysis, MapsAndLociOneLaw) {
  const Response r = post({{"scenario", "paper-claim"},
                           {"law", "MBC"},
                           {"map",
                            {{"x", {{"parameter", "tr5_s"}, {"from", 0.005}, {"to", 0.2}, {"points", 12}, {"log", true}}},
                             {"y", {{"parameter", "model_error_percent.damping"}, {"from", -20}, {"to", 20}, {"points", 5}}}}},
                           {"locus", {{"parameter", "tr5_s"}, {"from", 0.01}, {"to", 0.1}, {"points", 4}}}});
  ASSERT_EQ(r.result(), status::ok) << r.body();
  const json body = body_json(r);
  const json& map = body["map"];
  EXPECT_EQ(map["boundary"], 1.0);  // sampled: |z| < 1
  ASSERT_EQ(map["measure"].size(), 5u);
  ASSERT_EQ(map["measure"][0].size(), 12u);
  EXPECT_EQ(map["x"]["values"].size(), 12u);
  int stable = 0;
  for (const json& row : map["measure"]) {
    for (const json& cell : row) stable += cell.is_number() && cell.get<double>() < 1;
  }
  EXPECT_GT(stable, 0);
  EXPECT_LT(stable, 60);
  ASSERT_EQ(body["locus"]["points"].size(), 4u);
  EXPECT_EQ(body["locus"]["points"][0]["poles"].size(), body["laws"][0]["poles"].size());
}

TEST_F(Analysis, EachMapCellIsValidatedOnce) {
  // Issue 14 point 1: the request's scenario once where it is parsed; the
  // map's four corners once each before any work (to refuse a range that
  // leaves the limits), then each cell and locus point once, with both axes
  // set before its one validation. The linearisations never validate.
  const long before = scenario_validations();
  const Response r = post({{"scenario", "paper-claim"},
                           {"law", "MBC"},
                           {"frequency_response", {{"joints", {1}}, {"points", 10}}},
                           {"map",
                            {{"x", {{"parameter", "tr5_s"}, {"from", 0.01}, {"to", 0.1}, {"points", 3}}},
                             {"y", {{"parameter", "model_error_percent.damping"}, {"from", -10}, {"to", 10}, {"points", 2}}}}},
                           {"locus", {{"parameter", "tr5_s"}, {"from", 0.01}, {"to", 0.1}, {"points", 2}}}});
  ASSERT_EQ(r.result(), status::ok) << r.body();
  EXPECT_EQ(scenario_validations() - before, 1 + 4 + 3 * 2 + 2);
}

TEST_F(Analysis, RequestErrorsNameTheField) {
  EXPECT_EQ(problem_field({{"scenario", "paper-claim"}, {"bogus", 1}})["field"], "bogus");
  EXPECT_EQ(problem_field({{"scenario", "paper-claim"}, {"point", {{"move_time_s", 99}}}})["field"],
            "point.move_time_s");
  EXPECT_EQ(problem_field({{"scenario", "paper-claim"}, {"law", "Nope"}})["field"], "law");
  const json axis{{"parameter", "tr5_s"}, {"from", 0.01}, {"to", 0.1}, {"points", 500}};
  const json small{{"parameter", "model_error_percent.damping"}, {"from", -10}, {"to", 10}, {"points", 3}};
  EXPECT_EQ(problem_field({{"scenario", "paper-claim"}, {"law", "MBC"}, {"map", {{"x", axis}, {"y", small}}}})["field"],
            "map.x.points");
  // A map is about one law.
  EXPECT_EQ(problem_field({{"scenario", "paper-claim"}, {"map", {{"x", small}, {"y", small}}}})["field"], "law");
  EXPECT_EQ(problem_field({{"scenario", "paper-claim"}, {"frequency_response", {{"joints", {3}}}}})["field"],
            "frequency_response.joints");
  EXPECT_EQ(problem_field({{"scenario", "paper-claim"}, {"frequency_response", {{"to_Hz", 6000}}}})["field"],
            "frequency_response.to_Hz");
}

}  // namespace
}  // namespace flextune::server::test
