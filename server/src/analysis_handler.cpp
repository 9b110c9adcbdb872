// POST /api/v1/analysis: the linearised closed loop of a scenario's laws
// (docs/analysis.md): poles, and on request the loop broken at each joint's
// motor torque with its margins, a stability map over two settings and a
// root locus over one. Body:
//   {"scenario": "preset" | {...}, "law": "MBC", "point": {"q2_rad": -1} | {"move_time_s": 0.2} | {"pose_rad": [a, b]},
//    "frequency_response": {"joints": [1, 2], "from_Hz": 0.1, "to_Hz": 0, "points": 400},
//    "map": {"x": {"parameter": "tr5_s", "from": 0.005, "to": 0.2, "points": 100, "log": true}, "y": {...}},
//    "locus": {"parameter": "tr5_s", "from": 0.005, "to": 0.2, "points": 50, "log": true}, "matrix": false}
// Every part is bounded (points per axis, cells, frequencies) and the map
// runs on the server's pool, stopped with its request.
#include <algorithm>
#include <set>

#include "flextune/api/analysis_json.hpp"
#include "flextune/api/linear_model_json.hpp"
#include "flextune/errors.hpp"
#include "flextune/server/handlers.hpp"
#include "flextune/server/problem.hpp"
#include "flextune/server/request_checks.hpp"
#include "scenario_input.hpp"

