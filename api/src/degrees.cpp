#include "degrees.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include "flextune/types.hpp"

namespace flextune::api::detail {
namespace {

/// Length of the shortest decimal that round-trips `value`.
std::size_t shortest_length(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return static_cast<std::size_t>(result.ptr - buffer);
}

}  // namespace

double degrees_to_radians(double degrees) { return degrees * kDegToRad; }

double radians_to_degrees(double radians) {
  const double guess = radians / kDegToRad;
  if (!std::isfinite(guess)) return guess;
  // Multiplying by kDegToRad (< 1) can map two neighbouring doubles to one,
  // or skip one; the exact preimage, when there is one, lies within a few
  // units in the last place of the quotient.
  constexpr int kUlps = 4;
  double candidate = guess;
  for (int i = 0; i < kUlps; ++i) candidate = std::nextafter(candidate, -std::numeric_limits<double>::infinity());
  double best = guess;
  bool found = degrees_to_radians(guess) == radians;  // the quotient wins ties
  for (int i = 0; i <= 2 * kUlps; ++i) {
    if (degrees_to_radians(candidate) == radians &&
        (!found || shortest_length(candidate) < shortest_length(best))) {
      best = candidate;
      found = true;
    }
    candidate = std::nextafter(candidate, std::numeric_limits<double>::infinity());
  }
  return best;
}

}  // namespace flextune::api::detail
