// Stability maps and root loci (stability_map.hpp): each cell is the
// linearisation of its own scenario, the map finds Table 5's damping
// boundary, a locus follows one setting, and bad axes or a cancelled
// request end the work with a clear error.
#include <gtest/gtest.h>

#include "flextune/errors.hpp"
#include "flextune/stability_map.hpp"
#include "paper_robot.hpp"

namespace flextune {
namespace {

Scenario mbc_continuous() {
  Scenario s = test::paper_scenario(LawKind::mbc, 0.05);
  s.plant.dry_friction = false;
  s.timing.mode = TimingMode::continuous;
  return s;
}

TEST(StabilityMap, EachCellIsTheLinearisationOfItsSettings) {
  const Scenario s = mbc_continuous();
  const MapAxis tr5{"tr5_s", 0.01, 0.2, 5, true};
  const MapAxis damping{"model_error_percent.damping", -15, 5, 4, false};
  const StabilityMap map = stability_map(s, "", tr5, damping, {}, MapOptions{2, {}, nullptr});
  ASSERT_EQ(map.measure.size(), 20u);
  EXPECT_FALSE(map.sampled);
  EXPECT_EQ(map.boundary, 0.0);
  for (size_t iy = 0; iy < map.y_values.size(); ++iy) {
    for (size_t ix = 0; ix < map.x_values.size(); ++ix) {
      const Scenario cell = with_parameter(with_parameter(s, "tr5_s", map.x_values[ix]), "model_error_percent.damping",
                                           map.y_values[iy]);
      const auto& m = map.measure[iy * map.x_values.size() + ix];
      ASSERT_TRUE(m.has_value()) << ix << ", " << iy;
      // The map takes eigenvalues alone (a real solver), the model its complex ones.
      const double expected = linearize_law(cell, 0).stability_measure;
      EXPECT_NEAR(*m, expected, 1e-9 * std::abs(expected)) << ix << ", " << iy;
    }
  }
}

TEST(StabilityMap, FindsTable5sDampingBoundary) {
  // -10 % damping: unstable up to 0.07274 s, stable from 0.07275 s (the
  // simulated limit is 0.072745 s); 0 % damping error is stable throughout.
  const MapAxis tr5{"tr5_s", 0.07272, 0.07277, 6, false};
  const MapAxis damping{"model_error_percent.damping", -10, 0, 2, false};
  const StabilityMap map = stability_map(mbc_continuous(), "mbc", tr5, damping);
  for (size_t ix = 0; ix < 6; ++ix) {
    const double tr5_s = map.x_values[ix];
    ASSERT_TRUE(map.measure[ix].has_value()) << tr5_s;
    EXPECT_EQ(*map.measure[ix] < 0, tr5_s > 0.072745) << tr5_s << ": " << *map.measure[ix];
    EXPECT_LT(map.measure[6 + ix].value_or(1), 0) << tr5_s;
  }
}

TEST(StabilityMap, ARootLocusHasEveryPoleAtEveryValue) {
  const std::vector<LocusPoint> locus = root_locus(mbc_continuous(), "", MapAxis{"tr5_s", 0.01, 0.5, 25, true});
  ASSERT_EQ(locus.size(), 25u);
  for (const LocusPoint& p : locus) {
    ASSERT_TRUE(p.model.has_value()) << p.value;
    EXPECT_EQ(p.model->poles.size(), 8u) << p.value;  // 6 plant states (Jm = 0) and MBC's 2
    EXPECT_TRUE(p.model->stable) << p.value;
  }
  // Slower gains, slower least stable pole (the error poles follow kp, kd).
  EXPECT_LT(locus.front().model->stability_measure, locus.back().model->stability_measure);
}

TEST(StabilityMap, RefusesBadAxesAndStopsWhenCancelled) {
  const Scenario s = mbc_continuous();
  const MapAxis damping{"model_error_percent.damping", -10, 10, 3, false};
  try {
    (void)stability_map(s, "", MapAxis{"tr5_s", 0.01, 0.1, 201, false}, damping);
    FAIL() << "201 points were accepted";
  } catch (const ValidationError& e) {
    EXPECT_EQ(e.issues().front().field, "x.points");
  }
  EXPECT_THROW((void)stability_map(s, "", MapAxis{"tr5_s", -1, 0.1, 5, true}, damping), ValidationError);
  EXPECT_THROW((void)stability_map(s, "", MapAxis{"no_such", 0, 1, 5, false}, damping), ValidationError);
  // A damping error past the model-error limit is refused at the corners, before any cell runs.
  EXPECT_THROW((void)stability_map(s, "", MapAxis{"tr5_s", 0.01, 0.1, 5, false},
                                   MapAxis{"model_error_percent.damping", -95, 0, 3, false}),
               ValidationError);
  RunControl cancelled;
  cancelled.cancel();
  EXPECT_THROW((void)stability_map(s, "", MapAxis{"tr5_s", 0.01, 0.1, 5, false}, damping, {},
                                   MapOptions{2, {}, &cancelled}),
               RunsStopped);
}

}  // namespace
}  // namespace flextune
