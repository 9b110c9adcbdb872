// The request handlers as plain functions: handle_request(request, context)
// for every endpoint and every error class it can answer, no sockets.
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "../api/schema_validator.hpp"
#include "flextune/arm_model.hpp"
#include "flextune/law_registry.hpp"
#include "flextune/robot.hpp"
#include "flextune/server/result_cache.hpp"
#include "flextune/server/router.hpp"
#include "test_support.hpp"

namespace flextune::server::test {
namespace {

using nlohmann::json;
using http::status;
using http::verb;

class Handlers : public ::testing::Test {
 protected:
  Handlers() : context_(test_settings(data_.path())) {}

  Response call(verb method, const std::string& target, const std::string& body = "",
                const std::string& content_type = "application/json") {
    return handle_request(make_request(method, target, body, content_type), context_);
  }
  Response call(Request request) { return handle_request(request, context_); }

  /// A problem response with `expected` status; returns its body.
  json expect_problem(const Response& response, status expected) {
    EXPECT_EQ(response.result(), expected) << response.body();
    EXPECT_EQ(response[http::field::content_type], "application/problem+json");
    json problem = body_json(response);
    EXPECT_EQ(problem.at("status"), static_cast<unsigned>(expected));
    EXPECT_TRUE(problem.at("type").is_string());
    EXPECT_TRUE(problem.at("title").is_string());
    EXPECT_TRUE(problem.at("detail").is_string());
    EXPECT_TRUE(problem.at("errors").is_array());
    return problem;
  }

