// Small helpers for building labelled form controls (DOM only, no state).

let counter = 0;

/** Creates an element with attributes (`text` sets textContent) and children. */
export function el(tag, attributes = {}, children = []) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attributes)) {
    if (value === undefined || value === null || value === false) continue;
    if (key === "text") node.textContent = value;
    else if (key === "class") node.className = value;
    else if (key.startsWith("data-")) node.setAttribute(key, value);
    else if (key in node && typeof value !== "string") node[key] = value;
    else node.setAttribute(key, value === true ? "" : value);
  }
  node.append(...children);
  return node;
}

/**
 * A <label> and a number input; `unit` goes in the label. Returns {row, input}.
 * `hint` is announced with the input (aria-describedby).
 */
export function number_field(id, label, unit, value, { min, max, step = "any", hint } = {}) {
  const input = el("input", { id, type: "number", inputmode: "decimal", step: String(step), value });
  if (min !== undefined) input.min = String(min);
  if (max !== undefined) input.max = String(max);
  const children = [el("label", { for: id, text: unit ? `${label} (${unit})` : label }), input];
  if (hint) {
    const hint_id = `hint-${++counter}`;
    input.setAttribute("aria-describedby", hint_id);
    children.push(el("small", { id: hint_id, class: "hint", text: hint }));
  }
  return { row: el("div", { class: "field" }, children), input };
}

/** A <label> and a <select> of [value, text] options. Returns {row, select}. */
export function select_field(id, label, options, value) {
  const select = el("select", { id }, options.map(([v, text]) => el("option", { value: v, text })));
  select.value = value;
  return { row: el("div", { class: "field" }, [el("label", { for: id, text: label }), select]), select };
}

/** The number in an input, or null when it is empty or not a number (the input is then marked invalid). */
export function read_number(input) {
  const text = input.value.trim();
  const value = text === "" ? NaN : Number(text);
  const ok = Number.isFinite(value);
  input.setAttribute("aria-invalid", ok ? "false" : "true");
  return ok ? value : null;
}

/**
 * Sizes `canvas` to `width` x `height` CSS pixels at the screen's pixel
 * ratio (resizing only when that changed, which also clears it) and returns
 * its 2-D context, cleared, with one unit per CSS pixel.
 */
export function hidpi_context(canvas, width, height) {
  const dpr = window.devicePixelRatio || 1;
  if (canvas.width !== Math.round(width * dpr) || canvas.height !== Math.round(height * dpr)) {
    canvas.width = Math.round(width * dpr);
    canvas.height = Math.round(height * dpr);
    canvas.style.width = `${width}px`;
    canvas.style.height = `${height}px`;
  }
  const ctx = canvas.getContext("2d");
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, width, height);
  return ctx;
}
