// The bound on one request's total work, checked before anything runs: every
// field of a request can be within its limits while their product is not
// (16 laws x 2 million samples each). A simulation's cost follows the samples
// it hands out (CVODE stops at each), so the bound counts them over every run
// of the request: laws x samples per law, x scenarios, x sweep values, x a
// search's runs. The request's wall-clock budget (RunControl) bounds the rest.
#pragma once

#include <cstddef>
#include <string>

#include "flextune/scenario.hpp"

namespace flextune::server {

/// The most output samples one request may simulate, all its runs together.
inline constexpr double kMaxRequestSamples = 2e7;

/// The samples of one run of `scenario` (law): its output grid, floor(duration_s / output_period_s) + 1.
double samples_per_run(const Scenario& scenario);

/// Throws ValidationError naming `field`, with `how` (the product that
/// gives it: "16 laws x 2000001 samples"), when `total_samples` passes
/// kMaxRequestSamples.
void check_request_work(double total_samples, const std::string& field, const std::string& how);

/// Runs per law: 2 when each law is also run for its convergence check.
inline double runs_per_law(bool check_convergence) { return check_convergence ? 2 : 1; }

/// "3 laws", or "3 laws x 2 runs (check_convergence)": the runs of runs_times_samples.
std::string law_runs_text(std::size_t laws, bool check_convergence);

/// "16 laws x 2000001 samples" for a request running `runs` runs ("16 laws",
/// "101 values x 3 laws") of `scenario`'s output grid each.
std::string runs_times_samples(const std::string& runs, const Scenario& scenario);

}  // namespace flextune::server
