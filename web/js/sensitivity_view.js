// The sensitivity view (the columns of the paper's Table 5): for one law of
// the current scenario and each model defect, the smallest tr5% at which the
// tip still settles in the precision band, its gains and the time it needs
// to reach the band, from POST /api/v1/sensitivity (mode minimum_tr5).
import { post_sensitivity } from "./rest_api.js";
import { format_number, format_pair, format_time_s } from "./format.js";

/** The defects of the paper's Table 5, both signs (the paper does not give them), as in docs/reproduction.md. */
export const kTable5Defects = Object.freeze([
  { label: "none", parameter: null, value: 0 },
  { label: "inertia -12 %", parameter: "model_error_percent.inertia", value: -12 },
  { label: "inertia +12 %", parameter: "model_error_percent.inertia", value: 12 },
  { label: "stiffness -10 %", parameter: "model_error_percent.stiffness", value: -10 },
  { label: "stiffness +10 %", parameter: "model_error_percent.stiffness", value: 10 },
  { label: "damping -10 %", parameter: "model_error_percent.damping", value: -10 },
  { label: "damping +10 %", parameter: "model_error_percent.damping", value: 10 },
]);

/** The /api/v1/sensitivity body for one defect of one law. */
export function minimum_tr5_request(scenario, law, defect, bracket = [0.005, 1.0]) {
  const body = { scenario, mode: "minimum_tr5", law, tr5_min_s: bracket[0], tr5_max_s: bracket[1] };
  if (defect.parameter) Object.assign(body, { parameter: defect.parameter, from: defect.value, to: defect.value, step: 1 });
  return body;
}

export class SensitivityView {
  /**
   * @param {object} e {law, tr5_min, tr5_max, run, status, table}
   * @param {() => object} current_scenario
   */
  constructor(e, current_scenario) {
    this.e_ = e;
    this.current_scenario_ = current_scenario;
    e.run.addEventListener("click", () => this.run());
  }

  /** The laws of the scenario now edited, for the picker. */
  set_laws(laws) {
    const keep = this.e_.law.value;
    this.e_.law.replaceChildren(...laws.map((law) => {
      const option = document.createElement("option");
      option.value = law.label || law.law;
      option.textContent = law.label || law.law;
      return option;
    }));
    if ([...this.e_.law.options].some((o) => o.value === keep)) this.e_.law.value = keep;
  }

  async run() {
    const scenario = this.current_scenario_();
    const law = this.e_.law.value;
    const bracket = [Number(this.e_.tr5_min.value), Number(this.e_.tr5_max.value)];
    this.e_.run.disabled = true;
    const body = this.start_table_();
    try {
      // One defect after the other: each search is 12 to ~25 simulations, and
      // running them in turn leaves simulation slots to the live session.
      for (const [k, defect] of kTable5Defects.entries()) {
        this.status_(`Searching ${defect.label} (${k + 1} of ${kTable5Defects.length})…`);
        const answer = await post_sensitivity(minimum_tr5_request(scenario, law, defect, bracket));
        this.add_row_(body, defect, answer.rows[0]);
      }
      this.status_(`Done: ${law}, tr5% searched in [${bracket[0]}, ${bracket[1]}] s.`);
    } catch (error) {
      this.status_(error.message, true);
    } finally {
      this.e_.run.disabled = false;
    }
  }

  start_table_() {
    const table = this.e_.table;
    table.replaceChildren();
    const head = table.createTHead().insertRow();
    for (const h of ["Defect", "smallest settling tr5% (s)", "Kp", "Kd", "time to 1 µm (s)", "simulations"]) {
      const th = document.createElement("th");
      th.scope = "col";
      th.textContent = h;
      head.append(th);
    }
    table.hidden = false;
    return table.createTBody();
  }

  add_row_(body, defect, row) {
    const law = row.at_minimum ?? {};
    const tr5 = row.found ? format_number(row.tr5_s) : `none in the bracket (unsettled up to ${format_number(row.largest_unsettled_tr5_s)})`;
    const cells = [defect.label, tr5, format_pair(law.gains?.kp), format_pair(law.gains?.kd),
      row.found ? format_time_s(law.metrics?.time_to_goal_precision_s) : "–", String(row.simulations)];
    const tr = body.insertRow();
    for (const text of cells) tr.insertCell().textContent = text;
  }

  status_(text, is_error = false) {
    this.e_.status.textContent = text;
    this.e_.status.classList.toggle("error", is_error);
  }
}