  TemporaryDirectory data_;
  Context context_;
};

const api::test::SchemaValidator& schemas() {
  static const api::test::SchemaValidator validator(FLEXTUNE_SCHEMA_DIR);
  return validator;
}

std::string small_scenario(double duration_s = 1.0) {
  json scenario = json::parse(preset_text("paper-table4"));
  scenario["duration_s"] = duration_s;
  return scenario.dump();
}

TEST_F(Handlers, HealthSaysOkAndHowBusy) {
  const Response r = call(verb::get, "/api/v1/health");
  ASSERT_EQ(r.result(), status::ok);
  const json body = body_json(r);
  EXPECT_EQ(body["status"], "ok");
  EXPECT_EQ(body["max_concurrent_simulations"], 4);  // 2 x 2 threads
  EXPECT_EQ(body["simulations_in_progress"], 0);
  EXPECT_EQ(body["open_connections"], 0);  // called without a connection
  EXPECT_EQ(body["max_connections"], 1000);
}

TEST_F(Handlers, LawsListTheRegistryAndEachRuns) {
  const Response r = call(verb::get, "/api/v1/laws");
  ASSERT_EQ(r.result(), status::ok);
  const json body = body_json(r);
  ASSERT_EQ(body["laws"].size(), kLawRegistry.size());
  for (size_t i = 0; i < kLawRegistry.size(); ++i) {
    const json& law = body["laws"][i];
    EXPECT_EQ(law["name"], std::string(kLawRegistry[i].name));
    EXPECT_EQ(law["parameters"].size(), kLawRegistry[i].parameters.size());
  }
  const json& feedback = body["laws"][static_cast<size_t>(LawKind::torque_feedback)];
  EXPECT_EQ(feedback["gain_rule"], "eq10");
  EXPECT_EQ(feedback["gain_units"]["kp"], "N m/rad");
  EXPECT_EQ(feedback["parameters"][1]["name"], "torque_noise_N_m");
  EXPECT_EQ(feedback["parameters"][1]["noise"], true);
  // Every listed law, with its listed parameters at their defaults, runs.
  json scenario = json::parse(small_scenario(0.2));
  scenario["laws"] = json::array();
  for (const json& law : body["laws"]) {
    json parameters = json::object();
    for (const json& p : law["parameters"]) parameters[p["name"].get<std::string>()] = p["default"];
    scenario["laws"].push_back({{"law", law["name"]}, {"tr5_s", law["gain_rule"] == "eq9" ? 0.0143 : 0.103},
                                {"parameters", parameters}});
  }
  const Response run = call(verb::post, "/api/v1/simulations?points=0", scenario.dump());
  ASSERT_EQ(run.result(), status::ok) << run.body();
  const json result = body_json(run);
  ASSERT_EQ(result["laws"].size(), kLawRegistry.size());
  for (const json& law : result["laws"]) EXPECT_EQ(law["status"], "ok") << law["law"];
  expect_problem(call(verb::post, "/api/v1/laws", "{}"), status::method_not_allowed);
}

TEST_F(Handlers, RobotsListAndOne) {
  const json list = body_json(call(verb::get, "/api/v1/robots"));
  std::set<std::string> ids;  // the shipped robot files (presets/robots)
  for (const json& robot : list["robots"]) ids.insert(robot["id"].get<std::string>());
  EXPECT_EQ(ids, (std::set<std::string>{"articulated-3r", "planar-3r", "puma560", "scara-s600", "scara-s600-urdf"}));
  const Response one = call(verb::get, "/api/v1/robots/scara-s600");
  ASSERT_EQ(one.result(), status::ok);
  EXPECT_TRUE(schemas().validate(body_json(one), "robot.schema.json").empty());
  EXPECT_EQ(body_json(one)["joints"][1]["stiffness_N_m_per_rad"], 12062);
}

TEST_F(Handlers, ARobotsJointPositionsAreItsForwardKinematics) {
  // The articulated arm stretched out along x (its URDF): the waist at the
  // base, the shoulder 0.3 m up, the elbow 0.4 m out, the tip 0.35 m further;
  // raised straight up by the shoulder, the arm points along z.
  const Response r = call(verb::post, "/api/v1/robots/articulated-3r/joint_positions",
                          R"({"q_rad": [[0, 0, 0], [0.5, 1.5707963267948966, 0]]})");
  ASSERT_EQ(r.result(), status::ok) << r.body();
  const json body = body_json(r);
  EXPECT_EQ(body["spatial"], true);
  ASSERT_EQ(body["points_m"].size(), 2u);
  const std::vector<std::array<double, 3>> out{{0, 0, 0}, {0, 0, 0.3}, {0.4, 0, 0.3}, {0.75, 0, 0.3}};
  const std::vector<std::array<double, 3>> up{{0, 0, 0}, {0, 0, 0.3}, {0, 0, 0.7}, {0, 0, 1.05}};
  for (std::size_t k = 0; k < 4; ++k) {
    for (std::size_t c = 0; c < 3; ++c) {
      EXPECT_NEAR(body["points_m"][0][k][c].get<double>(), out[k][c], 1e-12) << k << " " << c;
      EXPECT_NEAR(body["points_m"][1][k][c].get<double>(), up[k][c], 1e-12) << k << " " << c;
    }
  }
  // A planar robot's points are x and y only.
  const json planar = body_json(call(verb::post, "/api/v1/robots/scara-s600/joint_positions", R"({"q_rad": [[0, 0]]})"));
  EXPECT_EQ(planar["spatial"], false);
  EXPECT_EQ(planar["points_m"][0].size(), 3u);
  EXPECT_EQ(planar["points_m"][0][2].size(), 2u);
  // Bad poses are refused by field, naming the limit; another leaf is 404, GET 405.
  const json wrong_count = expect_problem(
      call(verb::post, "/api/v1/robots/articulated-3r/joint_positions", R"({"q_rad": [[0, 0]]})"), status::unprocessable_entity);
  EXPECT_TRUE(has_error_field(wrong_count, "q_rad[0]"));
  const json not_a_number = expect_problem(
      call(verb::post, "/api/v1/robots/articulated-3r/joint_positions", R"({"q_rad": [[0, "x", 1e300]]})"),
      status::unprocessable_entity);
  EXPECT_TRUE(has_error_field(not_a_number, "q_rad[0][1]"));
  EXPECT_TRUE(has_error_field(not_a_number, "q_rad[0][2]"));
  std::string many = R"({"q_rad": [)";
  for (int k = 0; k < 65; ++k) many += std::string(k ? "," : "") + "[0, 0, 0]";
  expect_problem(call(verb::post, "/api/v1/robots/articulated-3r/joint_positions", many + "]}"),
                 status::unprocessable_entity);
  expect_problem(call(verb::post, "/api/v1/robots/articulated-3r/inverse", "{}"), status::not_found);
  expect_problem(call(verb::get, "/api/v1/robots/articulated-3r/joint_positions"), status::method_not_allowed);
  expect_problem(call(verb::post, "/api/v1/robots/no-such/joint_positions", R"({"q_rad": [[0]]})"), status::not_found);
}

TEST_F(Handlers, UnknownRobotIs404AndBadIdToo) {
  expect_problem(call(verb::get, "/api/v1/robots/puma-560"), status::not_found);
  const json problem = expect_problem(call(verb::get, "/api/v1/robots/Bad_Id"), status::not_found);
  EXPECT_TRUE(has_error_field(problem, "id"));
}

TEST_F(Handlers, WrongMethodIs405WithAllow) {
  const Response r = call(verb::delete_, "/api/v1/robots");
  expect_problem(r, status::method_not_allowed);
  EXPECT_EQ(r[http::field::allow], "GET, HEAD");
  EXPECT_EQ(call(verb::get, "/api/v1/simulations")[http::field::allow], "POST");
  EXPECT_EQ(call(verb::post, "/api/v1/presets/x", "{}")[http::field::allow], "GET, HEAD, PUT, DELETE");
}

TEST_F(Handlers, WorkKindsComeFromTheRouteTable) {
  // The router and work_kind read one table: each computing POST runs on the
  // worker pool with a slot, preset writes on the preset pool, the rest on the I/O thread.
  for (const char* path : {"/api/v1/simulations", "/api/v1/comparisons", "/api/v1/sensitivity",
                           "/api/v1/identification/modal"}) {
    EXPECT_EQ(work_kind(make_request(verb::post, path, "{}")), Work::simulation) << path;
  }
  // Analyses have slots of their own, so the page's previews cannot crowd them out.
  EXPECT_EQ(work_kind(make_request(verb::post, "/api/v1/analysis", "{}")), Work::analysis);
  EXPECT_EQ(work_kind(make_request(verb::post, "/api/v1/shapers", "{}")), Work::analysis);
  EXPECT_EQ(work_kind(make_request(verb::put, "/api/v1/presets/a", "{}")), Work::preset_write);
  EXPECT_EQ(work_kind(make_request(verb::delete_, "/api/v1/presets/a", "")), Work::preset_write);
  for (const auto& [method, path] : std::vector<std::pair<verb, const char*>>{
           {verb::get, "/api/v1/analysis"}, {verb::get, "/api/v1/shapers"}, {verb::get, "/api/v1/presets/a"}, {verb::post, "/api/v1/presets"},
           {verb::put, "/api/v1/simulations"}, {verb::post, "/api/v1/nothing-here"}, {verb::get, "/index.html"}}) {
    EXPECT_EQ(work_kind(make_request(method, path, "")), Work::io_thread) << path;
  }
}

TEST_F(Handlers, UnknownApiPathIs404) {
  expect_problem(call(verb::get, "/api/v1/nothing-here"), status::not_found);
  expect_problem(call(verb::get, "/api/v1/robots/scara-s600/extra"), status::not_found);
}

TEST_F(Handlers, SimulationGivesEveryLawWithDecimatedSeriesMatchingTheSchema) {
  const Response r = call(verb::post, "/api/v1/simulations?points=50", preset_text("paper-table4"));
  ASSERT_EQ(r.result(), status::ok) << r.body();
  EXPECT_EQ(r[http::field::content_type], "application/json");
  const json body = body_json(r);
  const auto errors = schemas().validate(body, "result.schema.json");
  EXPECT_TRUE(errors.empty()) << errors.front();
  ASSERT_EQ(body["laws"].size(), 3u);
  EXPECT_EQ(body["laws"][0]["label"], "MBC");
  EXPECT_EQ(body["laws"][0]["status"], "ok");
  const auto& t = body["laws"][0]["series"]["t_s"];
  EXPECT_EQ(t.size(), 50u);
  EXPECT_DOUBLE_EQ(t.back().get<double>(), 2.0);  // the last sample is kept
  // MBC on the exact model follows the move to within micrometres (Table 4).
  EXPECT_LT(body["laws"][0]["metrics"]["max_abs_ex_m"].get<double>(), 1e-5);
  EXPECT_GT(body["laws"][1]["metrics"]["max_abs_ex_m"].get<double>(), 1e-4);
}

TEST_F(Handlers, SimulationDefaultsTo500PointsAndZeroMeansMetricsOnly) {
  const json full = body_json(call(verb::post, "/api/v1/simulations", small_scenario()));
  EXPECT_EQ(full["laws"][2]["series"]["x_m"].size(), 500u);
  const json metrics_only = body_json(call(verb::post, "/api/v1/simulations?points=0", small_scenario()));
  EXPECT_FALSE(metrics_only["laws"][0].contains("series"));
}

TEST_F(Handlers, SimulationSeriesCarryOnlyTheColumnsAskedForAndAnUnknownOneIsNamed) {
  const json some = body_json(call(verb::post, "/api/v1/simulations?points=20&columns=ex_m,e1_rad", small_scenario()));
  const auto& series = some["laws"][0]["series"];
  std::vector<std::string> names;
  for (const auto& [name, values] : series.items()) {
    names.push_back(name);
    EXPECT_EQ(values.size(), 20u) << name;
  }
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"e1_rad", "ex_m", "t_s"}));  // t_s always
  const auto errors = schemas().validate(some, "result.schema.json");
  EXPECT_TRUE(errors.empty()) << errors.front();
  // The same values as in the full series.
  const json full = body_json(call(verb::post, "/api/v1/simulations?points=20", small_scenario()));
  EXPECT_EQ(series["ex_m"], full["laws"][0]["series"]["ex_m"]);
  const json problem =
      expect_problem(call(verb::post, "/api/v1/simulations?columns=ex_m,speed", small_scenario()), status::bad_request);
  EXPECT_EQ(problem["errors"][0]["field"], "columns");
  EXPECT_EQ(problem["errors"][0]["value"], "speed");
  EXPECT_NE(problem["errors"][0]["limit"].get<std::string>().find("torque2_N_m"), std::string::npos);
}

