#include "beyond_paper.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "flextune/law_registry.hpp"
#include "flextune/simulation.hpp"
#include "flextune/sweep.hpp"
#include "checked_number.hpp"
#include "report_number.hpp"
#include "reproduction.hpp"
#include "shaper_table.hpp"

namespace flextune::reproduction {
namespace {


/// The t_r5% each gain rule's law is shown at: MBC's Table 4 response time
/// for eq. 9, feedforward + PD's for eq. 10 (s).
double shown_tr5_s(GainRule rule) { return rule == GainRule::computed_torque ? 0.0143 : 0.103; }

/// Every registered law at its defaults, then feedforward + PD shaped by ZVD.
std::vector<LawSettings> compared_laws() {
  std::vector<LawSettings> laws;
  for (const auto& d : kLawRegistry) {
    LawSettings law;
    law.kind = d.kind;
    law.label = std::string(d.label);
    law.tr5_s = shown_tr5_s(d.gain_rule);
    laws.push_back(law);
  }
  LawSettings shaped;
  shaped.kind = LawKind::feedforward_pd;
  shaped.label = "Feedforward + PD, ZVD";
  shaped.tr5_s = shown_tr5_s(GainRule::feedforward);
  shaped.input_shaper.kind = ShaperKind::zvd;
  laws.push_back(shaped);
  return laws;
}

std::string outcome(const LawResult& r) {
  if (r.status == RunStatus::diverged) return "diverged at " + num(r.end_time_s, 3) + " s" + status_note(r);
  return checked_seconds(r, "time_to_goal_precision_s", r.metrics.time_to_goal_precision_s) + status_note(r);
}

/// Metrics only, each checked against ten times tighter integration: the section prints converged numbers only.
SimulationOptions checked_metrics() {
  SimulationOptions options;
  options.record_series = false;
  options.check_convergence = true;
  return options;
}

}  // namespace

void write_beyond_paper_section(std::ostream& md, const Scenario& configured, const StabilitySearchSettings& search,
                                unsigned threads) {
  const std::vector<LawSettings> laws = compared_laws();
  Scenario all = configured;
  all.laws = laws;
  const SimulationResult exact = simulate(all, checked_metrics());

  const std::vector<Table5Row> defects = table5_defects();
  // One search per (law, defect), each on one thread; the pairs run in parallel.
  std::vector<StabilitySearchResult> found(laws.size() * defects.size());
  StabilitySearchSettings one_thread = search;
  one_thread.threads = 1;
  // Table 5's bracket starts at 5 ms, which every law but MBC meets with
  // every defect here; a floor ten times lower tells them apart.
  one_thread.tr5_min_s = search.tr5_min_s / 10;
  parallel_for(found.size(), threads, [&](size_t k) {
    const size_t law = k / defects.size(), row = k % defects.size();
    Scenario s = configured;
    s.laws = {laws[law]};
    if (!defects[row].parameter.empty()) s = with_parameter(s, defects[row].parameter, defects[row].error_percent, "");
    found[k] = find_minimum_settling_tr5(s, 0, one_thread);
  });

  md << "\n## 6. Laws beyond the paper\n\n"
     << "Every law of the registry (`GET /api/v1/laws`, docs/model.md section 4) at its default parameters, and "
        "feedforward + PD with its reference shaped by a ZVD input shaper on both modes of its model, on the paper's "
        "move with the modelling choices of section 2. The composite law and torque feedback read sensors the "
        "paper's laws do without: the link angles and speeds, and the joint torques. The flatness law feeds forward "
        "the link reference's derivatives up to the fourth.\n\n"
     << "Exact model, eq. 9 laws at t_r5% = " << num(shown_tr5_s(GainRule::computed_torque))
     << " s and eq. 10 laws at " << num(shown_tr5_s(GainRule::feedforward)) << " s:\n\n"
     << "| law | max \\|ex\\| (mm) | max \\|ey\\| (mm) | Kp | Kd | 1 um at (s) | final tip error (m) | peak deflection "
        "(mrad) |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : exact.laws) {
    const auto& m = r.metrics;
    md << "| " << r.label << " | " << checked_num(r, "max_abs_ex_m", m.max_abs_ex_m, 1e3, 3) << " | "
       << checked_num(r, "max_abs_ey_m", m.max_abs_ey_m, 1e3, 3) << " | " << num(r.gains.kp(0), 6) << " | "
       << num(r.gains.kd(0), 6) << " | " << outcome(r) << " | "
       << checked_num(r, "final_tip_error_m", m.final_tip_error_m, 1, 2) << " | "
       << checked_num(r, "peak_deflection_rad[0]", m.peak_deflection_rad(0), 1e3, 3) << " / "
       << checked_num(r, "peak_deflection_rad[1]", m.peak_deflection_rad(1), 1e3, 3) << " |\n";
  }

