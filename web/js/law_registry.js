// The control laws the server knows (GET /api/v1/laws, from
// core/include/flextune/law_registry.hpp): label, summary, source, gain rule
// and units, and each law's own parameters with unit, default and limits.
// The page's law boxes are built from it. No DOM. When the list cannot be
// read, a fallback registry names each law by its JSON name and knows no
// gain rule and no parameters, so the page still runs the scenario as is.

/** The paper's equation number of each gain rule of the registry. */
const kEquationOfRule = Object.freeze({ eq9: 9, eq10: 10 });

/** "1/s^2" as the page prints it ("1/s²"). */
export function unit_text(unit) {
  return String(unit ?? "").replace(/\^2\b/g, "²");
}

/**
 * "deflection_damping_ratio" as a label: "Deflection damping ratio". The
 * name's unit suffix ("_N_m" for "N m", "_kg_m2" for "kg m^2") is dropped:
 * the field shows the unit beside it.
 */
export function parameter_label(name, unit = "") {
  const suffix = unit ? `_${unit.replace(/\^/g, "").replace(/ /g, "_")}` : "";
  const bare = suffix && name.endsWith(suffix) ? name.slice(0, -suffix.length) : name;
  const words = bare.replace(/_/g, " ");
  return words.charAt(0).toUpperCase() + words.slice(1);
}

/**
 * The slider's span of a law parameter: its registry limits are the
 * accepted values (e.g. [0, 1000] for a ratio), far wider than a useful
 * slider; the slider covers [min, 10 x default] (at least [min, min + 10])
 * and the number box takes any value within the limits.
 */
export function parameter_slider_range(parameter) {
  const hi = Math.max(parameter.min + 10, 10 * parameter.default);
  return [parameter.min, Math.min(parameter.max, hi)];
}

/**
 * Whether a parameter takes whole numbers only. The registry has no field
 * for it; its description says "(an integer)" (torque_feedback's noise_seed).
 */
export function parameter_is_integer(parameter) {
  return /\binteger\b/.test(parameter.description ?? "");
}

export class LawRegistry {
  /**
   * @param {object[]} laws the `laws` of GET /api/v1/laws
   * @param {{available?: boolean, problem?: string}} status available: false for the fallback,
   *   with the reason in `problem`
   */
  constructor(laws, { available = true, problem = "" } = {}) {
    this.laws_ = laws.map((law) => Object.freeze({ ...law, parameters: Object.freeze([...(law.parameters ?? [])]) }));
    this.available_ = available;
    this.problem_ = problem;
  }

  /** The fallback when the list cannot be read: the laws of `names` (JSON names) under their JSON names. */
  static unavailable(problem, names = []) {
    const laws = [...new Set(names)].map((name) => ({ name, label: name, summary: "", source: "", gain_rule: null,
      gain_units: null, sensors: null, parameters: [] }));
    return new LawRegistry(laws, { available: false, problem });
  }

  /** False for the fallback (the page says so). */
  available() {
    return this.available_;
  }

  /** Why the list could not be read ("" when it was). */
  problem() {
    return this.problem_;
  }

  /** Every law, in the server's order. */
  laws() {
    return this.laws_;
  }

  /** The descriptor of law `name`; a law the list lacks gets the fallback's (its JSON name, no parameters). */
  describe(name) {
    return this.laws_.find((law) => law.name === name) ??
      { name, label: name, summary: "", source: "", gain_rule: null, gain_units: null, sensors: null, parameters: [] };
  }

  /** The display name of law `name` (the server's default label too). */
  label(name) {
    return this.describe(name).label;
  }

  /** 9 or 10 (the paper's equation giving the gains from t_r5%), or null when unknown. */
  equation(name) {
    return kEquationOfRule[this.describe(name).gain_rule] ?? null;
  }
}

/**
 * Reads GET /api/v1/laws. Never throws: when the request fails, resolves
 * with the fallback registry (its problem() says why).
 * @param {typeof fetch} fetch_function the fetch to use (tests pass their own)
 */
export async function fetch_law_registry(fetch_function = fetch) {
  try {
    const response = await fetch_function("/api/v1/laws");
    if (!response.ok) return LawRegistry.unavailable(`GET /api/v1/laws answered ${response.status}`);
    const body = await response.json();
    if (!Array.isArray(body?.laws)) return LawRegistry.unavailable("GET /api/v1/laws sent no list of laws");
    return new LawRegistry(body.laws);
  } catch (error) {
    return LawRegistry.unavailable(`GET /api/v1/laws failed: ${error.message}`);
  }
}
