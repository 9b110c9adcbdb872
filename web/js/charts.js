// The time charts (uPlot): one chart per quantity, every law in its colour,
// a pinned reference run dashed behind. Each chart is created once per set
// of laws and fed with setData; the time axis spans the run from t = 0
// unless zoomed; zoom (drag: horizontal for time, vertical for the value,
// diagonal for both), pan (Shift + drag, or the wheel with Shift), wheel
// zoom and the linked cursor act on every chart at once, as in PlotJuggler.
// A zoom stays through new data (playback, a new preview) until reset.
// Error charts can show |e| on a log axis (uPlot distr 3), so the settling
// tail down to the 1 um band is visible. A law that diverged is drawn up to
// its divergence, where a marker says so.
import uPlot from "./uplot.js";
import { format_number } from "./format.js";
import { format_instant } from "./law_status.js";
import { chart_kinds, kPaperJoints } from "./joint_columns.js";
import { join_tables, lower_bound } from "./run_data.js";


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

/** [lo, hi] zoomed by `factor` (< 1 zooms in) about `at`. */
export function zoom_range([lo, hi], at, factor) {
  return [at - (at - lo) * factor, at + (hi - at) * factor];
}

/**
 * The series of one chart: {label, key, color, dash, run_index, law_index}
 * per drawn law, the live run's first, then the reference's.
 */
function series_plan(live, reference, colors) {
  const plan = [];
  if (live) live.labels().forEach((label, i) => plan.push({ label, key: label, color: colors.live(label, i), dash: null,
    source: "live", law: i }));
  if (reference) reference.run.labels().forEach((label, i) => plan.push({ label: `${label} (${reference.name})`,
    key: `ref:${label}`, color: colors.reference(label, i), dash: [6, 4], source: "reference", law: i }));
  return plan;
}

export class ChartBoard {
  /**
   * @param {HTMLElement} container where the charts go (a grid)
   * @param {object} options {colors: {live(label, i), reference(label, i)}, on_cursor(t_s | null), is_hidden(key)}
   */
  constructor(container, options) {
    this.container_ = container;
    this.options_ = options;
    this.log_ = true;
    this.band_m_ = 1e-6;
    this.duration_s_ = 2;
    this.live_ = null;          // RunData
    this.reference_ = null;     // {run: RunData, name}
    this.ends_ = [];            // per live law: {status, end_time_s} for the divergence marker
    // The charts offered for the robot's joints (joint_columns.js); `error` charts follow the
    // log switch, `band` ones draw the precision band.
    this.kinds_ = chart_kinds(kPaperJoints);
    this.shown_ = new Set(this.kinds_.filter((k) => k.shown).map((k) => k.id));
    this.x_range_ = null;       // [lo, hi] s when zoomed, null: the whole run
    this.y_ranges_ = new Map(); // chart id -> [lo, hi] when zoomed
    this.charts_ = [];          // {kind, plot, figure}
    this.plan_key_ = "";
    this.pending_ = false;
    this.active_chart_ = null;  // the chart the mouse went down on (a drag's selection is its own)
    this.draws_ = 0;            // redraws done (the benchmark counts them)
    this.resize_observer_ = new ResizeObserver(() => this.resize_());
    this.resize_observer_.observe(container);
  }

  /** The charts offered, in order: {id, quantity, title, unit, error, band, shown (by default)}. */
  kinds() {
    return this.kinds_;
  }

  /**
   * The robot's joint count: the charts offered become its joints' (e1..en,
   * torques, deflections). Shown charts stay shown; a joint's chart new to
   * the page is shown if its kind is by default. True when it changed.
   */
  set_joint_count(n, spatial = false) {
    const kinds = chart_kinds(n, spatial);
    if (kinds.length === this.kinds_.length && kinds.every((k, i) => k.id === this.kinds_[i].id)) return false;
    const known = new Set(this.kinds_.map((k) => k.id));
    this.shown_ = new Set(kinds.filter((k) => this.shown_.has(k.id) || (k.shown && !known.has(k.id))).map((k) => k.id));
    this.kinds_ = kinds;
    this.plan_key_ = "";
    this.request_draw();
    return true;
  }

  /** Which charts are shown (ids of kinds()). */
  set_shown(ids) {
    this.shown_ = new Set(ids);
    this.plan_key_ = "";
    this.request_draw();
  }

  shown() {
    return [...this.shown_];
  }

