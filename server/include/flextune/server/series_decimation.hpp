// Time series thinned to N points per law for transport: N samples evenly
// spread over the run, always the first and the last.
#pragma once

#include <cstddef>
#include <vector>

#include "flextune/metrics.hpp"
#include "flextune/simulation.hpp"

namespace flextune::server {

inline constexpr std::size_t kDefaultSeriesPoints = 500;
inline constexpr std::size_t kMaxSeriesPoints = 20000;

/// At most `max_points` samples of `series` (all of them when it is shorter;
/// none when max_points is 0).
std::vector<Sample> decimate_series(const std::vector<Sample>& series, std::size_t max_points);

/// At most `max_points` samples of `samples` for a live frame (all of them
/// when there are no more): the samples split into max_points runs of equal
/// length, each represented by its sample of largest tip error |p - pd| so
/// that peaks survive thinning, except the last run, represented by the last
/// sample so a frame always ends where the playback is.
std::vector<Sample> decimate_keeping_peaks(const std::vector<Sample>& samples, std::size_t max_points);

/// Decimates the series of every law of `result` in place.
void decimate_result(SimulationResult& result, std::size_t max_points);

}  // namespace flextune::server
