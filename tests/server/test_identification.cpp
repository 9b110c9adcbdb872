// POST /api/v1/identification/{geometric,dynamic,modal} as plain functions:
// CSV bodies from the measurement generator come back as the parameters that
// generated them; bad bodies and queries get problems naming the field.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "flextune/api/identification_csv.hpp"
#include "flextune/api/robot_json.hpp"
#include "flextune/identification/measurement_generator.hpp"
#include "flextune/server/router.hpp"
#include "test_support.hpp"

namespace flextune::server::test {
namespace {

using nlohmann::json;
using http::status;
using http::verb;

/// The paper's Table 1 (docs/identification/paper-table1.csv).
constexpr const char* kTable1 =
    "q2_deg,f1_Hz,f2_Hz,zeta1,zeta2\n0,20.33,81.96,0.0951,0.0218\n45,24,80,,\n90,31.98,75.01,,\n";

class Identification : public ::testing::Test {
 protected:
  Identification() : context_(test_settings(data_.path())) {}
  Response post(const std::string& target, const std::string& csv, const std::string& type = "text/csv") {
    return handle_request(make_request(verb::post, target, csv, type), context_);
  }
  json problem(const Response& r, status expected) {
    EXPECT_EQ(r.result(), expected) << r.body();
    EXPECT_EQ(r[http::field::content_type], "application/problem+json");
    return body_json(r);
  }
  RobotParameters paper() { return context_.robots("scara-s600"); }
  TemporaryDirectory data_;
  Context context_;
};

TEST_F(Identification, GeometricGivesTheLengthsBackAndARobot) {
  identification::GeometricGeneratorSettings g;
  const std::string csv = api::geometric_to_csv(identification::generate_geometric(g), {"test data"});
  const Response r = post("/api/v1/identification/geometric?id=my-robot", csv);
  ASSERT_EQ(r.result(), status::ok) << r.body();
  const json body = body_json(r);
  EXPECT_EQ(body["kind"], "geometric");
  EXPECT_EQ(body["base_robot"], "scara-s600");
  ASSERT_EQ(body["estimates"].size(), 2u);
  const double l1 = body["estimates"][0]["value"], s1 = body["estimates"][0]["sigma"];
  EXPECT_LE(std::abs(l1 - g.lengths_m(0)), 3 * s1);
  ASSERT_EQ(body["circles"].size(), 2u);
  EXPECT_EQ(body["circles"][0]["points_m"].size(), 20u);
  EXPECT_EQ(body["validation"]["points"].size(), 5u);
  // The robot document is a valid robot file with the identified lengths.
  const RobotParameters robot = api::robot_from_json(body["robot"]);
  EXPECT_EQ(robot.id, "my-robot");
  EXPECT_EQ(robot.joints[0].length_m, l1);
  EXPECT_EQ(robot.joints[0].mass_kg, paper().joints[0].mass_kg);
  EXPECT_FALSE(body["notes"].empty());
}

TEST_F(Identification, ModalFitsTable1) {
  const Response r = post("/api/v1/identification/modal", kTable1, "text/csv; charset=utf-8");
  ASSERT_EQ(r.result(), status::ok) << r.body();
  const json body = body_json(r);
  ASSERT_EQ(body["rows"].size(), 3u);
  EXPECT_EQ(body["rows"][2]["q2_deg"], 90.0);
  EXPECT_EQ(body["rows"][2]["measured_Hz"][0], 31.98);
  ASSERT_EQ(body["estimates"].size(), 4u);  // k1, k2, c1, c2
  const RobotParameters robot = api::robot_from_json(body["robot"]);
  EXPECT_EQ(robot.joints[0].stiffness_N_m_per_rad, body["estimates"][0]["value"].get<double>());
  EXPECT_EQ(robot.measured_modes.size(), 3u);
  EXPECT_EQ(robot.id, "scara-s600-identified");
}

TEST_F(Identification, DynamicGivesTheBaseParametersBack) {
  identification::DynamicGeneratorSettings d;
  d.robot = paper();
  d.sample_period_s = 2e-3;
  const std::string csv = api::dynamic_to_csv(identification::generate_dynamic(d), {});
  ASSERT_LT(csv.size(), kMaxRequestBodyBytes);
  const Response r =
      post("/api/v1/identification/dynamic?torque_constant_1=5&torque_constant_2=2.5&points=100", csv);
  ASSERT_EQ(r.result(), status::ok) << r.body().substr(0, 2000);
  const json body = body_json(r);
  const InertialConstants truth = inertial_constants(d.robot);
  // Within 1 %: the flexibility bias (0.2 %, tests/identification) plus the noise.
  EXPECT_NEAR(body["estimates"][0]["value"].get<double>(), truth.alpha_kg_m2, 0.01 * truth.alpha_kg_m2);
  EXPECT_NEAR(body["estimates"][1]["value"].get<double>(), truth.beta_kg_m2, 0.01 * truth.beta_kg_m2);
  EXPECT_NEAR(body["dry_friction_estimates"][0]["value"].get<double>(), 2.73, 0.05);
  ASSERT_EQ(body["traces"].size(), 8u);
  EXPECT_EQ(body["traces"][4]["kind"], "fast");
  EXPECT_EQ(body["traces"][4]["t_s"].size(), 100u);
  EXPECT_EQ(body["traces"][4]["model1_N_m"].size(), 100u);
  const RobotParameters robot = api::robot_from_json(body["robot"]);
  EXPECT_NEAR(inertial_constants(robot).beta_kg_m2, body["estimates"][1]["value"].get<double>(), 1e-12);
  EXPECT_EQ(work_kind(make_request(verb::post, "/api/v1/identification/dynamic", "", "text/csv")), Work::simulation);
}

TEST_F(Identification, BadCsvNamesTheLineAndTheColumn) {
  const json p = problem(post("/api/v1/identification/modal", "q2_deg,f1_Hz,f2_Hz,zeta1,zeta2\n0,20,abc,,\n"),
                         status::unprocessable_entity);
  ASSERT_TRUE(has_error_field(p, "line 2, column f2_Hz")) << p.dump();
  EXPECT_EQ(p["errors"][0]["value"], "\"abc\"");
  EXPECT_EQ(p["errors"][0]["limit"], "must be a number");
  const json header = problem(post("/api/v1/identification/geometric", "x,y\n1,2\n"), status::unprocessable_entity);
  EXPECT_TRUE(has_error_field(header, "line 1 (header)")) << header.dump();
  // A long header of two-byte characters ("é" is C3 A9) is cut between
  // characters, so the problem is valid UTF-8 with no replacement character.
  std::string accents;
  for (int i = 0; i < 100; ++i) accents += "\xC3\xA9";
  const json cut = problem(post("/api/v1/identification/geometric", accents + "\n1,2\n"), status::unprocessable_entity);
  const std::string shown = cut["errors"][0]["value"].get<std::string>();
  EXPECT_EQ(shown, "\"" + accents.substr(0, 56) + "...\"");
  const json ratio = problem(post("/api/v1/identification/modal", "q2_deg,f1_Hz,f2_Hz,zeta1,zeta2\n0,20,80,9.5,\n"),
                             status::unprocessable_entity);
  EXPECT_TRUE(has_error_field(ratio, "line 2, column zeta1")) << ratio.dump();
  // Too few configurations for the fit: the core's message comes through.
  const json rows = problem(post("/api/v1/identification/modal", "q2_deg,f1_Hz,f2_Hz,zeta1,zeta2\n0,20,80,,\n"),
                            status::unprocessable_entity);
  EXPECT_TRUE(has_error_field(rows, "modes")) << rows.dump();
}

TEST_F(Identification, RequestErrorsNameTheField) {
  EXPECT_TRUE(has_error_field(problem(post("/api/v1/identification/modal", kTable1, "application/json"),
                                      status::unsupported_media_type),
                              "Content-Type"));
  EXPECT_TRUE(has_error_field(problem(post("/api/v1/identification/dynamic", "x"), status::bad_request),
                              "torque_constant_1"));
  EXPECT_TRUE(has_error_field(problem(post("/api/v1/identification/modal?base=nope", kTable1), status::not_found),
                              "robot"));
  EXPECT_TRUE(has_error_field(problem(post("/api/v1/identification/modal?id=Bad_Id", kTable1), status::bad_request),
                              "id"));
  EXPECT_TRUE(has_error_field(problem(post("/api/v1/identification/thermal", kTable1), status::not_found), "kind"));
  const Response get = handle_request(make_request(verb::get, "/api/v1/identification/modal"), context_);
  EXPECT_EQ(get.result(), status::method_not_allowed);
  EXPECT_EQ(get[http::field::allow], "POST");
}

}  // namespace
}  // namespace flextune::server::test
