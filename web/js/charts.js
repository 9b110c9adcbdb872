// Live error charts (uPlot): joint errors e1, e2 (rad) and Cartesian tip
// errors ex, ey (m), one chart each, every law in its colour. In log view
// the charts show |e| on a log axis (uPlot distr 3) so the settling tail
// down to the 1 um precision band is visible; the band is a dashed line on
// the Cartesian charts. A pinned run ("overlay") is drawn dashed and paler.
import uPlot from "../node_modules/uplot/dist/uPlot.esm.js";
import { law_color, overlay_law_color } from "./law_colors.js";
import { join_tables } from "./run_data.js";
import { format_number } from "./format.js";

const kCharts = [
  { quantity: "e1_rad", title: "Joint error e1 = qd1 - qe1", unit: "rad", band: false },
  { quantity: "e2_rad", title: "Joint error e2 = qd2 - qe2", unit: "rad", band: false },
  { quantity: "ex_m", title: "Tip error ex = x - xd", unit: "m", band: true },
  { quantity: "ey_m", title: "Tip error ey = y - yd", unit: "m", band: true },
];

const kHeight = 230;  // CSS px of each chart

/** The values a chart draws: |v| on a log axis (null at 0, which a log axis cannot show), v on a linear one. */
export function chart_values(column, log) {
  if (!log) return column;
  return column.map((v) => (v === null || v === 0 ? null : Math.abs(v)));
}

/** Ticks of a log axis: whole decades, every k-th so that at most 7 are labelled. */
export function log_splits(min, max) {
  if (!(min > 0) || !(max > min)) return [];
  const lo = Math.ceil(Math.log10(min) - 1e-9);
  const hi = Math.floor(Math.log10(max) + 1e-9);
  const step = Math.max(1, Math.ceil((hi - lo + 1) / 7));
  const ticks = [];
  for (let e = hi; e >= lo; e -= step) ticks.unshift(Number(`1e${e}`));
  return ticks;
}

export class ErrorCharts {
  /** @param {HTMLElement} container the element the charts go in */
  constructor(container) {
    this.container_ = container;
    this.log_ = true;
    this.band_m_ = 1e-6;
    this.run_ = null;       // RunData of the live run
    this.overlay_ = null;   // {run: RunData, name} pinned
    this.plots_ = [];
    this.pending_ = false;
    this.resize_observer_ = new ResizeObserver(() => this.resize_());
    this.resize_observer_.observe(container);
  }

  set_log(log) {
    this.log_ = log;
    this.rebuild_();
  }

  set_band(band_m) {
    this.band_m_ = band_m;
    this.request_draw();
  }

  /** A new run: its RunData (filled by the caller) and the laws' labels. */
  set_run(run) {
    this.run_ = run;
    this.rebuild_();
  }

  /** A run to draw dashed behind the live one, or null. */
  set_overlay(overlay) {
    this.overlay_ = overlay;
    this.rebuild_();
  }

  /** Redraws at the next animation frame (frames arrive faster than the screen needs). */
  request_draw() {
    if (this.pending_) return;
    this.pending_ = true;
    requestAnimationFrame(() => {
      this.pending_ = false;
      this.draw_();
    });
  }

  /** The uPlot canvases, for the PNG export. */
  canvases() {
    return this.plots_.map((p) => ({ title: p.title_, canvas: p.plot.ctx.canvas }));
  }

  /** How many series of chart `index` have at least one drawable value (for the tests). */
  drawn_series(index = 2) {
    const plot = this.plots_[index]?.plot;
    if (!plot) return 0;
    return plot.data.slice(1).filter((column) => column.some((v) => v !== null)).length;
  }

  width_() {
    const width = this.container_.clientWidth;
    return Math.max(280, Math.floor((width > 760 ? width / 2 : width) - 16));
  }

