// The stability map: for one law, the least stable pole's measure over a
// grid of two settings (POST /api/v1/analysis with `map`): Re(s) (1/s) in
// continuous timing, |z| in sampled, the boundary (0 or 1) drawn between
// stable and unstable cells, cells with no solution hatched grey, the
// current setting marked. A click on a cell hands its two values to
// `on_pick` (the page loads them as its settings, so the preview re-runs).
// Maps are computed on request only ("Compute map"). The colour and grid
// rules are map_color / cell_at (no DOM).
import { el, hidpi_context } from "./dom.js";
import { format_number } from "./format.js";
import { current_setting, kMapParameters, law_map_parameters, map_axis, map_body, map_parameter } from "./analysis_request.js";
import { post_analysis } from "./rest_api.js";

/**
 * The signed distance of a measure from the boundary, squashed to [-1, 1]
 * (negative: stable): log10 |z| for sampled maps; Re(s) on a symmetric log
 * (asinh of Re(s) / 10 1/s) for continuous ones, since Re(s) spans -1e6 to 1e7 1/s.
 * `extent` is the largest distance on the map (the colour scale's end).
 */
export function boundary_distance(measure, timing) {
  if (measure === null || !Number.isFinite(measure)) return null;
  if (timing === "sampled") return measure > 0 ? Math.log10(measure) : -3;
  return Math.asinh(measure / 10);
}

/**
 * The colour of a cell: blue (stable) to white (the boundary) to red (unstable); null for no solution.
 * `extent` is [the most stable distance's size, the most unstable's]: each side has its own scale,
 * since a sampled map's stable cells lie within 0.03 of log10 |z| = 0 and its unstable ones up to 1.3.
 */
export function map_color(distance, extent) {
  if (distance === null) return null;
  const [stable_end, unstable_end] = Array.isArray(extent) ? extent : [extent, extent];
  const f = Math.max(-1, Math.min(1, distance / ((distance < 0 ? stable_end : unstable_end) || 1)));
  // A floor of 0.25 keeps a cell next to the boundary visibly tinted.
  const t = 0.25 + 0.75 * Math.abs(f);
  const mix = (a, b) => Math.round(a + (b - a) * t);
  const [r, g, b] = f < 0 ? [mix(247, 33), mix(247, 102), mix(247, 172)] : [mix(247, 178), mix(247, 24), mix(247, 43)];
  return `rgb(${r}, ${g}, ${b})`;
}

/** The cell [i (x), j (y)] under a point at fractions (fx, fy) of the map's width and height (fy from the top). */
export function cell_at(fx, fy, nx, ny) {
  if (fx < 0 || fx >= 1 || fy < 0 || fy >= 1) return null;
  return [Math.floor(fx * nx), ny - 1 - Math.floor(fy * ny)];
}

/** Where a value falls along an axis of the map, as a fraction of its width (cells centred on the values). */
export function axis_fraction(axis, value) {
  const n = axis.values.length;
  if (value === null || n < 2) return null;
  const t = axis.log ? Math.log(value / axis.from) / Math.log(axis.to / axis.from) : (value - axis.from) / (axis.to - axis.from);
  if (!Number.isFinite(t)) return null;
  return (t * (n - 1) + 0.5) / n;
}

export class StabilityMapView {
  /**
   * @param {object} e {law, x: {parameter, from, to, points, log}, y: {...}, run, status, canvas, tooltip, legend}
   * @param {{scenario: () => object, state: () => ScenarioState, gains: (i) => object, on_pick(pick), color: (i) => string,
   *   describe: (law_name) => object|null}} page; describe gives a law's registry entry (its own parameters)
   */
  constructor(e, page) {
    this.e_ = e;
    this.page_ = page;
    this.map_ = null;
    this.map_own_ = [];  // the own-parameter axes of the map's law, as when it was computed
    this.own_ = [];      // those of the law picked now
    this.law_index_ = 0;
    this.geometry_ = null;
    this.abort_ = null;
    for (const [axis, initial] of [[e.x, "tr5_s"], [e.y, "model_error_percent.damping"]]) {
      axis.initial = initial;
      axis.parameter.addEventListener("change", () => this.reset_axis_(axis));
    }
    this.fill_axes_();
    e.law.addEventListener("change", () => this.fill_axes_());
    e.run.addEventListener("click", () => this.run());
    e.canvas.addEventListener("click", (event) => this.on_click_(event));
    e.canvas.addEventListener("mousemove", (event) => this.on_hover_(event));
    e.canvas.addEventListener("mouseleave", () => { e.tooltip.hidden = true; });
    new ResizeObserver(() => this.draw()).observe(e.canvas.parentElement);
  }

