#include "flextune/run_control.hpp"

#include "flextune/errors.hpp"

namespace flextune {

RunControl::RunControl(double budget_s) {
  if (budget_s > 0) {
    budget_s_ = budget_s;
    has_deadline_ = true;
    deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(budget_s));
  }
}

std::string RunControl::stop_reason() const {
  if (cancelled()) return "its request was cancelled (the client went away)";
  if (past_deadline()) return "the request's wall-clock budget of " + format_number(budget_s_) + " s was spent";
  return "";
}

}  // namespace flextune
