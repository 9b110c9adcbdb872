#include "flextune/errors.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

namespace flextune {
namespace {

std::string join_messages(const std::vector<ValidationIssue>& issues) {
  std::string text;
  for (const auto& issue : issues) {
    if (!text.empty()) text += "; ";
    text += issue.message();
  }
  return text;
}

}  // namespace

ValidationError::ValidationError(std::vector<ValidationIssue> issues)
    : std::runtime_error(join_messages(issues)), issues_(std::move(issues)) {}

ValidationError::ValidationError(std::string field, std::string value, std::string limit)
    : ValidationError(std::vector<ValidationIssue>{{std::move(field), std::move(value), std::move(limit)}}) {}

std::string format_number(double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

void IssueCollector::add(std::string field, std::string value, std::string limit) {
  issues_.push_back({std::move(field), std::move(value), std::move(limit)});
}

void IssueCollector::check_range(const std::string& field, double value, double lower, double upper,
                                 bool lower_inclusive, bool upper_inclusive) {
  if (!std::isfinite(value)) {
    add(field, value, "must be a finite number");
    return;
  }
  const bool below = lower_inclusive ? value < lower : value <= lower;
  const bool above = upper_inclusive ? value > upper : value >= upper;
  if (below || above) {
    add(field, value,
        std::string("must be in ") + (lower_inclusive ? "[" : "(") + format_number(lower) + ", " +
            format_number(upper) + (upper_inclusive ? "]" : ")"));
  }
}

void IssueCollector::check_positive(const std::string& field, double value) {
  if (!std::isfinite(value)) {
    add(field, value, "must be a finite number");
  } else if (value <= 0) {
    add(field, value, "must be > 0");
  }
}

bool IssueCollector::check_size(const std::string& field, long size, long joints, const std::string& what) {
  if (size == joints) return true;
  add(field, std::to_string(size) + " entries", "must have one per " + what + " (" + std::to_string(joints) + ")");
  return false;
}

void IssueCollector::check_non_negative(const std::string& field, double value) {
  if (!std::isfinite(value)) {
    add(field, value, "must be a finite number");
  } else if (value < 0) {
    add(field, value, "must be >= 0");
  }
}

void IssueCollector::throw_if_any() const {
  if (!issues_.empty()) throw ValidationError(issues_);
}

}  // namespace flextune
