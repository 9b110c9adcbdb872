// How the reproduction report prints a number: `digits` significant digits,
// "-" for a non-finite value.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace flextune::reproduction {

inline std::string num(double v, int digits = 4) {
  if (!std::isfinite(v)) return "-";
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

}  // namespace flextune::reproduction
