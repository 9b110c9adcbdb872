// The comparison of the paper's Table 4, one row per law: max |ex| and
// max |ey| (mm), the gains Kp and Kd, time after which the tip stays within
// the precision band around the goal (s, or "never": the paper's "time for
// 1 um"), final tip error (m), plus the status, the peak deflection
// per joint (mrad) and the 5 % settling time (s).
#pragma once

#include <string>

#include "flextune/simulation.hpp"

namespace flextune::api {

/// A Markdown table. When the laws carry a convergence check
/// (SimulationOptions::check_convergence), a number below the integration's
/// resolution reads "< bound", one that did not converge ends in "*", and
/// notes under the table say so. `precision_band_m` only names the time-to-precision
/// column ("time to 1 um of goal (s)"): the metric itself was computed with the
/// scenario's band, which SimulationResult does not carry.
std::string comparison_table_markdown(const SimulationResult& result, double precision_band_m = 1e-6);

/// One sentence on a law whose convergence check failed: the metric that moved
/// most for its size, its two values and the tighter integration; empty when
/// the law converged or was not checked. Both tables end with it.
std::string convergence_sentence(const LawResult& law);

/// The same table as aligned plain text for a terminal.
std::string comparison_table_text(const SimulationResult& result, double precision_band_m = 1e-6);

}  // namespace flextune::api
