// Results: the JSON object (unit-suffixed names, null for "never", never a
// NaN), the CSV series (header, one row per sample per law, round-trippable
// numbers, quoted labels) and the comparison tables.
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "flextune/api/comparison_table.hpp"
#include "flextune/api/result_csv.hpp"
#include "flextune/api/result_json.hpp"
#include "flextune/api/series_columns.hpp"
#include "flextune/simulation.hpp"
#include "test_support.hpp"

namespace flextune::api::test {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

Sample sample(double t) {
  Sample s(kJoints);
  s.t_s = t;
  s.qd = {1.0 + t, -1.0 - t};
  s.q = {1.1 + t, -1.1 - t};
  s.qe = {1.05 + t, -1.05 - t};
  s.qe_estimate = {1.04 + t, -1.04 - t};
  s.tip_desired = {0.1 + t, 0.2 + t, 0.0};
  s.tip = {0.1003 + t, 0.1998 + t, 0.0};
  s.torque = {12.5, -3.25};
  return s;
}

/// Two laws: MBC settled, feedforward diverged; three samples each, all known.
SimulationResult hand_made_result() {
  SimulationResult r;
  r.scenario_name = "hand-made";
  r.move_duration_s = 0.8204;
  r.start_tip_m = {0.275019, 0.324489, 0.0};
  r.goal_tip_m = {-0.1709, 0.4982, 0.0};
  LawResult mbc;
  mbc.settings.kind = LawKind::mbc;
  mbc.settings.tr5_s = 0.0143;
  mbc.label = "MBC";
  mbc.gains = {Vec2(122500, 122500), Vec2(700, 700)};
  mbc.model_error.damping = -10;
  mbc.end_time_s = 2.0;
  mbc.metrics.max_abs_ex_m = 1.1e-3;
  mbc.metrics.max_abs_ey_m = 0.58e-3;
  mbc.metrics.mean_tip_error_m = 2e-4;
  mbc.metrics.std_tip_error_m = 1e-4;
  mbc.metrics.mean_abs_joint_error_rad = {1e-4, 2e-4};
  mbc.metrics.std_joint_error_rad = {3e-5, 4e-5};
  mbc.metrics.time_to_precision_s = 0.913;
  mbc.metrics.time_to_goal_precision_s = 0.934;
  mbc.metrics.final_tip_error_m = 1e-9;
  mbc.metrics.peak_deflection_rad = {1.5e-3, 2.5e-3};
  mbc.metrics.settling_time_5pct_s = 0.7;
  mbc.metrics.samples = 3;
  mbc.series = {sample(0), sample(1e-4), sample(2e-4)};
  mbc.integrator_method = IntegrationMethod::fixed_step;
  mbc.substeps_per_tick = 2;
  mbc.integrator_stats = {1000, 2500, 30, 4, 5};
  mbc.wall_time_s = 0.25;
  r.laws.push_back(mbc);

  LawResult ff;
  ff.settings.kind = LawKind::feedforward_pd;
  ff.settings.gains = Gains{Vec2(4441, 4000), Vec2(184, 150)};
  ff.label = "Feedforward, sampled";  // a comma: CSV must quote it
  ff.gains = *ff.settings.gains;
  ff.status = RunStatus::diverged;
  ff.end_time_s = 0.0123;
  ff.diverged_reason = "tip error 0.06 m exceeds divergence_tip_error_m = 0.05 m";
  ff.divergence_kind = DivergenceKind::unstable;
  ff.divergence_summary = "Unstable: the tip error grew past 0.05 m at 12.3 ms.";
  ff.metrics = LawMetrics(kJoints);  // the per-joint metrics zero, as a run that stopped at once leaves them
  ff.metrics.max_abs_ex_m = 0.06;
  ff.metrics.samples = 3;
  ff.series = {sample(0), sample(1e-4), sample(2e-4)};
  r.laws.push_back(ff);
  return r;
}

// ---- JSON ----

TEST(ResultJson, LawResultCarriesUnitSuffixedNames) {
  const auto r = hand_made_result();
  const json j = law_result_to_json(r.laws[0], false);
  EXPECT_EQ(j["label"], "MBC");
  EXPECT_EQ(j["law"], "mbc");
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["end_time_s"], 2.0);
  EXPECT_EQ(j["diverged_reason"], "");
  EXPECT_EQ(j["divergence"], json::parse(R"({"kind": "none", "summary": ""})"));
  EXPECT_EQ(j["gains"], json::parse(R"({"kp": [122500, 122500], "kd": [700, 700]})"));
  EXPECT_EQ(j["model_error_percent"], json::parse(R"({"inertia": 0, "stiffness": 0, "damping": -10, "friction": 0})"));
  const json& m = j["metrics"];
  EXPECT_EQ(m["max_abs_ex_m"], 1.1e-3);
  EXPECT_EQ(m["max_abs_ey_m"], 0.58e-3);
  EXPECT_EQ(m["mean_tip_error_m"], 2e-4);
  EXPECT_EQ(m["std_tip_error_m"], 1e-4);
  EXPECT_EQ(m["mean_abs_joint_error_rad"], json::array({1e-4, 2e-4}));
  EXPECT_EQ(m["std_joint_error_rad"], json::array({3e-5, 4e-5}));
  EXPECT_EQ(m["time_to_precision_s"], 0.913);
  EXPECT_EQ(m["final_tip_error_m"], 1e-9);
  EXPECT_EQ(m["peak_deflection_rad"], json::array({1.5e-3, 2.5e-3}));
  EXPECT_EQ(m["settling_time_5pct_s"], 0.7);
  EXPECT_EQ(m["samples"], 3);
  EXPECT_EQ(j["integrator"], json::parse(R"({"method": "fixed_step", "substeps_per_tick": 2, "steps": 1000, "rhs_evaluations": 2500, "jacobian_evaluations": 30,
                                             "error_test_failures": 4, "nonlinear_convergence_failures": 5})"));
  EXPECT_EQ(j["wall_time_s"], 0.25);
  EXPECT_EQ(j["settings"]["tr5_s"], 0.0143);
  EXPECT_FALSE(j.contains("series"));
}

