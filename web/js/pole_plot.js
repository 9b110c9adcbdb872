// The pole plot: each law's linearised closed-loop poles (docs/analysis.md)
// in the z-plane with the unit circle (sampled timing) or the s-plane
// (continuous), one colour per law, unstable poles ringed in red. The poles
// span 1e1 to 1e6 1/s, so two scales: "linear" zooms to the slow poles
// (|z| <= 2, or below a frequency in the s-plane) and draws the others as
// arrows at the border, listed under the plot; "log" is polar with a log
// radius (|z| from 1e-3, or the frequency in Hz), which keeps the angle:
// the unit circle stays a circle and the s-plane's imaginary axis (the
// stability boundary) and its lines of constant damping stay straight.
// Hovering shows a pole's s or z, frequency, damping and states; a table
// under the plot lists every pole. pole_layout is the geometry (no DOM).
import { el, hidpi_context } from "./dom.js";
import { format_number } from "./format.js";
import { dominant_states_text, pole_position_text, pole_value, format_complex } from "./analysis_format.js";

const kZLinearLimit = 2;       // |z| beyond which a pole is off-scale on the linear z-plane
const kZLogFloor = 1e-3;       // |z| drawn at the centre of the log z-plane (a tick's delay has z = 0)
const kSLogFloor_Hz = 0.1;     // |s|/(2 pi) drawn at the centre of the log s-plane
const kUnstable = "#c00000";

/**
 * Where each pole goes: {plane: "z" | "s", scale, window: [x0, x1, y0, y1] in plot units,
 * points: [{law, pole, x, y, off_scale}], off_scale: count, rings: [{r, label}] (log scales)}.
 * Linear: plot units are Re and Im of z (or s, 1/s). Log: the radius is 0..1 over the log range.
 * @param {object[]} laws the response's laws
 * @param {{scale: "linear" | "log", include_all: boolean, cutoff_Hz: number}} options
 */
export function pole_layout(laws, { scale = "linear", include_all = false, cutoff_Hz = 1000 } = {}) {
  // "s-log": a sampled loop's poles by their continuous equivalents s = ln(z) / h, which sort the slow
  // poles crowded near z = 1 by frequency.
  const plane = scale !== "s-log" && laws.some((l) => l.timing === "sampled") ? "z" : "s";
  if (scale === "s-log") scale = "log";
  const all = [];
  laws.forEach((law, li) => (law.poles ?? []).forEach((pole, pi) => {
    const v = plane === "s" ? pole.s : pole_value(law, pole);
    if (Array.isArray(v) && v[0] !== null && v[1] !== null) all.push({ law: li, pole: pi, re: v[0], im: v[1], hz: pole.frequency_Hz });
  }));
  if (scale === "log") return log_layout(plane, all);
  const in_range = (p) => include_all || (plane === "z" ? Math.hypot(p.re, p.im) <= kZLinearLimit : (p.hz ?? 0) <= cutoff_Hz);
  let [x0, x1, y0, y1] = plane === "z" ? [-1, 1, -1, 1] : [0, 0, 0, 0];
  for (const p of all.filter(in_range)) {
    x0 = Math.min(x0, p.re); x1 = Math.max(x1, p.re);
    y0 = Math.min(y0, p.im); y1 = Math.max(y1, p.im);
  }
  if (plane === "s") {
    // The imaginary axis (the stability boundary) stays in view, with room on its right.
    const span = Math.max(x1 - x0, y1 - y0, 1);
    x1 = Math.max(x1, 0.15 * span);
    y0 = Math.min(y0, -0.1 * span);
    y1 = Math.max(y1, 0.1 * span);
  }
  const pad = 0.08 * Math.max(x1 - x0, y1 - y0);
  const window = [x0 - pad, x1 + pad, y0 - pad, y1 + pad];
  const points = all.map((p) => {
    if (in_range(p)) return { law: p.law, pole: p.pole, x: p.re, y: p.im, off_scale: false };
    return { law: p.law, pole: p.pole, ...clamp_to_window(p.re, p.im, window), off_scale: true };
  });
  return { plane, scale, window, points, off_scale: points.filter((p) => p.off_scale).length, rings: [] };
}

/** The point where the ray from the window's centre to (x, y) leaves the window. */
function clamp_to_window(x, y, [x0, x1, y0, y1]) {
  const cx = (x0 + x1) / 2;
  const cy = (y0 + y1) / 2;
  const dx = x - cx;
  const dy = y - cy;
  const inset = 0.97;
  const t = Math.min(dx ? ((dx > 0 ? x1 : x0) - cx) / dx : Infinity, dy ? ((dy > 0 ? y1 : y0) - cy) / dy : Infinity) * inset;
  return { x: cx + dx * t, y: cy + dy * t };
}