TEST_F(Handlers, ASimulationValidatesItsScenarioOnce) {
  // A slider step is one POST (issue 14 point 1): its scenario is validated
  // where it is parsed, and nothing downstream (simulate, each law, the
  // convergence check's second runs) validates it again.
  for (const char* target : {"/api/v1/simulations?points=10", "/api/v1/simulations?points=0&check_convergence=true"}) {
    const long before = scenario_validations();
    const Response r = call(verb::post, target, preset_text("paper-table4"));
    ASSERT_EQ(r.result(), status::ok) << r.body();
    EXPECT_EQ(scenario_validations() - before, 1) << target;
  }
}

TEST_F(Handlers, ACheckedSimulationSaysWhichNumbersTheIntegrationBacks) {
  const Response r = call(verb::post, "/api/v1/simulations?points=0&check_convergence=true", preset_text("paper-table4"));
  ASSERT_EQ(r.result(), status::ok) << r.body();
  const json body = body_json(r);
  const auto errors = schemas().validate(body, "result.schema.json");
  EXPECT_TRUE(errors.empty()) << errors.front();
  // MBC with an exact model tracks exactly: its max |ex| is integration noise.
  const json& mbc = body["laws"][0]["convergence"];
  EXPECT_EQ(mbc["metrics"][0]["name"], "max_abs_ex_m");
  EXPECT_EQ(mbc["metrics"][0]["verdict"], "below_resolution");
  EXPECT_GE(mbc["metrics"][0]["bound"].get<double>(), body["laws"][0]["metrics"]["max_abs_ex_m"].get<double>());
  // The rigid law's millimetres are real.
  EXPECT_EQ(body["laws"][1]["convergence"]["metrics"][0]["verdict"], "converged");
  // Unchecked runs carry no verdict, and a checked one is not answered from the unchecked one's cache.
  const json unchecked = body_json(call(verb::post, "/api/v1/simulations?points=0", preset_text("paper-table4")));
  EXPECT_FALSE(unchecked["laws"][0].contains("convergence"));
  const json again = body_json(call(verb::post, "/api/v1/simulations?points=0&check_convergence=true", preset_text("paper-table4")));
  EXPECT_TRUE(again["laws"][0].contains("convergence"));
  const json problem = expect_problem(call(verb::post, "/api/v1/simulations?check_convergence=yes", small_scenario()),
                                      status::bad_request);
  EXPECT_EQ(problem["errors"][0]["field"], "check_convergence");
  EXPECT_EQ(problem["errors"][0]["value"], "yes");
  EXPECT_EQ(problem["errors"][0]["limit"], "must be true or false");
}

TEST_F(Handlers, ARepeatedSimulationIsAnsweredFromTheCacheWithTheSameBody) {
  const std::string target = "/api/v1/simulations?points=30&columns=ex_m";
  const Response first = call(verb::post, target, small_scenario());
  const Response again = call(verb::post, target, small_scenario());
  ASSERT_EQ(again.result(), status::ok);
  EXPECT_EQ(first["X-FlexTune-Cache"], "miss");
  EXPECT_EQ(again["X-FlexTune-Cache"], "hit");
  EXPECT_EQ(again.body(), first.body());
  EXPECT_EQ(again[http::field::content_type], "application/json");
  // Another query, format or scenario is another entry.
  EXPECT_EQ(call(verb::post, "/api/v1/simulations?points=31&columns=ex_m", small_scenario())["X-FlexTune-Cache"], "miss");
  EXPECT_EQ(call(verb::post, target + "&format=csv", small_scenario())["X-FlexTune-Cache"], "miss");
  json other = json::parse(small_scenario());
  other["duration_s"] = 0.3;
  EXPECT_EQ(call(verb::post, target, other.dump())["X-FlexTune-Cache"], "miss");
  EXPECT_EQ(context_.simulation_cache.hits(), 1u);
}

