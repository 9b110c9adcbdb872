// flextune analyze SCENARIO.json [--law NAME] [--q2 DEG | --at-time S] [--margins] [--json] [--matrix]
// Each law's closed loop linearised about a pose at rest (core
// linearization.hpp, docs/analysis.md): stable or not, and its poles with
// frequency, damping and the states they live in; with --margins the loop
// broken at each joint's motor torque and its gain, phase and disk margins.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "flextune/api/analysis_json.hpp"
#include "flextune/api/linear_model_json.hpp"
#include "flextune/api/robot_directory.hpp"
#include "flextune/api/scenario_file.hpp"
#include "flextune/errors.hpp"
#include "flextune/linearization.hpp"
#include "flextune/loop_response.hpp"
#include "law_selection.hpp"
#include "preset_paths.hpp"

namespace flextune::cli {
namespace {

struct AnalyzeOptions {
  std::string scenario_path;
  std::string law;
  std::string robots_dir;
  double q2_deg = NAN;
  double at_time_s = NAN;
  bool json = false;
  bool matrix = false;
  bool margins = false;
};

std::string complex_text(std::complex<double> v, bool pair) {
  char text[96];
  if (pair) {
    std::snprintf(text, sizeof text, "%.6g +- %.6gj", v.real(), std::abs(v.imag()));
  } else if (v.imag() != 0) {  // a real negative z: s = (log|z| + i pi) / h
    std::snprintf(text, sizeof text, "%.6g %c %.6gj", v.real(), v.imag() < 0 ? '-' : '+', std::abs(v.imag()));
  } else {
    std::snprintf(text, sizeof text, "%.6g", v.real());
  }
  return text;
}

void print_model(const LinearModel& m) {
  std::cout << m.law_label << " (" << (m.sampled ? "sampled, tick " + format_number(m.tick_s) + " s" : "continuous")
            << "), linearised at rest at q = (" << format_number(m.pose_rad(0) / kDegToRad) << ", "
            << format_number(m.pose_rad(1) / kDegToRad) << ") deg: " << (m.stable ? "stable" : "UNSTABLE") << ", "
            << (m.sampled ? "largest |z| = " : "largest Re(s) = ") << format_number(m.stability_measure)
            << (m.sampled ? "" : " 1/s") << "\n";
  for (const auto& choice : m.modelling) std::cout << "  modelling: " << choice << "\n";
  std::printf("  %-28s %-28s %12s %9s %-8s %s\n", "s (1/s)", m.sampled ? "z" : "", "f (Hz)", "zeta", "stable",
              "dominant states (share)");
  for (size_t i = 0; i < m.poles.size(); ++i) {
    const Pole& p = m.poles[i];
    // A complex pair is printed once, as re +- im j.
    const bool pair = p.s.imag() != 0 && i + 1 < m.poles.size() &&
                      std::abs(m.poles[i + 1].s - std::conj(p.s)) <= 1e-9 * (1 + std::abs(p.s));
    std::string states;
    for (const StateShare& d : p.dominant_states) {
      char share[32];
      std::snprintf(share, sizeof share, " %.2f", d.share);
      states += (states.empty() ? "" : ", ") + m.state_names[static_cast<size_t>(d.state)] + share;
    }
    const std::string s_text = p.at_origin ? "(z = 0: a pure delay)" : complex_text(p.s, pair);
    std::printf("  %-28s %-28s %12.4g %9.4f %-8s %s\n", s_text.c_str(),
                m.sampled ? complex_text(p.z, pair).c_str() : "", p.frequency_Hz, p.damping_ratio,
                p.stable ? "yes" : "NO", states.c_str());
    if (pair) ++i;
  }
}

std::string optional_text(const std::optional<double>& value, const char* unit) {
  return value ? format_number(std::round(*value * 1000) / 1000) + unit : "none";
}

void print_margins(const LoopResponse& r) {
  const Margins& m = r.margins;
  std::cout << "  loop broken at joint " << r.joint + 1 << "'s motor torque: ";
  if (!m.closed_loop_stable) {
    std::cout << "no margins (the closed loop is unstable)\n";
    return;
  }
  std::cout << (m.gain_margin_dB ? "gain margin " + optional_text(m.gain_margin_dB, " dB") + " at " +
                                       optional_text(m.phase_crossover_Hz, " Hz")
                                 : std::string("no phase crossover"))
            << ", "
            << (m.phase_margin_deg ? "phase margin " + optional_text(m.phase_margin_deg, " deg") + " at " +
                                         optional_text(m.gain_crossover_Hz, " Hz")
                                   : std::string("no gain crossover"))
            << ", disk margin "
            << optional_text(m.disk_margin, "") << " (gain +-" << optional_text(m.disk_gain_margin_dB, " dB")
            << " and phase +-" << optional_text(m.disk_phase_margin_deg, " deg") << " at once)\n";
}

int run(const AnalyzeOptions& o) {
  const auto robots = api::robots_from_directory(o.robots_dir.empty() ? robots_directory() : std::filesystem::path(o.robots_dir));
  Scenario loaded = api::load_scenario_file(o.scenario_path, robots);
  if (!o.law.empty()) select_law(loaded, o.law);
  const ValidatedScenario scenario(std::move(loaded));
  LinearizationPoint point;
  if (!std::isnan(o.q2_deg)) point.q2_rad = o.q2_deg * kDegToRad;
  if (!std::isnan(o.at_time_s)) point.move_time_s = o.at_time_s;

  nlohmann::json laws = nlohmann::json::array();
  for (size_t i = 0; i < scenario->laws.size(); ++i) {
    const LinearModel model = linearize_law(scenario, i, point);
    std::vector<LoopResponse> loops;
    if (o.margins) {
      for (int joint = 0; joint < 2; ++joint) loops.push_back(loop_response(scenario, i, joint, point));
    }
    if (o.json) {
      nlohmann::json law = api::linear_model_to_json(model, o.matrix);
      law["loops"] = nlohmann::json::array();
      for (const auto& loop : loops) law["loops"].push_back(api::loop_response_to_json(loop));
      laws.push_back(std::move(law));
    } else {
      if (i > 0) std::cout << "\n";
      print_model(model);
      for (const auto& loop : loops) print_margins(loop);
      if (o.matrix) {
        const Eigen::IOFormat rows(Eigen::FullPrecision, 0, " ", "\n", "    ", "");
        std::cout << "  " << (model.sampled ? "transition matrix" : "state matrix") << " (states in the order "
                  << "of the names above the poles' shares):\n"
                  << model.matrix.format(rows) << "\n";
      }
    }
  }
  if (o.json) std::cout << nlohmann::json{{"scenario", scenario->name}, {"laws", std::move(laws)}}.dump(2) << '\n';
  return 0;
}

}  // namespace

Command add_analyze_command(CLI::App& app) {
  auto options = std::make_shared<AnalyzeOptions>();
  CLI::App* sub = app.add_subcommand("analyze", "Poles of each law's closed loop linearised about a pose at rest");
  sub->add_option("scenario", options->scenario_path, "Scenario JSON file")->required();
  sub->add_option("--law", options->law, "Analyse only the law with this label or name");
  sub->add_option("--robots", options->robots_dir, "Folder of robot files (default: presets/robots)");
  auto* q2 = sub->add_option("--q2", options->q2_deg, "Linearise at the goal with this elbow angle q2 (deg)");
  sub->add_option("--at-time", options->at_time_s, "Linearise at the move's desired pose at this time (s), at rest")
      ->excludes(q2);
  sub->add_flag("--margins", options->margins,
                "Also break the loop at each joint's motor torque: gain, phase and disk margins");
  sub->add_flag("--json", options->json, "Print JSON instead of tables (with --margins, the frequency responses too)");
  sub->add_flag("--matrix", options->matrix, "Also print the state (or one-tick transition) matrix");
  return [options] { return run(*options); };
}

}  // namespace flextune::cli
