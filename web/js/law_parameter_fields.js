// A law box's fields for the law's own parameters (laws[i].parameters, the
// registry's list: GET /api/v1/laws): one slider with its number box each,
// with the registry's unit, default and limits. A noise parameter (the
// registry's `noise: true`) must be 0 with continuous timing, where the
// server refuses it: its field is disabled then, and says why. DOM only.
import { parameter_is_integer, parameter_label, parameter_slider_range, unit_text } from "./law_registry.js";
import { slider_field } from "./slider_field.js";

const kNoiseNeedsSampled = "0 while the timing is continuous: noise needs sampled timing (Timing: Control)";

export { parameter_label };

/** The hint under a parameter's field: its default and limits (registry units). */
export function parameter_hint(parameter) {
  const unit = parameter.unit ? ` ${unit_text(parameter.unit)}` : "";
  return `default ${parameter.default}${unit}; accepted [${parameter.min}, ${parameter.max}]`;
}

/**
 * @param {{prefix: string, descriptor: object, values: object, on_change: (name, value, phase) => void}} spec
 *   prefix of the ids (law-<i>); descriptor the registry's law; values the law's `parameters` (absent: defaults)
 * Returns {rows: HTMLElement[], sync_timing(sampled: boolean), set(name, value)}.
 */
export function law_parameter_fields({ prefix, descriptor, values = {}, on_change }) {
  const fields = descriptor.parameters.map((parameter) => {
    const hint = parameter_hint(parameter);
    const field = slider_field({ id: `${prefix}-param-${parameter.name}`, label: parameter_label(parameter.name, parameter.unit),
      unit: unit_text(parameter.unit), value: values[parameter.name] ?? parameter.default,
      range: parameter_slider_range(parameter), limits: [parameter.min, parameter.max],
      integer: parameter_is_integer(parameter), hint },
    (value, phase) => on_change(parameter.name, value, phase));
    // The description (often a sentence with the formula) as the label's tooltip: the hint stays one line.
    field.row.querySelector("label").title = parameter.description;
    field.row.dataset.parameter = parameter.name;
    return { parameter, field, hint };
  });
  return {
    rows: fields.map((f) => f.field.row),
    sync_timing: (sampled) => {
      for (const { parameter, field, hint } of fields) {
        if (!parameter.noise) continue;
        field.set_disabled(!sampled);
        field.set_hint(sampled ? hint : kNoiseNeedsSampled);
      }
    },
    set: (name, value) => fields.find((f) => f.parameter.name === name)?.field.set(value),
  };
}
