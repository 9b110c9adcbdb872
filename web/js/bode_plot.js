// The Bode plot of the loop broken at one joint's motor torque (the other
// joint closed; L = -T/(1+T), docs/analysis.md): magnitude (dB) and phase
// (deg, unwrapped) against frequency (Hz, log), one trace per law in its
// colour, a law whose closed loop is unstable dashed (its margins mean
// nothing). The margins are marked: a dot on 0 dB at each gain crossover and
// on the phase at each phase crossover (phase = -180 deg + k 360 deg), with
// a dotted line at the crossover that sets the law's gain or phase margin;
// the table under it prints the server's margins.
import uPlot from "./uplot.js";
import { el } from "./dom.js";
import { format_number } from "./format.js";
import { margins_cells } from "./analysis_format.js";
import { log_splits } from "./charts.js";

/** y at x of a curve (xs ascending) by linear interpolation in log x; null outside or over a gap. */
export function value_at_log(xs, ys, x) {
  if (!(x > 0) || xs.length === 0 || x < xs[0] || x > xs[xs.length - 1]) return null;
  let i = 1;
  while (i < xs.length - 1 && xs[i] < x) i += 1;
  const [a, b] = [xs[i - 1], xs[i]];
  if (ys[i - 1] === null || ys[i] === null) return null;
  const f = b === a ? 0 : (Math.log(x) - Math.log(a)) / (Math.log(b) - Math.log(a));
  return ys[i - 1] + f * (ys[i] - ys[i - 1]);
}

export class BodePlot {
  /** @param {object} e {magnitude, phase (chart containers), table, note} */
  constructor(e) {
    this.e_ = e;
    this.plots_ = [];
    this.key_ = "";
    this.loops_ = [];   // per law: {law, color, loop}
    new ResizeObserver(() => this.resize_()).observe(e.magnitude.parentElement);
  }

  /** The response's laws (each with the loop of `joint`), their colours. */
  set_laws(laws, colors, joint, joints = 2) {
    this.joints_ = joints;  // the robot's (the note names the joint left closed for two)
    this.loops_ = laws.map((law, i) => ({ law, color: colors[i], loop: (law.loops ?? []).find((l) => l.joint === joint) ?? null }));
    const first = this.loops_.find((l) => l.loop)?.loop;
    if (!first) {
      this.e_.note.textContent = "No frequency response in the reply.";
      return;
    }
    const xs = first.frequencies_Hz;
    const same = (loop) => loop && loop.frequencies_Hz.length === xs.length;
    const mag = [xs, ...this.loops_.map((l) => (same(l.loop) ? l.loop.magnitude_dB : xs.map(() => null)))];
    const phase = [xs, ...this.loops_.map((l) => (same(l.loop) ? l.loop.phase_deg : xs.map(() => null)))];
    const key = JSON.stringify(this.loops_.map((l) => [l.law.law, l.color, l.loop?.margins?.closed_loop_stable]));
    if (key !== this.key_) this.rebuild_(key);
    this.plots_[0].setData(mag);
    this.plots_[1].setData(phase);
    this.fill_table_(joint);
    const others = this.joints_ === 2 ? `joint ${3 - joint}` : "the other joints";
    this.e_.note.textContent = `Loop broken at joint ${joint}'s motor torque, ${others} closed; ` +
      `${format_number(xs[0], 3)} Hz to ${format_number(xs[xs.length - 1], 4)} Hz` +
      `${this.loops_[0]?.law.timing === "sampled" ? " (the Nyquist frequency)" : ""}. Dashed: closed loop unstable, no margins. ` +
      "Dots: gain crossovers on 0 dB, phase crossovers on the phase; dotted lines: the crossovers that set the margins.";
  }

  /** Per law: the margins printed (for the tests). */
  printed() {
    return [...this.e_.table.querySelectorAll("tbody tr")].map((tr) => ({ label: tr.dataset.label,
      cells: [...tr.cells].map((c) => c.textContent) }));
  }

  width_() {
    return Math.max(280, Math.min(620, this.e_.magnitude.parentElement.clientWidth || 480));
  }

  rebuild_(key) {
    for (const p of this.plots_) p.destroy();
    this.plots_ = [];
    this.key_ = key;
    const width = this.width_();
    const make = (container, label, is_phase) => {
      container.replaceChildren();
      const series = [{ label: "f (Hz)" }, ...this.loops_.map((l) => ({ label: l.law.law, stroke: l.color, width: 1.5,
        dash: l.loop?.margins?.closed_loop_stable === false ? [5, 4] : undefined, spanGaps: false, points: { show: false } }))];
      return new uPlot({
        width, height: is_phase ? 170 : 190, series,
        legend: { show: false },
        cursor: { sync: { key: "flextune-bode" }, drag: { x: false, y: false }, points: { show: false } },
        scales: { x: { time: false, distr: 3, log: 10 }, y: { range: (u, min, max) => padded(min, max, is_phase) } },
        axes: [
          { label: "frequency (Hz)", labelSize: 16, size: 34, splits: (u, axis, min, max) => log_splits(min, max),
            values: (u, ticks) => ticks.map((v) => format_number(v, 3)) },
          { label, labelSize: 16, size: 56, splits: is_phase ? (u, axis, min, max) => phase_splits(min, max) : undefined,
            values: (u, ticks) => ticks.map((v) => format_number(v, 3)) },
        ],
        hooks: { draw: [(u) => this.draw_marks_(u, is_phase)] },
      }, [[], ...this.loops_.map(() => [])], container);
    };
    this.plots_.push(make(this.e_.magnitude, "|L| (dB)", false), make(this.e_.phase, "arg L (deg)", true));
  }