TEST(ResultJson, NeverIsNull) {
  const auto r = hand_made_result();
  const json j = law_result_to_json(r.laws[1], false);
  EXPECT_EQ(j["status"], "diverged");
  EXPECT_EQ(j["diverged_reason"], "tip error 0.06 m exceeds divergence_tip_error_m = 0.05 m");
  EXPECT_EQ(j["divergence"]["kind"], "unstable");
  EXPECT_EQ(j["divergence"]["summary"], "Unstable: the tip error grew past 0.05 m at 12.3 ms.");
  EXPECT_TRUE(j["metrics"]["time_to_precision_s"].is_null());
  EXPECT_TRUE(j["metrics"]["settling_time_5pct_s"].is_null());
}

TEST(ResultJson, SeriesAreColumnsOfEqualLength) {
  const auto r = hand_made_result();
  const json j = law_result_to_json(r.laws[0], true);
  ASSERT_TRUE(j["series"].is_object());
  EXPECT_EQ(j["series"].size(), series_columns().size());
  for (const auto& column : series_columns()) {
    const json& values = j["series"][std::string(column.name)];
    ASSERT_EQ(values.size(), 3u) << column.name;
  }
  EXPECT_EQ(j["series"]["t_s"], json::array({0.0, 1e-4, 2e-4}));
  EXPECT_EQ(j["series"]["torque2_N_m"][1], -3.25);
  EXPECT_DOUBLE_EQ(j["series"]["deflection1_rad"][0].get<double>(), 1.1 - 1.05);
  EXPECT_DOUBLE_EQ(j["series"]["ex_m"][0].get<double>(), 0.1003 - 0.1);
  // qe - qd, the sign of the tip error (issue 14 point 4; it was qd - qe).
  EXPECT_DOUBLE_EQ(j["series"]["e2_rad"][0].get<double>(), -1.05 + 1.0);
}

