#include "flextune/server/series_decimation.hpp"

namespace flextune::server {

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

}  // namespace flextune::server
