// Difference-quotient Jacobian with per-state increments that stay inside the
// right-hand side's domain and do not straddle its kinks.
//
// Used for continuous-time control, whose closed-loop right-hand side contains
// the law and (for Jm = 0) an implicitly solved motor speed, so no analytic
// Jacobian is at hand. CVODE's own difference quotients scale each increment
// with |y_j|: for MBC's deflection estimate (about 1e-5 rad) that gave
// increments near 1e-13 rad, a Jacobian drowned in round-off and about eight
// times more steps on the paper's run. Here each state has a typical
// magnitude and the base increment is 1e-6 times max(|y_j|, magnitude_j).
//
// Why increments that adapt, and not an analytic Jacobian by the implicit
// function theorem: the loop solve (algebraic_loop.cpp) already has the
// derivatives in the motor speed and the law's unknown, but the theorem also
// needs every law's derivatives in every state (reference, estimated link
// angle, mass matrix and Coriolis terms of the law's model), for three laws
// and two plant orders; that is new analytic code per law, each a place to be
// wrong. Adapting the increments fixes what was actually wrong, for every law.
// What was wrong (issue 14, point 7): MBC with a -10 % damping error near its
// stability boundary has a nearly singular torque/speed loop at rest (the
// boundary is where that loop becomes singular, a pole through infinity,
// DESIGN.md 6.5). The loop is quadratic in the link-speed estimate (Coriolis
// terms), so a nearly singular loop has a fold close to the state: an
// increment of 1e-6 crossed it, the loop had no solution, the right-hand side
// failed, and CVODE cut its step to 1e-17 s; where it survived, the central
// difference spanned the fold's curvature and one entry was 25 % off.
//
// Per state j:
//  1. Domain: when the right-hand side fails (status > 0) at y +- delta, the
//     increment is halved, at most `max_halvings` times; if only one side
//     is valid at the smallest increment, a second-order one-sided
//     difference on that side is used, over the largest increment (from
//     half the base down) whose two points are valid (unless
//     `one_sided_at_boundary` is false; see simulation.cpp for why the
//     closed loop turns it off). A status < 0 (abort) is returned at once.
//  2. Kinks and folds: with both sides valid, half the difference of the
//     forward and backward quotients estimates the central quotient's error.
//     When that error, scaled by the base increment, exceeds
//     `kink_tolerance` times the row's scale (the largest change of that
//     component of f over one base increment of any state), the increment
//     is halved until it does not, at most `max_halvings` times in all; the
//     increment with the smallest error is kept. A kink at distance s from
//     y is then not straddled once delta < s; a kink exactly at y (nothing
//     avoids it) keeps the central quotient, the mean of the two slopes.
// On a smooth right-hand side nothing is retried: the result is the plain
// central difference, with one more evaluation (f(y)) per Jacobian.
#pragma once

#include <functional>
#include <span>

namespace flextune {

using RightHandSide = std::function<int(double t, std::span<const double> y, std::span<double> dydt)>;

struct DifferenceJacobianSettings {
  /// Base increment over max(|y_j|, typical magnitude_j). Central
  /// differences have error O(step^2), so 1e-6 balances truncation (1e-12)
  /// against round-off in the right-hand side.
  double relative_step = 1e-6;
  /// Halvings of the base increment, at most: the smallest is 2^-6 of it,
  /// about 1.6e-8 relative, near sqrt(eps), below which round-off outgrows
  /// what a smaller increment gains. More halvings buy nothing in Table 5:
  /// with 10, the damping -10 % search (`flextune sensitivity
  /// --min-stable-tr5`) found the same 0.0728032 s in 1.25 s of CPU instead
  /// of 0.57 s (measured before simulation.cpp's creeping check), the
  /// unstable runs below the boundary creeping closer to the loop's fold.
  int max_halvings = 6;
  /// Accepted error of a central quotient times the base increment, against
  /// the row's scale (dimensionless).
  double kink_tolerance = 1e-3;
  /// false: a state with only one valid side at the smallest increment is a
  /// failure (the status of the failing side) instead of a one-sided column.
  bool one_sided_at_boundary = true;
};

/// Fills `jacobian` (row-major n x n) with d rhs / dy at (t, y). Returns 0,
/// the status of rhs(t, y) when that fails, a status < 0 of any evaluation,
/// or a status > 0 when a state has no valid increment on either side.
int difference_jacobian(const RightHandSide& rhs, double t, std::span<const double> y,
                        std::span<const double> typical_magnitude, std::span<double> jacobian,
                        const DifferenceJacobianSettings& settings = {});

}  // namespace flextune
