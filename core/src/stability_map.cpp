#include "flextune/stability_map.hpp"

#include <atomic>
#include <cmath>

#include "flextune/errors.hpp"

namespace flextune {
namespace {

/// The law of `scenario` a map or locus is about: `law`, or its only law.
std::string chosen_law(const Scenario& scenario, const std::string& law) {
  if (!law.empty()) return law;
  if (scenario.laws.size() != 1) {
    throw ValidationError("law", "(none)", "name one of the scenario's " + std::to_string(scenario.laws.size()) +
                                               " laws");
  }
  return law_label(scenario.laws[0]);
}

/// The scenario at one cell; validation errors of the settings themselves
/// propagate (the whole map is refused), as the axes' ranges are checked
/// at their ends before any cell runs.
ValidatedScenario at_cell(const Scenario& base, const std::string& law, const MapAxis& x, double xv,
                          const MapAxis& y, double yv) {
  return with_parameters(base, {{x.parameter, xv}, {y.parameter, yv}}, law);
}

}  // namespace

std::vector<double> axis_values(const MapAxis& axis, const std::string& field, int max_points) {
  IssueCollector issues;
  issues.check_range(field + ".points", axis.points, 2, max_points);
  if (!std::isfinite(axis.from)) issues.add(field + ".from", axis.from, "must be a finite number");
  if (!std::isfinite(axis.to)) issues.add(field + ".to", axis.to, "must be a finite number");
  if (axis.log && !(axis.from > 0 && axis.to > 0)) {
    issues.add(field + ".from", axis.from, "a log axis needs from and to > 0");
  }
  issues.throw_if_any();
  std::vector<double> values;
  for (int i = 0; i < axis.points; ++i) {
    const double u = static_cast<double>(i) / (axis.points - 1);
    values.push_back(axis.log ? axis.from * std::pow(axis.to / axis.from, u) : axis.from + u * (axis.to - axis.from));
  }
  return values;
}

StabilityMap stability_map(const Scenario& scenario, const std::string& law, const MapAxis& x, const MapAxis& y,
                           const LinearizationPoint& point, const MapOptions& options) {
  StabilityMap map;
  map.law = chosen_law(scenario, law);
  map.x = x;
  map.y = y;
  map.x_values = axis_values(x, "x", kMaxMapPoints);
  map.y_values = axis_values(y, "y", kMaxMapPoints);
  if (x.parameter == y.parameter) throw ValidationError("y.parameter", y.parameter, "must differ from x.parameter");
  // The corners first: a setting out of its range is refused before any work.
  // (timing.rate_Hz as an axis makes every cell sampled: the first corner says.)
  for (const double xv : {map.x_values.front(), map.x_values.back()}) {
    for (const double yv : {map.y_values.front(), map.y_values.back()}) {
      const ValidatedScenario corner = at_cell(scenario, map.law, x, xv, y, yv);
      if (xv == map.x_values.front() && yv == map.y_values.front()) {
        map.sampled = corner->timing.mode == TimingMode::sampled;
      }
    }
  }
  map.boundary = map.sampled ? 1.0 : 0.0;
  const size_t nx = map.x_values.size(), ny = map.y_values.size();
  map.measure.assign(nx * ny, std::nullopt);
  std::atomic<bool> stopped{false};
  parallel_for(
      ny,
      options.threads,
      [&](size_t iy) {
        for (size_t ix = 0; ix < nx; ++ix) {
          if (options.control && options.control->stopped()) {
            stopped = true;
            return;
          }
          const ValidatedScenario s = at_cell(scenario, map.law, x, map.x_values[ix], y, map.y_values[iy]);
          try {
            map.measure[iy * nx + ix] = linear_stability_measure(s, 0, point);
          } catch (const ValidationError&) {
            // This cell's torque/speed loop has no solution at rest: no measure.
          }
        }
      },
      options.post);
  if (stopped) throw_if_stopped(options.control, "the stability map stopped");
  return map;
}

std::vector<LocusPoint> root_locus(const Scenario& scenario, const std::string& law, const MapAxis& axis,
                                   const LinearizationPoint& point) {
  const std::string chosen = chosen_law(scenario, law);
  const std::vector<double> values = axis_values(axis, "locus", kMaxLocusPoints);
  std::vector<LocusPoint> locus;
  for (const double v : values) {
    const ValidatedScenario s = with_parameter(scenario, axis.parameter, v, chosen);
    LocusPoint p{v, std::nullopt};
    try {
      p.model = linearize_law(s, 0, point);
    } catch (const ValidationError&) {
      // No solution of the torque/speed loop at rest here.
    }
    locus.push_back(std::move(p));
  }
  return locus;
}

}  // namespace flextune