  /** The laws of the scenario edited, for the picker. */
  set_laws(laws) {
    const keep = this.e_.law.value;
    this.e_.law.replaceChildren(...laws.map((law, i) => el("option", { value: String(i), text: law.label || law.law })));
    if ([...this.e_.law.options].some((o) => o.value === keep)) this.e_.law.value = keep;
    this.fill_axes_();
  }

  /** The axes' settings: the shared ones, then the picked law's own parameters; a choice still offered is kept. */
  fill_axes_() {
    const law = this.page_.scenario?.()?.laws?.[Number(this.e_.law.value)];
    this.own_ = law_map_parameters(law ? this.page_.describe?.(law.law) : null);
    for (const axis of [this.e_.x, this.e_.y]) {
      const keep = axis.parameter.value || axis.initial;
      axis.parameter.replaceChildren(...[...kMapParameters, ...this.own_].map((p) => el("option", { value: p.parameter,
        text: p.unit ? `${p.label} (${p.unit})` : p.label })));
      const kept = map_parameter(keep, this.own_) !== null;
      axis.parameter.value = kept ? keep : axis.initial;
      if (!kept || !axis.from.value) this.reset_axis_(axis);
    }
  }

  /** The settings changed: the current-setting mark moves (the map itself is not recomputed). */
  settings_changed() {
    if (this.map_) this.draw();
  }

  /** Where the cells are on the canvas (CSS px: left, top, width, height), for the tests; null before a map. */
  box() {
    return this.map_ ? this.geometry_ : null;
  }

  /** The map shown (for the tests), or null. */
  map() {
    return this.map_;
  }

  reset_axis_(axis) {
    const p = map_parameter(axis.parameter.value, this.own_);
    axis.from.value = String(p.range[0]);
    axis.to.value = String(p.range[1]);
    axis.log.checked = p.log;
    if (!axis.points.value) axis.points.value = "40";
  }

  read_axis_(axis) {
    return map_axis(axis.parameter.value, Number(axis.from.value), Number(axis.to.value), Number(axis.points.value), axis.log.checked,
      this.own_);
  }

  async run() {
    const x = this.read_axis_(this.e_.x);
    const y = this.read_axis_(this.e_.y);
    const problem = x.error ?? y.error ?? (x.axis.parameter === y.axis.parameter ? "choose two different settings" : null);
    if (problem) {
      this.status_(problem, true);
      return;
    }
    const index = Number(this.e_.law.value);
    const scenario = this.page_.scenario();
    const label = scenario.laws[index]?.label || scenario.laws[index]?.law;
    this.abort_?.abort();
    this.abort_ = new AbortController();
    this.e_.run.disabled = true;
    this.status_(`Computing ${x.axis.points} × ${y.axis.points} linearisations of ${label}…`);
    const t0 = performance.now();
    try {
      const result = await with_retries(() => post_analysis(map_body(scenario, label, x.axis, y.axis), this.abort_.signal));
      this.map_ = result.map;
      this.map_own_ = this.own_;
      this.law_index_ = index;
      this.draw();
      const cells = this.map_.measure.flat();
      const stable = cells.filter((v) => v !== null && v < this.map_.boundary).length;
      const none = cells.filter((v) => v === null).length;
      this.status_(`${label}, ${this.map_.timing}: ${stable} of ${cells.length} cells stable, ${cells.length - stable - none} unstable` +
        `${none ? `, ${none} with no solution` : ""} (${format_number(performance.now() - t0, 3)} ms). Click a cell to load its settings.`);
    } catch (error) {
      if (error.name === "AbortError") return;
      this.status_(error.message.split("\n").join("; "), true);
    } finally {
      this.e_.run.disabled = false;
    }
  }

