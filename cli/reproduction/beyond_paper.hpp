// Section 6 of docs/reproduction.md (issue 16 point 4): every registered law,
// and feedforward + PD with a ZVD input shaper, on the paper's move with the
// exact model and with each of Table 5's defects: the Table 4 columns, and
// the smallest settling t_r5% per defect.
#pragma once

#include <ostream>

#include "flextune/scenario.hpp"
#include "flextune/stability_search.hpp"

namespace flextune::reproduction {

/// `configured`: the paper's Table 5 scenario with the study's chosen
/// modelling choices; its laws are replaced.
void write_beyond_paper_section(std::ostream& md, const Scenario& configured, const StabilitySearchSettings& search,
                                unsigned threads);

}  // namespace flextune::reproduction
