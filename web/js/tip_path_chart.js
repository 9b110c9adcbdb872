// The tip path: y against x (m) for every law, the desired path in grey,
// on equal axis scales so the path keeps its shape (uPlot's xy mode,
// mode 2). Drag a box to zoom (the errors are micrometres on a path of
// decimetres), double-click to see the whole path again.
import uPlot from "./uplot.js";
import { format_number } from "./format.js";

/** [lo, hi] of x and y widened so that one metre spans the same pixels on both axes. */
export function equal_aspect(x, y, width_px, height_px) {
  const sx = (x[1] - x[0]) / width_px;
  const sy = (y[1] - y[0]) / height_px;
  const s = Math.max(sx, sy) || 1e-3;
  const cx = (x[0] + x[1]) / 2;
  const cy = (y[0] + y[1]) / 2;
  return { x: [cx - (s * width_px) / 2, cx + (s * width_px) / 2], y: [cy - (s * height_px) / 2, cy + (s * height_px) / 2] };
}

function bounds(columns) {
  let lo = Infinity;
  let hi = -Infinity;
  for (const column of columns) for (const v of column) if (v !== null && Number.isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
  if (!Number.isFinite(lo)) return [0, 1];
  const pad = Math.max((hi - lo) * 0.05, 1e-4);
  return [lo - pad, hi + pad];
}

export class TipPathChart {
  /** @param {HTMLElement} figure the <figure> it draws in; options {colors: {live(label, i)}, is_hidden(key)} */
  constructor(figure, options) {
    this.figure_ = figure;
    this.options_ = options;
    this.run_ = null;
    this.plot_ = null;
    this.key_ = "";
    this.zoomed_ = false;
  }

  set_run(run) {
    this.run_ = run;
    this.draw();
  }

  draw() {
    if (!this.run_ || this.figure_.hidden) return;
    const labels = this.run_.labels();
    const key = JSON.stringify(labels.map((l, i) => [l, this.options_.colors.live(l, i), this.options_.is_hidden(l)]));
    if (key !== this.key_) this.rebuild_(labels, key);
    this.plot_.setData(this.data_(), !this.zoomed_);
  }

  /** Builds the chart again (it was hidden, or its laws changed) and draws. */
  redraw() {
    this.key_ = "";
    this.draw();
  }

  data_() {
    const data = [null];
    const first = this.run_.law(0);
    // The desired path, from the first law's samples (every law has the same reference).
    data.push([first?.columns.get("xd_m") ?? [], first?.columns.get("yd_m") ?? []]);
    for (let i = 0; i < this.run_.law_count(); ++i) {
      const law = this.run_.law(i);
      data.push([law.columns.get("x_m") ?? [], law.columns.get("y_m") ?? []]);
    }
    return data;
  }

  rebuild_(labels, key) {
    this.key_ = key;
    this.plot_?.destroy();
    const caption = this.figure_.querySelector("figcaption");
    this.figure_.replaceChildren(caption);
    const width = Math.max(260, this.figure_.clientWidth || 500);
    const height = Math.min(360, Math.round(width * 0.6));
    const range = (axis) => (u) => {
      if (this.zoomed_) return [u.scales[axis].min, u.scales[axis].max];
      const data = this.data_();
      const xs = data.slice(1).map((d) => d[0]);
      const ys = data.slice(1).map((d) => d[1]);
      const fit = equal_aspect(bounds(xs), bounds(ys), u.bbox.width || width, u.bbox.height || height);
      return fit[axis];
    };
    const series = [null, { label: "desired path", stroke: "#9a9a9a", width: 4, facets: [{ scale: "x", auto: true }, { scale: "y", auto: true }] }];
    labels.forEach((label, i) => series.push({ label, stroke: this.options_.colors.live(label, i), width: 1.5,
      show: !this.options_.is_hidden(label), facets: [{ scale: "x", auto: true }, { scale: "y", auto: true }] }));
    const fmt = (u, ticks) => ticks.map((v) => format_number(v, 4));
    this.plot_ = new uPlot({
      mode: 2, width, height, legend: { show: false },
      scales: { x: { time: false, range: range("x") }, y: { range: range("y") } },
      axes: [{ label: "x (m)", labelSize: 16, size: 34, values: fmt }, { label: "y (m)", labelSize: 16, size: 62, values: fmt }],
      series,
      cursor: { drag: { x: true, y: true, setScale: true }, points: { show: false } },
      hooks: { setSelect: [(u) => { if (u.select.width > 2) this.zoomed_ = true; }] },
    }, this.data_(), this.figure_);
    this.plot_.over.addEventListener("dblclick", () => {
      this.zoomed_ = false;
      this.plot_.setData(this.data_(), true);
    });
  }
}