  set_log(log) {
    this.log_ = log;
    this.y_ranges_.clear();
    this.plan_key_ = "";
    this.request_draw();
  }

  /** The run's duration (s, the time axis) and precision band (m). */
  set_run_shape(duration_s, band_m) {
    this.duration_s_ = duration_s;
    this.band_m_ = band_m;
  }

  /** The live run (RunData) and, per law, {status, end_time_s}; redrawn at the next animation frame. */
  set_live(run, ends = []) {
    this.live_ = run;
    this.ends_ = ends;
    this.request_draw();
  }

  set_ends(ends) {
    this.ends_ = ends;
    this.request_draw();
  }

  /** Per live law, {status, end_time_s}, as last set. */
  ends() {
    return this.ends_;
  }

  /** A run drawn dashed behind the live one ({run, name}), or null. */
  set_reference(reference) {
    this.reference_ = reference;
    this.request_draw();
  }

  /** Shows or hides the series `key` (a label, or "ref:" + label) on every chart. */
  apply_visibility() {
    for (const chart of this.charts_) {
      chart.plan.forEach((s, i) => {
        const show = !this.options_.is_hidden(s.key);
        if (chart.plot.series[i + 1].show !== show) chart.plot.setSeries(i + 1, { show });
      });
    }
  }

  /** Back to the whole run and automatic value ranges on every chart. */
  reset_zoom() {
    this.x_range_ = null;
    this.y_ranges_.clear();
    this.draw_now();
  }

  /** Shows the time range [lo, hi] (s) on every chart. */
  set_x_range(range) {
    this.x_range_ = range;
    this.draw_now();
  }

  /** The time range shown (s). */
  x_range() {
    return this.x_range_ ?? [0, this.duration_s_];
  }

  request_draw() {
    if (this.pending_) return;
    this.pending_ = true;
    requestAnimationFrame(() => {
      // A draw_now since the request drew what it asked for.
      if (this.pending_) this.draw_now();
    });
  }

  /** Draws now (rebuilds the charts when the shown charts or the laws changed). */
  draw_now() {
    this.pending_ = false;
    const plan = series_plan(this.live_, this.reference_, this.options_.colors);
    const key = JSON.stringify([[...this.shown_], this.log_, plan.map((s) => [s.key, s.color])]);
    if (key !== this.plan_key_) this.rebuild_(plan, key);
    // The value axes fit the laws that did not diverge (when there are such): a diverged law's
    // values grow by decades and would squash the others; its trace leaves the chart at the top,
    // where its marker stays.
    const diverged = (s) => s.source === "live" && this.ends_[s.law]?.status === "diverged";
    const some_stable = plan.some((s) => !diverged(s));
    for (const chart of this.charts_) {
      chart.plan.forEach((s, i) => { chart.plot.series[i + 1].auto = !(some_stable && diverged(s)); });
      // In one batch, drawn before draw_now returns: uPlot otherwise draws in a microtask after it,
      // and the page's timings (and the benchmark's) would stop before the drawing.
      chart.plot.batch(() => {
        chart.plot.setData(this.data_for_(chart.kind), true);
        // A zoomed value axis is not an automatic one, so setData leaves it: set it again.
        const y = this.y_ranges_.get(chart.kind.id);
        if (y) chart.plot.setScale("y", { min: y[0], max: y[1] });
      });
    }
    this.draws_ += 1;
  }

  /** The uPlot instances with their titles, for the PNG export and the tests. */
  charts() {
    return this.charts_.map((c) => ({ id: c.kind.id, title: c.title, plot: c.plot, kind: c.kind, plan: c.plan,
      data: c.plot.data }));
  }