  resize_() {
    const width = this.width_();
    for (const p of this.plots_) p.setSize({ width, height: p.height });
  }

  draw_marks_(u, is_phase) {
    const ctx = u.ctx;
    const px = devicePixelRatio || 1;
    const { left, top, width, height } = u.bbox;
    ctx.save();
    ctx.beginPath();
    ctx.rect(left, top, width, height);
    ctx.clip();
    // References: 0 dB, or -180 deg + k 360 deg.
    ctx.strokeStyle = "#555";
    ctx.lineWidth = px;
    ctx.setLineDash([6 * px, 4 * px]);
    const refs = is_phase ? phase_references(u.scales.y.min, u.scales.y.max) : [0];
    for (const r of refs) {
      const y = u.valToPos(r, "y", true);
      ctx.beginPath(); ctx.moveTo(left, y); ctx.lineTo(left + width, y); ctx.stroke();
    }
    ctx.setLineDash([]);
    this.loops_.forEach((l, i) => {
      const m = l.loop?.margins;
      if (!m || m.closed_loop_stable !== true || !u.series[i + 1].show) return;
      const xs = l.loop.frequencies_Hz;
      const ys = is_phase ? l.loop.phase_deg : l.loop.magnitude_dB;
      ctx.fillStyle = l.color;
      ctx.strokeStyle = l.color;
      const dot = (f, value) => {
        if (value === null) return;
        const x = u.valToPos(f, "x", true);
        const y = u.valToPos(value, "y", true);
        ctx.beginPath(); ctx.arc(x, y, 4 * px, 0, 2 * Math.PI); ctx.fill();
        ctx.strokeStyle = "#fff"; ctx.lineWidth = px; ctx.stroke(); ctx.strokeStyle = l.color;
      };
      for (const f of m.gain_crossovers_Hz ?? []) dot(f, is_phase ? value_at_log(xs, ys, f) : 0);
      for (const f of m.phase_crossovers_Hz ?? []) dot(f, value_at_log(xs, ys, f));
      ctx.lineWidth = 1.5 * px;
      ctx.setLineDash([2 * px, 3 * px]);
      for (const f of [m.gain_crossover_Hz, m.phase_crossover_Hz]) {
        if (f === null || f === undefined) continue;
        const x = u.valToPos(f, "x", true);
        ctx.beginPath(); ctx.moveTo(x, top); ctx.lineTo(x, top + height); ctx.stroke();
      }
      ctx.setLineDash([]);
    });
    ctx.restore();
  }

  fill_table_(joint) {
    const table = this.e_.table;
    table.replaceChildren();
    const head = table.createTHead().insertRow();
    for (const h of ["Law", `gain margin (joint ${joint})`, "phase margin", "disk margin", ""]) head.append(el("th", { scope: "col", text: h }));
    const body = table.createTBody();
    for (const l of this.loops_) {
      const cells = margins_cells(l.loop?.margins);
      const row = body.insertRow();
      row.dataset.label = l.law.law;
      const name = row.insertCell();
      name.append(el("span", { class: "swatch", style: `--swatch:${l.color}` }), document.createTextNode(l.law.law));
      if (l.loop?.margins?.closed_loop_stable === false || !l.loop) {
        const note = row.insertCell();
        note.colSpan = 4;
        note.className = "error no-margins";
        note.textContent = cells.note;
        continue;
      }
      for (const text of [cells.gm, cells.pm, cells.disk, cells.note]) row.insertCell().textContent = text;
    }
  }
}

function padded(min, max, is_phase) {
  if (!Number.isFinite(min) || !Number.isFinite(max)) return is_phase ? [-270, 90] : [-40, 40];
  const pad = Math.max((max - min) * 0.05, is_phase ? 10 : 3);
  return [min - pad, max + pad];
}

/** The phase crossover lines, -180 + k 360 deg, inside [min, max]. */
export function phase_references(min, max) {
  const refs = [];
  for (let k = Math.ceil((min + 180) / 360); -180 + 360 * k <= max; ++k) refs.push(-180 + 360 * k);
  return refs;
}

/** Phase ticks every 90 deg (every 180 or 360 on a tall range). */
function phase_splits(min, max) {
  const step = max - min > 1440 ? 360 : max - min > 540 ? 180 : 90;
  const ticks = [];
  for (let v = Math.ceil(min / step) * step; v <= max; v += step) ticks.push(v);
  return ticks;
}