TEST(SeriesColumns, AreGeneratedFromTheJointCountWithTheNamesOfTheApi) {
  std::vector<std::string> names;
  for (const auto& column : series_columns()) names.push_back(column.name);
  EXPECT_EQ(names, (std::vector<std::string>{"t_s", "qd1_rad", "qd2_rad", "q1_rad", "q2_rad", "qe1_rad", "qe2_rad",
                                             "qe_est1_rad", "qe_est2_rad", "deflection1_rad", "deflection2_rad", "xd_m",
                                             "yd_m", "x_m", "y_m", "ex_m", "ey_m", "e1_rad", "e2_rad", "torque1_N_m",
                                             "torque2_N_m"}));
  std::vector<std::string> one_joint;
  for (const auto& column : make_series_columns(1)) one_joint.push_back(column.name);
  EXPECT_EQ(one_joint, (std::vector<std::string>{"t_s", "qd1_rad", "q1_rad", "qe1_rad", "qe_est1_rad", "deflection1_rad",
                                                 "xd_m", "yd_m", "x_m", "y_m", "ex_m", "ey_m", "e1_rad", "torque1_N_m"}));
  EXPECT_THROW(make_series_columns(0), std::invalid_argument);
  EXPECT_THROW(make_series_columns(kMaxJoints + 1), std::invalid_argument);  // more than a Sample holds
}

TEST(SeriesColumns, EachValueIsTheSamplesQuantity) {
  const Sample s = sample(0.5);
  auto value = [&](const std::string& name) {
    for (const auto& column : series_columns()) {
      if (column.name == name) return column.value(s);
    }
    ADD_FAILURE() << "no column " << name;
    return 0.0;
  };
  EXPECT_EQ(value("t_s"), 0.5);
  EXPECT_EQ(value("qd2_rad"), s.qd(1));
  EXPECT_EQ(value("q1_rad"), s.q(0));
  EXPECT_EQ(value("qe2_rad"), s.qe(1));
  EXPECT_EQ(value("qe_est1_rad"), s.qe_estimate(0));
  EXPECT_EQ(value("deflection2_rad"), s.deflection()(1));
  EXPECT_EQ(value("yd_m"), s.tip_desired(1));
  EXPECT_EQ(value("x_m"), s.tip(0));
  EXPECT_EQ(value("ey_m"), s.tip_error()(1));
  EXPECT_EQ(value("e1_rad"), s.joint_error()(0));
  EXPECT_EQ(value("torque2_N_m"), s.torque(1));
}

TEST(SeriesColumns, LiveFramesCarryTheErrorsTipsDeflectionsAndTorques) {
  std::vector<std::string> names;
  for (const auto& column : live_frame_columns(kJoints)) names.push_back(column.name);
  EXPECT_EQ(names, (std::vector<std::string>{"t_s", "e1_rad", "e2_rad", "ex_m", "ey_m", "x_m", "y_m", "xd_m", "yd_m",
                                             "deflection1_rad", "deflection2_rad", "torque1_N_m", "torque2_N_m"}));
}

TEST(SeriesColumns, ASpatialRobotsTipsHaveAZColumnAfterEachY) {
  Sample s = sample(0.25);
  s.tip(2) = 0.4;
  s.tip_desired(2) = 0.375;
  std::vector<std::string> names;
  for (const auto& column : make_series_columns(1, true)) {
    names.push_back(column.name);
    const std::map<std::string, double> z{{"z_m", 0.4}, {"zd_m", 0.375}, {"ez_m", 0.4 - 0.375}};
    if (const auto it = z.find(column.name); it != z.end()) {
      EXPECT_EQ(column.value(s), it->second) << column.name;
    }
  }
  EXPECT_EQ(names, (std::vector<std::string>{"t_s", "qd1_rad", "q1_rad", "qe1_rad", "qe_est1_rad", "deflection1_rad",
                                             "xd_m", "yd_m", "zd_m", "x_m", "y_m", "z_m", "ex_m", "ey_m", "ez_m",
                                             "e1_rad", "torque1_N_m"}));
  std::vector<std::string> frame;
  for (const auto& column : live_frame_columns(1, true)) frame.push_back(column.name);
  EXPECT_EQ(frame, (std::vector<std::string>{"t_s", "e1_rad", "ex_m", "ey_m", "ez_m", "x_m", "y_m", "z_m", "xd_m", "yd_m",
                                             "zd_m", "deflection1_rad", "torque1_N_m"}));
  // The metrics and the tips follow: a z for a spatial law only.
  LawMetrics m(1);
  m.max_abs_ez_m = 2e-3;
  EXPECT_EQ(metrics_to_json(m, true)["max_abs_ez_m"], 2e-3);
  EXPECT_FALSE(metrics_to_json(m, false).contains("max_abs_ez_m"));
}