TEST_F(Handlers, ARunCutShortByItsWallClockBudgetIsNotCached) {
  ServerSettings settings = test_settings(data_.path());
  settings.simulation_budget_s = 1e-6;  // far too short for any run
  Context tight(settings);
  const auto run = [&] {
    return handle_request(make_request(verb::post, "/api/v1/simulations?points=0", small_scenario()), tight);
  };
  EXPECT_EQ(run()["X-FlexTune-Cache"], "miss");
  EXPECT_EQ(run()["X-FlexTune-Cache"], "miss");
  EXPECT_EQ(tight.simulation_cache.bytes(), 0u);
}

TEST(ResultCache, DropsTheLeastRecentlyUsedToStayWithinItsBytes) {
  ResultCache cache(400);  // entries of at most 100 bytes
  cache.store("a", std::string(90, 'a'));
  cache.store("b", std::string(90, 'b'));
  cache.store("c", std::string(90, 'c'));
  ASSERT_TRUE(cache.find("a"));  // a is now the most recent
  cache.store("d", std::string(90, 'd'));
  cache.store("e", std::string(90, 'e'));  // over 400: b goes, then c is the oldest
  EXPECT_FALSE(cache.find("b"));
  EXPECT_TRUE(cache.find("a"));
  EXPECT_TRUE(cache.find("e"));
  EXPECT_LE(cache.bytes(), 400u);
  cache.store("big", std::string(200, 'x'));  // over a quarter: not stored
  EXPECT_FALSE(cache.find("big"));
  cache.store("a", "new");
  EXPECT_EQ(*cache.find("a"), "new");
}

TEST_F(Handlers, ABodyWithARepeatedKeyIs400NamingTheKey) {
  // The last duration_s would otherwise win silently.
  std::string body = small_scenario();
  body.insert(body.rfind('}'), R"(, "duration_s": 60)");
  const json problem = expect_problem(call(verb::post, "/api/v1/simulations?points=0", body), status::bad_request);
  ASSERT_EQ(problem["errors"].size(), 1u) << problem.dump();
  EXPECT_EQ(problem["errors"][0]["field"], "duration_s");
  EXPECT_NE(problem["errors"][0]["limit"].get<std::string>().find("must not repeat a key"), std::string::npos);
}

TEST_F(Handlers, SimulationAsCsvByQueryOrAccept) {
  const Response by_query = call(verb::post, "/api/v1/simulations?format=csv&points=5", small_scenario());
  ASSERT_EQ(by_query.result(), status::ok);
  EXPECT_EQ(by_query[http::field::content_type], "text/csv; charset=utf-8");
  EXPECT_EQ(by_query.body().rfind("t_s,law,qd1_rad", 0), 0u);
  // header + 5 rows for each of 3 laws
  EXPECT_EQ(std::count(by_query.body().begin(), by_query.body().end(), '\n'), 16);
  Request accept = make_request(verb::post, "/api/v1/simulations?points=5", small_scenario());
  accept.set(http::field::accept, "text/csv");
  EXPECT_EQ(call(accept).body(), by_query.body());
}

TEST_F(Handlers, SimulationBadJsonIs400WithThePosition) {
  const json problem = expect_problem(call(verb::post, "/api/v1/simulations", "{\"laws\": [}"), status::bad_request);
  ASSERT_EQ(problem["errors"].size(), 1u);
  EXPECT_EQ(problem["errors"][0]["field"], "(body)");
  EXPECT_NE(problem["errors"][0]["value"].get<std::string>().find("byte 11"), std::string::npos);
  EXPECT_EQ(problem["errors"][0]["limit"], "must be valid JSON");
}

TEST_F(Handlers, SimulationWithoutJsonContentTypeIs415) {
  const json problem =
      expect_problem(call(verb::post, "/api/v1/simulations", small_scenario(), "text/plain"), status::unsupported_media_type);
  EXPECT_EQ(problem["errors"][0]["field"], "Content-Type");
  EXPECT_EQ(problem["errors"][0]["value"], "text/plain");
  EXPECT_EQ(call(verb::post, "/api/v1/simulations", small_scenario(), "application/json; charset=utf-8").result(),
            status::ok);
}

TEST_F(Handlers, InvalidScenarioIs422NamingFieldValueAndLimit) {
  json scenario = json::parse(preset_text("paper-table4"));
  scenario["duration_s"] = 1000;
  scenario["laws"][1]["tr5_s"] = -1;
  const json problem = expect_problem(call(verb::post, "/api/v1/simulations", scenario.dump()), status::unprocessable_entity);
  bool duration_named = false;
  for (const auto& e : problem["errors"]) {
    if (e["field"] == "duration_s") {
      duration_named = true;
      EXPECT_EQ(e["value"], "1000");
      EXPECT_NE(e["limit"].get<std::string>().find("60"), std::string::npos) << e.dump();
    }
  }
  EXPECT_TRUE(duration_named) << problem.dump();
  EXPECT_TRUE(has_error_field(problem, "laws[1].tr5_s")) << problem.dump();
}

TEST_F(Handlers, TooManyPointsOrUnknownFormatIs400) {
  json problem = expect_problem(call(verb::post, "/api/v1/simulations?points=20001", small_scenario()), status::bad_request);
  EXPECT_EQ(problem["errors"][0]["field"], "points");
  EXPECT_EQ(problem["errors"][0]["value"], "20001");
  EXPECT_EQ(problem["errors"][0]["limit"], "must be a whole number in [0, 20000]");
  problem = expect_problem(call(verb::post, "/api/v1/simulations?format=xml", small_scenario()), status::bad_request);
  EXPECT_EQ(problem["errors"][0]["field"], "format");
}