  /** uPlot options of one chart; `k` scales sizes (the PNG export draws at twice the size). */
  options_for(kind, plan, width, height, k = 1) {
    const log = this.log_ && kind.error;
    const font = `${12 * k}px system-ui, sans-serif`;
    const series = [{ label: "t (s)" }];
    for (const s of plan) {
      series.push({ label: s.label, stroke: s.source === "reference" ? `${s.color}99` : s.color, width: 1 * k,
        dash: s.dash ? s.dash.map((d) => d * k) : undefined, spanGaps: true, points: { show: false },
        show: !this.options_.is_hidden(s.key) });
    }
    return {
      width, height, series,
      legend: { show: false },
      scales: {
        x: { time: false, auto: false, range: () => this.x_range() },
        y: log
          ? { distr: 3, log: 10, auto: () => !this.y_ranges_.has(kind.id), range: (u, min, max) => this.y_ranges_.get(kind.id) ?? this.log_range_(min, max, kind.band) }
          : { auto: () => !this.y_ranges_.has(kind.id), range: (u, min, max) => this.y_ranges_.get(kind.id) ?? linear_range(min, max) },
      },
      axes: [
        { label: "t (s)", labelSize: 16 * k, size: 34 * k, font, labelFont: font, ticks: { size: 4 * k },
          values: (u, ticks) => ticks.map((v) => format_number(v, 3)) },
        { label: `${log ? "|e|" : kind.error ? "e" : ""} (${kind.unit})`.trim(), labelSize: 16 * k, size: 62 * k, font,
          labelFont: font, ticks: { size: 4 * k },
          splits: log ? (u, axis, min, max) => log_splits(min, max) : undefined,
          values: (u, ticks) => ticks.map((v) => (v === null ? "" : format_number(v, 2))) },
      ],
      cursor: {
        sync: { key: "flextune-time", setSeries: false },
        drag: { x: true, y: true, uni: 24, setScale: false },
        bind: { mousedown: (u, target, handler) => (event) => this.on_mousedown_(u, kind, event, handler) },
        points: { show: false },
      },
      hooks: {
        draw: [(u) => this.draw_marks_(u, kind, plan, k)],
        setSelect: [(u) => this.on_select_(u, kind)],
        setCursor: [(u) => this.on_cursor_(u)],
      },
    };
  }

  rebuild_(plan, key) {
    for (const c of this.charts_) c.plot.destroy();
    this.container_.replaceChildren();
    this.charts_ = [];
    this.plan_key_ = key;
    const width = this.width_();
    for (const kind of this.kinds_.filter((k) => this.shown_.has(k.id))) {
      const log = this.log_ && kind.error;
      const figure = document.createElement("figure");
      figure.className = "chart";
      figure.dataset.chart = kind.id;
      const caption = document.createElement("figcaption");
      const title = `${kind.title} (${log ? "|e|, " : ""}${kind.unit}${log ? ", log" : ""})`;
      caption.textContent = title;
      figure.append(caption);
      this.container_.append(figure);
      const plot = new uPlot(this.options_for(kind, plan, width, this.height_()), this.empty_data_(plan), figure);
      plot.over.addEventListener("mousedown", () => { this.active_chart_ = kind.id; });
      plot.over.addEventListener("wheel", (event) => this.on_wheel_(plot, kind, event), { passive: false });
      plot.over.addEventListener("dblclick", () => this.reset_zoom());
      plot.over.addEventListener("mouseleave", () => this.options_.on_cursor?.(null));
      this.charts_.push({ kind, plot, figure, plan, title });
    }
  }

  empty_data_(plan) {
    return [[], ...plan.map(() => [])];
  }

  data_for_(kind) {
    const log = this.log_ && kind.error;
    const tables = [];
    if (this.live_) {
      const j = this.live_.joined(kind.quantity);
      tables.push({ t: j.t, columns: j.columns.map((c) => chart_values(c, log)) });
    }
    if (this.reference_) {
      const j = this.reference_.run.joined(kind.quantity);
      tables.push({ t: j.t, columns: j.columns.map((c) => chart_values(c, log)) });
    }
    if (tables.length === 1) return [tables[0].t, ...tables[0].columns];
    const joined = join_tables(tables);
    return [joined.t, ...joined.columns];
  }

  /** Whole decades around the data; the Cartesian charts reach the band so it is always drawn. */
  log_range_(min, max, band) {
    let lo = Number.isFinite(min) && min > 0 ? min : 1e-9;
    let hi = Number.isFinite(max) && max > 0 ? max : 1e-3;
    if (band) {
      lo = Math.min(lo, this.band_m_ / 10);
      hi = Math.max(hi, this.band_m_ * 10);
    }
    lo = Math.max(lo, 1e-13);  // below this is round-off (the tip is ~0.5 m from the base)
    return uPlot.rangeLog(lo, Math.max(hi, lo * 10), 10, true);
  }

