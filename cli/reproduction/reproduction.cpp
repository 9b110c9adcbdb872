#include "reproduction.hpp"

#include "flextune/sweep.hpp"

namespace flextune::reproduction {

LawSettings law_at(const Scenario& s, LawKind kind) {
  for (const auto& l : s.laws) {
    if (l.kind == kind) return l;
  }
  throw std::runtime_error(std::string("the paper scenario has no ") + law_name(kind) + " law");
}

namespace {

bool reaches_before(const LawResult& a, const LawResult& b) {
  const auto& ta = a.metrics.time_to_goal_precision_s;
  const auto& tb = b.metrics.time_to_goal_precision_s;
  return ta && (!tb || *ta < *tb);
}

}  // namespace

std::vector<Configuration> study_configurations() {
  return {
      {"C1", "continuous control, no motor inertia, dry friction (the paper's eq. 3)", 0, {}, 0, true, 0},
      {"C2", "continuous control, no motor inertia, no dry friction", 0, {}, 0, false, 0},
      {"C3", "C1 with the printed eq. 2 (Lc1 in the coupling terms) in the controllers' model only", 0, {}, 0, true,
       0.12},
      {"C4", "continuous control, motor inertia 1e-4 kg m^2, dry friction", 1e-4, {}, 0, true, 0},
      {"C5", "sampled at 10 kHz, no motor inertia, dry friction", 0, 10000.0, 0, true, 0},
      {"C6", "sampled at 10 kHz, no motor inertia, no dry friction", 0, 10000.0, 0, false, 0},
      {"C7", "sampled at 10 kHz with one sample of delay, no motor inertia, no dry friction", 0, 10000.0, 1, false,
       0},
      {"C8", "sampled at 10 kHz, motor inertia 1e-4 kg m^2, no dry friction", 1e-4, 10000.0, 0, false, 0},
  };
}

Scenario configure(const Scenario& paper, const Configuration& c) {
  Scenario s = paper;
  s.name = paper.name + "-" + c.id;
  s.plant.motor_inertia_kg_m2 = Vec2::Constant(c.motor_inertia_kg_m2);
  if (c.sampled_rate_Hz) {
    s.timing.mode = TimingMode::sampled;
    s.timing.rate_Hz = *c.sampled_rate_Hz;
    s.timing.delay_samples = c.delay_samples;
  } else {
    s.timing.mode = TimingMode::continuous;
    s.timing.delay_samples = 0;
  }
  s.plant.dry_friction = c.dry_friction;
  for (auto& l : s.laws) l.model_coupling_com_distance_m = c.model_coupling_com_distance_m;
  return s;
}

Findings evaluate_findings(const Scenario& configured, double tail_s, bool record_series) {
  Scenario s = configured;
  LawSettings fast = law_at(s, LawKind::rigid);
  fast.gains.reset();
  fast.tr5_s = 0.0143;
  fast.label = "Rigid, tr5 0.0143 s";
  s.laws = {law_at(configured, LawKind::mbc), fast, law_at(configured, LawKind::rigid),
            law_at(configured, LawKind::feedforward_pd)};
  std::vector<LawResult> runs(s.laws.size());
  SimulationOptions options;
  options.record_series = record_series;
  options.check_convergence = true;  // the report prints converged numbers only
  parallel_for(s.laws.size(), 0, [&](size_t i) { runs[i] = simulate_law(s, i, options); });
  Findings f;
  f.mbc = std::move(runs[0]);
  f.rigid_fast = std::move(runs[1]);
  f.rigid = std::move(runs[2]);
  f.feedforward = std::move(runs[3]);
  const double d = s.duration_s;
  f.mbc_settles = settles(f.mbc, d, tail_s);
  f.mbc_fastest = f.mbc_settles && reaches_before(f.mbc, f.rigid) && reaches_before(f.mbc, f.feedforward);
  f.rigid_fast_unsettled = !settles(f.rigid_fast, d, tail_s);
  f.rigid_settles = settles(f.rigid, d, tail_s);
  f.feedforward_in_between = settles(f.feedforward, d, tail_s) && reaches_before(f.mbc, f.feedforward) &&
                             reaches_before(f.feedforward, f.rigid);
  return f;
}

std::vector<Table5Row> table5_defects() {
  return {
      {"none", "", 0, {}, {}},
      {"inertia -12 %", "model_error_percent.inertia", -12, {}, {}},
      {"inertia +12 %", "model_error_percent.inertia", 12, {}, {}},
      {"stiffness -10 %", "model_error_percent.stiffness", -10, {}, {}},
      {"stiffness +10 %", "model_error_percent.stiffness", 10, {}, {}},
      {"damping -10 %", "model_error_percent.damping", -10, {}, {}},
      {"damping +10 %", "model_error_percent.damping", 10, {}, {}},
  };
}

namespace {

Scenario mbc_only(const Scenario& configured, const std::string& parameter, double error) {
  Scenario s = configured;
  s.laws = {law_at(configured, LawKind::mbc)};
  return parameter.empty() ? s : with_parameter(s, parameter, error, "");
}

}  // namespace

void run_table5(const Scenario& configured, std::vector<Table5Row>& rows, const StabilitySearchSettings& settings,
                unsigned threads) {
  StabilitySearchSettings one_thread = settings;
  one_thread.threads = 1;  // the rows run in parallel instead
  parallel_for(rows.size(), threads, [&](size_t i) {
    const Scenario row = mbc_only(configured, rows[i].parameter, rows[i].error_percent);
    rows[i].search = find_minimum_settling_tr5(row, 0, one_thread);
    // The run the table prints, again with its convergence check: the same
    // metrics (a run is a pure function of its scenario) and their verdicts.
    Scenario at = row;
    at.laws[0].gains.reset();
    at.laws[0].tr5_s = rows[i].search.found ? rows[i].search.tr5_s : one_thread.tr5_max_s;
    SimulationOptions checked;
    checked.record_series = false;
    checked.check_convergence = true;
    rows[i].search.at_minimum = simulate_law(at, 0, checked);
    StabilitySearchSettings fine = one_thread;
    fine.relative_tolerance = 1e-4;
    rows[i].linear_tr5_s = find_minimum_linearly_stable_tr5(row, 0, fine);
  });
}

SensitivityCurve run_sensitivity_curve(const Scenario& configured, const std::string& parameter,
                                       const std::vector<double>& errors, const StabilitySearchSettings& settings,
                                       unsigned threads) {
  SensitivityCurve curve;
  curve.parameter = parameter;
  curve.error_percent = errors;
  for (const auto& r : minimum_settling_tr5_sweep(ValidatedScenario(mbc_only(configured, "", 0)), parameter, errors, "", settings, threads)) {
    curve.tr5_s.push_back(r.found ? std::optional<double>(r.tr5_s) : std::nullopt);
  }
  return curve;
}

}  // namespace flextune::reproduction