TEST(ResultJson, SimulationResultHoldsTheMoveAndEveryLaw) {
  const json j = simulation_result_to_json(hand_made_result(), false);
  EXPECT_EQ(j["scenario"], "hand-made");
  EXPECT_EQ(j["move_duration_s"], 0.8204);
  EXPECT_EQ(j["start_tip_m"], json::array({0.275019, 0.324489}));
  EXPECT_EQ(j["goal_tip_m"], json::array({-0.1709, 0.4982}));
  ASSERT_EQ(j["laws"].size(), 2u);
  EXPECT_EQ(j["laws"][1]["law"], "feedforward_pd");
  EXPECT_EQ(j["laws"][1]["gains"]["kp"], json::array({4441, 4000}));
}

/// Calls `f` on every leaf of `j` with its JSON pointer.
void for_each_leaf(const json& j, const std::string& pointer, const std::function<void(const json&, const std::string&)>& f) {
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) for_each_leaf(v, pointer + "/" + k, f);
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) for_each_leaf(j[i], pointer + "/" + std::to_string(i), f);
  } else {
    f(j, pointer);
  }
}

/// Sets every double of a law result to `value`.
LawResult poisoned(double value) {
  LawResult r = hand_made_result().laws[0];
  r.settings.tr5_s = value;
  r.settings.a11_kg_m2 = value;
  r.settings.c11_N_m_s = value;
  r.settings.model_coupling_com_distance_m = value;
  r.settings.gains = Gains{Vec2::Constant(value), Vec2::Constant(value)};
  r.settings.model_error = ModelErrorPercent{value, value, value, value};
  r.gains = {Vec2::Constant(value), Vec2::Constant(value)};
  r.model_error = {value, value, value, value};
  r.end_time_s = value;
  LawMetrics& m = r.metrics;
  m.max_abs_ex_m = m.max_abs_ey_m = m.mean_tip_error_m = m.std_tip_error_m = m.final_tip_error_m = value;
  m.mean_abs_joint_error_rad = m.std_joint_error_rad = m.peak_deflection_rad = Vec2::Constant(value);
  m.time_to_precision_s = m.time_to_goal_precision_s = value;
  m.settling_time_5pct_s = value;
  r.wall_time_s = value;
  for (auto& s : r.series) {
    s.t_s = value;
    s.qd = s.q = s.qe = s.qe_estimate = s.torque = Vec2::Constant(value);
    s.tip_desired = s.tip = Point3::Constant(value);
  }
  return r;
}

TEST(ResultJson, NonFiniteNumbersAreNeverEmitted) {
  for (const double bad : {kNaN, kInf, -kInf}) {
    SimulationResult sim = hand_made_result();
    sim.move_duration_s = bad;
    sim.start_tip_m = Point3::Constant(bad);
    sim.goal_tip_m = Point3::Constant(bad);
    sim.laws = {poisoned(bad)};
    const json j = simulation_result_to_json(sim, true);
    int nulls = 0;
    for_each_leaf(j, "", [&](const json& leaf, const std::string& pointer) {
      // nlohmann keeps a NaN double as a number and dump() would print null
      // without a word: no such leaf may exist.
      if (leaf.is_number_float()) {
        EXPECT_TRUE(std::isfinite(leaf.get<double>())) << pointer;
      }
      if (leaf.is_null()) ++nulls;
    });
    // move: duration 1 + start tip 2 + goal tip 2; law: end time 1, gains 4, model errors 4,
    // metrics 14 (samples is an integer), wall time 1; settings: tr5 1, gains 4, a11 1, c11 1,
    // errors 4, coupling 1; series: 21 columns x 3 samples.
    const int expected = 5 + (1 + 4 + 4 + 14 + 1) + (1 + 4 + 1 + 1 + 4 + 1) + 21 * 3;
    EXPECT_EQ(nulls, expected) << j.dump();
    const std::string text = j.dump();
    EXPECT_EQ(text.find("NaN"), std::string::npos);
    EXPECT_EQ(text.find("nan"), std::string::npos);
    EXPECT_EQ(text.find("inf"), std::string::npos);
  }
}