  on_mousedown_(u, kind, event, handler) {
    if (!event.shiftKey || event.button !== 0) return handler(event);
    // Shift + drag pans every chart in time and this one in value.
    event.preventDefault();
    const start = { x: event.clientX, y: event.clientY, xr: this.x_range(), yr: [u.scales.y.min, u.scales.y.max] };
    const log = u.scales.y.distr === 3;
    const move = (e) => {
      const dt = ((e.clientX - start.x) / u.bbox.width) * devicePixelRatio * (start.xr[1] - start.xr[0]);
      this.x_range_ = [start.xr[0] - dt, start.xr[1] - dt];
      const frac = ((e.clientY - start.y) / u.bbox.height) * devicePixelRatio;
      if (log) {
        const span = Math.log10(start.yr[1]) - Math.log10(start.yr[0]);
        const shift = 10 ** (frac * span);
        this.y_ranges_.set(kind.id, [start.yr[0] * shift, start.yr[1] * shift]);
      } else {
        const dy = frac * (start.yr[1] - start.yr[0]);
        this.y_ranges_.set(kind.id, [start.yr[0] + dy, start.yr[1] + dy]);
      }
      this.draw_now();
    };
    const up = () => {
      window.removeEventListener("mousemove", move);
      window.removeEventListener("mouseup", up);
    };
    window.addEventListener("mousemove", move);
    window.addEventListener("mouseup", up);
    return null;
  }

  on_wheel_(u, kind, event) {
    event.preventDefault();
    const factor = event.deltaY < 0 ? 0.8 : 1.25;
    const rect = u.over.getBoundingClientRect();
    if (event.shiftKey || event.altKey) {
      // The value axis of this chart.
      const at = u.posToVal(event.clientY - rect.top, "y");
      const log = u.scales.y.distr === 3;
      const range = [u.scales.y.min, u.scales.y.max];
      const zoomed = log
        ? zoom_range(range.map(Math.log10), Math.log10(at), factor).map((v) => 10 ** v)
        : zoom_range(range, at, factor);
      this.y_ranges_.set(kind.id, zoomed);
    } else {
      const at = u.posToVal(event.clientX - rect.left, "x");
      this.x_range_ = zoom_range(this.x_range(), at, factor);
    }
    this.draw_now();
  }

  /** A drag selection: time (every chart), value (this chart) or both. */
  on_select_(u, kind) {
    // The linked charts get the drag too (uPlot's cursor sync); only the chart dragged on decides.
    if (kind.id !== this.active_chart_) {
      if (u.select.width || u.select.height) u.setSelect({ left: 0, top: 0, width: 0, height: 0 }, false);
      return;
    }
    const { left, top, width, height } = u.select;
    if (width < 3 && height < 3) return;
    const full_w = u.bbox.width / devicePixelRatio;
    const full_h = u.bbox.height / devicePixelRatio;
    if (width >= 3 && width < full_w - 1) this.x_range_ = [u.posToVal(left, "x"), u.posToVal(left + width, "x")];
    if (height >= 3 && height < full_h - 1) {
      const a = u.posToVal(top + height, "y");
      const b = u.posToVal(top, "y");
      this.y_ranges_.set(kind.id, [Math.min(a, b), Math.max(a, b)]);
    }
    u.setSelect({ left: 0, top: 0, width: 0, height: 0 }, false);
    this.draw_now();
  }

  on_cursor_(u) {
    const left = u.cursor.left;
    const t = left === undefined || left < 0 ? null : u.posToVal(left, "x");
    this.options_.on_cursor?.(t);
  }

