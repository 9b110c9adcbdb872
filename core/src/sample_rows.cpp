#include "flextune/sample_rows.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace flextune {

void SampleRows::push_back(const Sample& s) {
  if (s.joint_count() != joints_) {
    throw std::invalid_argument("a sample of " + std::to_string(s.joint_count()) + " joints in rows of " +
                                std::to_string(joints_));
  }
  values_.push_back(s.t_s);
  for (int axis = 0; axis < 3; ++axis) values_.push_back(s.tip(axis));
  for (int axis = 0; axis < 3; ++axis) values_.push_back(s.tip_desired(axis));
  for (const JointVector* v : {&s.qd, &s.q, &s.qe, &s.qe_estimate, &s.torque}) values_.insert(values_.end(), v->begin(), v->end());
}

Sample SampleRows::at(std::size_t i) const {
  Sample s(joints_);
  const double* row = values_.data() + front_ + i * stride_;
  s.t_s = row[0];
  s.tip = {row[1], row[2], row[3]};
  s.tip_desired = {row[4], row[5], row[6]};
  const double* joint = row + 7;
  for (JointVector* v : {&s.qd, &s.q, &s.qe, &s.qe_estimate, &s.torque}) {
    for (int j = 0; j < joints_; ++j) (*v)(j) = *joint++;
  }
  return s;
}

std::size_t SampleRows::count_until(double until_s) const {
  // Binary search on the rows' times.
  std::size_t lo = 0, hi = size();
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (time_at(mid) <= until_s) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  return lo;
}

void SampleRows::pop_front(std::size_t count) {
  front_ += std::min(count, size()) * stride_;
  // Compact once the taken rows are at least half the storage: amortised O(1) per row.
  if (front_ >= values_.size() / 2) {
    values_.erase(values_.begin(), values_.begin() + static_cast<std::ptrdiff_t>(front_));
    front_ = 0;
  }
}

}  // namespace flextune
