// A run's time series thinned to N samples: evenly spread over the run,
// always the first and the last. SeriesDecimator does it while the run
// records, so a run's memory follows the N asked for, not the run's length
// (a 20 s run at output_period_s = 1e-5 has 2 million samples per law).
#pragma once

#include <cstddef>
#include <vector>

#include "flextune/metrics.hpp"

namespace flextune {

/// At most `max_points` samples of `series` (all of them when it is shorter;
/// none when max_points is 0): indices round(k (n - 1) / (N - 1)).
std::vector<Sample> decimate_series(const std::vector<Sample>& series, std::size_t max_points);

/// Keeps, of a run expected to hand `expected_count` samples, exactly what
/// decimate_series(all samples, max_points) would keep, holding at most
/// 3 max_points + 1 samples at any time. A run that ends early (diverged) or
/// hands one more (its final state) gets decimate_series of a uniform
/// subsample of what it handed: every sample when it handed at most
/// 2 max_points, else every 2^k-th, and its last sample.
class SeriesDecimator {
 public:
  /// max_points 0: keep every sample.
  SeriesDecimator(std::size_t expected_count, std::size_t max_points);

  void add(const Sample& sample);
  /// The kept samples; the decimator is empty afterwards.
  std::vector<Sample> finish();
  [[nodiscard]] std::size_t held() const { return on_grid_.size() + strided_.size(); }

 private:
  [[nodiscard]] std::size_t grid_index(std::size_t k) const;

  std::size_t expected_;
  std::size_t max_points_;
  std::size_t count_ = 0;           ///< samples handed so far
  std::vector<Sample> on_grid_;     ///< the samples decimate_series would keep of expected_count
  std::size_t next_grid_ = 0;       ///< k of the next grid index
  std::vector<Sample> strided_;     ///< every stride_-th sample handed (at most 2 max_points)
  std::size_t stride_ = 1;
  Sample last_{0};  ///< the last sample handed (replaced by the first)
};

}  // namespace flextune
