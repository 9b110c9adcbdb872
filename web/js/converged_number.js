// How the page prints a metric once the server has checked it against the
// same run at ten times tighter integration (?check_convergence=true,
// docs/model.md "Converged numbers"): digits when converged or not yet
// checked, "< bound" when the number is integration noise, and the digits
// with "*" when they depend on the integration. No DOM.
import { format_number } from "./format.js";

/** The check of metric `name` ("max_abs_ex_m", "peak_deflection_rad[1]") of a result law, or null. */
export function check_of(law, name) {
  return law?.convergence?.metrics?.find((m) => m.name === name) ?? null;
}

/**
 * The text and tooltip of a metric: `value` in SI (null: never), shown times
 * `scale` in `unit` with `digits` significant digits. `verdict` is the
 * check's, or "unchecked".
 */
export function checked_metric(law, name, value, { scale = 1, digits = 3, unit = "", never = false } = {}) {
  const shown = (v) => (v === null || v === undefined ? (never ? "never" : "–") : format_number(v * scale, digits));
  const check = check_of(law, name);
  if (!check) return { text: shown(value), verdict: "unchecked", title: "" };
  const with_unit = (v) => `${shown(v)}${unit && v !== null && v !== undefined ? ` ${unit}` : ""}`;
  if (check.verdict === "below_resolution") {
    const bound = format_number(check.bound * scale, 1);
    return { text: `< ${bound}`, verdict: check.verdict,
      title: `Below the integration's resolution: ${with_unit(check.value)} as run, ${with_unit(check.tightened)} at ten ` +
        `times tighter integration. Integration noise no larger than ${bound}${unit ? ` ${unit}` : ""}; the exact value is smaller.` };
  }
  if (check.verdict === "not_converged") {
    return { text: `${shown(value)}*`, verdict: check.verdict,
      title: `Not converged: ${with_unit(check.value)} as run, ${with_unit(check.tightened)} at ten times tighter ` +
        "integration. Its digits depend on the integration." };
  }
  return { text: shown(value), verdict: check.verdict,
    title: `Converged: ${with_unit(check.tightened)} at ten times tighter integration.` };
}

/**
 * One sentence on the checks of `laws` (result laws, labels alongside), for
 * the line above the charts; null while none is checked.
 */
export function convergence_summary(laws) {
  const checked = (laws ?? []).filter((law) => law?.convergence);
  if (!checked.length) return null;
  const below = checked.some((law) => law.convergence.metrics.some((m) => m.verdict === "below_resolution"));
  // A diverged law shows no metrics: only a status the tighter run does not share counts against it.
  const unconverged = checked.filter((law) => !law.convergence.status_agrees ||
    (law.status !== "diverged" && !law.convergence.converged)).map((law) => law.label);
  if (!unconverged.length) {
    return `Checked at 10× tighter integration: every number holds${below ? "; < x is integration noise" : ""}.`;
  }
  return `Checked at 10× tighter integration: ${unconverged.join(", ")} not converged (*)` +
    `${below ? "; < x is integration noise" : ""}.`;
}
