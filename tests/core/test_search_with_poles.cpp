// The smallest-settling-tr5 search (stability_search.hpp) with the
// linearised loop's poles in its criterion (issue 15 point 5): Table 5's
// rows whose reported limit had a slowly growing mode come out where the
// loop turns stable, and no longer move when the simulated duration doubles.
#include <gtest/gtest.h>

#include <iostream>

#include "flextune/linearization.hpp"
#include "flextune/stability_search.hpp"
#include "paper_robot.hpp"

namespace flextune {
namespace {

/// presets/paper-table5.json's modelling: MBC, Jm = 0, no dry friction, continuous.
Scenario table5_row(const std::string& which, double error_percent, double duration_s) {
  Scenario s = test::paper_scenario(LawKind::mbc, 0.05);
  s.plant.dry_friction = false;
  s.timing.mode = TimingMode::continuous;
  s.duration_s = duration_s;
  ModelErrorPercent e;
  (which == "stiffness" ? e.stiffness : e.damping) = error_percent;
  s.laws[0].model_error = e;
  return s;
}

double measure_at(Scenario s, double tr5) {
  s.laws[0].tr5_s = tr5;
  return linear_stability_measure(s, 0);
}

TEST(SearchWithPoles, Table5RowsNoLongerDependOnTheDuration) {
  StabilitySearchSettings settings;  // the report's bracket and tolerance
  settings.tr5_min_s = 0.005;
  settings.tr5_max_s = 1.0;
  for (const auto& [which, error] : std::vector<std::pair<std::string, double>>{{"stiffness", -10}, {"damping", 10}}) {
    const StabilitySearchResult two = find_minimum_settling_tr5(table5_row(which, error, 2.0), 0, settings);
    const StabilitySearchResult four = find_minimum_settling_tr5(table5_row(which, error, 4.0), 0, settings);
    StabilitySearchSettings without = settings;
    without.check_poles = false;
    const StabilitySearchResult old = find_minimum_settling_tr5(table5_row(which, error, 2.0), 0, without);
    std::cout << which << " " << error << " %: " << two.tr5_s << " s (2 s run), " << four.tr5_s
              << " s (4 s run); without the poles " << old.tr5_s << " s, where the largest Re(s) is "
              << measure_at(table5_row(which, error, 2.0), old.tr5_s) << " 1/s\n";
    ASSERT_TRUE(two.found && four.found && old.found) << which;
    EXPECT_TRUE(two.poles_checked);
    EXPECT_FALSE(old.poles_checked);
    // Within the bisection's tolerance of each other, and linearly stable.
    EXPECT_NEAR(two.tr5_s / four.tr5_s, 1.0, 2e-3) << which;
    EXPECT_LT(measure_at(table5_row(which, error, 2.0), two.tr5_s), 0) << which;
    // Without the poles, the 2 s run accepted a growing mode (issue 15 point 5).
    EXPECT_GT(measure_at(table5_row(which, error, 2.0), old.tr5_s), 0) << which;
  }
}

TEST(SearchWithPoles, WithCoulombFrictionThePolesAreNotChecked) {
  Scenario s = table5_row("damping", -10, 2.0);
  s.plant.dry_friction = true;
  StabilitySearchSettings settings;
  settings.tr5_min_s = 0.05;
  settings.tr5_max_s = 0.2;
  settings.scan_points = 3;
  settings.relative_tolerance = 0.05;
  EXPECT_FALSE(find_minimum_settling_tr5(s, 0, settings).poles_checked);
}

}  // namespace
}  // namespace flextune
