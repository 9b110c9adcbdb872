#include "linear_checks.hpp"

#include <algorithm>

#include "flextune/errors.hpp"
#include "flextune/linearization.hpp"
#include "flextune/stability_search.hpp"
#include "flextune/sweep.hpp"
#include "reproduction.hpp"

namespace flextune::reproduction {
namespace {

constexpr double kKdLow = 1, kKdHigh = 1000;  // N m s/rad
constexpr int kKdScan = 12;
constexpr double kKdTolerance = 1e-3;         // relative

}  // namespace

std::vector<VerdictPair> rigid_law_both_timings(const Scenario& continuous, const Scenario& sampled, double tr5_s) {
  std::vector<VerdictPair> out;
  for (const Scenario* base : {&continuous, &sampled}) {
    Scenario s = *base;
    LawSettings rigid = law_at(s, LawKind::rigid);
    rigid.gains.reset();
    rigid.tr5_s = tr5_s;
    s.laws = {rigid};
    VerdictPair v;
    v.timing = s.timing.mode == TimingMode::sampled ? "sampled at " + format_number(s.timing.rate_Hz / 1000) + " kHz"
                                                    : "continuous";
    v.linear_measure = linear_stability_measure(s, 0);
    v.linear_stable = linearly_stable(s, 0);
    v.run = simulate_law(s, 0, SimulationOptions{false, {}});
    out.push_back(std::move(v));
  }
  return out;
}

KdBound feedforward_kd_bound(const Scenario& configured, unsigned threads) {
  Scenario s = configured;
  s.laws = {law_at(configured, LawKind::feedforward_pd)};
  const std::string label = law_label(s.laws[0]);
  KdBound b;
  const RobotModel robot(s.robot);
  b.closed_form = (robot.damping() + robot.viscous_friction()).minCoeff();
  const auto at = [&](double kd) { return with_parameter(s, "gains.kd", kd, label); };
  // The lowest Kd that is unstable: the "passing" predicate of the boundary search.
  b.linear = find_lowest_passing(kKdLow, kKdHigh, kKdScan, kKdTolerance, threads,
                                 [&](double kd) { return !linearly_stable(at(kd), 0); })
                 .lowest_passing;
  const BoundarySearchResult simulated = find_lowest_passing(
      kKdLow, kKdHigh, kKdScan, kKdTolerance, threads,
      [&](double kd) { return simulate_law(at(kd), 0, SimulationOptions{false, {}}).status == RunStatus::diverged; });
  b.simulated = simulated.lowest_passing;
  b.simulations = simulated.evaluations;
  return b;
}

}  // namespace flextune::reproduction