TEST_F(Handlers, TheServerBudgetCapsEverySimulation) {
  ServerSettings settings = test_settings(data_.path());
  settings.simulation_budget_s = 1e-6;  // far too short for any run
  Context tight(settings);
  const Response r = handle_request(make_request(verb::post, "/api/v1/simulations?points=0", small_scenario()), tight);
  ASSERT_EQ(r.result(), status::ok);
  const json body = body_json(r);
  EXPECT_EQ(body["laws"][0]["status"], "diverged");
  EXPECT_NE(body["laws"][0]["diverged_reason"].get<std::string>().find("wall-clock budget"), std::string::npos);
  EXPECT_EQ(body["laws"][0]["divergence"]["kind"], "budget");
  EXPECT_EQ(body["laws"][0]["divergence"]["summary"].get<std::string>().rfind("Stopped: the run's wall-clock budget", 0),
            0u);
}

TEST_F(Handlers, ModalFrequenciesAtQ2) {
  const Response r = call(verb::get, "/api/v1/modal?q2=0");
  ASSERT_EQ(r.result(), status::ok) << r.body();
  const json body = body_json(r);
  EXPECT_EQ(body["robot"], "scara-s600");
  // The model's values at q2 = 0, as `flextune modal` prints them (Table 1
  // measures 20.33 Hz and 81.96 Hz; docs/model.md discusses the gap).
  EXPECT_NEAR(body["frequencies_Hz"][0].get<double>(), 20.66, 0.01);
  EXPECT_NEAR(body["frequencies_Hz"][1].get<double>(), 91.08, 0.01);
  const json at_90 = body_json(call(verb::get, "/api/v1/modal?q2=90&robot=scara-s600"));
  EXPECT_GT(at_90["frequencies_Hz"][0].get<double>(), body["frequencies_Hz"][0].get<double>());
}

TEST_F(Handlers, ModalNeedsAFiniteQ2InRangeAndAKnownRobot) {
  json problem = expect_problem(call(verb::get, "/api/v1/modal"), status::bad_request);
  EXPECT_EQ(problem["errors"][0]["field"], "q2");
  problem = expect_problem(call(verb::get, "/api/v1/modal?q2=nan"), status::bad_request);
  EXPECT_EQ(problem["errors"][0]["value"], "nan");
  problem = expect_problem(call(verb::get, "/api/v1/modal?q2=400"), status::bad_request);
  EXPECT_EQ(problem["errors"][0]["limit"], "must be a number in [-360, 360]");
  // strtod reads these as numbers (16, infinity, 16); a decimal number is asked for.
  for (const std::string q2 : {"0x10", "inf", "1e1000", "0X1p4", "%2010"}) {
    problem = expect_problem(call(verb::get, "/api/v1/modal?q2=" + q2), status::bad_request);
    EXPECT_EQ(problem["errors"][0]["field"], "q2") << q2;
  }
  expect_problem(call(verb::get, "/api/v1/modal?q2=10&robot=nobody"), status::not_found);
}

/// A presets directory of its own whose robots/ holds the paper's robot, the
/// same with a light third link ("three-link", presets/robots/planar-3r.json) and its first link alone
/// ("one-link"): the modal endpoint on arms other than the paper's two links.
class ModalOfAnyArm : public ::testing::Test {
 protected:
  ModalOfAnyArm() : context_(settings()) {}

  ServerSettings settings() {
    std::filesystem::create_directories(presets_.path() / "robots");
    const auto shipped = [](const std::string& id) {
      std::ifstream in(std::filesystem::path(FLEXTUNE_PRESET_DIR) / "robots" / (id + ".json"));
      return json::parse(in);
    };
    const json paper = shipped("scara-s600");
    json three = shipped("planar-3r");  // the paper's two joints and a light outer link
    three["id"] = "three-link";
    json one = three;
    one["id"] = "one-link";
    one["joints"] = json::array({paper["joints"][0]});
    for (const json& robot : {paper, three, one}) {
      std::ofstream(presets_.path() / "robots" / (robot["id"].get<std::string>() + ".json")) << robot.dump(2);
    }
    ServerSettings s = test_settings(data_.path());
    s.presets_dir = presets_.path();
    return s;
  }
  json get(const std::string& target, status expected = status::ok) {
    const Response r = handle_request(make_request(verb::get, target, "", "application/json"), context_);
    EXPECT_EQ(r.result(), expected) << target << ": " << r.body();
    return body_json(r);
  }

  TemporaryDirectory presets_, data_;
  Context context_;
};

TEST_F(ModalOfAnyArm, ThreeJointsHaveThreeModesSolvingKPhiEqualsW2APhiAtThePose) {
  const json body = get("/api/v1/modal?pose=0,30,-45&robot=three-link");
  EXPECT_EQ(body["pose_deg"], json::parse("[0, 30, -45]"));
  EXPECT_EQ(body["q2_deg"], 30);
  ASSERT_EQ(body["frequencies_Hz"].size(), 3u);
  ASSERT_EQ(body["mode_shapes"].size(), 3u);
  // The known answer: each mode solves K phi = w^2 A(q) phi at the pose,
  // with A from the arm's own model (not the handler's path).
  const RobotParameters robot = context_.robots("three-link");
  const auto arm = make_arm(robot);
  JointVector pose(3);
  pose << 0, 30 * kDegToRad, -45 * kDegToRad;
  const JointMatrix a = arm->mass_matrix(pose);
  const JointVector k = RobotModel(robot).stiffness();
  double previous = 0;
  for (size_t i = 0; i < 3; ++i) {
    const double f = body["frequencies_Hz"][i].get<double>();
    EXPECT_GT(f, previous) << "ascending";
    previous = f;
    JointVector phi(3);
    for (int j = 0; j < 3; ++j) phi(j) = body["mode_shapes"][i][static_cast<size_t>(j)].get<double>();
    EXPECT_NEAR(phi.norm(), 1.0, 1e-12);
    const double w2 = std::pow(2 * kPi * f, 2);
    const JointVector residual = k.asDiagonal() * phi - w2 * (a * phi);
    EXPECT_LT(residual.norm(), 1e-9 * (k.asDiagonal() * phi).norm()) << "mode " << i + 1;
  }
  // q2 alone is joint 2 of a pose with the others at 0.
  const json by_q2 = get("/api/v1/modal?q2=30&robot=three-link");
  EXPECT_EQ(by_q2["pose_deg"], json::parse("[0, 30, 0]"));
}

