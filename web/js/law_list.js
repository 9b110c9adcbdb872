// The rules of the page's law list (no DOM): how many laws the page holds,
// what a new law starts from, and the labels of added and duplicated laws,
// which stay unique (the server matches laws by label in some requests:
// sensitivity, maps, a pinned reference's colours).

/**
 * Laws the page holds at most: one per colour of web/js/law_colors.js (the
 * scenario format allows 16, but a ninth law would repeat a colour).
 */
export const kMaxPageLaws = 8;

/** t_r5% (s) a new law starts from: the paper's values, 0.0143 s for the eq. 9 laws and 0.103 s for the eq. 10 laws. */
export const kStartTr5ByRule = Object.freeze({ eq9: 0.0143, eq10: 0.103 });
const kStartTr5Unknown = 0.1;

/** The label a law shows: its own, or the registry's label of its law (the server's default too). */
export function effective_label(law, registry_label = (name) => name) {
  return law.label || registry_label(law.law);
}

/**
 * `base`, or the first of "base 2", "base 3", … that `taken` (labels) lacks.
 */
export function unique_label(base, taken) {
  const used = new Set(taken);
  if (!used.has(base)) return base;
  for (let n = 2; ; ++n) {
    if (!used.has(`${base} ${n}`)) return `${base} ${n}`;
  }
}

/** The label of a copy of the law labelled `label`: "label (copy)", or "label (copy) 2" when that is taken. */
export function copy_label(label, taken) {
  return unique_label(`${label} (copy)`, taken);
}

/**
 * A new law of registry descriptor `descriptor` ({name, label, gain_rule,
 * parameters}): the paper's t_r5% of its gain rule and every parameter at its default.
 */
export function new_law(descriptor) {
  const law = { law: descriptor.name, label: descriptor.label, tr5_s: kStartTr5ByRule[descriptor.gain_rule] ?? kStartTr5Unknown };
  if (descriptor.parameters?.length) {
    law.parameters = Object.fromEntries(descriptor.parameters.map((p) => [p.name, p.default]));
  }
  return law;
}