  // The flatness law on the move it is made for: the septic keeps the jerk,
  // hence the feedforward's deflection rate, continuous.
  Scenario septic = configured;
  septic.move.profile = MoveProfile::septic;
  septic.laws = {laws[static_cast<size_t>(LawKind::flatness)], laws[static_cast<size_t>(LawKind::feedforward_pd)]};
  const SimulationResult on_septic = simulate(septic, checked_metrics());
  const auto max_tip_mm = [](const LawResult& r) {
    const bool x_larger = r.metrics.max_abs_ex_m >= r.metrics.max_abs_ey_m;
    return checked_num(r, x_larger ? "max_abs_ex_m" : "max_abs_ey_m",
                       x_larger ? r.metrics.max_abs_ex_m : r.metrics.max_abs_ey_m, 1e3, 3);
  };
  md << "\nThe flatness law feeds the quintic's jerk forward, and that jerk jumps at both ends of the move. On the "
        "septic move (`move.profile`, continuous jerk, "
     << num(on_septic.move_duration_s, 4) << " s instead of " << num(exact.move_duration_s, 4)
     << " s for the same limits), its largest tip error is " << max_tip_mm(on_septic.laws[0]) << " mm, against "
     << max_tip_mm(on_septic.laws[1]) << " mm for feedforward + PD at the same gains.\n";

  md << "\nThe smallest settling t_r5% (s) of each law with each of Table 5's defects (section 3's search and "
        "criterion, in ["
     << num(one_thread.tr5_min_s) << ", " << num(search.tr5_max_s)
     << "] s; \"<= \" the bracket's floor settles; \"none\": no t_r5% there settles):\n\n| law |";
  for (const auto& d : defects) md << " " << d.defect << " |";
  md << "\n|---|";
  for (size_t i = 0; i < defects.size(); ++i) md << "---|";
  md << "\n";
  size_t damping_row = 0;
  for (size_t i = 0; i < defects.size(); ++i) {
    if (defects[i].defect == "damping -10 %") damping_row = i;
  }
  for (size_t law = 0; law < laws.size(); ++law) {
    md << "| " << laws[law].label << " |";
    for (size_t row = 0; row < defects.size(); ++row) {
      const StabilitySearchResult& r = found[law * defects.size() + row];
      md << " " << (!r.found ? "none" : (r.largest_unsettled_tr5_s == 0 ? "<= " : "") + num(r.tr5_s)) << " |";
    }
    md << "\n";
  }
  // Robustness to the damping underestimate: how much it raises a law's
  // smallest settling t_r5% over the exact model's.
  std::vector<std::string> unaffected;
  for (size_t law = 0; law < laws.size(); ++law) {
    const StabilitySearchResult& exact_row = found[law * defects.size()];
    const StabilitySearchResult& damped = found[law * defects.size() + damping_row];
    if (exact_row.found && damped.found && damped.tr5_s <= exact_row.tr5_s * (1 + search.relative_tolerance)) {
      unaffected.push_back(laws[law].label);
    }
  }
  const StabilitySearchResult& mbc_damped = found[damping_row];
  md << "\nWith the damping underestimated by 10 %, the defect that limits MBC most (its smallest settling t_r5% "
     << (mbc_damped.found ? "rises to " + num(mbc_damped.tr5_s) + " s" : std::string("is none in the bracket"))
     << "), the laws whose smallest settling t_r5% does not rise are: ";
  for (size_t i = 0; i < unaffected.size(); ++i) md << (i ? ", " : "") << unaffected[i];
  md << (unaffected.empty() ? "none" : "") << ". In this model (no motor inertia, continuous timing) every law "
        "but MBC settles at every t_r5% down to the bracket's floor with every defect, so the search does not rank "
        "them; sampled timing is where the motor-side laws meet their limits (section 5). None of them uses the model's damping the way MBC's spring model "
     << "does: the rigid law and feedforward + PD ignore the spring, the composite law measures the link (its fast "
        "term uses xi^ only as a gain), torque feedback measures the spring's torque, and the flatness law uses xi^ only in its feedforward.\n";

  write_shaper_table(md, configured);
}

}  // namespace flextune::reproduction