TEST_F(ModalOfAnyArm, ThePaperRobotsPoseAndQ2AgreeAndBadPosesAreRefusedByName) {
  const json by_q2 = get("/api/v1/modal?q2=45");
  const json by_pose = get("/api/v1/modal?pose=0,45");
  EXPECT_EQ(by_q2["frequencies_Hz"], by_pose["frequencies_Hz"]);
  EXPECT_EQ(by_q2["pose_deg"], json::parse("[0, 45]"));
  json problem = get("/api/v1/modal?pose=0,45&robot=three-link", status::bad_request);
  EXPECT_EQ(problem["errors"][0]["field"], "pose");
  EXPECT_EQ(problem["errors"][0]["value"], "0,45");
  EXPECT_EQ(problem["errors"][0]["limit"], "must be 3 comma-separated numbers in [-360, 360]");
  for (const std::string pose : {"0,45,", ",0,45", "0,45,1,2", "0,nan,1", "0,400,1", "0;45;1"}) {
    problem = get("/api/v1/modal?robot=three-link&pose=" + pose, status::bad_request);
    EXPECT_EQ(problem["errors"][0]["field"], "pose") << pose;
  }
  problem = get("/api/v1/modal?q2=10&pose=0,10", status::bad_request);
  EXPECT_EQ(problem["errors"][0]["field"], "pose");
}

TEST_F(ModalOfAnyArm, OneJointHasOneModeSqrtKOverIAndNoJoint2) {
  const json body = get("/api/v1/modal?pose=10&robot=one-link");
  ASSERT_EQ(body["frequencies_Hz"].size(), 1u);
  EXPECT_FALSE(body.contains("q2_deg"));
  // About its joint: I1 + m1 Lc1^2 (kg m^2); f = sqrt(k / I) / (2 pi).
  const double inertia = 0.082 + 12 * 0.12 * 0.12;
  EXPECT_NEAR(body["frequencies_Hz"][0].get<double>(), std::sqrt(124743 / inertia) / (2 * kPi), 1e-9);
  const json problem = get("/api/v1/modal?q2=10&robot=one-link", status::bad_request);
  EXPECT_EQ(problem["errors"][0]["field"], "q2");
  EXPECT_NE(problem["errors"][0]["limit"].get<std::string>().find("1 joint"), std::string::npos);
}

TEST_F(Handlers, PresetListHasBuiltInsWithETags) {
  const json body = body_json(call(verb::get, "/api/v1/presets"));
  bool found = false;
  for (const auto& p : body["presets"]) {
    if (p["name"] == "paper-table4") {
      found = true;
      EXPECT_TRUE(p["builtin"].get<bool>());
      EXPECT_EQ(p["etag"].get<std::string>().size(), 18u);
      EXPECT_FALSE(p["description"].get<std::string>().empty());
    }
  }
  EXPECT_TRUE(found);
}

TEST_F(Handlers, GetPresetGivesTheFileAndItsETagAnd304WhenUnchanged) {
  const Response r = call(verb::get, "/api/v1/presets/paper-table4");
  ASSERT_EQ(r.result(), status::ok);
  EXPECT_EQ(r.body(), preset_text("paper-table4"));
  const std::string etag(r[http::field::etag]);
  ASSERT_FALSE(etag.empty());
  Request again = make_request(verb::get, "/api/v1/presets/paper-table4");
  again.set(http::field::if_none_match, etag);
  EXPECT_EQ(call(again).result(), status::not_modified);
  expect_problem(call(verb::get, "/api/v1/presets/not-there"), status::not_found);
  const json problem = expect_problem(call(verb::get, "/api/v1/presets/Bad_Name"), status::bad_request);
  EXPECT_EQ(problem["errors"][0]["limit"], "must match [a-z0-9-]{1,64}");
}

TEST_F(Handlers, BuiltInPresetsAreReadOnly) {
  json problem = expect_problem(call(verb::put, "/api/v1/presets/paper-table4", small_scenario()), status::conflict);
  EXPECT_EQ(problem["errors"][0]["field"], "name");
  expect_problem(call(verb::delete_, "/api/v1/presets/paper-table4"), status::conflict);
  EXPECT_EQ(call(verb::get, "/api/v1/presets/paper-table4").body(), preset_text("paper-table4"));
}

TEST_F(Handlers, PutCreatesThenReplacesWithIfMatch) {
  const Response created = call(verb::put, "/api/v1/presets/my-run", small_scenario(1.0));
  ASSERT_EQ(created.result(), status::created) << created.body();
  const std::string etag(created[http::field::etag]);
  EXPECT_EQ(created[http::field::location], "/api/v1/presets/my-run");
  EXPECT_EQ(std::string(call(verb::get, "/api/v1/presets/my-run")[http::field::etag]), etag);
  EXPECT_TRUE(std::filesystem::exists(data_.path() / "presets" / "my-run.json"));

  Request stale = make_request(verb::put, "/api/v1/presets/my-run", small_scenario(1.5));
  stale.set(http::field::if_match, "\"0000000000000000\"");
  const json problem = expect_problem(call(stale), status::precondition_failed);
  EXPECT_EQ(problem["errors"][0]["field"], "If-Match");

  Request fresh = make_request(verb::put, "/api/v1/presets/my-run", small_scenario(1.5));
  fresh.set(http::field::if_match, etag);
  const Response replaced = call(fresh);
  ASSERT_EQ(replaced.result(), status::ok) << replaced.body();
  EXPECT_NE(std::string(replaced[http::field::etag]), etag);
  EXPECT_EQ(body_json(call(verb::get, "/api/v1/presets/my-run"))["duration_s"], 1.5);

  Request create_only = make_request(verb::put, "/api/v1/presets/my-run", small_scenario());
  create_only.set(http::field::if_none_match, "*");
  expect_problem(call(create_only), status::precondition_failed);
}

