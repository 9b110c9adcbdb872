#include "law_selection.hpp"

#include <utility>
#include <vector>

#include "flextune/errors.hpp"

namespace flextune::cli {

void select_law(Scenario& scenario, const std::string& name) {
  std::vector<LawSettings> kept;
  std::string known;
  for (const auto& law : scenario.laws) {
    const std::string label = law_label(law);
    if (label == name || law_name(law.kind) == name) kept.push_back(law);
    known += (known.empty() ? "" : ", ") + label;
  }
  if (kept.empty()) throw ValidationError("--law", name, "no such law in the scenario; laws: " + known);
  scenario.laws = std::move(kept);
}

}  // namespace flextune::cli