function log_layout(plane, all) {
  // Radius: log10 |z| from log10(1e-3), or log10 of the frequency (Hz) from 0.1 Hz, up to the largest pole's.
  const magnitude = (p) => (plane === "z" ? Math.hypot(p.re, p.im) : Math.hypot(p.re, p.im) / (2 * Math.PI));
  const floor = plane === "z" ? kZLogFloor : kSLogFloor_Hz;
  const lo = Math.log10(floor);
  let hi = plane === "z" ? Math.log10(3) : 3;
  for (const p of all) hi = Math.max(hi, Math.log10(Math.max(magnitude(p), floor)));
  hi = Math.ceil(hi * 10) / 10 + 0.05;
  const radius = (m) => (Math.log10(Math.max(m, floor)) - lo) / (hi - lo);
  const points = all.map((p) => {
    const r = radius(magnitude(p));
    const angle = Math.atan2(p.im, p.re);
    return { law: p.law, pole: p.pole, x: r * Math.cos(angle), y: r * Math.sin(angle), off_scale: false };
  });
  const rings = [];
  for (let e = Math.ceil(lo); e <= Math.floor(hi); ++e) {
    const value = 10 ** e;
    rings.push({ r: radius(value), value, label: plane === "z" ? `|z| = ${format_number(value, 3)}` : `${format_number(value, 3)} Hz` });
  }
  return { plane, scale: "log", window: [-1.08, 1.08, -1.08, 1.08], points, off_scale: 0, rings, radius, floor };
}

export class PolePlot {
  /**
   * @param {object} e {canvas, tooltip, scale (select), include_all (checkbox), note, legend, table}
   */
  constructor(e) {
    this.e_ = e;
    this.laws_ = [];
    this.colors_ = [];
    this.layout_ = null;
    this.map_ = null;   // plot units -> canvas px
    e.scale.addEventListener("change", () => this.draw());
    e.include_all.addEventListener("change", () => this.draw());
    e.canvas.addEventListener("mousemove", (event) => this.on_hover_(event));
    e.canvas.addEventListener("mouseleave", () => { e.tooltip.hidden = true; });
    new ResizeObserver(() => this.draw()).observe(e.canvas.parentElement);
  }

  /** The response's laws and their colours. */
  set_laws(laws, colors) {
    this.laws_ = laws;
    this.colors_ = colors;
    this.draw();
    this.fill_table_();
  }

  /** Per law: how many poles are drawn (in range or as off-scale arrows), for the tests. */
  drawn() {
    return this.laws_.map((law, i) => ({ label: law.law, poles: (this.layout_?.points ?? []).filter((p) => p.law === i).length,
      off_scale: (this.layout_?.points ?? []).filter((p) => p.law === i && p.off_scale).length }));
  }

  /** Where each drawn pole is on the canvas (CSS px), with its law and index, for the tests. */
  positions() {
    if (!this.layout_ || !this.map_) return [];
    return this.layout_.points.map((p) => ({ law: p.law, pole: p.pole, x: this.map_.px(p.x), y: this.map_.py(p.y), off_scale: p.off_scale }));
  }