TEST_F(Handlers, PutValidatesBeforeSavingAndKeepsTheOldPreset) {
  ASSERT_EQ(call(verb::put, "/api/v1/presets/keep-me", small_scenario(1.0)).result(), status::created);
  const std::string before = call(verb::get, "/api/v1/presets/keep-me").body();
  json bad = json::parse(small_scenario());
  bad["move"]["goal"] = {1, "up"};
  const json problem = expect_problem(call(verb::put, "/api/v1/presets/keep-me", bad.dump()), status::unprocessable_entity);
  EXPECT_FALSE(problem["errors"].empty());
  expect_problem(call(verb::put, "/api/v1/presets/keep-me", "{not json"), status::bad_request);
  expect_problem(call(verb::put, "/api/v1/presets/keep-me", small_scenario(), "text/plain"), status::unsupported_media_type);
  EXPECT_EQ(call(verb::get, "/api/v1/presets/keep-me").body(), before);
  expect_problem(call(verb::put, "/api/v1/presets/new-bad", bad.dump()), status::unprocessable_entity);
  EXPECT_FALSE(std::filesystem::exists(data_.path() / "presets" / "new-bad.json"));
  const json name_problem = expect_problem(call(verb::put, "/api/v1/presets/" + std::string(65, 'a'), small_scenario()),
                                           status::bad_request);
  EXPECT_EQ(name_problem["errors"][0]["field"], "name");
}

TEST_F(Handlers, DeleteHonoursIfMatch) {
  const Response created = call(verb::put, "/api/v1/presets/to-delete", small_scenario());
  Request stale = make_request(verb::delete_, "/api/v1/presets/to-delete");
  stale.set(http::field::if_match, "\"1234\"");
  expect_problem(call(stale), status::precondition_failed);
  Request fresh = make_request(verb::delete_, "/api/v1/presets/to-delete");
  fresh.set(http::field::if_match, std::string(created[http::field::etag]));
  EXPECT_EQ(call(fresh).result(), status::no_content);
  expect_problem(call(verb::get, "/api/v1/presets/to-delete"), status::not_found);
  expect_problem(call(verb::delete_, "/api/v1/presets/to-delete"), status::not_found);
}

TEST_F(Handlers, UserPresetsAreListedAndRunnable) {
  ASSERT_EQ(call(verb::put, "/api/v1/presets/short-one", small_scenario(0.9)).result(), status::created);
  const json list = body_json(call(verb::get, "/api/v1/presets"));
  bool found = false;
  for (const auto& p : list["presets"]) found = found || (p["name"] == "short-one" && !p["builtin"].get<bool>());
  EXPECT_TRUE(found);
  const Response run = call(verb::post, "/api/v1/comparisons", R"({"scenarios": ["short-one"]})");
  ASSERT_EQ(run.result(), status::ok) << run.body();
}

TEST_F(Handlers, AFailingDiskIs500WithoutDetailsLeaking) {
  std::filesystem::remove_all(data_.path() / "presets");
  std::ofstream(data_.path() / "presets") << "not a folder";
  const json problem = expect_problem(call(verb::put, "/api/v1/presets/anything", small_scenario()),
                                      status::internal_server_error);
  EXPECT_EQ(problem["detail"], "internal error; the server log has the details");
}

TEST_F(Handlers, ComparisonOfPresetsAndInlineScenarios) {
  json inline_scenario = json::parse(small_scenario());
  inline_scenario["name"] = "inline";
  const json request = {{"scenarios", {"paper-table4", inline_scenario}}};
  const Response r = call(verb::post, "/api/v1/comparisons", request.dump());
  ASSERT_EQ(r.result(), status::ok) << r.body();
  const json rows = body_json(r)["rows"];
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(rows[0]["scenario"], "paper-table4");
  EXPECT_EQ(rows[3]["scenario"], "inline");
  EXPECT_EQ(rows[1]["kp"][0], 169);
  EXPECT_GT(rows[1]["max_abs_ex_mm"].get<double>(), 0.1);  // Table 4: about 0.27 mm for the rigid law
}

TEST_F(Handlers, ComparisonAsMarkdownCsvAndBundle) {
  const std::string request = R"({"scenarios": ["paper-table4"]})";
  const Response markdown = call(verb::post, "/api/v1/comparisons?format=markdown", request);
  EXPECT_EQ(markdown[http::field::content_type], "text/markdown; charset=utf-8");
  EXPECT_NE(markdown.body().find("### paper-table4"), std::string::npos);
  EXPECT_NE(markdown.body().find("| MBC"), std::string::npos);
  const Response csv = call(verb::post, "/api/v1/comparisons?format=csv", request);
  EXPECT_EQ(csv.body().rfind("scenario,label,law,status,max_abs_ex_mm", 0), 0u);
  EXPECT_EQ(std::count(csv.body().begin(), csv.body().end(), '\n'), 4);
  const Response bundle = call(verb::post, "/api/v1/comparisons?format=bundle&points=20", request);
  ASSERT_EQ(bundle.result(), status::ok);
  EXPECT_NE(std::string(bundle[http::field::content_disposition]).find("attachment"), std::string::npos);
  const json b = body_json(bundle);
  EXPECT_EQ(b["kind"], "flextune-comparison-bundle");
  EXPECT_TRUE(schemas().validate(b["scenarios"][0], "scenario.schema.json").empty());
  EXPECT_TRUE(schemas().validate(b["results"][0], "result.schema.json").empty());
  EXPECT_LE(b["results"][0]["laws"][0]["series"]["t_s"].size(), 20u);
  EXPECT_EQ(b["table"].size(), 3u);
}

