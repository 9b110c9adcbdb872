// The bodies of POST /api/v1/analysis the page sends (no DOM): the poles and
// one joint's loop of every law for the page's settings, and a stability
// map of one law over two settings (api/openapi.yaml, AnalysisRequest).
import { parameter_label, parameter_slider_range, unit_text } from "./law_registry.js";

/** The frequency-response points per law: about one per pixel of the Bode plot. */
export const kBodePoints = 400;

/** Poles of every law, and the loop broken at `joint`'s motor torque (1 or 2) only: half the data of both. */
export function analysis_body(scenario, joint = 1, points = kBodePoints) {
  return { scenario, frequency_response: { joints: [joint], points } };
}

/** The settings a map can sweep: [parameter, label, unit, log by default]. Those of /api/v1/sensitivity. */
export const kMapParameters = Object.freeze([
  { parameter: "tr5_s", label: "t_r5% of the law", unit: "s", log: true, range: [0.005, 0.2] },
  { parameter: "model_error_percent.inertia", label: "inertia error of the law's model", unit: "%", log: false, range: [-20, 20] },
  { parameter: "model_error_percent.stiffness", label: "stiffness error of the law's model", unit: "%", log: false, range: [-20, 20] },
  { parameter: "model_error_percent.damping", label: "damping error of the law's model", unit: "%", log: false, range: [-20, 20] },
  { parameter: "model_error_percent.friction", label: "friction error of the law's model", unit: "%", log: false, range: [-20, 20] },
  { parameter: "plant.motor_inertia_kg_m2", label: "motor inertia (both motors, every law)", unit: "kg m²", log: false, range: [0, 0.003] },
  { parameter: "timing.rate_Hz", label: "control rate (every law; sampled)", unit: "Hz", log: true, range: [1000, 100000] },
  { parameter: "gains.kp", label: "Kp of the law (both joints)", unit: "", log: true, range: [100, 1e6] },
  { parameter: "gains.kd", label: "Kd of the law (both joints)", unit: "", log: true, range: [10, 1e4] },
]);

/**
 * A law's own parameters (a registry descriptor's, GET /api/v1/laws) as map
 * axes, "parameters.<name>" (core/src/sweep.cpp): each over its slider's
 * span, from its default. Noise levels are left out: the linear analysis sets them to 0.
 */
export function law_map_parameters(descriptor) {
  return (descriptor?.parameters ?? []).filter((p) => !p.noise).map((p) => ({
    parameter: `parameters.${p.name}`, label: `${parameter_label(p.name, p.unit).toLowerCase()} of the law`,
    short: parameter_label(p.name, p.unit), unit: unit_text(p.unit), log: false, range: parameter_slider_range(p), default: p.default }));
}

/** The axis of `parameter`: one of kMapParameters, or of `own` (law_map_parameters); null when neither. */
export function map_parameter(parameter, own = []) {
  return kMapParameters.find((p) => p.parameter === parameter) ?? own.find((p) => p.parameter === parameter) ?? null;
}

/**
 * One axis of a map; {error} when it cannot be sent: `points` a whole number
 * in [2, 200] (the server's limit), from < to, both > 0 on a log axis.
 */
export function map_axis(parameter, from, to, points, log, own = []) {
  if (!map_parameter(parameter, own)) return { error: `unknown setting ${parameter}` };
  if (![from, to].every(Number.isFinite)) return { error: `${parameter}: from and to must be numbers` };
  if (!(to > from)) return { error: `${parameter}: "to" (${to}) must be above "from" (${from})` };
  if (!Number.isInteger(points) || points < 2 || points > 200) return { error: `${parameter}: points must be a whole number in [2, 200]` };
  if (log && !(from > 0)) return { error: `${parameter}: a log axis needs from > 0` };
  return { axis: { parameter, from, to, points, log: Boolean(log) } };
}

/** The map request: one law (label), x and y axes from map_axis. */
export function map_body(scenario, law, x, y) {
  return { scenario, law, map: { x, y } };
}

/**
 * The current value of a map's setting for law `index` of a ScenarioState-like
 * `state` ({get(path), laws()}) and its gains as last computed (`gains`
 * {kp, kd} pairs, or null): a number, or null when there is none (manual gains' tr5).
 */
export function current_setting(state, index, parameter, gains = null, own = []) {
  const law = state.laws()[index] ?? {};
  if (parameter.startsWith("parameters.")) {
    const name = parameter.slice("parameters.".length);
    return law.parameters?.[name] ?? map_parameter(parameter, own)?.default ?? null;
  }
  if (parameter === "tr5_s") return law.gains ? null : law.tr5_s ?? null;
  if (parameter.startsWith("model_error_percent.")) {
    const which = parameter.split(".")[1];
    return law.model_error_percent ? law.model_error_percent[which] ?? 0 : state.get(parameter) ?? 0;
  }
  if (parameter === "plant.motor_inertia_kg_m2") {
    const jm = state.get(parameter) ?? [0, 0];
    return jm[0] === jm[1] ? jm[0] : null;
  }
  if (parameter === "timing.rate_Hz") return state.get("timing.mode") === "sampled" ? state.get(parameter) : null;
  if (parameter === "gains.kp" || parameter === "gains.kd") {
    const pair = (law.gains ?? gains)?.[parameter.split(".")[1]];
    return Array.isArray(pair) && pair[0] === pair[1] ? pair[0] : null;
  }
  return null;
}

/**
 * Loads one map setting into a ScenarioState as the map computed it
 * (core/src/sweep.cpp, with_parameter): tr5_s and the model errors are law
 * `index`'s own (a model error gives the law its own errors, starting from
 * those it used); gains.kp / gains.kd set both joints' gain with the other
 * gains as last used (`gains`); the motor inertia and the rate are the
 * scenario's (the rate switches to sampled timing). Returns the patch.
 */
export function apply_setting(state, index, parameter, value, gains = null) {
  if (parameter === "tr5_s") return state.set_law_tr5(index, value);
  if (parameter.startsWith("parameters.")) return state.set_law_parameter(index, parameter.slice("parameters.".length), value);
  if (parameter.startsWith("model_error_percent.")) {
    const which = parameter.split(".")[1];
    const law = state.laws()[index];
    const errors = law.model_error_percent
      ? { inertia: 0, stiffness: 0, damping: 0, friction: 0, ...law.model_error_percent }
      : Object.fromEntries(["inertia", "stiffness", "damping", "friction"].map((k) => [k, state.get(`model_error_percent.${k}`) ?? 0]));
    errors[which] = value;
    return state.set_law_errors(index, errors);
  }
  if (parameter === "gains.kp" || parameter === "gains.kd") {
    const base = structuredClone(state.laws()[index].gains ?? gains);
    if (!base) throw new Error("the law's gains are not known yet: wait for the preview");
    base[parameter.split(".")[1]] = [value, value];
    return state.set_law_gains(index, base);
  }
  if (parameter === "plant.motor_inertia_kg_m2") return state.set(parameter, [value, value]);
  if (parameter === "timing.rate_Hz") {
    return state.set("timing", { ...state.get("timing"), mode: "sampled", rate_Hz: value });
  }
  throw new Error(`unknown setting ${parameter}`);
}