namespace flextune::server {
namespace {

const std::set<std::string> kAnalysisKeys{"scenario", "law", "point", "frequency_response", "map", "locus", "matrix"};
const std::set<std::string> kPointKeys{"q2_rad", "move_time_s", "pose_rad"};
const std::set<std::string> kResponseKeys{"joints", "from_Hz", "to_Hz", "points"};
const std::set<std::string> kAxisKeys{"parameter", "from", "to", "points", "log"};

struct AnalysisRequest {
  explicit AnalysisRequest(ValidatedScenario parsed) : scenario(std::move(parsed)) {}
  ValidatedScenario scenario;  ///< validated once, where it was parsed
  std::string law;
  LinearizationPoint point;
  bool matrix = false;
  std::vector<int> joints;  ///< 0-based; empty: no frequency response
  FrequencyGrid grid;
  std::optional<std::pair<MapAxis, MapAxis>> map;
  std::optional<MapAxis> locus;
};

void check_keys(const nlohmann::json& object, const std::set<std::string>& keys, const std::string& prefix) {
  if (!object.is_object()) throw ValidationError(prefix.empty() ? "(body)" : prefix.substr(0, prefix.size() - 1),
                                                 object.dump().substr(0, 80), "must be an object");
  IssueCollector issues;
  for (const auto& [key, value] : object.items()) {
    if (!keys.count(key)) issues.add(prefix + key, value.dump().substr(0, 80), "unknown key");
  }
  issues.throw_if_any();
}

double number_at(const nlohmann::json& object, const std::string& key, const std::string& field) {
  if (!object.contains(key)) throw ValidationError(field, "(absent)", "is required");
  if (!object[key].is_number()) throw ValidationError(field, object[key].dump().substr(0, 80), "must be a number");
  return object[key].get<double>();
}

MapAxis axis_from(const nlohmann::json& object, const std::string& field, int max_points) {
  check_keys(object, kAxisKeys, field + ".");
  MapAxis axis;
  if (!object.contains("parameter") || !object["parameter"].is_string()) {
    throw ValidationError(field + ".parameter", object.value("parameter", nlohmann::json()).dump(),
                          "is required: a setting's name");
  }
  axis.parameter = object["parameter"].get<std::string>();
  axis.from = number_at(object, "from", field + ".from");
  axis.to = number_at(object, "to", field + ".to");
  const double points = number_at(object, "points", field + ".points");
  if (points != std::floor(points) || points < 2 || points > max_points) {
    throw ValidationError(field + ".points", format_number(points), "must be a whole number in [2, " +
                                                                        std::to_string(max_points) + "]");
  }
  axis.points = static_cast<int>(points);
  if (object.contains("log")) {
    if (!object["log"].is_boolean()) throw ValidationError(field + ".log", object["log"].dump(), "must be true or false");
    axis.log = object["log"].get<bool>();
  }
  (void)axis_values(axis, field, max_points);  // the points and the log range, named as the request names them
  return axis;
}

LinearizationPoint point_from(const nlohmann::json& object) {
  check_keys(object, kPointKeys, "point.");
  LinearizationPoint point;
  if (object.contains("q2_rad")) point.q2_rad = number_at(object, "q2_rad", "point.q2_rad");
  if (object.contains("move_time_s")) point.move_time_s = number_at(object, "move_time_s", "point.move_time_s");
  if (object.contains("pose_rad")) {
    const auto& pose = object["pose_rad"];
    // The count is checked against the robot's joints where the pose is used (linearization.cpp).
    const bool numbers = pose.is_array() && std::all_of(pose.begin(), pose.end(), [](const auto& v) { return v.is_number(); });
    if (!numbers || pose.empty() || pose.size() > static_cast<std::size_t>(kMaxJoints)) {
      throw ValidationError("point.pose_rad", pose.dump().substr(0, 80),
                            "must be 1 to " + std::to_string(kMaxJoints) + " numbers (rad), one per joint");
    }
    JointVector angles(static_cast<Eigen::Index>(pose.size()));
    for (std::size_t i = 0; i < pose.size(); ++i) angles(static_cast<Eigen::Index>(i)) = pose[i].get<double>();
    point.pose_rad = angles;
  }
  return point;
}

/// 0, 1, ..., n - 1: every joint of the scenario's robot.
std::vector<int> every_joint(const Scenario& s) {
  std::vector<int> joints(s.robot.joints.size());
  for (std::size_t j = 0; j < joints.size(); ++j) joints[j] = static_cast<int>(j);
  return joints;
}

void frequency_response_from(const nlohmann::json& object, AnalysisRequest& r) {
  r.joints = every_joint(*r.scenario);
  const int n = static_cast<int>(r.joints.size());
  const std::string range = n == 2 ? "[1], [2] or [1, 2]" : "joints 1 to " + std::to_string(n) + ", each at most once";
  if (object.is_boolean()) {
    if (!object.get<bool>()) r.joints.clear();
    return;
  }
  check_keys(object, kResponseKeys, "frequency_response.");
  if (object.contains("joints")) {
    const auto& joints = object["joints"];
    if (!joints.is_array() || joints.empty() || joints.size() > static_cast<std::size_t>(n)) {
      throw ValidationError("frequency_response.joints", joints.dump().substr(0, 80), "must be " + range);
    }
    r.joints.clear();
    for (const auto& j : joints) {
      if (!j.is_number_integer() || j.get<int>() < 1 || j.get<int>() > n) {
        throw ValidationError("frequency_response.joints", j.dump(),
                              n == 2 ? "each must be joint 1 or 2" : "each must be a joint, 1 to " + std::to_string(n));
      }
      r.joints.push_back(j.get<int>() - 1);
    }
  }
  if (object.contains("from_Hz")) r.grid.from_Hz = number_at(object, "from_Hz", "frequency_response.from_Hz");
  if (object.contains("to_Hz")) r.grid.to_Hz = number_at(object, "to_Hz", "frequency_response.to_Hz");
  if (object.contains("points")) {
    const double points = number_at(object, "points", "frequency_response.points");
    if (points != std::floor(points) || points < 10 || points > 5000) {
      throw ValidationError("frequency_response.points", format_number(points), "must be a whole number in [10, 5000]");
    }
    r.grid.points = static_cast<int>(points);
  }
}

AnalysisRequest parse_request(const nlohmann::json& body, Context& context) {
  check_keys(body, kAnalysisKeys, "");
  if (!body.contains("scenario")) throw ValidationError("scenario", "(absent)", "is required: a preset name or a scenario object");
  AnalysisRequest r(scenario_from_request_value(body["scenario"], context, "scenario"));
  if (body.contains("law")) {
    if (!body["law"].is_string()) throw ValidationError("law", body["law"].dump().substr(0, 80), "must be a string");
    r.law = body["law"].get<std::string>();
  }
  if (body.contains("point")) r.point = point_from(body["point"]);
  if (body.contains("matrix")) {
    if (!body["matrix"].is_boolean()) throw ValidationError("matrix", body["matrix"].dump(), "must be true or false");
    r.matrix = body["matrix"].get<bool>();
  }
  if (body.contains("frequency_response")) frequency_response_from(body["frequency_response"], r);
  if (body.contains("map")) {
    const auto& map = body["map"];
    check_keys(map, {"x", "y"}, "map.");
    if (!map.contains("x") || !map.contains("y")) throw ValidationError("map", map.dump().substr(0, 80), "needs x and y");
    r.map = std::make_pair(axis_from(map["x"], "map.x", kMaxMapPoints), axis_from(map["y"], "map.y", kMaxMapPoints));
  }
  if (body.contains("locus")) r.locus = axis_from(body["locus"], "locus", kMaxLocusPoints);
  return r;
}

/// The indices of the laws the request is about: `law` (label or name), or all.
std::vector<size_t> chosen_laws(const Scenario& s, const std::string& law) {
  std::vector<size_t> chosen;
  std::string labels;
  for (size_t i = 0; i < s.laws.size(); ++i) {
    const std::string label = law_label(s.laws[i]);
    if (law.empty() || label == law || law_name(s.laws[i].kind) == law) chosen.push_back(i);
    labels += (labels.empty() ? "" : ", ") + label;
  }
  if (chosen.empty()) throw ValidationError("law", law, "no such law in the scenario; laws: " + labels);
  return chosen;
}

}  // namespace

Response handle_analysis(const Request& request, Context& context, const RunControl& control) {
  if (request.method() != http::verb::post) throw method_not_allowed("POST");
  const AnalysisRequest r = parse_request(parse_json_body(request), context);
  const std::vector<size_t> laws = chosen_laws(r.scenario, r.law);
  if ((r.map || r.locus) && laws.size() != 1) {
    throw ValidationError("law", r.law.empty() ? "(absent)" : r.law, "a map or a locus is about one law: name it");
  }
  nlohmann::json out{{"scenario", r.scenario->name}};
  nlohmann::json models = nlohmann::json::array();
  for (const size_t i : laws) {
    nlohmann::json model = api::linear_model_to_json(linearize_law(r.scenario, i, r.point), r.matrix);
    nlohmann::json loops = nlohmann::json::array();
    for (const int joint : r.joints) {
      loops.push_back(api::loop_response_to_json(loop_response(r.scenario, i, joint, r.point, r.grid)));
    }
    model["loops"] = std::move(loops);
    models.push_back(std::move(model));
    throw_if_stopped(&control, "the analysis stopped");
  }
  out["laws"] = std::move(models);
  const std::string law = law_label(r.scenario->laws[laws[0]]);
  if (r.map) {
    const MapOptions options{context.settings.threads, context.post_work, &control};
    out["map"] = api::stability_map_to_json(stability_map(r.scenario, law, r.map->first, r.map->second, r.point, options));
  }
  if (r.locus) out["locus"] = api::root_locus_to_json(*r.locus, root_locus(r.scenario, law, *r.locus, r.point));
  return json_response(request, out);
}

}  // namespace flextune::server
