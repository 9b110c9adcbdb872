// The modelling choices of a scenario in one line ("sampled at 10 kHz
// (zero-order hold, no delay), no motor inertia (eq. 3), no dry friction,
// exact controller model"): the paper's results depend on them
// (docs/reproduction.md), so the page says which are in force. No DOM.
import { format_number } from "./format.js";

export function modelling_line(scenario) {
  const parts = [];
  const timing = scenario.timing ?? {};
  if ((timing.mode ?? "sampled") === "continuous") {
    parts.push("continuous-time control");
  } else {
    const rate = timing.rate_Hz ?? 10000;
    const delay = timing.delay_samples ?? 0;
    parts.push(`sampled at ${rate >= 1000 ? `${format_number(rate / 1000, 4)} kHz` : `${format_number(rate, 4)} Hz`} ` +
      `(zero-order hold, ${delay ? `${delay} sample${delay > 1 ? "s" : ""} of delay` : "no delay"})`);
  }
  const jm = scenario.plant?.motor_inertia_kg_m2 ?? [0, 0];
  parts.push(jm[0] === 0 && jm[1] === 0 ? "no motor inertia (paper eq. 3)"
    : `motor inertia ${format_number(jm[0], 3)} / ${format_number(jm[1], 3)} kg m²`);
  parts.push((scenario.plant?.dry_friction ?? true) ? "dry friction" : "no dry friction");
  const errors = scenario.model_error_percent ?? {};
  const nonzero = Object.entries(errors).filter(([, v]) => v);
  const own = (scenario.laws ?? []).some((law) => law.model_error_percent);
  parts.push(nonzero.length ? `model errors ${nonzero.map(([k, v]) => `${k} ${v > 0 ? "+" : ""}${v} %`).join(", ")}`
    : own ? "per-law model errors" : "exact controller model");
  return parts.join(", ");
}