  rebuild_() {
    for (const p of this.plots_) p.plot.destroy();
    this.container_.replaceChildren();
    this.plots_ = [];
    if (!this.run_) return;
    const labels = this.run_.labels();
    for (const chart of kCharts) {
      const figure = document.createElement("figure");
      figure.className = "chart";
      const caption = document.createElement("figcaption");
      caption.textContent = `${chart.title} (${this.log_ ? "|e|, " : ""}${chart.unit}${this.log_ ? ", log" : ""})`;
      figure.append(caption);
      this.container_.append(figure);
      const series = [{ label: "t (s)", value: (u, v) => (v === null ? "–" : format_number(v, 4)) }];
      labels.forEach((label, i) => series.push({
        label, stroke: law_color(i), width: 1.5, spanGaps: true, points: { show: false },
        value: (u, v) => (v === null ? "–" : format_number(v, 3)),
      }));
      if (this.overlay_) {
        this.overlay_.run.labels().forEach((label, i) => series.push({
          label: `${label} (${this.overlay_.name})`, stroke: overlay_law_color(labels, label, i) + "80", width: 1.2,
          dash: [6, 4],
          spanGaps: true, points: { show: false }, value: (u, v) => (v === null ? "–" : format_number(v, 3)),
        }));
      }
      const band = chart.band;
      const options = {
        width: this.width_(),
        height: kHeight,
        scales: {
          x: { time: false },
          y: this.log_ ? { distr: 3, log: 10, range: (u, min, max) => this.log_range_(min, max, band) } : { distr: 1 },
        },
        axes: [
          { label: "t (s)", labelSize: 18, size: 36 },
          { label: `${this.log_ ? "|e|" : "e"} (${chart.unit})`, labelSize: 18, size: 64,
            splits: this.log_ ? (u, axis, min, max) => log_splits(min, max) : undefined,
            values: (u, ticks) => ticks.map((v) => (v === null ? "" : format_number(v, 2))) },
        ],
        legend: { live: false },
        series,
        cursor: { drag: { x: true, y: false } },
        hooks: { draw: [(u) => { if (band) this.draw_band_(u); }] },
      };
      const plot = new uPlot(options, this.data_for_(chart.quantity), figure);
      // The legend toggles a series on click; make it operable from the keyboard too.
      for (const entry of figure.querySelectorAll(".u-legend .u-series")) {
        entry.tabIndex = 0;
        entry.setAttribute("role", "button");
        entry.setAttribute("aria-label", `show or hide ${entry.textContent.trim()}`);
        entry.addEventListener("keydown", (event) => {
          if (event.key !== "Enter" && event.key !== " ") return;
          event.preventDefault();
          entry.querySelector("th")?.click();
        });
      }
      this.plots_.push({ plot, quantity: chart.quantity, title_: caption.textContent });
    }
  }

  data_for_(quantity) {
    const n = this.run_.labels().length;
    const live = { t: this.run_.times(), columns: [] };
    for (let i = 0; i < n; ++i) live.columns.push(chart_values(this.run_.column(i, quantity), this.log_));
    if (!this.overlay_) return [live.t, ...live.columns];
    const other = this.overlay_.run;
    const pinned = { t: other.times(), columns: [] };
    for (let i = 0; i < other.labels().length; ++i) pinned.columns.push(chart_values(other.column(i, quantity), this.log_));
    const joined = join_tables([live, pinned]);
    return [joined.t, ...joined.columns];
  }

  /** Whole decades around the data, on the Cartesian charts reaching the band so it is always drawn. */
  log_range_(min, max, band) {
    let lo = Number.isFinite(min) && min > 0 ? min : 1e-9;
    let hi = Number.isFinite(max) && max > 0 ? max : 1e-3;
    if (band) {
      lo = Math.min(lo, this.band_m_ / 10);
      hi = Math.max(hi, this.band_m_ * 10);
    }
    lo = Math.max(lo, 1e-13);  // below this is round-off (the tip is ~0.5 m from the base); keeps the axis readable
    return uPlot.rangeLog(lo, Math.max(hi, lo * 10), 10, true);
  }

  draw_() {
    if (!this.run_) return;
    for (const p of this.plots_) p.plot.setData(this.data_for_(p.quantity));
  }

  /** The precision band: |e| = band (log view) or e = +-band (linear view), dashed. */
  draw_band_(u) {
    const ctx = u.ctx;
    const values = this.log_ ? [this.band_m_] : [this.band_m_, -this.band_m_];
    ctx.save();
    ctx.strokeStyle = "#6a3d9a";
    ctx.lineWidth = 1.5 * devicePixelRatio;
    ctx.setLineDash([8 * devicePixelRatio, 4 * devicePixelRatio]);
    for (const v of values) {
      const y = u.valToPos(v, "y", true);
      if (!Number.isFinite(y) || y < u.bbox.top || y > u.bbox.top + u.bbox.height) continue;
      ctx.beginPath();
      ctx.moveTo(u.bbox.left, y);
      ctx.lineTo(u.bbox.left + u.bbox.width, y);
      ctx.stroke();
      ctx.setLineDash([]);
      ctx.fillStyle = "#6a3d9a";
      ctx.font = `${11 * devicePixelRatio}px sans-serif`;
      const text = `${format_number(this.band_m_ * 1e6, 3)} µm band`;
      const width = ctx.measureText(text).width;
      ctx.fillText(text, u.bbox.left + u.bbox.width - width - 6 * devicePixelRatio, y - 4 * devicePixelRatio);
    }
    ctx.restore();
  }

  resize_() {
    const width = this.width_();
    for (const p of this.plots_) p.plot.setSize({ width, height: kHeight });
  }
}