TEST(ResultJson, NonFiniteMetricsAreNullInPlace) {
  LawResult r = hand_made_result().laws[0];
  r.metrics.std_tip_error_m = kNaN;
  r.metrics.peak_deflection_rad(1) = kInf;
  const json j = law_result_to_json(r, false);
  EXPECT_TRUE(j["metrics"]["std_tip_error_m"].is_null());
  EXPECT_EQ(j["metrics"]["peak_deflection_rad"][0], 1.5e-3);
  EXPECT_TRUE(j["metrics"]["peak_deflection_rad"][1].is_null());
}

// ---- CSV ----

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// Splits a CSV line with RFC 4180 quoting.
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

TEST(ResultCsv, HeaderIsExact) {
  EXPECT_EQ(series_csv_header(),
            "t_s,law,qd1_rad,qd2_rad,q1_rad,q2_rad,qe1_rad,qe2_rad,qe_est1_rad,qe_est2_rad,deflection1_rad,"
            "deflection2_rad,xd_m,yd_m,x_m,y_m,ex_m,ey_m,e1_rad,e2_rad,torque1_N_m,torque2_N_m");
}

TEST(ResultCsv, OneRowPerSamplePerLaw) {
  std::ostringstream out;
  write_series_csv(out, hand_made_result());
  const auto lines = lines_of(out.str());
  ASSERT_EQ(lines.size(), 1u + 3u + 3u);
  EXPECT_EQ(lines[0], series_csv_header());
  for (size_t i = 1; i < lines.size(); ++i) EXPECT_EQ(csv_fields(lines[i]).size(), 22u) << lines[i];
  EXPECT_EQ(csv_fields(lines[1])[1], "MBC");
  EXPECT_EQ(csv_fields(lines[6])[1], "Feedforward, sampled");
  EXPECT_EQ(lines[6].substr(0, 26), "0.00020000000000000001,\"Fe");
}

TEST(ResultCsv, NumbersReadBackToTheSameDouble) {
  SimulationResult r = hand_made_result();
  r.laws.resize(1);
  r.laws[0].series = {sample(0.1)};
  r.laws[0].series[0].qd = {1.0 / 3.0, -2.0 / 3.0};
  std::ostringstream out;
  write_series_csv(out, r);
  const auto fields = csv_fields(lines_of(out.str())[1]);
  EXPECT_EQ(fields[0], "0.10000000000000001");
  EXPECT_EQ(std::strtod(fields[2].c_str(), nullptr), 1.0 / 3.0);
  EXPECT_EQ(std::strtod(fields[3].c_str(), nullptr), -2.0 / 3.0);
  EXPECT_EQ(fields[21], "-3.25");
}

TEST(ResultCsv, LabelsWithQuotesAreEscaped) {
  SimulationResult r = hand_made_result();
  r.laws[0].label = "MBC \"fast\"";
  std::ostringstream out;
  write_series_csv(out, r);
  const auto line = lines_of(out.str())[1];
  EXPECT_NE(line.find(",\"MBC \"\"fast\"\"\","), std::string::npos) << line;
  EXPECT_EQ(csv_fields(line)[1], "MBC \"fast\"");
}

TEST(ResultCsv, NonFiniteValuesAreEmptyFields) {
  SimulationResult r = hand_made_result();
  r.laws.resize(1);
  r.laws[0].series = {sample(0)};
  r.laws[0].series[0].torque = {kNaN, kInf};
  std::ostringstream out;
  write_series_csv(out, r);
  const auto fields = csv_fields(lines_of(out.str())[1]);
  ASSERT_EQ(fields.size(), 22u);
  EXPECT_EQ(fields[20], "");
  EXPECT_EQ(fields[21], "");
}

TEST(ResultCsv, AResultWithoutSeriesIsJustTheHeader) {
  SimulationResult r = hand_made_result();
  for (auto& law : r.laws) law.series.clear();
  std::ostringstream out;
  write_series_csv(out, r);
  EXPECT_EQ(out.str(), series_csv_header() + "\n");
}

