// Central-difference Jacobian with per-state increments.
//
// Used for continuous-time control, whose closed-loop right-hand side contains
// the law and (for Jm = 0) an implicitly solved motor speed, so no analytic
// Jacobian is at hand. CVODE's own difference quotients scale each increment
// with |y_j|: for MBC's deflection estimate (about 1e-5 rad) that gave
// increments near 1e-13 rad, a Jacobian drowned in round-off and about eight
// times more steps on the paper's run. Here each state has a typical
// magnitude and the increment is 1e-6 times max(|y_j|, magnitude_j).
#pragma once

#include <functional>
#include <span>

namespace flextune {

using RightHandSide = std::function<int(double t, std::span<const double> y, std::span<double> dydt)>;

/// Fills `jacobian` (row-major n x n); returns the first non-zero status of `rhs`.
int central_difference_jacobian(const RightHandSide& rhs, double t, std::span<const double> y,
                                std::span<const double> typical_magnitude, std::span<double> jacobian);

}  // namespace flextune
