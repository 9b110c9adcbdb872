#include "flextune/server/live_replies.hpp"

#include "flextune/api/enum_names.hpp"
#include "flextune/api/json_writer.hpp"
#include "flextune/api/result_json.hpp"
#include "flextune/api/series_columns.hpp"
#include "flextune/kinematics.hpp"
#include "flextune/api/robot_json.hpp"
#include "flextune/robot.hpp"

namespace flextune::server::live {

namespace {

using nlohmann::json;
using api::number_or_null;
using api::joint_json;
using api::point_json;

json envelope(const char* type) { return {{"v", kProtocolVersion}, {"type", type}}; }

void add_reply_to(json& message, const std::string& in_reply_to) {
  if (!in_reply_to.empty()) message["in_reply_to"] = in_reply_to;
}

/// The sample columns a frame carries: api::live_frame_columns, named and
/// computed as in the REST API's series.
json sample_columns(const std::vector<Sample>& samples, bool spatial) {
  // For the robot the samples come from.
  const int joints = samples.empty() ? kJoints : samples.front().joint_count();
  json columns = json::object();
  for (const auto& column : api::live_frame_columns(joints, spatial)) {
    json values = json::array();
    for (const Sample& s : samples) values.push_back(number_or_null(column.value(s)));
    columns[column.name] = std::move(values);
  }
  return columns;
}

json points_json(const std::vector<Point3>& points, bool spatial) {
  json out = json::array();
  for (const Point3& p : points) out.push_back(point_json(p, spatial));
  return out;
}

json pose_json(const FrameLaw& law) {
  const Sample& s = *law.pose;
  return {{"t_s", number_or_null(s.t_s)},
          {"qd_rad", joint_json(s.qd)},
          {"qe_rad", joint_json(s.qe)},
          {"qe_est_rad", joint_json(s.qe_estimate)},
          {"tip_m", point_json(s.tip, law.spatial)},
          {"tip_desired_m", point_json(s.tip_desired, law.spatial)},
          {"points_m",
           {{"desired", points_json(law.desired_points, law.spatial)},
            {"link", points_json(law.link_points, law.spatial)},
            {"estimate", points_json(law.estimate_points, law.spatial)}}}};
}

}  // namespace

std::string to_text(const json& message) { return message.dump(-1, ' ', false, json::error_handler_t::replace); }

json speed_json(const PlaybackSpeed& speed) {
  return speed.as_fast_as_possible ? json("max") : number_or_null(speed.factor);
}

json hello_message(std::uint64_t session_id) {
  json m = envelope("hello");
  m["session"] = session_id;
  m["limits"] = {{"max_message_bytes", LiveLimits::kMaxMessageBytes},
                 {"fps", {LiveLimits::kMinFps, LiveLimits::kMaxFps}},
                 {"speed", {LiveLimits::kMinSpeed, LiveLimits::kMaxSpeed}},
                 {"max_samples_per_law", LiveLimits::kMaxSamplesPerLaw},
                 {"max_samples_per_session", LiveLimits::kMaxSamplesPerSession},
                 {"max_points_per_frame", {LiveLimits::kMinPointsPerFrame, LiveLimits::kMaxPointsPerFrame}}};
  return m;
}

json started_message(int run_number, const std::string& in_reply_to, const json& document, const PreparedRun& run,
                     const PlaybackSpeed& speed, bool paused) {
  const Scenario& scenario = *run.scenario;
  json laws = json::array();
  for (const PreparedLawSummary& law : run.laws) {
    const ModelErrorPercent& error = law.error;
    laws.push_back({{"label", law.label},
                    {"law", api::enum_to_name(api::kLawKindNames, law.settings.kind)},
                    {"gains", {{"kp", joint_json(law.gains.kp)}, {"kd", joint_json(law.gains.kd)}}},
                    {"tr5_s", number_or_null(law.settings.tr5_s)},
                    {"model_error_percent",
                     {{"inertia", number_or_null(error.inertia)},
                      {"stiffness", number_or_null(error.stiffness)},
                      {"damping", number_or_null(error.damping)},
                      {"friction", number_or_null(error.friction)}}}});
  }
  json m = envelope("started");
  m["run"] = run_number;
  add_reply_to(m, in_reply_to);
  m["scenario"] = document;
  m["robot"] = api::robot_summary_json(scenario.robot.id, run.robot.lengths_m(), run.spatial);
  m["duration_s"] = number_or_null(scenario.duration_s);
  m["move_duration_s"] = number_or_null(run.move.duration_s());
  m["precision_band_m"] = number_or_null(scenario.precision_band_m);
  m["start_tip_m"] = point_json(run.start_tip_m, run.spatial);
  m["goal_tip_m"] = point_json(run.goal_tip_m, run.spatial);
  m["speed"] = speed_json(speed);
  m["paused"] = paused;
  m["laws"] = std::move(laws);
  return m;
}

json frame_message(int run, std::uint64_t seq, double t_s, const PlaybackSpeed& speed, std::uint64_t coalesced,
                   const std::vector<FrameLaw>& laws) {
  json m = envelope("frame");
  m["run"] = run;
  m["seq"] = seq;
  m["t_s"] = number_or_null(t_s);
  m["speed"] = speed_json(speed);
  m["coalesced"] = coalesced;
  json out = json::array();
  for (const FrameLaw& law : laws) {
    json entry = {{"label", law.label}, {"status", law_progress_name(law.progress)}, {"samples", sample_columns(law.samples, law.spatial)}};
    entry["pose"] = law.pose ? pose_json(law) : json(nullptr);
    out.push_back(std::move(entry));
  }
  m["laws"] = std::move(out);
  return m;
}

json finished_message(int run, const std::vector<LawResult>& results) {
  json m = envelope("finished");
  m["run"] = run;
  json laws = json::array();
  for (const LawResult& r : results) laws.push_back(api::law_result_to_json(r, false));
  m["laws"] = std::move(laws);
  return m;
}

json state_message(const std::string& in_reply_to, int run, const char* state, const PlaybackSpeed& speed) {
  json m = envelope("state");
  add_reply_to(m, in_reply_to);
  m["run"] = run;
  m["state"] = state;
  m["speed"] = speed_json(speed);
  return m;
}

json error_message(const std::string& in_reply_to, const std::string& title, const std::string& detail,
                   const std::vector<ValidationIssue>& issues) {
  json m = envelope("error");
  add_reply_to(m, in_reply_to);
  m["title"] = title;
  m["detail"] = detail;
  json errors = json::array();
  for (const auto& issue : issues) errors.push_back({{"field", issue.field}, {"value", issue.value}, {"limit", issue.limit}});
  m["errors"] = std::move(errors);
  return m;
}

}  // namespace flextune::server::live