// ---- tables ----

TEST(ComparisonTable, MarkdownHasTheColumnsOfTable4) {
  const std::string table = comparison_table_markdown(hand_made_result());
  const auto lines = lines_of(table);
  ASSERT_EQ(lines.size(), 4u) << table;
  EXPECT_EQ(lines[0],
            "| law | status | max \\|ex\\| (mm) | max \\|ey\\| (mm) | Kp | Kd | time to 1 um of goal (s) | final tip error (m) "
            "| peak deflection (mrad) | 5 % settling (s) |");
  EXPECT_EQ(lines[1], "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |");
  EXPECT_EQ(lines[2], "| MBC | ok | 1.1 | 0.58 | 122500 | 700 | 0.934 | 1.000e-09 | 1.5 / 2.5 | 0.7 |");
  EXPECT_EQ(lines[3],
            "| Feedforward, sampled | diverged at 0.0123 s | 60 | 0 | 4441 / 4000 | 184 / 150 | never | 0.000e+00 | 0 | "
            "never |");
}

TEST(ComparisonTable, TheBandNamesTheColumn) {
  EXPECT_NE(comparison_table_markdown(hand_made_result(), 5e-5).find("| time to 50 um of goal (s) |"), std::string::npos);
  EXPECT_NE(comparison_table_text(hand_made_result(), 1e-3).find("time to 1 mm of goal (s)"), std::string::npos);
}

TEST(ComparisonTable, MarkdownEscapesPipesInLabels) {
  SimulationResult r = hand_made_result();
  r.laws[0].label = "a|b";
  EXPECT_NE(comparison_table_markdown(r).find("| a\\|b | ok |"), std::string::npos);
}

TEST(ComparisonTable, TextIsAlignedInColumns) {
  const std::string table = comparison_table_text(hand_made_result());
  const auto lines = lines_of(table);
  ASSERT_EQ(lines.size(), 4u) << table;
  EXPECT_EQ(lines[1].find_first_not_of('-'), std::string::npos);
  // Numbers are right-aligned: each column ends where its header ends.
  const size_t kp_end = lines[0].find("Kp") + 2;
  EXPECT_EQ(lines[2].substr(kp_end - 6, 6), "122500");
  EXPECT_EQ(lines[3].substr(kp_end - 11, 11), "4441 / 4000");
  EXPECT_EQ(lines[2].substr(0, 22), "MBC                   ");
  EXPECT_EQ(lines[1].size(), lines[0].size());
}

/// The hand-made result with a convergence check on MBC: max |ex| is noise
/// below 2e-9 m, the final tip error did not converge, the rest did.
SimulationResult checked_result() {
  SimulationResult r = hand_made_result();
  LawMetrics tightened = r.laws[0].metrics;
  r.laws[0].metrics.max_abs_ex_m = 7.343e-10;
  tightened.max_abs_ex_m = 1.306e-10;
  tightened.final_tip_error_m = 3e-6;
  r.laws[0].metrics.final_tip_error_m = 7e-6;
  ConvergenceFloors floors;
  floors.angle_rad = 1e-7 / 0.6;
  floors.time_s = 1e-3;
  r.laws[0].convergence = compare_metrics(r.laws[0].metrics, tightened, true, floors);
  r.laws[0].convergence->tightened = tightened_integrator({}, IntegrationMethod::fixed_step, 2);
  return r;
}

TEST(ComparisonTable, ChecksShowNoiseAsABoundAndMarkWhatDidNotConverge) {
  const auto lines = lines_of(comparison_table_markdown(checked_result()));
  ASSERT_GE(lines.size(), 7u);
  EXPECT_EQ(lines[2], "| MBC | ok | < 2e-06 | 0.58 | 122500 | 700 | 0.934 | 7.000e-06* | 1.5 / 2.5 | 0.7 |");
  // The unchecked law reads as before.
  EXPECT_EQ(lines[3],
            "| Feedforward, sampled | diverged at 0.0123 s | 60 | 0 | 4441 / 4000 | 184 / 150 | never | 0.000e+00 | 0 | "
            "never |");
  const std::string notes = comparison_table_text(checked_result());
  EXPECT_NE(notes.find("< x: below the integration's resolution"), std::string::npos) << notes;
  EXPECT_NE(notes.find("*: not converged"), std::string::npos) << notes;
  EXPECT_NE(notes.find("MBC: not converged: final_tip_error_m is 7e-06 and 3e-06 with 8 RK4 sub-steps per tick "
                       "instead of 2"),
            std::string::npos)
      << notes;
}

