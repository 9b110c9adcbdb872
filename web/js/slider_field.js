// A setting as a slider with its number box. The slider sends every step
// while dragged ("drag") and once when let go ("commit"); the box commits
// ("typed") on Enter, on leaving it, or after a pause in typing, and only a complete
// value inside the limits: "0.0" on the way to "0.02", or an empty box,
// is never sent. DOM only; the value rule is slider_value / slider_position.
import { el } from "./dom.js";
import { input_text } from "./format.js";

let counter = 0;
const kSteps = 1000;           // slider positions
export const kTypingPauseMs = 700;

/** The value at slider position p in [0, kSteps] of a linear or log scale over [lo, hi]. */
export function slider_value(p, lo, hi, log) {
  const f = Math.min(1, Math.max(0, p / kSteps));
  const v = log ? lo * (hi / lo) ** f : lo + (hi - lo) * f;
  return Number(v.toPrecision(4));  // a readable value (0.0143, not 0.014298...)
}

/** The slider position of value v (clamped to the slider's range). */
export function slider_position(v, lo, hi, log) {
  if (!Number.isFinite(v)) return 0;
  const f = log ? Math.log(Math.max(v, lo) / lo) / Math.log(hi / lo) : (v - lo) / (hi - lo);
  return Math.round(Math.min(1, Math.max(0, f)) * kSteps);
}

/**
 * The number typed, or {error} naming the value and the limit. `limits`
 * [min, max] are the scenario format's (the slider's range may be narrower);
 * `open` [min excluded, max excluded] for a limit the format excludes, as
 * the notch's depth in [-60, 0).
 */
export function parse_setting(text, [min, max], label, [open_min, open_max] = [false, false]) {
  const trimmed = text.trim();
  if (trimmed === "") return { error: `${label}: a number is needed` };
  const value = Number(trimmed);
  if (!Number.isFinite(value)) return { error: `${label} = "${trimmed}": not a number` };
  const below = open_min ? value <= min : value < min;
  const above = open_max ? value >= max : value > max;
  if (below || above) {
    return { error: `${label} = ${trimmed}: must be in ${open_min ? "(" : "["}${min}, ${max}${open_max ? ")" : "]"}` };
  }
  return { value };
}

/**
 * @param {object} spec {id, label, unit, value, range: [lo, hi] of the slider, limits: [min, max] accepted,
 *   open: [min excluded, max excluded] (default neither), log, hint, integer}
 * @param {(value: number, phase: "drag" | "commit" | "typed") => void} on_change
 * Returns {row, range, number, set(value), set_disabled(bool), set_hint(text)}.
 */
export function slider_field(spec, on_change) {
  const { id, label, unit, range: [lo, hi], limits = spec.range, open = [false, false], log = false } = spec;
  const hint_id = `slider-hint-${++counter}`;
  const title = unit ? `${label} (${unit})` : label;
  const range = el("input", { type: "range", id: `${id}-slider`, min: "0", max: String(kSteps), step: "1",
    "aria-label": `${title}, slider${log ? " (log scale)" : ""}` });
  const number = el("input", { type: "text", id, inputmode: "decimal", autocomplete: "off", spellcheck: "false",
    "aria-describedby": hint_id });
  const message = el("small", { id: hint_id, class: "hint", text: spec.hint ?? "" });
  const row = el("div", { class: "slider-field" }, [el("label", { for: id, text: title }), range, number, message]);
  let current = spec.value;
  let timer = null;
  let hint = spec.hint ?? "";
  const show = (v) => {
    current = v;
    number.value = input_text(v, 6);
    range.value = String(slider_position(v, lo, hi, log));
  };
  show(current);
  const from_slider = () => {
    const v = slider_value(Number(range.value), lo, hi, log);
    const value = spec.integer ? Math.round(v) : v;
    current = value;
    number.value = input_text(value, 6);
    number.setAttribute("aria-invalid", "false");
    message.textContent = hint;
    return value;
  };
  range.addEventListener("input", () => on_change(from_slider(), "drag"));
  range.addEventListener("change", () => on_change(from_slider(), "commit"));
  const commit = () => {
    clearTimeout(timer);
    timer = null;
    const parsed = parse_setting(number.value, limits, title, open);
    if (parsed.error) {
      number.setAttribute("aria-invalid", "true");
      message.textContent = parsed.error;
      row.classList.add("invalid");
      return;
    }
    number.setAttribute("aria-invalid", "false");
    row.classList.remove("invalid");
    message.textContent = hint;
    const value = spec.integer ? Math.round(parsed.value) : parsed.value;
    range.value = String(slider_position(value, lo, hi, log));
    if (value !== current) {
      current = value;
      on_change(value, "typed");
    }
  };
  number.addEventListener("keydown", (event) => {
    if (event.key === "Enter") {
      event.preventDefault();
      commit();
    } else if (event.key === "Escape") {
      // Back to the value in use: no longer a refused one.
      show(current);
      number.setAttribute("aria-invalid", "false");
      row.classList.remove("invalid");
      message.textContent = hint;
    }
  });
  number.addEventListener("blur", () => { if (timer !== null || number.value !== input_text(current, 6)) commit(); });
  number.addEventListener("input", () => {
    clearTimeout(timer);
    // Only a complete, valid value goes out after the pause; a partial one waits for Enter or blur.
    timer = setTimeout(() => {
      timer = null;
      if (!parse_setting(number.value, limits, title, open).error) commit();
    }, kTypingPauseMs);
  });
  return {
    row, range, number,
    set: (v) => show(v),
    set_disabled: (disabled) => { range.disabled = disabled; number.disabled = disabled; },
    // A hint that changes with other settings (why the field is disabled, say).
    set_hint: (text) => {
      hint = text;
      if (number.getAttribute("aria-invalid") !== "true") message.textContent = text;
    },
  };
}
