// Number formatting for the dashboard (no DOM). Every function takes SI
// values (m, s, rad) and returns display text; null, undefined and non-finite
// numbers (the protocol sends those as null) become a dash or "never".

/** A number with `digits` significant digits; exponent notation (1.2e-6) outside [1e-3, 1e6). */
export function format_number(value, digits = 4) {
  if (value === null || value === undefined || !Number.isFinite(value)) return "–";
  if (value === 0) return "0";
  const magnitude = Math.abs(value);
  // Number(...) turns toPrecision's "1.225e+5" into 122500.
  if (magnitude >= 1e-3 && magnitude < 1e6) return trim_zeros(String(Number(value.toPrecision(digits))));
  return value.toExponential(digits - 1).replace(/\.?0+e/, "e").replace("e+", "e");
}

/** A length given in m, shown in um with 4 significant digits (the paper's tables use mm and um). */
export function format_um(value_m, digits = 4) {
  if (value_m === null || value_m === undefined || !Number.isFinite(value_m)) return "–";
  return format_number(value_m * 1e6, digits);
}

/** A time in s; null means the event never happened (e.g. the 1 um band never reached). */
export function format_time_s(value_s, digits = 4) {
  if (value_s === null || value_s === undefined) return "never";
  return format_number(value_s, digits);
}

/** Joint 1 / joint 2 of a pair, e.g. gains. */
export function format_pair(values, digits = 6) {
  if (!Array.isArray(values)) return "–";
  return values.map((v) => format_number(v, digits)).join(" / ");
}

/** The value an <input type="number"> shows: `digits` significant digits, no float noise (0.30000000000000004). */
export function input_text(value, digits = 12) {
  if (value === null || value === undefined || !Number.isFinite(value)) return "";
  return String(Number(value.toPrecision(digits)));
}

function trim_zeros(text) {
  return text.includes(".") && !text.includes("e") ? text.replace(/\.?0+$/, "") : text;
}
