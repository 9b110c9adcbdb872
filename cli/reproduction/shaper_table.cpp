#include "shaper_table.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "flextune/shaper_robustness.hpp"
#include "flextune/sweep.hpp"
#include "report_number.hpp"
#include "reproduction.hpp"

namespace flextune::reproduction {
namespace {

/// The residual vibration accepted, in the band column and as EI's design tolerance (a ratio).
constexpr double kTolerance = 0.05;

struct ShaperRow {
  const char* name;
  ShaperKind kind;
};
constexpr ShaperRow kShapers[] = {{"ZV", ShaperKind::zv}, {"ZVD", ShaperKind::zvd}, {"EI", ShaperKind::ei}};

/// `configured` with one feedforward + PD law shaped by `kind` on both modes.
Scenario shaped(const Scenario& configured, ShaperKind kind) {
  Scenario s = configured;
  LawSettings law;
  law.kind = LawKind::feedforward_pd;
  law.label = "shaped";
  law.tr5_s = 0.103;  // the law's gains do not time the shaper; eq. 10's paper value keeps the scenario valid
  law.input_shaper.kind = kind;
  law.input_shaper.vibration_tolerance = kTolerance;
  s.laws = {law};
  return s;
}

/// A vibration ratio in % with two decimals: the exact model's V of ~1e-15 reads 0.00.
std::string percent(double ratio) {
  if (!std::isfinite(ratio)) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", ratio * 100);
  return b;
}

/// "-3.18 to +3.18": the band of frequency errors (%) where V <= kTolerance on `mode`; an edge at the
/// search's limit (+-50 %) is marked "(limit)".
std::string band_text(const LawShaperReport& r, size_t mode) {
  const auto band = insensitive_band(r.impulses, r.modes[mode].design, kTolerance);
  if (!band) return "none";
  const auto edge = [](double ratio, double limit) {
    return (ratio > 1 ? "+" : "") + num((ratio - 1) * 100, 3) + (ratio == limit ? " (limit)" : "");
  };
  return edge((*band)[0], RobustnessGrid::kFromRatio) + " to " + edge((*band)[1], RobustnessGrid::kToRatio);
}

}  // namespace

void write_shaper_table(std::ostream& md, const Scenario& configured) {
  // Table 5's defects that move the modes (stiffness and inertia: a damping error changes the damping
  // ratio only), found by timing a shaper on each and comparing the model's frequencies with the plant's.
  std::vector<Table5Row> shifting;
  for (const Table5Row& d : table5_defects()) {
    if (d.parameter.empty()) continue;
    const LawShaperReport r = law_shaper_report(with_parameter(shaped(configured, ShaperKind::zv), d.parameter, d.error_percent, ""), 0);
    if (std::abs(r.modes[0].plant_frequency_ratio - 1) > 1e-9 || std::abs(r.modes[1].plant_frequency_ratio - 1) > 1e-9) {
      shifting.push_back(d);
    }
  }
  const LawShaperReport exact_zv = law_shaper_report(shaped(configured, ShaperKind::zv), 0);
  const Vec2& pose = exact_zv.tuning_pose_rad;
  md << "\n### Input shapers: delay and robustness to a frequency error\n\n"
     << "ZV, ZVD and EI (accepting V = " << num(kTolerance * 100) << " % at its design frequencies) timed on both modes of the exact model at the paper's "
     << "start pose q = (" << num(pose(0), 4) << ", " << num(pose(1), 4) << ") rad, where the modes are "
     << num(exact_zv.modes[0].design.frequency_rad_per_s / (2 * kPi), 4) << " Hz (damping ratio "
     << num(exact_zv.modes[0].design.damping_ratio, 3) << ") and "
     << num(exact_zv.modes[1].design.frequency_rad_per_s / (2 * kPi), 4) << " Hz ("
     << num(exact_zv.modes[1].design.damping_ratio, 3) << "). V is Singer and Seering's residual vibration, in % of "
     << "an unshaped step's, of the whole two-mode shaper on each mode (mode 1 / mode 2); the band is the frequency "
        "error (actual / design - 1, %) around the design frequency over which V <= "
     << num(kTolerance * 100) << " %, found numerically (core/src/shaper_robustness.cpp, walked in steps of 0.1 % and "
        "bisected). The last columns time the shaper on a model with one of Table 5's defects and give V on the true "
        "plant; a stiffness error e moves the model's frequencies by sqrt(1 + e/100), an inertia error by "
        "1 / sqrt(1 + e/100) (the damping defects move no frequency and are left out). POST /api/v1/shapers gives "
        "the same numbers for any scenario, and the page draws them under each law's \"Input shaper\".\n\n"
     << "| shaper | delay (ms) | V at design (%) | V <= " << num(kTolerance * 100) << " % band, mode 1 (%) | V <= "
     << num(kTolerance * 100) << " % band, mode 2 (%) |";
  for (const auto& d : shifting) md << " V on the plant, model " << d.defect << " (%) |";
  md << "\n|---|---|---|---|---|";
  for (size_t i = 0; i < shifting.size(); ++i) md << "---|";
  md << "\n";
  for (const ShaperRow& row : kShapers) {
    const LawShaperReport r = law_shaper_report(shaped(configured, row.kind), 0);
    md << "| " << row.name << " | " << num(r.delay_s * 1e3, 4) << " | "
       << percent(residual_vibration(r.impulses, r.modes[0].design)) << " / "
       << percent(residual_vibration(r.impulses, r.modes[1].design)) << " | " << band_text(r, 0) << " | "
       << band_text(r, 1) << " |";
    for (const auto& d : shifting) {
      const LawShaperReport e = law_shaper_report(with_parameter(shaped(configured, row.kind), d.parameter, d.error_percent, ""), 0);
      md << " " << percent(e.modes[0].plant_vibration) << " / " << percent(e.modes[1].plant_vibration) << " |";
    }
    md << "\n";
  }
}

}  // namespace flextune::reproduction