TEST(ComparisonTable, AConvergedCheckAddsOnlyTheNoteThatItWasMade) {
  SimulationResult r = hand_made_result();
  r.laws[0].convergence = compare_metrics(r.laws[0].metrics, r.laws[0].metrics, true, ConvergenceFloors{});
  const std::string table = comparison_table_markdown(r);
  EXPECT_EQ(lines_of(table)[2], lines_of(comparison_table_markdown(hand_made_result()))[2]);
  EXPECT_NE(table.find("Every number was checked"), std::string::npos);
  EXPECT_EQ(table.find("not converged"), std::string::npos);
  EXPECT_EQ(table.find("< x"), std::string::npos);
}

TEST(ComparisonTable, ADifferentStatusWithTheTighterRunIsMarked) {
  SimulationResult r = hand_made_result();
  r.laws[0].convergence = compare_metrics(r.laws[0].metrics, r.laws[0].metrics, false, ConvergenceFloors{});
  r.laws[0].convergence->tightened_divergence = "the tip error passed 0.05 m at 0.5 s";
  const std::string table = comparison_table_text(r);
  EXPECT_NE(table.find("ok*"), std::string::npos) << table;
  EXPECT_NE(table.find("the run diverges: the tip error passed 0.05 m at 0.5 s"), std::string::npos) << table;
}

TEST(ResultJson, AConvergenceCheckIsWrittenPerMetric) {
  const json j = law_result_to_json(checked_result().laws[0], false);
  ASSERT_TRUE(j.contains("convergence"));
  const json& c = j["convergence"];
  EXPECT_EQ(c["converged"], false);
  EXPECT_EQ(c["status_agrees"], true);
  EXPECT_EQ(c["tightened_integrator"]["method"], "fixed_step");
  EXPECT_EQ(c["tightened_integrator"]["substeps_per_tick"], 8);
  ASSERT_EQ(c["metrics"].size(), 14u);
  EXPECT_EQ(c["metrics"][0]["name"], "max_abs_ex_m");
  EXPECT_EQ(c["metrics"][0]["verdict"], "below_resolution");
  EXPECT_DOUBLE_EQ(c["metrics"][0]["bound"].get<double>(), 2e-9);
  EXPECT_FALSE(law_result_to_json(hand_made_result().laws[0], false).contains("convergence"));
}

// ---- a real run end to end ----

TEST(ResultEndToEnd, ASimulatedScenarioGivesConsistentJsonAndCsv) {
  json doc = minimal_scenario();
  doc["duration_s"] = 0.02;
  doc["output_period_s"] = 1e-3;
  doc["timing"] = {{"mode", "sampled"}, {"rate_Hz", 10000}};
  doc["laws"].push_back({{"law", "rigid"}, {"label", "Rigid"}, {"tr5_s", 0.3846}});
  const Scenario s = scenario_from_json(doc, paper_resolver());
  const SimulationResult r = simulate(s);
  ASSERT_EQ(r.laws.size(), 2u);
  const json j = simulation_result_to_json(r, true);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(j["laws"][i]["metrics"]["samples"], r.laws[i].series.size());
    EXPECT_EQ(j["laws"][i]["series"]["t_s"].size(), r.laws[i].series.size());
  }
  EXPECT_EQ(j["laws"][0]["label"], "mbc");  // the law's name when no label is given
  std::ostringstream out;
  write_series_csv(out, r);
  EXPECT_EQ(lines_of(out.str()).size(), 1 + r.laws[0].series.size() + r.laws[1].series.size());
  EXPECT_EQ(r.laws[0].series.size(), 21u);  // 0, 1 ms, ..., 20 ms
}

}  // namespace
}  // namespace flextune::api::test
