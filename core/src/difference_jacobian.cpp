#include "flextune/difference_jacobian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace flextune {
namespace {

/// Statuses of f at y with one state moved up and down by one increment.
struct SideStatus {
  int plus = 0;
  int minus = 0;
};

/// Evaluates f at y with one state moved; keeps the two values.
class ShiftedEvaluations {
 public:
  ShiftedEvaluations(const RightHandSide& rhs, double t, std::span<const double> y)
      : rhs_(rhs), t_(t), y_(y), shifted_(y.begin(), y.end()), plus_(y.size()), minus_(y.size()) {}

  /// f(y + offset e_state) into `out`; the rhs's status.
  int evaluate_at(size_t state, double offset, std::vector<double>& out) {
    shifted_[state] = y_[state] + offset;
    const int status = rhs_(t_, shifted_, out);
    shifted_[state] = y_[state];
    return status;
  }

  SideStatus evaluate(size_t state, double step) {
    SideStatus s;
    shifted_[state] = y_[state] + step;
    s.plus = rhs_(t_, shifted_, plus_);
    shifted_[state] = y_[state] - step;
    s.minus = rhs_(t_, shifted_, minus_);
    shifted_[state] = y_[state];
    return s;
  }

  [[nodiscard]] const std::vector<double>& plus() const { return plus_; }
  [[nodiscard]] const std::vector<double>& minus() const { return minus_; }

 private:
  const RightHandSide& rhs_;
  double t_;
  std::span<const double> y_;
  std::vector<double> shifted_, plus_, minus_;
};

/// How far a central quotient's estimated error (|forward - backward| / 2,
/// times the base increment: units of f) exceeds the accepted error
/// `tolerance * row_scale`; <= 1 is accepted.
double error_ratio(double error, double row_scale, double tolerance) {
  if (error == 0) return 0;
  if (row_scale == 0) return std::numeric_limits<double>::infinity();
  return error / (tolerance * row_scale);
}

/// Column `state` of `jacobian` by a one-sided difference on `side` (+1 or
/// -1), where the other side is outside the domain. Second order,
/// (-3 f0 + 4 f(y + h) - f(y + 2 h)) / (2 h) with h signed by `side`, at the
/// largest h from base / 2 down to `smallest` whose two points are valid:
/// about 1e-9 relative accuracy (round-off 4 eps / h), where a first-order
/// quotient at the smallest increment (1.6e-8 relative) loses about 1e-8 to
/// truncation and as much to round-off. If none is, first order at `smallest`
/// (valid there: the caller saw it). Returns 0 or a status < 0.
int one_sided_column(ShiftedEvaluations& shifted, size_t state, double side, double base, double smallest,
                     const std::vector<double>& f0, std::span<double> jacobian) {
  const size_t n = f0.size();
  std::vector<double> f_near(n), f_far(n);
  for (double h = base / 2; h >= smallest; h /= 2) {
    const int near = shifted.evaluate_at(state, side * h, f_near);
    if (near < 0) return near;
    if (near != 0) continue;
    const int far = shifted.evaluate_at(state, side * 2 * h, f_far);
    if (far < 0) return far;
    if (far != 0) continue;
    for (size_t r = 0; r < n; ++r) jacobian[r * n + state] = side * (-3 * f0[r] + 4 * f_near[r] - f_far[r]) / (2 * h);
    return 0;
  }
  const int last = shifted.evaluate_at(state, side * smallest, f_near);
  if (last != 0) return last;
  for (size_t r = 0; r < n; ++r) jacobian[r * n + state] = side * (f_near[r] - f0[r]) / smallest;
  return 0;
}

}  // namespace

