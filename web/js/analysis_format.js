// The linear analysis in words (no DOM): a law's verdict, a pole, the
// margins of a loop, from POST /api/v1/analysis (docs/analysis.md). Numbers
// may be null (the server never sends NaN); null shows as a dash.
import { format_number } from "./format.js";

export const kDash = "—";

/** A complex [re, im] as "a ± bj" text (`unit` after it); a real one as "a". */
export function format_complex(c, digits = 4, unit = "") {
  if (!Array.isArray(c)) return kDash;
  const [re, im] = c;
  const tail = unit ? ` ${unit}` : "";
  // |Im| below 1e-9 of |z| is round-off of a real eigenvalue.
  if (im === null || Math.abs(im) <= 1e-9 * Math.max(Math.abs(re ?? 0), 1e-300)) return `${format_number(re, digits)}${tail}`;
  const sign = im < 0 ? "−" : "+";
  return `${format_number(re, digits)} ${sign} ${format_number(Math.abs(im), digits)}j${tail}`;
}

/** The value a pole plot places: z (sampled) or s (continuous, 1/s). */
export function pole_value(law, pole) {
  return law.timing === "sampled" && Array.isArray(pole.z) ? pole.z : pole.s;
}

/** "z = ..." or "s = ... 1/s" of one pole of `law`. */
export function pole_position_text(law, pole, digits = 4) {
  return law.timing === "sampled" && Array.isArray(pole.z)
    ? `z = ${format_complex(pole.z, digits)}`
    : `s = ${format_complex(pole.s, digits, "1/s")}`;
}

/** A state's name without its unit: "held G1 (N m)" -> "held G1". */
export function state_name(name) {
  return String(name).replace(/\s*\([^)]*\)\s*$/, "");
}

/** The states a pole lives in, in words: "held G2 and held G1" (or "the held torques" when those are all). */
export function dominant_states_text(pole) {
  const names = (pole.dominant_states ?? []).map((d) => state_name(d.state));
  if (names.length === 0) return "";
  if (names.every((n) => /^held G\d$/.test(n)) && names.length > 1) return "the held torques";
  // "previous G": the torque of the previous tick (MBC's deflection-rate estimate uses it).
  if (names.every((n) => /^(held|previous) G\d$/.test(n)) && names.length > 1) return "the held and previous torques";
  if (names.length === 1 && /^held G(\d)$/.test(names[0])) return `joint ${names[0].slice(-1)}'s held torque`;
  if (names.length === 1) return names[0];
  return `${names.slice(0, -1).join(", ")} and ${names[names.length - 1]}`;
}

/**
 * The pole that decides stability: the largest |z| (sampled) or Re(s)
 * (continuous), i.e. the one whose measure the server reports.
 */
export function least_stable_pole(law) {
  let best = null;
  let best_measure = -Infinity;
  for (const pole of law.poles ?? []) {
    const value = pole_value(law, pole);
    if (!Array.isArray(value) || value[0] === null) continue;
    const measure = law.timing === "sampled" ? Math.hypot(value[0], value[1] ?? 0) : value[0];
    if (measure > best_measure) {
      best_measure = measure;
      best = pole;
    }
  }
  return best;
}

/** The verdict line of one law: {stable, text}. */
export function verdict(law) {
  const pole = least_stable_pole(law);
  if (law.stable === null || law.stable === undefined) return { stable: null, text: "no verdict: the linearisation failed" };
  if (!pole) return { stable: law.stable, text: law.stable ? "stable" : "unstable" };
  const where = dominant_states_text(pole);
  if (!law.stable) {
    return { stable: false, text: `unstable: pole at ${pole_position_text(law, pole)}${where ? ` in ${where}` : ""}` };
  }
  const zeta = pole.damping_ratio === null ? "" : `, ζ ${format_number(pole.damping_ratio, 2)}`;
  return { stable: true, text: `stable; least stable pole ${pole_position_text(law, pole)} ` +
    `(${format_number(pole.frequency_Hz, 3)} Hz${zeta}${where ? `, in ${where}` : ""})` };
}

/** Margins of one loop as display cells: {gm, pm, disk, note}; "—" where the server sent null. */
export function margins_cells(margins) {
  if (!margins || margins.closed_loop_stable === false) {
    return { gm: kDash, pm: kDash, disk: kDash, note: "closed loop unstable: no margins" };
  }
  const at = (hz) => (hz === null || hz === undefined ? "" : ` at ${format_number(hz, 3)} Hz`);
  const gm = margins.gain_margin_dB === null ? kDash : `${format_number(margins.gain_margin_dB, 3)} dB${at(margins.phase_crossover_Hz)}`;
  const pm = margins.phase_margin_deg === null ? kDash : `${format_number(margins.phase_margin_deg, 3)}°${at(margins.gain_crossover_Hz)}`;
  const disk = margins.disk_margin === null ? kDash
    : `α ${format_number(margins.disk_margin, 3)} (±${format_number(margins.disk_gain_margin_dB, 3)} dB, ` +
      `±${format_number(margins.disk_phase_margin_deg, 3)}°)${at(margins.disk_margin_Hz)}`;
  const notes = [];
  if ((margins.gain_crossovers_Hz ?? []).length > 1) notes.push(`${margins.gain_crossovers_Hz.length} gain crossovers`);
  if ((margins.phase_crossovers_Hz ?? []).length > 1) notes.push(`${margins.phase_crossovers_Hz.length} phase crossovers`);
  return { gm, pm, disk, note: notes.join(", ") };
}
