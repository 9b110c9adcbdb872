// The JSON Schemas of api/schemas/ against the parser and the writers, so the
// two cannot drift: the same keys in every object (both ways), the same
// required keys, enum names, defaults and core's limits, and documents the
// parser accepts (or writes) validate against the schema.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "flextune/api/enum_names.hpp"
#include "flextune/api/keys.hpp"
#include "flextune/api/robot_directory.hpp"
#include "flextune/api/result_json.hpp"
#include "flextune/simulation.hpp"
#include "schema_validator.hpp"
#include "test_support.hpp"

namespace flextune::api::test {
namespace {

using KeyMap = std::map<std::string, std::set<std::string>>;

const SchemaValidator& validator() {
  static const SchemaValidator v(FLEXTUNE_SCHEMA_DIR);
  return v;
}

std::string child(const std::string& location, const std::string& key) {
  return location.empty() ? key : location + "." + key;
}

/// Every object of a schema by location ("", "move", "laws[]", ...): its
/// properties, its enums and its defaults. Local references are followed;
/// references to other files are left to that file's own test.
struct SchemaWalk {
  KeyMap keys;
  std::map<std::string, json> enums;
  std::map<std::string, json> defaults;
  std::vector<std::string> open_objects;  // objects lacking additionalProperties: false