  draw() {
    const canvas = this.e_.canvas;
    const map = this.map_;
    canvas.hidden = !map;
    this.e_.legend.hidden = !map;
    if (!map) return;
    const width = Math.max(300, Math.min(640, canvas.parentElement.clientWidth || 560));
    const height = Math.round(Math.min(width * 0.75, 440));
    const ctx = hidpi_context(canvas, width, height);
    ctx.font = "11px system-ui, sans-serif";
    const box = { left: 64, top: 10, width: width - 64 - 12, height: height - 10 - 44 };
    this.geometry_ = box;
    const nx = map.x.values.length;
    const ny = map.y.values.length;
    const cw = box.width / nx;
    const ch = box.height / ny;
    const distances = map.measure.map((row) => row.map((v) => boundary_distance(v === null ? null : v, map.timing)));
    const known = distances.flat().filter((d) => d !== null);
    const extent = [Math.max(1e-9, ...known.filter((d) => d < 0).map((d) => -d)), Math.max(1e-9, ...known.filter((d) => d >= 0))];
    this.extent_ = extent;
    for (let j = 0; j < ny; ++j) {
      for (let i = 0; i < nx; ++i) {
        const x = box.left + i * cw;
        const y = box.top + (ny - 1 - j) * ch;
        const color = map_color(distances[j][i], extent);
        if (color === null) {
          ctx.fillStyle = "#bdbdbd";
          ctx.fillRect(x, y, cw + 0.5, ch + 0.5);
          ctx.strokeStyle = "#8a8a8a";
          ctx.lineWidth = 1;
          ctx.beginPath();
          ctx.moveTo(x, y + ch); ctx.lineTo(x + cw, y);
          ctx.stroke();
        } else {
          ctx.fillStyle = color;
          ctx.fillRect(x, y, cw + 0.5, ch + 0.5);
        }
      }
    }
    // The boundary: cell edges between a stable and an unstable cell.
    const unstable = (i, j) => map.measure[j][i] !== null && map.measure[j][i] >= map.boundary;
    const solved = (i, j) => map.measure[j][i] !== null;
    ctx.strokeStyle = "#111";
    ctx.lineWidth = 2.5;
    ctx.beginPath();
    for (let j = 0; j < ny; ++j) {
      for (let i = 0; i < nx; ++i) {
        if (!solved(i, j)) continue;
        const x = box.left + i * cw;
        const y = box.top + (ny - 1 - j) * ch;
        if (i + 1 < nx && solved(i + 1, j) && unstable(i, j) !== unstable(i + 1, j)) { ctx.moveTo(x + cw, y); ctx.lineTo(x + cw, y + ch); }
        if (j + 1 < ny && solved(i, j + 1) && unstable(i, j) !== unstable(i, j + 1)) { ctx.moveTo(x, y); ctx.lineTo(x + cw, y); }
      }
    }
    ctx.stroke();
    ctx.strokeStyle = "#888";
    ctx.lineWidth = 1;
    ctx.strokeRect(box.left, box.top, box.width, box.height);
    this.draw_axes_(ctx, map, box);
    this.draw_current_(ctx, map, box);
    this.fill_legend_(map, extent);
  }

  draw_axes_(ctx, map, box) {
    ctx.fillStyle = "#333";
    ctx.strokeStyle = "#333";
    ctx.lineWidth = 1;
    for (const v of axis_ticks(map.x)) {
      const label = format_number(v, 3);
      const x = box.left + axis_fraction(map.x, v) * box.width;
      ctx.beginPath(); ctx.moveTo(x, box.top + box.height); ctx.lineTo(x, box.top + box.height + 4); ctx.stroke();
      ctx.fillText(label, Math.min(Math.max(x - ctx.measureText(label).width / 2, box.left - 20), box.left + box.width - ctx.measureText(label).width), box.top + box.height + 15);
    }
    for (const v of axis_ticks(map.y)) {
      const label = format_number(v, 3);
      const y = box.top + (1 - axis_fraction(map.y, v)) * box.height;
      ctx.beginPath(); ctx.moveTo(box.left - 4, y); ctx.lineTo(box.left, y); ctx.stroke();
      ctx.fillText(label, box.left - ctx.measureText(label).width - 6, y + 4);
    }
    const xname = axis_title(map.x, true, this.map_own_);
    ctx.fillText(xname, box.left + box.width / 2 - ctx.measureText(xname).width / 2, box.top + box.height + 32);
    ctx.save();
    ctx.translate(12, box.top + box.height / 2);
    ctx.rotate(-Math.PI / 2);
    const yname = axis_title(map.y, true, this.map_own_);
    ctx.fillText(yname, -ctx.measureText(yname).width / 2, 0);
    ctx.restore();
  }