int difference_jacobian(const RightHandSide& rhs, double t, std::span<const double> y,
                        std::span<const double> typical_magnitude, std::span<double> jacobian,
                        const DifferenceJacobianSettings& settings) {
  const size_t n = y.size();
  std::vector<double> f0(n);
  if (const int status = rhs(t, y, f0); status != 0) return status;
  ShiftedEvaluations shifted(rhs, t, y);
  auto at = [&](size_t row, size_t col) -> double& { return jacobian[row * n + col]; };

  std::vector<double> base_step(n), step(n);  // increments (units of y_j)
  std::vector<int> halvings(n, 0);
  std::vector<char> central(n, 0);
  // |forward - backward| / 2 * base increment, per entry (units of f_i).
  std::vector<double> error(n * n, 0.0);
  auto store_central = [&](size_t c, double h) {
    const auto& p = shifted.plus();
    const auto& m = shifted.minus();
    for (size_t r = 0; r < n; ++r) {
      at(r, c) = (p[r] - m[r]) / (2 * h);
      error[r * n + c] = std::abs(p[r] - 2 * f0[r] + m[r]) / (2 * h) * base_step[c];
    }
  };

  // 1. Every state at the largest increment whose two sides are in the
  //    domain; one-sided where only one side is, down to the smallest.
  for (size_t c = 0; c < n; ++c) {
    base_step[c] = settings.relative_step * std::max(std::abs(y[c]), typical_magnitude[c]);
    double h = base_step[c];
    for (int k = 0;; ++k, h /= 2) {
      const SideStatus s = shifted.evaluate(c, h);
      if (s.plus < 0) return s.plus;
      if (s.minus < 0) return s.minus;
      if (s.plus == 0 && s.minus == 0) {
        store_central(c, h);
        central[c] = 1;
      } else if (k == settings.max_halvings) {
        if (s.plus != 0 && s.minus != 0) return s.plus;  // no valid side: CVODE cuts its step
        if (!settings.one_sided_at_boundary) return s.plus != 0 ? s.plus : s.minus;
        const double side = s.plus == 0 ? 1.0 : -1.0;
        if (const int status = one_sided_column(shifted, c, side, base_step[c], h, f0, jacobian); status < 0) {
          return status;
        }
      } else {
        continue;
      }
      step[c] = h;
      halvings[c] = k;
      break;
    }
  }

  // 2. Each row's scale: the largest change of f_i over one base increment.
  std::vector<double> row_scale(n, 0.0);
  for (size_t r = 0; r < n; ++r) {
    for (size_t c = 0; c < n; ++c) row_scale[r] = std::max(row_scale[r], std::abs(at(r, c)) * base_step[c]);
  }
  auto column_ratio = [&](size_t c) {
    double worst = 0;
    for (size_t r = 0; r < n; ++r) {
      worst = std::max(worst, error_ratio(error[r * n + c], row_scale[r], settings.kink_tolerance));
    }
    return worst;
  };

  // 3. Central quotients that straddle a kink or a fold: smaller increments,
  //    keeping the one with the smallest error.
  std::vector<double> best_column(n), best_error(n);
  for (size_t c = 0; c < n; ++c) {
    if (!central[c]) continue;
    double best = column_ratio(c);
    double h = step[c];
    for (int k = halvings[c]; best > 1 && k < settings.max_halvings; ++k) {
      for (size_t r = 0; r < n; ++r) {
        best_column[r] = at(r, c);
        best_error[r] = error[r * n + c];
      }
      h /= 2;
      const SideStatus s = shifted.evaluate(c, h);
      if (s.plus < 0) return s.plus;
      if (s.minus < 0) return s.minus;
      if (s.plus != 0 || s.minus != 0) break;  // the domain ends within h: keep the best so far
      store_central(c, h);
      const double ratio = column_ratio(c);
      if (ratio < best) {
        best = ratio;
        continue;
      }
      for (size_t r = 0; r < n; ++r) {  // no better: restore the best
        at(r, c) = best_column[r];
        error[r * n + c] = best_error[r];
      }
      // Round-off grows as 1/h, a straddled kink's error does not: a
      // growing error is noise, and smaller increments only add to it.
      if (ratio > 1.5 * best) break;
    }
  }
  return 0;
}

}  // namespace flextune