TEST_F(Handlers, ACheckedComparisonMarksItsMarkdownAndCarriesTheVerdicts) {
  const std::string request = R"({"scenarios": ["paper-table4"]})";
  const Response markdown = call(verb::post, "/api/v1/comparisons?format=markdown&check_convergence=true", request);
  ASSERT_EQ(markdown.result(), status::ok) << markdown.body();
  // MBC with an exact model: its max |ex| is integration noise, shown as a bound.
  EXPECT_NE(markdown.body().find("| MBC | ok | < "), std::string::npos) << markdown.body();
  EXPECT_NE(markdown.body().find("Every number was checked"), std::string::npos);
  const json b = body_json(call(verb::post, "/api/v1/comparisons?format=bundle&points=0&check_convergence=true", request));
  EXPECT_TRUE(b["results"][0]["laws"][0].contains("convergence"));
  EXPECT_TRUE(schemas().validate(b["results"][0], "result.schema.json").empty());
  const Response plain = call(verb::post, "/api/v1/comparisons?format=markdown", request);
  EXPECT_EQ(plain.body().find("Every number was checked"), std::string::npos);
  // The rows say it too: MBC's errors are noise; an unchecked row has no verdict.
  const json rows = body_json(call(verb::post, "/api/v1/comparisons?check_convergence=true", request))["rows"];
  ASSERT_TRUE(rows[0].contains("convergence")) << rows[0].dump();
  EXPECT_TRUE(rows[0]["convergence"]["converged"].get<bool>());
  const json& noise = rows[0]["convergence"]["below_resolution"];
  EXPECT_NE(std::find(noise.begin(), noise.end(), "max_abs_ex_m"), noise.end()) << noise.dump();
  EXPECT_EQ(rows[0]["label"], b["table"][0]["label"]);
  EXPECT_EQ(rows[0]["convergence"], b["table"][0]["convergence"]);  // the bundle's table is the same rows
  EXPECT_FALSE(body_json(call(verb::post, "/api/v1/comparisons", request))["rows"][0].contains("convergence"));
  const std::string csv = call(verb::post, "/api/v1/comparisons?format=csv&check_convergence=true", request).body();
  EXPECT_NE(csv.find("settling_time_5pct_s,convergence,not_converged,below_resolution\r\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",converged,,"), std::string::npos) << csv;  // MBC: converged, nothing moved, then its noise
  const std::string plain_csv = call(verb::post, "/api/v1/comparisons?format=csv", request).body();
  EXPECT_EQ(plain_csv.find("convergence"), std::string::npos);
}

TEST_F(Handlers, ComparisonErrorsNameTheItem) {
  json problem = expect_problem(call(verb::post, "/api/v1/comparisons", R"({"scenarios": ["paper-table4", "nope"]})"),
                                status::not_found);
  EXPECT_EQ(problem["errors"][0]["field"], "scenarios[1]");
  problem = expect_problem(call(verb::post, "/api/v1/comparisons", R"({"scenarios": []})"), status::unprocessable_entity);
  EXPECT_EQ(problem["errors"][0]["field"], "scenarios");
  problem = expect_problem(call(verb::post, "/api/v1/comparisons", R"({"scenarios": [1]})"), status::unprocessable_entity);
  EXPECT_EQ(problem["errors"][0]["field"], "scenarios[0]");
  json bad = json::parse(small_scenario());
  bad["duration_s"] = -1;
  problem = expect_problem(call(verb::post, "/api/v1/comparisons", json{{"scenarios", {bad}}}.dump()),
                           status::unprocessable_entity);
  EXPECT_TRUE(has_error_field(problem, "scenarios[0].duration_s")) << problem.dump();
  problem = expect_problem(call(verb::post, "/api/v1/comparisons", R"({"scenarios": ["a"], "extra": 1})"),
                           status::unprocessable_entity);
  EXPECT_EQ(problem["errors"][0]["field"], "extra");
}

TEST_F(Handlers, StaticFilesWithMimeTypesAndCacheHeaders) {
  const Response index = call(verb::get, "/");
  ASSERT_EQ(index.result(), status::ok);
  EXPECT_EQ(index[http::field::content_type], "text/html; charset=utf-8");
  EXPECT_EQ(index[http::field::cache_control], "no-cache");
  EXPECT_NE(index.body().find("<title>FlexTune"), std::string::npos);
  EXPECT_EQ(call(verb::get, "/app.js")[http::field::content_type], "text/javascript; charset=utf-8");
  EXPECT_EQ(call(verb::get, "/style.css")[http::field::content_type], "text/css; charset=utf-8");
  Request again = make_request(verb::get, "/index.html");
  again.set(http::field::if_none_match, std::string(index[http::field::etag]));
  EXPECT_EQ(call(again).result(), status::not_modified);
  expect_problem(call(verb::get, "/missing.html"), status::not_found);
  EXPECT_EQ(call(verb::post, "/index.html", "{}")[http::field::allow], "GET, HEAD");
}

TEST_F(Handlers, StaticFilesNeverLeaveTheWebRoot) {
  for (const std::string target : {"/../CMakeLists.txt", "/%2e%2e/CMakeLists.txt", "/%2E%2E%2FCMakeLists.txt",
                                   "/..%5cCMakeLists.txt", "/a/../../CMakeLists.txt", "/..", "//etc/passwd"}) {
    const Response r = call(verb::get, target);
    EXPECT_EQ(r.result(), status::not_found) << target;
    EXPECT_EQ(r.body().find("project(flextune"), std::string::npos) << target;
  }
  expect_problem(call(verb::get, "/index.html%00.js"), status::bad_request);
  expect_problem(call(verb::get, "/%zz"), status::bad_request);
}

TEST_F(Handlers, TheDocsAreServedAsTextUnderDocsAndNothingBesideThem) {
  // The page links the reproduction report (docs/reproduction.md).
  const Response report = call(verb::get, "/docs/reproduction.md");
  ASSERT_EQ(report.result(), status::ok);
  EXPECT_EQ(report[http::field::content_type], "text/plain; charset=utf-8");
  EXPECT_NE(report.body().find("C6"), std::string::npos);
  for (const std::string target : {"/docs/../CMakeLists.txt", "/docs/%2e%2e/README.md", "/docs/missing.md", "/docs/"}) {
    EXPECT_EQ(call(verb::get, target).result(), status::not_found) << target;
  }
  ServerSettings settings = test_settings(data_.path());
  settings.docs_dir.clear();
  Context without(settings);
  EXPECT_EQ(handle_request(make_request(verb::get, "/docs/reproduction.md"), without).result(), status::not_found);
}

}  // namespace
}  // namespace flextune::server::test
