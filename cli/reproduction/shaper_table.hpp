// Section 6's input-shaper table of docs/reproduction.md (issue 16 point 2):
// ZV, ZVD and EI timed on both modes of the exact model at the paper's start
// pose: each one's delay, its residual vibration at the design frequencies,
// the frequency-error band where that stays at or below 5 %, and the
// vibration left on the true plant when the shaper is timed on a model with
// one of Table 5's defects that shifts the modes.
#pragma once

#include <ostream>

#include "flextune/scenario.hpp"

namespace flextune::reproduction {

/// `configured`: the paper's scenario with the study's modelling choices; its laws are replaced.
void write_shaper_table(std::ostream& md, const Scenario& configured);

}  // namespace flextune::reproduction
