// What differs between two scenarios, per law, in a few words ("damping
// −10 %", "t_r5% 0.02 s", "sampled 1 kHz"): the names of a pinned
// reference run ("MBC, damping −10 %"). No DOM.
import { format_number } from "./format.js";

const kErrorNames = { inertia: "inertia", stiffness: "stiffness", damping: "damping", friction: "friction" };

function effective_errors(scenario, law) {
  const shared = { inertia: 0, stiffness: 0, damping: 0, friction: 0, ...(scenario.model_error_percent ?? {}) };
  return law?.model_error_percent ? { inertia: 0, stiffness: 0, damping: 0, friction: 0, ...law.model_error_percent } : shared;
}

function timing_text(timing = {}) {
  const mode = timing.mode ?? "sampled";
  if (mode === "continuous") return "continuous";
  const rate = timing.rate_Hz ?? 10000;
  const delay = timing.delay_samples ?? 0;
  return `sampled ${rate >= 1000 ? `${format_number(rate / 1000, 4)} kHz` : `${format_number(rate, 4)} Hz`}` +
    (delay ? `, delay ${delay}` : "");
}

const kShaperPoseText = { goal: " tuned at the goal", scheduled: " scheduled along the move" };

/** "ZVD shaper" (" tuned at the goal", " scheduled along the move"), or "no shaper": a law's input_shaper in words. */
function shaper_text(shaper) {
  if (!shaper || shaper.type === "none") return "no shaper";
  return `${String(shaper.type).toUpperCase()} shaper${kShaperPoseText[shaper.pose] ?? ""}` +
    (shaper.modes === "first" ? " (first mode)" : "");
}

/** "notch 22.8 / 62.2 Hz, −20 dB", or "no notch". */
function notch_text(notch) {
  if (!notch) return "no notch";
  const f = (notch.frequency_Hz ?? []).map((v) => format_number(v, 3)).join(" / ");
  return `notch ${f} Hz, ${signed(notch.depth_dB ?? 0)} dB, width ${format_number(notch.width ?? 0, 3)}`;
}

/** The law's own parameters that differ ("deflection damping ratio 2.5"; "default" where the reference has none). */
function parameter_differences(ref_law, cur_law) {
  const ref = ref_law.parameters ?? {};
  const cur = cur_law.parameters ?? {};
  return [...new Set([...Object.keys(ref), ...Object.keys(cur)])].sort().filter((k) => ref[k] !== cur[k])
    .map((k) => `${k.replace(/_/g, " ")} ${k in ref ? format_number(ref[k], 4) : "default"}`);
}

function signed(v) {
  return `${v > 0 ? "+" : v < 0 ? "−" : ""}${format_number(Math.abs(v), 3)}`;
}

/**
 * The settings of `reference`'s law `label` that differ from `current`'s
 * (the law with the same label there), as short phrases, in the reference's
 * values. An empty list: the same settings.
 */
export function law_differences(reference, current, label) {
  const ref_law = (reference.laws ?? []).find((l) => (l.label ?? l.law) === label);
  const cur_law = (current.laws ?? []).find((l) => (l.label ?? l.law) === label);
  if (!ref_law) return [];
  if (!cur_law) return ["not in the current run"];
  const out = [];
  const re = effective_errors(reference, ref_law);
  const ce = effective_errors(current, cur_law);
  for (const key of Object.keys(kErrorNames)) if (re[key] !== ce[key]) out.push(`${kErrorNames[key]} ${signed(re[key])} %`);
  if (ref_law.gains && JSON.stringify(ref_law.gains) !== JSON.stringify(cur_law.gains)) {
    out.push(`Kp ${format_number(ref_law.gains.kp[0], 4)}, Kd ${format_number(ref_law.gains.kd[0], 4)}`);
  } else if (!ref_law.gains && (cur_law.gains || ref_law.tr5_s !== cur_law.tr5_s)) {
    out.push(`t_r5% ${format_number(ref_law.tr5_s, 4)} s`);
  }
  out.push(...parameter_differences(ref_law, cur_law));
  if (shaper_text(ref_law.input_shaper) !== shaper_text(cur_law.input_shaper)) out.push(shaper_text(ref_law.input_shaper));
  if (notch_text(ref_law.notch) !== notch_text(cur_law.notch)) out.push(notch_text(ref_law.notch));
  if (timing_text(reference.timing) !== timing_text(current.timing)) out.push(timing_text(reference.timing));
  const rj = JSON.stringify(reference.plant?.motor_inertia_kg_m2 ?? [0, 0]);
  if (rj !== JSON.stringify(current.plant?.motor_inertia_kg_m2 ?? [0, 0])) out.push(`Jm ${rj.replace(/[[\]]/g, "").replace(",", " / ")} kg m²`);
  if ((reference.plant?.dry_friction ?? true) !== (current.plant?.dry_friction ?? true)) {
    out.push(reference.plant?.dry_friction ?? true ? "dry friction" : "no dry friction");
  }
  if ((reference.duration_s ?? 2) !== (current.duration_s ?? 2)) out.push(`${format_number(reference.duration_s ?? 2, 4)} s run`);
  if (JSON.stringify(reference.move) !== JSON.stringify(current.move)) out.push("another move");
  return out;
}

/** "MBC, damping −10 %" (or "MBC, same settings"): a reference law's name. */
export function reference_label(reference, current, label) {
  const differences = law_differences(reference, current, label);
  return `${label}, ${differences.length ? differences.join(", ") : "same settings"}`;
}