  draw() {
    const canvas = this.e_.canvas;
    const sampled = this.laws_.some((l) => l.timing === "sampled");
    const s_option = this.e_.scale.querySelector('option[value="s-log"]');
    if (s_option) s_option.hidden = s_option.disabled = !sampled;
    if (!sampled && this.e_.scale.value === "s-log") this.e_.scale.value = "log";
    this.e_.include_all.disabled = this.e_.scale.value !== "linear";
    const layout = pole_layout(this.laws_, { scale: this.e_.scale.value, include_all: this.e_.include_all.checked, cutoff_Hz: 1000 });
    this.layout_ = layout;
    const margin = { left: 54, right: 12, top: 12, bottom: 36 };
    const [x0, x1, y0, y1] = layout.window;
    const width = Math.max(260, Math.min(620, canvas.parentElement.clientWidth || 480));
    // As tall as the window's aspect needs (equal scales), within 220 to 420 px: a wide, flat s-plane
    // window leaves no empty band above and below.
    const plot_width = width - margin.left - margin.right;
    const height = Math.round(Math.max(220, Math.min(width * 0.8, 420, plot_width * (y1 - y0) / (x1 - x0) + margin.top + margin.bottom)));
    const ctx = hidpi_context(canvas, width, height);
    // Equal scales on both axes (a circle stays round, damping angles stay true).
    const k = Math.min((width - margin.left - margin.right) / (x1 - x0), (height - margin.top - margin.bottom) / (y1 - y0));
    const ox = margin.left + ((width - margin.left - margin.right) - k * (x1 - x0)) / 2;
    const oy = margin.top + ((height - margin.top - margin.bottom) - k * (y1 - y0)) / 2;
    const px = (x) => ox + (x - x0) * k;
    const py = (y) => oy + (y1 - y) * k;
    this.map_ = { px, py };
    ctx.font = "11px system-ui, sans-serif";
    ctx.fillStyle = "#fbfbfd";
    ctx.fillRect(px(x0), py(y1), k * (x1 - x0), k * (y1 - y0));
    ctx.strokeStyle = "#c8c8c8";
    ctx.lineWidth = 1;
    ctx.strokeRect(px(x0), py(y1), k * (x1 - x0), k * (y1 - y0));
    if (layout.scale === "linear") this.draw_linear_frame_(ctx, layout, px, py);
    else this.draw_log_frame_(ctx, layout, px, py);
    // Poles: the laws in reverse order, so the first law's marks are on top.
    for (const p of [...layout.points].reverse()) {
      const law = this.laws_[p.law];
      const pole = law.poles[p.pole];
      const color = this.colors_[p.law] ?? "#000";
      const x = px(p.x);
      const y = py(p.y);
      ctx.strokeStyle = color;
      ctx.lineWidth = 2;
      if (p.off_scale) {
        // An arrow pointing outwards, at the border.
        const angle = Math.atan2(-(p.y - (y0 + y1) / 2), p.x - (x0 + x1) / 2);
        ctx.fillStyle = color;
        ctx.beginPath();
        ctx.moveTo(x + 7 * Math.cos(angle), y + 7 * Math.sin(angle));
        ctx.lineTo(x + 6 * Math.cos(angle + 2.4), y + 6 * Math.sin(angle + 2.4));
        ctx.lineTo(x + 6 * Math.cos(angle - 2.4), y + 6 * Math.sin(angle - 2.4));
        ctx.closePath();
        ctx.fill();
      } else {
        const s = 4.5;
        ctx.beginPath();
        ctx.moveTo(x - s, y - s); ctx.lineTo(x + s, y + s);
        ctx.moveTo(x + s, y - s); ctx.lineTo(x - s, y + s);
        ctx.stroke();
      }
      if (pole.stable === false) {
        ctx.strokeStyle = kUnstable;
        ctx.lineWidth = 2.5;
        ctx.beginPath();
        ctx.arc(x, y, 9, 0, 2 * Math.PI);
        ctx.stroke();
      }
    }
    if (layout.scale === "linear" && layout.off_scale > 0) {
      // Said on the plot too, not only under it: the arrows are easy to take for poles at the border.
      const text = `${layout.off_scale} pole${layout.off_scale > 1 ? "s" : ""} off-scale ` +
        `(${layout.plane === "z" ? `|z| > ${kZLinearLimit}` : "> 1 kHz"}): arrows at the border`;
      ctx.font = "bold 11px system-ui, sans-serif";
      const w = ctx.measureText(text).width;
      ctx.fillStyle = "#ffffffd0";
      ctx.fillRect(px(x0) + 4, py(y0) - 20, w + 8, 16);
      ctx.fillStyle = kUnstable;
      ctx.fillText(text, px(x0) + 8, py(y0) - 8);
    }
    this.write_note_(layout, sampled);
    canvas.setAttribute("aria-label", `Pole plot (${layout.plane}-plane, ${layout.scale} scale): ` +
      this.drawn().map((d) => `${d.label} ${d.poles} poles`).join(", "));
    canvas.dataset.poles = JSON.stringify(this.drawn().map((d) => d.poles));
  }

