// Time series thinned to N points per law for transport. A REST answer's
// series is thinned while it is simulated (core's SeriesDecimator); a live
// frame's samples here.
#pragma once

#include <cstddef>
#include <vector>

#include "flextune/metrics.hpp"
#include "flextune/series_decimation.hpp"
#include "flextune/simulation.hpp"

namespace flextune::server {

inline constexpr std::size_t kDefaultSeriesPoints = 500;
inline constexpr std::size_t kMaxSeriesPoints = 20000;

using flextune::decimate_series;

/// At most `max_points` samples of `samples` for a live frame (all of them
/// when there are no more): the samples split into max_points runs of equal
/// length, each represented by its sample of largest tip error |p - pd| so
/// that peaks survive thinning, except the last run, represented by the last
/// sample so a frame always ends where the playback is.
std::vector<Sample> decimate_keeping_peaks(const std::vector<Sample>& samples, std::size_t max_points);

}  // namespace flextune::server
