// POST /api/v1/sensitivity as a plain function: sweeps and the minimum-tr5
// search over core's sweep API, and the request's validation.
#include <gtest/gtest.h>

#include "flextune/server/router.hpp"
#include "test_support.hpp"

namespace flextune::server::test {
namespace {

using nlohmann::json;
using http::status;
using http::verb;

class Sensitivity : public ::testing::Test {
 protected:
  Sensitivity() : context_(test_settings(data_.path())) {}
  Response post(const json& body) {
    return handle_request(make_request(verb::post, "/api/v1/sensitivity", body.dump()), context_);
  }
  TemporaryDirectory data_;
  Context context_;
};

TEST_F(Sensitivity, SweepsAModelErrorOverAGrid) {
  const Response r = post({{"scenario", "paper-table4"},
                           {"law", "MBC"},
                           {"parameter", "model_error_percent.damping"},
                           {"from", -10},
                           {"to", 10},
                           {"step", 10}});
  ASSERT_EQ(r.result(), status::ok) << r.body();
  const json body = body_json(r);
  EXPECT_EQ(body["mode"], "sweep");
  ASSERT_EQ(body["points"].size(), 3u);
  EXPECT_EQ(body["points"][0]["value"], -10.0);
  ASSERT_EQ(body["points"][1]["laws"].size(), 1u);
  EXPECT_EQ(body["points"][1]["laws"][0]["label"], "MBC");
  EXPECT_EQ(body["points"][0]["laws"][0]["model_error_percent"]["damping"], -10.0);
  // The exact model (0 %) tracks best.
  const auto ex = [&](int i) { return body["points"][i]["laws"][0]["metrics"]["max_abs_ex_m"].get<double>(); };
  EXPECT_LT(ex(1), ex(0));
  EXPECT_LT(ex(1), ex(2));
}

TEST_F(Sensitivity, FindsTheSmallestSettlingTr5) {
  const Response r = post({{"scenario", "paper-table4"}, {"mode", "minimum_tr5"}, {"law", "Rigid"},
                           {"tr5_min_s", 0.05}, {"tr5_max_s", 1.0}});
  ASSERT_EQ(r.result(), status::ok) << r.body();
  const json row = body_json(r)["rows"][0];
  EXPECT_TRUE(row["value"].is_null());
  ASSERT_TRUE(row["found"].get<bool>()) << row.dump();
  EXPECT_GE(row["tr5_s"].get<double>(), 0.05);
  EXPECT_LE(row["tr5_s"].get<double>(), 1.0);
  EXPECT_GT(row["simulations"].get<int>(), 3);
  EXPECT_EQ(row["at_minimum"]["status"], "ok");
}

TEST_F(Sensitivity, EachSweptScenarioIsValidatedOnce) {
  // Issue 14 point 1: the request's scenario once where it is parsed, then
  // each value's scenario once where the value is set; the runs and the
  // search's evaluations (each a tr5 on a validated scenario) never again.
  const auto validations_of = [&](const json& body) {
    const long before = scenario_validations();
    const Response r = post(body);
    EXPECT_EQ(r.result(), status::ok) << r.body();
    return scenario_validations() - before;
  };
  const json sweep{{"scenario", "paper-table4"}, {"parameter", "model_error_percent.damping"},
                   {"from", -10},                {"to", 10},
                   {"step", 10}};
  EXPECT_EQ(validations_of(sweep), 1 + 3);  // every law of 3 values
  json one_law = sweep;
  one_law["law"] = "MBC";
  EXPECT_EQ(validations_of(one_law), 1 + 3);
  // The search runs more than 3 simulations per row; none validates.
  const json search{{"scenario", "paper-table4"}, {"mode", "minimum_tr5"}, {"law", "Rigid"},
                    {"tr5_min_s", 0.05},          {"tr5_max_s", 1.0}};
  EXPECT_EQ(validations_of(search), 1 + 1);  // the one law kept
  json rows = search;
  rows["parameter"] = "model_error_percent.stiffness";
  rows["from"] = 0;
  rows["to"] = 10;
  rows["step"] = 10;
  EXPECT_EQ(validations_of(rows), 1 + 2);
}

TEST_F(Sensitivity, RequestErrorsNameTheField) {
  const auto problem_of = [&](const json& body) {
    const Response r = post(body);
    EXPECT_EQ(r.result(), status::unprocessable_entity) << r.body();
    return body_json(r);
  };
  EXPECT_TRUE(has_error_field(problem_of({{"law", "MBC"}}), "scenario"));
  EXPECT_TRUE(has_error_field(problem_of({{"scenario", "paper-table4"}}), "parameter"));
  EXPECT_TRUE(has_error_field(problem_of({{"scenario", "paper-table4"}, {"mode", "guess"}}), "mode"));
  EXPECT_TRUE(has_error_field(problem_of({{"scenario", "paper-table4"}, {"parameter", "tr5_s"}, {"from", 0.01}}), "to"));
  EXPECT_TRUE(has_error_field(
      problem_of({{"scenario", "paper-table4"}, {"parameter", "gains.kq"}, {"from", 1}, {"to", 2}, {"step", 1}}),
      "parameter"));
  const json too_many =
      problem_of({{"scenario", "paper-table4"}, {"parameter", "tr5_s"}, {"from", 0.01}, {"to", 0.5}, {"step", 0.001}});
  EXPECT_TRUE(has_error_field(too_many, "step")) << too_many.dump();
  EXPECT_TRUE(has_error_field(problem_of({{"scenario", "paper-table4"}, {"mode", "minimum_tr5"}}), "law"));
  EXPECT_TRUE(has_error_field(problem_of({{"scenario", "paper-table4"}, {"extra", 1}}), "extra"));
  const Response missing = post({{"scenario", "no-such-preset"}, {"parameter", "tr5_s"}});
  EXPECT_EQ(missing.result(), status::not_found);
}

}  // namespace
}  // namespace flextune::server::test
