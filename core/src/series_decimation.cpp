#include "flextune/series_decimation.hpp"

#include <utility>

namespace flextune {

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

SeriesDecimator::SeriesDecimator(std::size_t expected_count, std::size_t max_points)
    : expected_(expected_count), max_points_(max_points) {}

std::size_t SeriesDecimator::grid_index(std::size_t k) const {
  // decimate_series' indices for n = expected_ (max_points_ >= 2 here).
  const std::size_t steps = max_points_ - 1;
  return (k * (expected_ - 1) + steps / 2) / steps;
}

void SeriesDecimator::add(const Sample& sample) {
  const std::size_t index = count_++;
  last_ = sample;
  if (max_points_ == 0 || expected_ <= max_points_) {
    // Nothing to thin (yet): what is kept is everything handed.
    strided_.push_back(sample);
    return;
  }
  if (max_points_ >= 2 && next_grid_ < max_points_ && index == grid_index(next_grid_)) {
    on_grid_.push_back(sample);
    ++next_grid_;
  }
  if (index % stride_ != 0) return;
  strided_.push_back(sample);
  if (strided_.size() <= 2 * max_points_) return;
  // Over full: keep every other one, and every 2 stride_-th from now on.
  std::size_t kept = 0;
  for (std::size_t i = 0; i < strided_.size(); i += 2) strided_[kept++] = strided_[i];
  strided_.erase(strided_.begin() + static_cast<std::ptrdiff_t>(kept), strided_.end());
  stride_ *= 2;
}

std::vector<Sample> SeriesDecimator::finish() {
  std::vector<Sample> out;
  if (max_points_ == 0) {
    out = std::move(strided_);
  } else if (expected_ > max_points_ && max_points_ >= 2 && count_ == expected_) {
    out = std::move(on_grid_);  // the run handed what it was expected to: the exact grid
  } else {
    if (count_ > 0 && (strided_.empty() || strided_.back().t_s != last_.t_s)) strided_.push_back(last_);
    out = decimate_series(strided_, max_points_);
  }
  on_grid_.clear();
  strided_.clear();
  count_ = 0;
  next_grid_ = 0;
  stride_ = 1;
  return out;
}

}  // namespace flextune
