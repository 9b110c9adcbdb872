#include "flextune/difference_jacobian.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace flextune {

int central_difference_jacobian(const RightHandSide& rhs, double t, std::span<const double> y,
                                std::span<const double> typical_magnitude, std::span<double> jacobian) {
  const size_t n = y.size();
  // Relative increment: central differences have error O(step^2), so 1e-6
  // balances truncation (1e-12) against round-off in the right-hand side.
  constexpr double kRelativeStep = 1e-6;
  thread_local std::vector<double> shifted, plus, minus;
  shifted.assign(y.begin(), y.end());
  plus.resize(n);
  minus.resize(n);
  for (size_t c = 0; c < n; ++c) {
    const double step = kRelativeStep * std::max(std::abs(y[c]), typical_magnitude[c]);
    shifted[c] = y[c] + step;
    if (const int status = rhs(t, shifted, plus); status != 0) return status;
    shifted[c] = y[c] - step;
    if (const int status = rhs(t, shifted, minus); status != 0) return status;
    shifted[c] = y[c];
    for (size_t r = 0; r < n; ++r) jacobian[r * n + c] = (plus[r] - minus[r]) / (2 * step);
  }
  return 0;
}

}  // namespace flextune
