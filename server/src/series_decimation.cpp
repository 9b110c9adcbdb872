#include "flextune/server/series_decimation.hpp"

namespace flextune::server {

std::vector<Sample> decimate_series(const std::vector<Sample>& series, std::size_t max_points) {
  if (max_points == 0) return {};
  if (series.size() <= max_points) return series;
  if (max_points == 1) return {series.back()};
  // Indices k (n - 1) / (N - 1), rounded to nearest, for k = 0 .. N - 1:
  // exactly N distinct samples (n > N), evenly spread, the first and the last.
  const std::size_t last = series.size() - 1;
  const std::size_t steps = max_points - 1;
  std::vector<Sample> kept;
  kept.reserve(max_points);
  for (std::size_t k = 0; k <= steps; ++k) kept.push_back(series[(k * last + steps / 2) / steps]);
  return kept;
}

std::vector<Sample> decimate_keeping_peaks(const std::vector<Sample>& samples, std::size_t max_points) {
  if (max_points == 0) return {};
  if (samples.size() <= max_points) return samples;
  std::vector<Sample> kept;
  kept.reserve(max_points);
  const std::size_t n = samples.size();
  for (std::size_t k = 0; k + 1 < max_points; ++k) {
    // Run k is [k n / N, (k + 1) n / N): non-empty because n > N.
    const std::size_t begin = k * n / max_points;
    const std::size_t end = (k + 1) * n / max_points;
    std::size_t peak = begin;
    for (std::size_t i = begin + 1; i < end; ++i) {
      if (samples[i].tip_error().squaredNorm() > samples[peak].tip_error().squaredNorm()) peak = i;
    }
    kept.push_back(samples[peak]);
  }
  kept.push_back(samples.back());
  return kept;
}

void decimate_result(SimulationResult& result, std::size_t max_points) {
  for (auto& law : result.laws) law.series = decimate_series(law.series, max_points);
}

}  // namespace flextune::server
