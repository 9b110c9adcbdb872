// What the validation tests read from a ValidationError.
#pragma once

#include <string>
#include <vector>

#include "flextune/errors.hpp"

namespace flextune::test {

/// The issues `check()` throws as a ValidationError; none when it passes.
template <class Check>
std::vector<ValidationIssue> issues_thrown_by(Check&& check) {
  try {
    check();
  } catch (const ValidationError& e) {
    return e.issues();
  }
  return {};
}

inline bool has_field(const std::vector<ValidationIssue>& issues, const std::string& field) {
  for (const auto& i : issues) {
    if (i.field == field) return true;
  }
  return false;
}

}  // namespace flextune::test
