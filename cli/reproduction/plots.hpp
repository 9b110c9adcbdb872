// Plots of the reproduction report, rendered by gnuplot (Debian's gnuplot-nox).
#pragma once

#include <filesystem>
#include <vector>

#include "reproduction.hpp"

namespace flextune::reproduction {

/// Tip error |p - pd| against time for the three laws, log scale, with the 1 um band.
void plot_tip_errors(const Findings& runs, const std::filesystem::path& png);

/// Smallest settling tr5 against model error, one curve per parameter.
void plot_min_tr5(const std::vector<SensitivityCurve>& curves, const std::filesystem::path& png);

}  // namespace flextune::reproduction
