// GET /api/v1/laws: the law registry (core/include/flextune/law_registry.hpp)
// as JSON, so a client (the page, a script) builds its law choices, gain
// units and parameter controls from what the server can run.
#pragma once

#include <nlohmann/json.hpp>

namespace flextune::api {

/// {"laws": [{name, label, summary, source, gain_rule, gain_units, sensors,
/// parameters: [{name, unit, default, min, max, description, noise}]}]}
nlohmann::json law_registry_to_json();

}  // namespace flextune::api