  /** The band, and the divergence markers. */
  draw_marks_(u, kind, plan, k) {
    const ctx = u.ctx;
    const px = devicePixelRatio;
    ctx.save();
    // uPlot leaves its axes' text alignment on the context.
    ctx.textAlign = "left";
    ctx.textBaseline = "alphabetic";
    if (kind.band) {
      const log = u.scales.y.distr === 3;
      const values = log ? [this.band_m_] : [this.band_m_, -this.band_m_];
      ctx.strokeStyle = "#6a3d9a";
      ctx.fillStyle = "#6a3d9a";
      ctx.lineWidth = 1.2 * px * k;
      ctx.font = `${11 * px * k}px sans-serif`;
      for (const v of values) {
        const y = u.valToPos(v, "y", true);
        if (!Number.isFinite(y) || y < u.bbox.top || y > u.bbox.top + u.bbox.height) continue;
        ctx.setLineDash([8 * px * k, 4 * px * k]);
        ctx.beginPath();
        ctx.moveTo(u.bbox.left, y);
        ctx.lineTo(u.bbox.left + u.bbox.width, y);
        ctx.stroke();
        ctx.setLineDash([]);
        const text = `${format_number(this.band_m_ * 1e6, 3)} µm band`;
        ctx.fillText(text, u.bbox.left + u.bbox.width - ctx.measureText(text).width - 6 * px, y - 4 * px);
      }
    }
    // A diverged law: a cross at its last value (at the top edge when its values left the range) and a line at the instant.
    let diverged_index = 0;
    plan.forEach((s, i) => {
      if (s.source !== "live" || !u.series[i + 1].show) return;
      const end = this.ends_[s.law];
      if (!end || end.status !== "diverged" || !Number.isFinite(end.end_time_s)) return;
      const x = u.valToPos(end.end_time_s, "x", true);
      if (!Number.isFinite(x) || x < u.bbox.left - 1 || x > u.bbox.left + u.bbox.width + 1) return;
      ctx.strokeStyle = s.color;
      ctx.fillStyle = s.color;
      ctx.lineWidth = 1.5 * px * k;
      ctx.setLineDash([3 * px * k, 3 * px * k]);
      ctx.beginPath();
      ctx.moveTo(x, u.bbox.top);
      ctx.lineTo(x, u.bbox.top + u.bbox.height);
      ctx.stroke();
      ctx.setLineDash([]);
      const values = u.data[i + 1];
      let y = null;
      for (let r = values.length - 1; r >= 0; --r) if (values[r] !== null && values[r] !== undefined) { y = values[r]; break; }
      const top = u.bbox.top + 6 * px;
      const ypos = y === null ? top : Math.min(Math.max(u.valToPos(y, "y", true), top), u.bbox.top + u.bbox.height);
      const size = 5 * px * k;
      ctx.lineWidth = 2.5 * px * k;
      ctx.beginPath();
      ctx.moveTo(x - size, ypos - size); ctx.lineTo(x + size, ypos + size);
      ctx.moveTo(x + size, ypos - size); ctx.lineTo(x - size, ypos + size);
      ctx.stroke();
      ctx.font = `bold ${11 * px * k}px sans-serif`;
      const text = `${s.label} diverged at ${format_instant(end.end_time_s)}`;
      const tx = Math.max(u.bbox.left + 4 * px, Math.min(x + 8 * px, u.bbox.left + u.bbox.width - ctx.measureText(text).width - 2 * px));
      // Along the bottom, clear of the band's label and of the traces' first peaks.
      ctx.fillText(text, tx, u.bbox.top + u.bbox.height - (6 + 13 * diverged_index) * px * k);
      diverged_index += 1;
    });
    ctx.restore();
  }

  /** The width of one chart: the grid's column (CSS: two columns, one on narrow screens). */
  width_() {
    const columns = getComputedStyle(this.container_).gridTemplateColumns.split(" ").length || 1;
    const gap = parseFloat(getComputedStyle(this.container_).columnGap) || 0;
    return Math.max(240, Math.floor((this.container_.clientWidth - gap * (columns - 1)) / columns));
  }

  height_() {
    return Number(getComputedStyle(this.container_).getPropertyValue("--chart-height")) || 200;
  }

  resize_() {
    const width = this.width_();
    const height = this.height_();
    for (const c of this.charts_) c.plot.setSize({ width, height });
  }
}

/** A linear range with 5 % margins; a flat or empty series gets a small symmetric range. */
export function linear_range(min, max) {
  if (!Number.isFinite(min) || !Number.isFinite(max)) return [-1, 1];
  if (max - min < 1e-300) {
    const pad = Math.abs(max) * 0.1 || 1e-9;
    return [min - pad, max + pad];
  }
  const pad = (max - min) * 0.05;
  return [min - pad, max + pad];
}

/** The value of column `name` of `law` (a RunData law) at the last sample at or before `t`, or null. */
export function value_at(law, name, t) {
  if (!law || law.t.length === 0 || t === null) return null;
  let i = lower_bound(law.t, t);
  if (i >= law.t.length || law.t[i] > t) i -= 1;
  if (i < 0) return null;
  // The nearer of the two neighbours.
  if (i + 1 < law.t.length && Math.abs(law.t[i + 1] - t) < Math.abs(t - law.t[i])) i += 1;
  const values = law.columns.get(name);
  return values ? values[i] : null;
}