  draw_linear_frame_(ctx, layout, px, py) {
    const [x0, x1, y0, y1] = layout.window;
    ctx.strokeStyle = "#999";
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.moveTo(px(x0), py(0)); ctx.lineTo(px(x1), py(0));
    ctx.moveTo(px(0), py(y0)); ctx.lineTo(px(0), py(y1));
    ctx.stroke();
    ctx.fillStyle = "#333";
    if (layout.plane === "z") {
      ctx.strokeStyle = "#1b1b1b";
      ctx.lineWidth = 1.5;
      ctx.beginPath();
      ctx.arc(px(0), py(0), px(1) - px(0), 0, 2 * Math.PI);
      ctx.stroke();
      ctx.fillText("unit circle |z| = 1", px(0.72) + 4, py(0.72) - 4);
    } else {
      ctx.strokeStyle = "#1b1b1b";
      ctx.lineWidth = 1.5;
      ctx.beginPath();
      ctx.moveTo(px(0), py(y0)); ctx.lineTo(px(0), py(y1));
      ctx.stroke();
      ctx.fillText("stable ←  Re(s) = 0", px(0) - ctx.measureText("stable ←  Re(s) = 0").width - 4, py(y1) + 14);
    }
    // Ticks: about 5 per axis.
    const unit = layout.plane === "z" ? "" : " (1/s)";
    const step = nice_step((x1 - x0) / 5);
    ctx.fillStyle = "#333";
    for (let v = Math.ceil(x0 / step) * step; v <= x1; v += step) {
      const label = format_number(Math.abs(v) < step * 1e-6 ? 0 : v, 3);
      ctx.fillText(label, px(v) - ctx.measureText(label).width / 2, py(y0) + 14);
    }
    const ystep = nice_step((y1 - y0) / 5);
    for (let v = Math.ceil(y0 / ystep) * ystep; v <= y1; v += ystep) {
      const label = format_number(Math.abs(v) < ystep * 1e-6 ? 0 : v, 3);
      ctx.fillText(label, px(x0) - ctx.measureText(label).width - 4, py(v) + 4);
    }
    const xlabel = `Re(${layout.plane})${unit}`;
    ctx.fillText(xlabel, px((x0 + x1) / 2) - ctx.measureText(xlabel).width / 2, py(y0) + 28);
    ctx.save();
    ctx.translate(12, py((y0 + y1) / 2));
    ctx.rotate(-Math.PI / 2);
    const ylabel = `Im(${layout.plane})${unit}`;
    ctx.fillText(ylabel, -ctx.measureText(ylabel).width / 2, 0);
    ctx.restore();
  }

  draw_log_frame_(ctx, layout, px, py) {
    ctx.lineWidth = 1;
    for (const ring of layout.rings) {
      const boundary = layout.plane === "z" && ring.value === 1;
      ctx.strokeStyle = boundary ? "#1b1b1b" : "#d0d0d0";
      ctx.lineWidth = boundary ? 1.5 : 1;
      ctx.beginPath();
      ctx.arc(px(0), py(0), px(ring.r) - px(0), 0, 2 * Math.PI);
      ctx.stroke();
      ctx.fillStyle = boundary ? "#1b1b1b" : "#666";
      const text = boundary ? "|z| = 1 (unit circle)" : ring.label;
      // Labels below the positive real axis, where the fewest poles are: a z-plane's slow poles sit
      // near z = 1 (angle 0), an s-plane's unstable ones near Im(s) = +-pi/h.
      const angle = layout.plane === "z" ? -0.95 : -0.4;
      ctx.fillText(text, px(ring.r * Math.cos(angle)) + 3, py(ring.r * Math.sin(angle)) + 11);
    }
    ctx.strokeStyle = "#999";
    ctx.beginPath();
    ctx.moveTo(px(-1.05), py(0)); ctx.lineTo(px(1.05), py(0));
    ctx.moveTo(px(0), py(-1.05)); ctx.lineTo(px(0), py(1.05));
    ctx.stroke();
    ctx.fillStyle = "#333";
    if (layout.plane === "s") {
      ctx.strokeStyle = "#1b1b1b";
      ctx.lineWidth = 1.5;
      ctx.beginPath();
      ctx.moveTo(px(0), py(-1.05)); ctx.lineTo(px(0), py(1.05));
      ctx.stroke();
      ctx.fillText("stable (Re s < 0)", px(-1.04), py(-1.0));
      ctx.fillText("radius: frequency |s|/2π, log; angle: damping", px(-1.04), py(1.0) + 6);
    } else {
      ctx.fillText("radius: |z|, log; angle: arg z", px(-1.04), py(1.0) + 6);
    }
  }