  /** The current settings of the map's law: a ring and cross hairs (on the border when outside the map). */
  draw_current_(ctx, map, box) {
    const state = this.page_.state();
    const gains = this.page_.gains(this.law_index_);
    const vx = current_setting(state, this.law_index_, map.x.parameter, gains, this.map_own_);
    const vy = current_setting(state, this.law_index_, map.y.parameter, gains, this.map_own_);
    const fx = axis_fraction(map.x, vx);
    const fy = axis_fraction(map.y, vy);
    this.current_ = { x: vx, y: vy };
    if (fx === null || fy === null) return;
    const inside = fx >= 0 && fx <= 1 && fy >= 0 && fy <= 1;
    const x = box.left + Math.min(1, Math.max(0, fx)) * box.width;
    const y = box.top + (1 - Math.min(1, Math.max(0, fy))) * box.height;
    ctx.strokeStyle = "#000";
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.arc(x, y, 7, 0, 2 * Math.PI);
    ctx.moveTo(x - 12, y); ctx.lineTo(x - 4, y);
    ctx.moveTo(x + 4, y); ctx.lineTo(x + 12, y);
    ctx.moveTo(x, y - 12); ctx.lineTo(x, y - 4);
    ctx.moveTo(x, y + 4); ctx.lineTo(x, y + 12);
    ctx.stroke();
    ctx.strokeStyle = "#fff";
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.arc(x, y, 9, 0, 2 * Math.PI);
    ctx.stroke();
    ctx.fillStyle = "#000";
    const text = inside ? "now" : "now (outside the map)";
    ctx.fillText(text, Math.min(x + 11, box.left + box.width - ctx.measureText(text).width - 2), Math.max(y - 10, box.top + 10));
  }

  fill_legend_(map, extent) {
    const quantity = map.timing === "sampled" ? "|z| of the least stable pole" : "Re(s) of the least stable pole (1/s)";
    const boundary = map.timing === "sampled" ? "|z| = 1" : "Re(s) = 0";
    const back = (d) => (map.timing === "sampled" ? 10 ** d : 10 * Math.sinh(d));
    const ends = [-extent[0], 0, extent[1]].map((d) => format_number(back(d), 3));
    const bar = el("span", { class: "map-bar", style: `background: linear-gradient(90deg, ${map_color(-extent[0], extent)}, ` +
      `${map_color(-1e-12, extent)} 49.5%, ${map_color(1e-12, extent)} 50.5%, ${map_color(extent[1], extent)})` });
    this.e_.legend.replaceChildren(
      el("span", { text: `Colour: ${quantity}: stable ${ends[0]} ` }), bar, el("span", { text: ` ${ends[2]} unstable. ` }),
      el("span", { text: `Black line: the stability boundary (${boundary}). ` }),
      el("span", { class: "map-none", text: "grey, hatched" }), el("span", { text: ": no solution (the loop has none there). " }),
      el("span", { text: "⊕: the current setting." }));
  }

  cell_of_(event) {
    if (!this.map_ || !this.geometry_) return null;
    const rect = this.e_.canvas.getBoundingClientRect();
    const box = this.geometry_;
    const fx = (event.clientX - rect.left - box.left) / box.width;
    const fy = (event.clientY - rect.top - box.top) / box.height;
    return cell_at(fx, fy, this.map_.x.values.length, this.map_.y.values.length);
  }

