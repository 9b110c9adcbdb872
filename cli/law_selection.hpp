// `--law NAME` of the commands that take a scenario: keeps the laws whose
// label or law name is NAME.
#pragma once

#include <string>

#include "flextune/scenario.hpp"

namespace flextune::cli {

/// Throws ValidationError naming --law and the scenario's laws when none matches.
void select_law(Scenario& scenario, const std::string& name);

}  // namespace flextune::cli
