// Error types. Validation errors name the field, the offending value and the
// limit it broke, in the style of ruckig's input checks.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace flextune {

/// One broken rule in an input: `field` is a JSON-pointer-like path such as
/// "robot.joints[1].stiffness_N_m_per_rad", `value` the offending value as
/// text, `limit` the rule it broke ("must be > 0").
struct ValidationIssue {
  std::string field;
  std::string value;
  std::string limit;

  [[nodiscard]] std::string message() const { return field + " = " + value + ": " + limit; }
};

/// Thrown when an input fails validation; carries every issue found.
class ValidationError : public std::runtime_error {
 public:
  explicit ValidationError(std::vector<ValidationIssue> issues);
  ValidationError(std::string field, std::string value, std::string limit);

  [[nodiscard]] const std::vector<ValidationIssue>& issues() const { return issues_; }

 private:
  std::vector<ValidationIssue> issues_;
};

/// Formats a double for messages with enough digits to identify it.
std::string format_number(double value);

/// The field of entry i of an array field: "plant.motor_inertia_kg_m2[1]".
inline std::string index_field(const std::string& base, long i) { return base + "[" + std::to_string(i) + "]"; }

/// Collects issues during validation, then throws them all at once. The one
/// collector: the JSON readers' IssueList (api) extends it.
class IssueCollector {
 public:
  void add(std::string field, std::string value, std::string limit);
  void add(std::string field, double value, std::string limit) {
    add(std::move(field), format_number(value), std::move(limit));
  }
  /// Checks lower < value < upper (or <= when inclusive) and that value is finite.
  void check_range(const std::string& field, double value, double lower, double upper,
                   bool lower_inclusive = true, bool upper_inclusive = true);
  void check_positive(const std::string& field, double value);
  void check_non_negative(const std::string& field, double value);
  /// Checks a per-joint field has one entry per joint (`joints`, of `what`:
  /// "joint", "joint of move.start"); false, with the issue added, when not.
  bool check_size(const std::string& field, long size, long joints, const std::string& what = "joint");
  [[nodiscard]] bool empty() const { return issues_.empty(); }
  [[nodiscard]] const std::vector<ValidationIssue>& issues() const { return issues_; }
  void throw_if_any() const;

 private:
  std::vector<ValidationIssue> issues_;
};

}  // namespace flextune
