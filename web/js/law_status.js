// What each law's run came to, in words (no DOM): settled (with its time to
// the precision band around the goal), still moving, running, or diverged
// at t, and why in plain words. The server classifies a divergence
// (`divergence.kind`: unstable, solver or budget, docs/model.md); its own
// technical text (`diverged_reason`, e.g. a CVODE flag) stays for a tooltip.
import { format_number, format_um } from "./format.js";

/** A time in s as ms below 0.1 s ("0.93 ms"), in s above ("1.328 s"). */
export function format_instant(t_s) {
  if (typeof t_s !== "number" || !Number.isFinite(t_s)) return "–";
  return t_s < 0.1 ? `${format_number(t_s * 1e3, 3)} ms` : `${format_number(t_s, 4)} s`;
}

/** Plain words for why a law diverged, from the server's classification or, failing that, its text. */
export function divergence_words(law) {
  const summary = law.divergence?.summary;
  if (summary) return summary;
  const reason = law.diverged_reason ?? "";
  if (/tip error .* exceeds/.test(reason)) return "Unstable: the tip error grew past the divergence bound.";
  if (/non-finite/.test(reason)) return "Unstable: the state grew without bound.";
  if (/wall-clock/.test(reason)) return "Stopped: the run's wall-clock budget was spent (not a physical result).";
  if (/algebraic loop/.test(reason)) return "The law's torque has no solution at this state (its algebraic loop failed).";
  if (reason) return "The solver could not follow the motion (usually because it grows too fast: an unstable loop).";
  return "";
}

/**
 * The status of one law: {state, text, detail, settled_at_s}. `law` has the
 * fields of a result law (status, end_time_s, metrics, divergence,
 * diverged_reason) or of a frame (status only); `duration_s` is the run's.
 */
export function law_status(law, duration_s) {
  const status = law?.status ?? "running";
  if (status === "diverged") {
    const text = Number.isFinite(law.end_time_s) ? `diverged at ${format_instant(law.end_time_s)}` : "diverged";
    return { state: "diverged", text, detail: divergence_words(law), technical: law.diverged_reason ?? "",
      settled_at_s: null };
  }
  if (status === "running" || !law.metrics) {
    return { state: "running", text: "running", detail: "", technical: "", settled_at_s: null };
  }
  const settled = law.metrics.time_to_goal_precision_s;
  if (typeof settled === "number") {
    return { state: "settled", text: `settled at ${format_instant(settled)}`,
      detail: "In the precision band around the goal for good from this time on, the move included (Table 4's column).",
      technical: "", settled_at_s: settled };
  }
  return { state: "moving", text: `not settled by ${format_instant(duration_s)}`,
    detail: `Still outside the precision band at the end of the run: final |p − pd| = ${format_um(law.metrics.final_tip_error_m, 3)} µm.`,
    technical: "", settled_at_s: null };
}
