#include "flextune/server/request_work.hpp"

#include <cmath>

#include "flextune/errors.hpp"

namespace flextune::server {

double samples_per_run(const Scenario& scenario) {
  return std::floor(scenario.duration_s / scenario.output_period_s + 1e-9) + 1;
}

std::string law_runs_text(std::size_t laws, bool check_convergence) {
  return std::to_string(laws) + " laws" + (check_convergence ? " x 2 runs (check_convergence)" : "");
}

std::string runs_times_samples(const std::string& runs, const Scenario& scenario) {
  return runs + " x " + format_number(samples_per_run(scenario)) + " samples";
}

void check_request_work(double total_samples, const std::string& field, const std::string& how) {
  if (total_samples <= kMaxRequestSamples) return;
  throw ValidationError(field, how + " = " + format_number(total_samples) + " samples",
                        "must not exceed " + format_number(kMaxRequestSamples) +
                            " samples in one request (fewer laws or values, a shorter duration_s or a longer "
                            "output_period_s)");
}

}  // namespace flextune::server