  void walk(const json& s, const std::string& file, const std::string& location, int depth = 0) {
    ASSERT_LT(depth, 20) << "reference cycle at " << location;
    if (!s.is_object()) return;
    if (s.contains("$ref")) {
      const std::string ref = s["$ref"];
      if (ref.rfind('#', 0) == 0) {
        std::string base = file;
        walk(validator().resolve(ref, base), base, location, depth + 1);
      }
    }
    if (s.contains("enum")) enums[location] = s["enum"];
    if (s.contains("default")) defaults[location] = s["default"];
    if (s.contains("properties")) {
      if (s.value("additionalProperties", json(true)) != json(false)) open_objects.push_back(location);
      auto& set = keys[location];
      for (const auto& [key, sub] : s["properties"].items()) {
        set.insert(key);
        walk(sub, file, child(location, key), depth + 1);
      }
    }
    if (s.contains("items")) walk(s["items"], file, location + "[]", depth + 1);
    for (const char* list : {"oneOf", "anyOf", "allOf"}) {
      if (s.contains(list)) {
        for (const auto& sub : s[list]) walk(sub, file, location, depth + 1);
      }
    }
  }
};

SchemaWalk walk_schema(const std::string& file) {
  SchemaWalk w;
  w.walk(validator().schema(file), file, "");
  return w;
}

template <size_t N>
KeyMap parser_keys(const std::array<ObjectKeys, N>& objects) {
  KeyMap map;
  for (const auto& o : objects) {
    auto& set = map[std::string(o.location)];
    for (const auto& k : o.keys) set.insert(std::string(k));
  }
  return map;
}

/// Locations and keys of an emitted document, arrays merged as "[]".
void document_keys(const json& j, const std::string& location, KeyMap& map, const std::set<std::string>& skip) {
  if (skip.count(location)) return;
  if (j.is_object()) {
    auto& set = map[location];
    for (const auto& [key, value] : j.items()) {
      set.insert(key);
      document_keys(value, child(location, key), map, skip);
    }
  } else if (j.is_array()) {
    for (const auto& e : j) document_keys(e, location + "[]", map, skip);
  }
}

/// "laws[].gains" -> "/laws/0/gains".
json::json_pointer pointer_of(const std::string& location) {
  std::string p;
  std::string part;
  std::istringstream in(location);
  while (std::getline(in, part, '.')) {
    const bool array = part.size() > 2 && part.substr(part.size() - 2) == "[]";
    p += "/" + (array ? part.substr(0, part.size() - 2) + "/0" : part);
  }
  return json::json_pointer(p);
}

/// A scenario using every key of every object (law 0 holds every law key).
json complete_scenario() {
  return json::parse(R"({
    "name": "complete", "description": "every key",
    "robot": "scara-s600",
    "plant": {"motor_inertia_kg_m2": [0.001, 0.001], "dry_friction_velocity_scale_rad_per_s": 1e-4,
              "dry_friction": false},
    "move": {"space": "joint", "start": [1.5707963267948966, -1.5707963267948966], "goal": [2.356194490192345, -1.0],
             "elbow": "negative", "start_time_s": 0, "duration_s": 1.0,
             "max_velocity_rad_per_s": [0, 0], "max_acceleration_rad_per_s2": [0, 0], "profile": "quintic"},
    "duration_s": 2.0,
    "timing": {"mode": "sampled", "rate_Hz": 10000, "delay_samples": 1},
    "measurement": {"encoder_resolution_rad": 1e-6, "velocity": "backward_difference"},
    "model_error_percent": {"inertia": 1, "stiffness": 2, "damping": 3, "friction": 4},
    "laws": [
      {"law": "feedforward_pd", "label": "FF", "tr5_s": 0.103, "gains": {"kp": [4441, 4441], "kd": [184, 184]},
       "a11_kg_m2": 1.9117, "c11_N_m_s": 1.14, "model_error_percent": {"inertia": 0, "stiffness": 0, "damping": -10, "friction": 0},
       "model_coupling_com_distance_m": 0.12, "mbc_deflection_rate": "previous_torque", "parameters": {},
       "input_shaper": {"type": "zvd", "modes": "both", "vibration_tolerance": 0.05, "pose": "start"},
       "notch": {"frequency_Hz": [20, 0], "depth_dB": -20, "width": 0.5}}
    ],
    "precision_band_m": 1e-6, "output_period_s": 1e-4, "divergence_tip_error_m": 0.05, "wall_clock_budget_s": 0,
    "integrator": {"method": "fixed_step", "substeps_per_tick": 2, "relative_tolerance": 1e-8,
                   "absolute_tolerance": 1e-10, "max_step_s": 0, "reinit_at_ticks": false, "max_steps": 2000000}
  })");
}

std::string describe_errors(const std::vector<std::string>& errors) {
  std::string text;
  for (const auto& e : errors) text += "\n  " + e;
  return text;
}

// ---- the files ----

TEST(Schemas, AreValidJsonOfDraft2020_12) {
  for (const char* name : {"scenario.schema.json", "robot.schema.json", "result.schema.json"}) {
    std::ifstream in(std::string(FLEXTUNE_SCHEMA_DIR) + "/" + name);
    ASSERT_TRUE(in) << name;
    json schema;
    ASSERT_NO_THROW(schema = json::parse(in)) << name;
    EXPECT_EQ(schema["$schema"], "https://json-schema.org/draft/2020-12/schema") << name;
    EXPECT_EQ(schema["type"], "object") << name;
  }
}

TEST(Schemas, EveryObjectForbidsUnknownKeys) {
  for (const char* name : {"scenario.schema.json", "robot.schema.json", "result.schema.json"}) {
    const auto w = walk_schema(name);
    EXPECT_TRUE(w.open_objects.empty()) << name << ": " << testing::PrintToString(w.open_objects);
  }
}

// ---- keys: parser <-> schema ----

TEST(Schemas, ScenarioKeysMatchTheParserBothWays) {
  EXPECT_EQ(walk_schema("scenario.schema.json").keys, parser_keys(kScenarioObjects));
}

TEST(Schemas, RobotKeysMatchTheParserBothWays) {
  EXPECT_EQ(walk_schema("robot.schema.json").keys, parser_keys(kRobotObjects));
}

TEST(Schemas, ResultKeysMatchTheWriterBothWays) {
  // A result with every optional part: series, a "never" time, a diverged
  // law, a convergence check.
  json doc = minimal_scenario();
  doc["duration_s"] = 0.01;
  doc["output_period_s"] = 1e-3;
  SimulationOptions options;
  options.check_convergence = true;
  const SimulationResult r = simulate(scenario_from_json(doc, paper_resolver()), options);
  KeyMap written;
  document_keys(simulation_result_to_json(r, true), "", written, {"laws[].settings"});
  // And a spatial robot's, whose tips have a z (max_abs_ez_m, zd_m, z_m, ez_m): the
  // articulated arm's shoulder and elbow (the chain from its column), two
  // joints as the schema's named columns are.
  Scenario spatial = scenario_from_json(doc, paper_resolver());
  RobotParameters arm = robots_from_directory(std::filesystem::path(FLEXTUNE_PRESET_DIR) / "robots")("articulated-3r");
  arm.urdf->base_link = "column";
  arm.joints.erase(arm.joints.begin());
  spatial.robot = arm;
  const SimulationResult s = simulate(spatial, options);
  ASSERT_TRUE(s.spatial);
  document_keys(simulation_result_to_json(s, true), "", written, {"laws[].settings"});
  EXPECT_EQ(walk_schema("result.schema.json").keys, written);
}

TEST(Schemas, LawSettingsInResultsAreTheScenarioLaw) {
  const json& law = validator().schema("result.schema.json")["$defs"]["law_result"]["properties"]["settings"];
  EXPECT_EQ(law["$ref"], "scenario.schema.json#/$defs/law");
}

// ---- required keys: removing a key from a complete document ----

TEST(Schemas, RequiredKeysAreTheOnesTheParserRequires) {
  const json schema = validator().schema("scenario.schema.json");
  for (const auto& object : kScenarioObjects) {
    // The schema's "required" of this location, found by walking it.
    std::set<std::string> required;
    std::function<void(const json&, const std::string&, const std::string&)> find =
        [&](const json& s, const std::string& file, const std::string& location) {
          if (!s.is_object()) return;
          if (s.contains("$ref") && s["$ref"].get<std::string>()[0] == '#') {
            std::string base = file;
            find(validator().resolve(s["$ref"].get<std::string>(), base), base, location);
          }
          if (location == object.location && s.contains("required")) {
            for (const auto& k : s["required"]) required.insert(k.get<std::string>());
          }
          if (s.contains("properties")) {
            for (const auto& [k, sub] : s["properties"].items()) find(sub, file, child(location, k));
          }
          if (s.contains("items")) find(s["items"], file, location + "[]");
        };
    find(schema, "scenario.schema.json", "");
    for (const auto& key : object.keys) {
      json doc = complete_scenario();
      const auto pointer = pointer_of(std::string(object.location));
      ASSERT_TRUE(doc[pointer].contains(std::string(key))) << object.location << " " << key;
      doc[pointer].erase(std::string(key));
      const std::string field = child(std::string(object.location), std::string(key));
      if (required.count(std::string(key))) {
        std::string concrete = field;  // laws[] -> laws[0]
        for (size_t at; (at = concrete.find("[]")) != std::string::npos;) concrete.replace(at, 2, "[0]");
        EXPECT_TRUE(has_issue(scenario_issues(doc), concrete, "(missing)", "is required")) << field;
      } else {
        EXPECT_NO_THROW((void)scenario_from_json(doc, paper_resolver())) << field << " is optional";
      }
    }
  }
}

TEST(Schemas, RobotRequiredKeysAreTheOnesTheParserRequires) {
  const json& schema = validator().schema("robot.schema.json");
  const std::map<std::string, const json*> objects{{"", &schema},
                                                   {"joints[]", &schema["$defs"]["joint"]},
                                                   {"measured_modes[]", &schema["$defs"]["measured_modes"]}};
  for (const auto& object : kRobotObjects) {
    if (object.location == "urdf") continue;  // the paper's robot has none: api.UrdfRobot.EveryKeyOfItsUrdfIsRequired
    const json& s = *objects.at(std::string(object.location));
    const json required = s.value("required", json::array());
    for (const auto& key : object.keys) {
      json doc = paper_robot_json();
      doc[pointer_of(std::string(object.location))].erase(std::string(key));
      bool is_required = std::find(required.begin(), required.end(), json(std::string(key))) != required.end();
      // A key of a oneOf of alternatives (a joint's limit in rad or in deg) is
      // required when the document then has none of them.
      for (const json& group : s.value("allOf", json::array())) {
        std::vector<std::string> keys;
        for (const json& option : group.value("oneOf", json::array())) keys.push_back(option["required"][0]);
        if (std::find(keys.begin(), keys.end(), std::string(key)) == keys.end()) continue;
        const json& object_after = doc[pointer_of(std::string(object.location))];
        is_required = std::none_of(keys.begin(), keys.end(), [&](const std::string& k) { return object_after.contains(k); });
      }
      if (is_required) {
        std::string concrete = child("robot", child(std::string(object.location), std::string(key)));
        for (size_t at; (at = concrete.find("[]")) != std::string::npos;) concrete.replace(at, 2, "[0]");
        EXPECT_TRUE(has_issue(issues_of([&] { (void)robot_from_json(doc); }), concrete, "(missing)", "is required"));
      } else {
        EXPECT_NO_THROW((void)robot_from_json(doc)) << key;
      }
    }
  }
}

// ---- enums, defaults, limits ----

template <class E, size_t N>
json names(const std::array<EnumName<E>, N>& table) {
  json list = json::array();
  for (const auto& e : table) list.push_back(std::string(e.name));
  return list;
}

TEST(Schemas, EnumNamesAreTheParsers) {
  const auto w = walk_schema("scenario.schema.json");
  const std::map<std::string, json> expected{
      {"move.space", names(kMoveSpaceNames)},
      {"move.profile", names(kMoveProfileNames)},
      {"move.elbow", names(kElbowNames)},
      {"timing.mode", names(kTimingModeNames)},
      {"measurement.velocity", names(kVelocityMeasurementNames)},
      {"laws[].law", names(kLawKindNames)},
      {"laws[].mbc_deflection_rate", names(kMbcDeflectionRateNames)},
      {"laws[].input_shaper.type", names(kShaperKindNames)},
      {"laws[].input_shaper.modes", names(kShaperModesNames)},
      {"laws[].input_shaper.pose", names(kShaperPoseNames)},
      {"integrator.method", names(kIntegrationMethodNames)},
  };
  EXPECT_EQ(w.enums, expected);
  EXPECT_EQ(walk_schema("result.schema.json").enums.at("laws[].law"), names(kLawKindNames));
  json kinds = json::array();
  for (const auto kind :
       {DivergenceKind::none, DivergenceKind::unstable, DivergenceKind::solver, DivergenceKind::budget}) {
    kinds.push_back(divergence_kind_name(kind));
  }
  EXPECT_EQ(walk_schema("result.schema.json").enums.at("laws[].divergence.kind"), kinds);
}

TEST(Schemas, DefaultsAreWhatTheParserGivesForAnAbsentKey) {
  json doc = minimal_scenario();
  doc["laws"][0] = {{"law", "mbc"}, {"tr5_s", 0.0143}, {"model_error_percent", json::object()}};
  const json parsed = scenario_to_json(scenario_from_json(doc, paper_resolver()));
  const auto w = walk_schema("scenario.schema.json");
  ASSERT_GT(w.defaults.size(), 25u);
  for (const auto& [location, value] : w.defaults) {
    const auto pointer = pointer_of(location);
    ASSERT_TRUE(parsed.contains(pointer)) << location;
    EXPECT_EQ(parsed[pointer], value) << location;
  }
}

TEST(Schemas, LimitsAreCoresScenarioLimits) {
  using L = ScenarioLimits;
  const json& s = validator().schema("scenario.schema.json");
  const json& p = s["properties"];
  const json& law = s["$defs"]["law"]["properties"];
  EXPECT_EQ(p["duration_s"]["maximum"], L::kMaxDuration_s);
  EXPECT_EQ(p["move"]["properties"]["duration_s"]["maximum"], L::kMaxDuration_s);
  EXPECT_EQ(p["output_period_s"]["minimum"], L::kMinOutputPeriod_s);
  EXPECT_EQ(p["timing"]["properties"]["rate_Hz"]["minimum"], L::kMinRate_Hz);
  EXPECT_EQ(p["timing"]["properties"]["rate_Hz"]["maximum"], L::kMaxRate_Hz);
  EXPECT_EQ(p["timing"]["properties"]["delay_samples"]["maximum"], L::kMaxDelaySamples);
  for (const char* key : {"inertia", "stiffness", "damping", "friction"}) {
    EXPECT_EQ(s["$defs"]["model_error"]["properties"][key]["minimum"], L::kMinErrorPercent);
    EXPECT_EQ(s["$defs"]["model_error"]["properties"][key]["maximum"], L::kMaxErrorPercent);
  }
  EXPECT_EQ(law["tr5_s"]["minimum"], L::kMinTr5_s);
  EXPECT_EQ(law["tr5_s"]["maximum"], L::kMaxTr5_s);
  EXPECT_EQ(p["laws"]["maxItems"], L::kMaxLaws);
  EXPECT_EQ(p["integrator"]["properties"]["substeps_per_tick"]["maximum"], L::kMaxSubstepsPerTick);
}

// ---- documents against the schemas ----

TEST(Schemas, AcceptedDocumentsValidate) {
  EXPECT_TRUE(validator().validate(complete_scenario(), "scenario.schema.json").empty())
      << describe_errors(validator().validate(complete_scenario(), "scenario.schema.json"));
  EXPECT_TRUE(validator().validate(minimal_scenario(), "scenario.schema.json").empty());
  EXPECT_TRUE(validator().validate(paper_robot_json(), "robot.schema.json").empty());
  json inline_robot = minimal_scenario();
  inline_robot["robot"] = paper_robot_json();
  EXPECT_TRUE(validator().validate(inline_robot, "scenario.schema.json").empty());
}

TEST(Schemas, WrittenScenariosValidate) {
  const json written = scenario_to_json(scenario_from_json(complete_scenario(), paper_resolver()));
  const auto errors = validator().validate(written, "scenario.schema.json");
  EXPECT_TRUE(errors.empty()) << describe_errors(errors);
}

TEST(Schemas, WrittenResultsValidateWithAndWithoutSeries) {
  json doc = minimal_scenario();
  doc["duration_s"] = 0.01;
  doc["output_period_s"] = 1e-3;
  doc["laws"].push_back({{"law", "feedforward_pd"}, {"tr5_s", 0.103}});
  SimulationResult r = simulate(scenario_from_json(doc, paper_resolver()));
  r.laws[1].metrics.time_to_precision_s.reset();  // "never" is null
  r.laws[1].metrics.std_tip_error_m = std::numeric_limits<double>::quiet_NaN();
  for (const bool series : {false, true}) {
    const auto errors = validator().validate(simulation_result_to_json(r, series), "result.schema.json");
    EXPECT_TRUE(errors.empty()) << describe_errors(errors);
  }
  SimulationOptions options;
  options.check_convergence = true;
  const SimulationResult checked = simulate(scenario_from_json(doc, paper_resolver()), options);
  const auto errors = validator().validate(simulation_result_to_json(checked, false), "result.schema.json");
  EXPECT_TRUE(errors.empty()) << describe_errors(errors);
}

TEST(Schemas, RejectWhatTheParserRejectsStructurally) {
  const std::vector<std::pair<std::string, json>> changes{
      {"/durationn_s", 2},          {"/duration_s", "2"},          {"/timing/mode", "sampeld"},
      {"/laws/0/gains/kp", json::array()}, {"/timing/delay_samples", 1.5}, {"/integrator/reinit_at_ticks", 1},
      {"/laws/0/law", "pid"},       {"/robot", 600},               {"/robot", "Scara S600"},
      {"/plant/colour", "red"},     {"/laws", json::array()},      {"/laws/0/model_error_percent/dampng", 1},
  };
  for (const auto& [pointer, value] : changes) {
    json doc = complete_scenario();
    doc[json::json_pointer(pointer)] = value;
    EXPECT_FALSE(validator().validate(doc, "scenario.schema.json").empty()) << pointer;
    EXPECT_THROW((void)scenario_from_json(doc, paper_resolver()), ValidationError) << pointer;
  }
  for (const char* key : {"robot", "move", "laws"}) {
    json doc = complete_scenario();
    doc.erase(key);
    EXPECT_FALSE(validator().validate(doc, "scenario.schema.json").empty()) << key;
  }
}

TEST(Schemas, RejectSingleFieldRangesLikeCore) {
  const std::vector<std::pair<std::string, json>> changes{
      {"/duration_s", 61},          {"/duration_s", 0},           {"/timing/rate_Hz", 5},
      {"/timing/delay_samples", 1001}, {"/laws/0/tr5_s", 0},       {"/laws/0/gains/kp/1", 0},
      {"/laws/0/gains/kd/0", -1},   {"/model_error_percent/damping", -95}, {"/integrator/max_steps", 0},
      {"/output_period_s", 1e-6},   {"/precision_band_m", 0},     {"/plant/motor_inertia_kg_m2/0", -1},
  };
  for (const auto& [pointer, value] : changes) {
    json doc = complete_scenario();
    doc[json::json_pointer(pointer)] = value;
    EXPECT_FALSE(validator().validate(doc, "scenario.schema.json").empty()) << pointer;
    EXPECT_THROW((void)scenario_from_json(doc, paper_resolver()), ValidationError) << pointer;
  }
}

}  // namespace
}  // namespace flextune::api::test
