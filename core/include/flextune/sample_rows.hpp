// Samples of one robot kept as flat rows of doubles, for the buffers that
// hold many of them (a live session holds up to 96,000). A Sample keeps its
// joint vectors inline up to kMaxJoints, about 400 bytes whatever the robot;
// a row is 5 n + 7 doubles, 136 bytes for the paper's two joints.
#pragma once

#include <cstddef>
#include <vector>

#include "flextune/metrics.hpp"

namespace flextune {

/// First in, first out: samples go in at the back and are taken from the
/// front, in time order.
class SampleRows {
 public:
  explicit SampleRows(int joints) : joints_(joints), stride_(row_doubles(joints)) {}

  /// The doubles one row takes: t, tip and desired tip (x, y, z), and qd, q, qe, the
  /// estimate and the torque per joint.
  static constexpr std::size_t row_doubles(int joints) { return 5 * static_cast<std::size_t>(joints) + 7; }

  /// Throws std::invalid_argument for a sample of another joint count.
  void push_back(const Sample& sample);
  [[nodiscard]] std::size_t size() const { return (values_.size() - front_) / stride_; }
  [[nodiscard]] bool empty() const { return size() == 0; }
  /// The i-th sample from the front, rebuilt.
  [[nodiscard]] Sample at(std::size_t i) const;
  [[nodiscard]] double time_at(std::size_t i) const { return values_[front_ + i * stride_]; }
  /// How many samples from the front have t_s <= until_s (rows are in time order).
  [[nodiscard]] std::size_t count_until(double until_s) const;
  /// Removes the first `count` samples.
  void pop_front(std::size_t count);

 private:
  int joints_;
  std::size_t stride_;
  std::vector<double> values_;
  std::size_t front_ = 0;  ///< index of the first live value; the space before it is reused on compaction
};

}  // namespace flextune