  write_note_(layout, sampled) {
    const parts = [];
    if (layout.scale === "linear" && layout.off_scale > 0) {
      const names = layout.points.filter((p) => p.off_scale).map((p) => {
        const law = this.laws_[p.law];
        return `${law.law}: ${pole_position_text(law, law.poles[p.pole], 4)}`;
      });
      const where = layout.plane === "z" ? `|z| > ${kZLinearLimit}` : "faster than 1 kHz";
      parts.push(`${layout.off_scale} pole${layout.off_scale > 1 ? "s" : ""} off-scale (${where}), drawn as arrows at the border: ` +
        `${names.join("; ")}. Tick "show every pole" or use the log scale to place them.`);
    } else if (layout.scale === "log") {
      parts.push(layout.plane === "z" ? `Poles with |z| < ${kZLogFloor} are drawn at the centre.`
        : `Poles below ${kSLogFloor_Hz} Hz are drawn at the centre.`);
    }
    if (sampled) parts.push("Sampled: z is a pole of the one-tick map; hover a pole for its continuous equivalent s = ln(z)/h.");
    this.e_.note.textContent = parts.join(" ");
  }

  on_hover_(event) {
    const tooltip = this.e_.tooltip;
    if (!this.layout_ || !this.map_) return;
    const rect = this.e_.canvas.getBoundingClientRect();
    const mx = event.clientX - rect.left;
    const my = event.clientY - rect.top;
    let best = null;
    let best_d = 12;
    for (const p of this.layout_.points) {
      const d = Math.hypot(this.map_.px(p.x) - mx, this.map_.py(p.y) - my);
      if (d < best_d) { best_d = d; best = p; }
    }
    if (!best) {
      tooltip.hidden = true;
      return;
    }
    // Every pole at (nearly) that spot: coincident poles of several laws are common.
    const here = this.layout_.points.filter((p) => Math.hypot(this.map_.px(p.x) - this.map_.px(best.x), this.map_.py(p.y) - this.map_.py(best.y)) < 3);
    tooltip.replaceChildren(...here.slice(0, 4).map((p) => {
      const law = this.laws_[p.law];
      return el("div", {}, [el("strong", { text: `${law.law}: ` }), document.createTextNode(pole_description(law, law.poles[p.pole]))]);
    }));
    if (here.length > 4) tooltip.append(el("div", { text: `and ${here.length - 4} more (see the table)` }));
    tooltip.hidden = false;
    const box = this.e_.canvas.parentElement.getBoundingClientRect();
    const left = Math.min(mx + 14, box.width - tooltip.offsetWidth - 4);
    tooltip.style.left = `${Math.max(0, left)}px`;
    tooltip.style.top = `${my + 14}px`;
  }

  fill_table_() {
    const table = this.e_.table;
    table.replaceChildren();
    const sampled = this.laws_.some((l) => l.timing === "sampled");
    const head = table.createTHead().insertRow();
    for (const h of ["Law", ...(sampled ? ["z"] : []), "s (1/s)", "frequency (Hz)", "damping ratio ζ", "stable", "dominant states (share)"]) {
      head.append(el("th", { scope: "col", text: h }));
    }
    const body = table.createTBody();
    this.laws_.forEach((law, i) => law.poles.forEach((pole) => {
      const row = body.insertRow();
      row.dataset.law = law.law;
      row.dataset.stable = String(pole.stable);
      const name = row.insertCell();
      name.append(el("span", { class: "swatch", style: `--swatch:${this.colors_[i]}` }), document.createTextNode(law.law));
      if (sampled) row.insertCell().textContent = format_complex(pole.z, 4);
      row.insertCell().textContent = format_complex(pole.s, 4);
      row.insertCell().textContent = format_number(pole.frequency_Hz, 4);
      row.insertCell().textContent = format_number(pole.damping_ratio, 3);
      const stable = row.insertCell();
      stable.textContent = pole.stable ? "yes" : "no";
      if (pole.stable === false) stable.className = "error";
      row.insertCell().textContent = (pole.dominant_states ?? []).map((d) => `${d.state} ${Math.round(d.share * 100)} %`).join(", ");
    }));
  }
}

/** One pole in a line: position, its s when sampled, frequency, damping, stability and states. */
export function pole_description(law, pole) {
  const parts = [pole_position_text(law, pole)];
  if (law.timing === "sampled") parts.push(`s = ${format_complex(pole.s, 4, "1/s")}`);
  parts.push(`${format_number(pole.frequency_Hz, 4)} Hz`, `ζ ${format_number(pole.damping_ratio, 3)}`, pole.stable ? "stable" : "UNSTABLE");
  const states = dominant_states_text(pole);
  if (states) parts.push(`in ${states}`);
  return parts.join(", ");
}

/** A round step (1, 2 or 5 times a power of ten) near `raw`. */
export function nice_step(raw) {
  if (!(raw > 0)) return 1;
  const p = 10 ** Math.floor(Math.log10(raw));
  const f = raw / p;
  return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * p;
}