  on_hover_(event) {
    const cell = this.cell_of_(event);
    const tooltip = this.e_.tooltip;
    if (!cell) {
      tooltip.hidden = true;
      return;
    }
    const [i, j] = cell;
    const map = this.map_;
    const v = map.measure[j][i];
    const what = v === null ? "no solution" : `${map.timing === "sampled" ? "|z|" : "Re(s)"} = ${format_number(v, 4)}` +
      `${map.timing === "sampled" ? "" : " 1/s"}: ${v < map.boundary ? "stable" : "unstable"}`;
    const named = (axis, value) => `${axis_title(axis, false, this.map_own_).replace(/ \((.*)\)$/, "")} = ${format_number(value, 4)}` +
      `${map_parameter(axis.parameter, this.map_own_)?.unit ? ` ${map_parameter(axis.parameter, this.map_own_).unit}` : ""}`;
    tooltip.textContent = `${named(map.x, map.x.values[i])}, ${named(map.y, map.y.values[j])}: ${what}. Click to load these settings.`;
    tooltip.hidden = false;
    const rect = this.e_.canvas.getBoundingClientRect();
    const holder = this.e_.canvas.parentElement.getBoundingClientRect();
    const left = event.clientX - holder.left + 14;
    tooltip.style.left = `${Math.max(0, Math.min(left, holder.width - tooltip.offsetWidth - 4))}px`;
    tooltip.style.top = `${event.clientY - rect.top + 16}px`;
  }

  on_click_(event) {
    const cell = this.cell_of_(event);
    if (!cell) return;
    const [i, j] = cell;
    const map = this.map_;
    this.page_.on_pick({ law_index: this.law_index_, law: map.law,
      settings: [[map.x.parameter, map.x.values[i]], [map.y.parameter, map.y.values[j]]], measure: map.measure[j][i] });
  }

  status_(text, is_error = false) {
    this.e_.status.textContent = text;
    this.e_.status.classList.toggle("error", is_error);
  }
}

/** Round values inside an axis's range: 1, 2, 5 per decade on a log axis, a 1-2-5 step on a linear one (about 5). */
export function axis_ticks(axis) {
  const { from, to } = axis;
  const ticks = [];
  if (axis.log) {
    const decades = Math.log10(to / from);
    const mantissas = decades > 4 ? [1] : decades > 1.5 ? [1, 2, 5] : [1, 1.5, 2, 3, 5, 7];
    for (let e = Math.floor(Math.log10(from)); e <= Math.ceil(Math.log10(to)); ++e) {
      for (const m of mantissas) {
        const v = Number((m * 10 ** e).toPrecision(6));
        if (v >= from * (1 - 1e-9) && v <= to * (1 + 1e-9)) ticks.push(v);
      }
    }
    return ticks;
  }
  const raw = (to - from) / 5;
  const p = 10 ** Math.floor(Math.log10(raw));
  const f = raw / p;
  const step = (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * p;
  for (let v = Math.ceil(from / step - 1e-9) * step; v <= to + step * 1e-9; v += step) ticks.push(Number(v.toPrecision(10)));
  return ticks;
}

/**
 * `send()`, again after 0.3, 0.6 and 1.2 s while the server's simulation slots are full (429: a
 * preview or a playback holds them; they free within about a second).
 */
async function with_retries(send) {
  for (let attempt = 0; ; ++attempt) {
    try {
      return await send();
    } catch (error) {
      if (error.status !== 429 || attempt >= 3) throw error;
      await new Promise((done) => setTimeout(done, 300 * 2 ** attempt));
    }
  }
}

function axis_title(axis, with_scale = true, own = []) {
  const p = map_parameter(axis.parameter, own);
  const short = { "tr5_s": "t_r5%", "plant.motor_inertia_kg_m2": "motor inertia", "timing.rate_Hz": "rate", "gains.kp": "Kp", "gains.kd": "Kd" };
  const name = short[axis.parameter] ?? p?.short ?? `${axis.parameter.split(".")[1]} error`;
  return `${name}${p?.unit ? ` (${p.unit})` : ""}${axis.log && with_scale ? ", log" : ""}`;
}
