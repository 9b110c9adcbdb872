// The linear analysis beside the simulation for the report's section 5
// (issue 15 point 4): the fast rigid law in both timings, and feedforward +
// PD's bound on Kd with no motor inertia (DESIGN.md 6.2).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "flextune/scenario.hpp"
#include "flextune/simulation.hpp"

namespace flextune::reproduction {

struct VerdictPair {
  std::string timing;          ///< "continuous" or "sampled at 10 kHz"
  bool linear_stable = false;
  double linear_measure = 0;   ///< largest Re(s) (1/s) or |z|
  LawResult run;               ///< the simulation (metrics only)
};

/// The rigid law at tr5 = `tr5_s` on `continuous` and on `sampled` (two configured paper scenarios).
std::vector<VerdictPair> rigid_law_both_timings(const Scenario& continuous, const Scenario& sampled, double tr5_s);

struct KdBound {
  double closed_form = 0;               ///< min over the joints of xi + Fv (N m s/rad): the bound as the rate grows
  std::optional<double> linear;         ///< the smallest Kd (both joints) whose linearised loop is unstable
  std::optional<double> simulated;      ///< the smallest Kd whose simulation diverges
  int simulations = 0;
};

/// Feedforward + PD of `configured` (sampled, Jm = 0) with Kd set on both joints, over [1, 1000] N m s/rad.
KdBound feedforward_kd_bound(const Scenario& configured, unsigned threads);

}  // namespace flextune::reproduction
