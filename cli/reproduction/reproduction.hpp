// The reproduction study of issue 3: which modelling choices reproduce the
// paper's qualitative findings (Table 4, Table 5), computed, not asserted.
// Pure computation; report.cpp turns the result into docs/reproduction.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "flextune/scenario.hpp"
#include "flextune/simulation.hpp"
#include "flextune/stability_search.hpp"

namespace flextune::reproduction {

/// One combination of modelling choices, applied to the paper's scenario.
struct Configuration {
  std::string id;           ///< short name used in the report, e.g. "C1"
  std::string description;  ///< the choices in words
  double motor_inertia_kg_m2 = 0;
  std::optional<double> sampled_rate_Hz;  ///< empty: continuous-time control
  int delay_samples = 0;
  bool dry_friction = true;               ///< plant.dry_friction: false sets Fs = 0 in plant and model
  double model_coupling_com_distance_m = 0;  ///< 0.12: the paper's printed Lc1 in the model only
};

/// The configurations the study compares (see docs/reproduction.md).
std::vector<Configuration> study_configurations();

/// The paper's Table 4 scenario with `c` applied.
Scenario configure(const Scenario& paper, const Configuration& c);

/// The first law of `kind` in the paper's scenario; throws when it has none.
LawSettings law_at(const Scenario& s, LawKind kind);

/// The paper's qualitative findings, evaluated for one configuration.
struct Findings {
  LawResult mbc;          ///< MBC at Table 4's gains
  LawResult rigid_fast;   ///< rigid at tr5 = 0.0143 s (MBC's response time)
  LawResult rigid;        ///< rigid at Table 4's gains (tr5 = 0.3846 s)
  LawResult feedforward;  ///< feedforward + PD at Table 4's gains
  bool mbc_settles = false;
  bool mbc_fastest = false;           ///< MBC reaches 1 um of the goal before the other two
  bool rigid_fast_unsettled = false;
  bool rigid_settles = false;
  bool feedforward_in_between = false;  ///< settles, after MBC and before rigid
  [[nodiscard]] int count() const {
    return mbc_settles + mbc_fastest + rigid_fast_unsettled + rigid_settles + feedforward_in_between;
  }
};

/// `tail_s`: the settling criterion of stability_search.hpp.
Findings evaluate_findings(const Scenario& configured, double tail_s, bool record_series);

/// One row of Table 5: the smallest settling tr5 of MBC with one model error.
struct Table5Row {
  std::string defect;      ///< "none", "inertia -12 %", ...
  std::string parameter;   ///< sweep parameter name, empty for "none"
  double error_percent = 0;
  StabilitySearchResult search;
  /// The smallest tr5 at which the loop linearised at the goal is stable
  /// (find_minimum_linearly_stable_tr5, to 0.01 %); none when none in the bracket is.
  std::optional<double> linear_tr5_s;
};

/// The defects of the paper's Table 5 on both sides (the paper gives no sign).
std::vector<Table5Row> table5_defects();

/// Fills every row's search (rows run in parallel on `threads`).
void run_table5(const Scenario& configured, std::vector<Table5Row>& rows, const StabilitySearchSettings& settings,
                unsigned threads);

/// Smallest settling tr5 against one model error over a grid (for the plot).
struct SensitivityCurve {
  std::string parameter;
  std::vector<double> error_percent;
  std::vector<std::optional<double>> tr5_s;  ///< empty: none settles within the bracket
};
SensitivityCurve run_sensitivity_curve(const Scenario& configured, const std::string& parameter,
                                       const std::vector<double>& errors, const StabilitySearchSettings& settings,
                                       unsigned threads);

}  // namespace flextune::reproduction
