// Stability maps and root loci from the linearised closed loop
// (linearization.hpp, docs/analysis.md): the least stable pole of one law
// over a grid of two settings, and its poles along one setting.
// Settings are sweep.hpp's (with_parameter): model errors, tr5_s, gains,
// motor inertia, control rate and delay.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "flextune/linearization.hpp"
#include "flextune/run_control.hpp"
#include "flextune/sweep.hpp"

namespace flextune {

struct MapAxis {
  std::string parameter;  ///< a sweep parameter (sweep_parameter_names())
  double from = 0;
  double to = 0;
  int points = 2;         ///< in [2, kMaxMapPoints] (a map) or [2, kMaxLocusPoints] (a locus)
  bool log = false;       ///< log-spaced (from and to > 0)
};

inline constexpr int kMaxMapPoints = 200;        ///< per axis
inline constexpr int kMaxLocusPoints = 2000;

/// Evenly (or log-) spaced values of an axis of at most `max_points`;
/// throws ValidationError naming `field` (e.g. "x.points").
std::vector<double> axis_values(const MapAxis& axis, const std::string& field, int max_points);

struct StabilityMap {
  std::string law;                  ///< the law's label
  MapAxis x, y;
  std::vector<double> x_values, y_values;
  bool sampled = false;             ///< at the first cell: a rate axis may switch timing
  /// Per cell, row by row (index iy * x_values.size() + ix): the largest
  /// Re(s) (1/s, continuous) or |z| (sampled); none where the law's
  /// torque/speed loop has no solution at rest.
  std::vector<std::optional<double>> measure;
  double boundary = 0;              ///< 0 (continuous) or 1 (sampled): stable below it
};

struct MapOptions {
  unsigned threads = 0;             ///< 0: one per hardware thread
  TaskPoster post = {};             ///< the server's pool (empty: threads of its own)
  const RunControl* control = nullptr;  ///< stops the map (RunsStopped) when the client leaves
};

/// The map of law `law` (label or name; empty: the scenario's only law)
/// over `x` and `y`, about `point`.
StabilityMap stability_map(const Scenario& scenario, const std::string& law, const MapAxis& x, const MapAxis& y,
                           const LinearizationPoint& point = {}, const MapOptions& options = {});

struct LocusPoint {
  double value = 0;
  std::optional<LinearModel> model;  ///< none where the loop has no solution at rest
};

/// The poles of law `law` at every value of `axis.parameter`.
std::vector<LocusPoint> root_locus(const Scenario& scenario, const std::string& law, const MapAxis& axis,
                                   const LinearizationPoint& point = {});

}  // namespace flextune
