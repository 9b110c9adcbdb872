// Under each law box's "Input shaper" select (issue 16 point 2): the delay
// the shaper adds and a small chart of its residual vibration V (Singer and
// Seering; % of an unshaped step's) against the frequency error (%) for mode
// 1 and mode 2, with a marker where the true plant is: the model errors
// (stiffness, inertia) set that error. What POST /api/v1/shapers answers for
// the page's settings, requested like the linear analysis: at most one
// request out, the latest settings winning (PreviewRunner), so a dragged
// slider never waits on it nor queues a backlog; settings that change
// nothing the shapers depend on send nothing.
import uPlot from "./uplot.js";
import { format_number } from "./format.js";
import { PreviewRunner } from "./preview.js";

const kModeColors = ["#0072b2", "#d55e00"];  // mode 1, mode 2, as in the modal view

/** True when some law of `scenario` has an input shaper. */
export function has_shaper(scenario) {
  return (scenario.laws ?? []).some((law) => law.input_shaper && law.input_shaper.type !== "none");
}

/**
 * The parts of `scenario` a shaper's report depends on (the robot, the
 * plant, the move's start, the model errors, each law's kind, label, own
 * errors, coupling distance and shaper), as text: equal texts, equal reports.
 */
export function shaper_settings_key(scenario) {
  return JSON.stringify([scenario.name, scenario.robot, scenario.plant, scenario.move, scenario.model_error_percent,
    (scenario.laws ?? []).map((l) => [l.law, l.label, l.model_error_percent, l.model_coupling_com_distance_m, l.input_shaper])]);
}

/** Frequency error (%) of a ratio actual / design. */
export function frequency_error_percent(ratio) {
  return (ratio - 1) * 100;
}

/**
 * uPlot data of one law's report: x the frequency errors (%) of the server's
 * grid with the plant's errors merged in, then V (%) of mode 1 and mode 2
 * (null at a plant-only x), then the plant's marker of each mode (null
 * everywhere but at its error).
 */
export function robustness_data(ratios, law) {
  const grid = ratios.map(frequency_error_percent);
  const markers = law.mode_reports.map((m) => ({ x: m.plant_frequency_ratio === null ? null : frequency_error_percent(m.plant_frequency_ratio),
    v: m.plant_vibration === null ? null : m.plant_vibration * 100 }));
  const xs = [...new Set([...grid, ...markers.filter((m) => m.x !== null).map((m) => m.x)])].sort((a, b) => a - b);
  const curve = (m) => {
    const at = new Map(grid.map((x, k) => [x, m.vibration[k] === null ? null : m.vibration[k] * 100]));
    return xs.map((x) => (at.has(x) ? at.get(x) : null));
  };
  return [xs, ...law.mode_reports.map(curve), ...markers.map((m) => xs.map((x) => (x === m.x ? m.v : null)))];
}

/** The text above the chart: the delay, and the modes of the design and of the plant. */
export function shaper_summary(law) {
  const modes = law.mode_reports;  // two, or the one mode of a one-joint arm
  // Fixed decimals: a V of 1e-15 % (an exact model) reads 0.00 %, not 1e-15.
  const fixed = (x) => (Math.abs(x) < 0.005 ? 0 : x).toFixed(2);  // no "-0.00"
  const pct = (v) => (v === null ? "–" : `${fixed(v * 100)} %`);
  const error = (m) => (m.plant_frequency_ratio === null ? "–" : `${fixed(frequency_error_percent(m.plant_frequency_ratio))} %`);
  const hz = (mode) => format_number(mode.frequency_Hz, 4);
  const each = (text) => modes.map(text).join(" and ");
  return {
    delay: `Delay ${format_number(law.delay_s * 1e3, 4)} ms (${law.impulses.length} impulses)`,
    modes: `Tuned on ${each((m) => hz(m.design))} Hz (the law's model); the plant has ${each((m) => hz(m.plant))} ` +
      `Hz: frequency error ${each(error)}, V there ${each((m) => pct(m.plant_vibration))}.`,
  };
}

export class ShaperRobustnessView {
  /**
   * @param {(scenario) => Promise<object>} post the REST call (rest_api.js post_shapers)
   * @param {(i: number) => HTMLElement | null} container law i's place under its shaper select
   * @param {() => number} law_count the laws on the page
   */
  constructor(post, container, law_count) {
    this.container_ = container;
    this.law_count_ = law_count;
    this.result_ = null;      // the last report shown
    this.shown_key_ = null;   // the settings it answers
    this.plots_ = new Map();  // law index -> uPlot
    this.drawn_ = new Map();  // law index -> {delay, modes}
    this.boxes_ = [];         // the places drawn into, by law index
    this.requests_ = 0;
    this.runner_ = new PreviewRunner((scenario) => post(scenario), {
      on_result: (result, info) => this.show_(result, shaper_settings_key(info.scenario)),
      on_error: (error, info) => this.show_error_(error, info.scenario),
    }, undefined, 1);
  }

  /** The page's settings changed (or its law boxes were built again): ask for the shapers' reports. */
  request(scenario) {
    if (!has_shaper(scenario)) {
      this.runner_.cancel();
      this.show_({ laws: [], frequency_ratios: [] }, shaper_settings_key(scenario));
      return;
    }
    const key = shaper_settings_key(scenario);
    if (key === this.shown_key_ && !this.runner_.busy()) {
      // The same reports (a t_r5% dragged): drawn again only into law boxes built since.
      if (this.boxes_rebuilt_()) this.draw_all_();
      return;
    }
    this.requests_ += 1;
    this.runner_.request(scenario);
  }

  /** For the tests: the last report, what each law box shows, and how many requests went out. */
  state() {
    return { result: this.result_, requests: this.requests_,
      drawn: Object.fromEntries([...this.drawn_].map(([i, d]) => [i, { ...d, data: this.plots_.get(i)?.data.map((s) => [...s]) ?? null }])) };
  }

  show_(result, key) {
    this.result_ = result;
    this.shown_key_ = key;
    this.draw_all_();
  }

  /** A refused request: each shaped law's place says why (the page's error box has the details too). */
  show_error_(error, scenario) {
    this.result_ = null;
    this.shown_key_ = null;  // asked again with the next change
    this.drawn_.clear();
    for (let i = 0; i < this.law_count_(); ++i) {
      const box = this.container_(i);
      if (!box) continue;
      this.clear_(i, box);
      const shaper = scenario.laws?.[i]?.input_shaper;
      box.hidden = !shaper || shaper.type === "none";
      if (box.hidden) continue;
      box.append(Object.assign(document.createElement("p"), { className: "note error", textContent: `Shaper report: ${error.message}` }));
    }
  }

  boxes_rebuilt_() {
    const count = this.law_count_();
    if (count !== this.boxes_.length) return true;
    for (let i = 0; i < count; ++i) if (this.container_(i) !== this.boxes_[i]) return true;
    return false;
  }

  draw_all_() {
    const by_index = new Map((this.result_?.laws ?? []).map((law) => [law.index, law]));
    this.drawn_.clear();
    this.boxes_ = [];
    for (let i = 0; i < this.law_count_(); ++i) {
      const box = this.container_(i);
      this.boxes_.push(box);
      if (!box) continue;
      this.clear_(i, box);
      const law = by_index.get(i);
      box.hidden = !law;
      if (law) this.draw_(i, box, law);
    }
  }

  clear_(i, box) {
    this.plots_.get(i)?.destroy();
    this.plots_.delete(i);
    box.replaceChildren();
  }

  draw_(i, box, law) {
    const summary = shaper_summary(law);
    const text = (cls, content) => Object.assign(document.createElement("p"), { className: cls, textContent: content });
    const chart = document.createElement("div");
    chart.className = "shaper-chart";
    const key = (color, mark, label) => Object.assign(document.createElement("span"), { className: "shaper-key",
      textContent: `${mark} ${label}`, style: `color:${color}` });
    const legend = document.createElement("p");
    legend.className = "shaper-legend";
    const modes = law.mode_reports.map((_, m) => m);
    legend.append(...modes.map((m) => key(kModeColors[m], "\u2014", `mode ${m + 1}`)),
      key("inherit", "\u25cb", "the plant (where the model errors put it)"));
    box.append(text("shaper-delay", summary.delay), chart, legend, text("shaper-modes", summary.modes));
    const data = robustness_data(this.result_.frequency_ratios, law);
    const v = (u, value) => (value === null ? "–" : `${format_number(value, 3)} %`);
    const marker = (color) => ({ show: true, size: 9, stroke: color, fill: "#fff", width: 2 });
    const plot = new uPlot({
      width: Math.max(220, Math.min(420, box.clientWidth || 280)),
      height: 150,
      // V from 0 to the next 10 % above the largest drawn (at most 100 %): the low values stay readable.
      scales: { x: { time: false }, y: { range: (u, lo, hi) => [0, Math.min(100, Math.max(10, Math.ceil((hi ?? 0) / 10) * 10))] } },
      axes: [{ label: "frequency error (%)", size: 34, labelSize: 16 }, { label: "V (%)", size: 40, labelSize: 16 }],
      legend: { show: false },
      cursor: { show: false },
      series: [
        { label: "error (%)" },
        // As robustness_data: each mode's curve, then each mode's plant marker.
        ...modes.map((m) => ({ label: `mode ${m + 1}`, stroke: kModeColors[m], width: 1.5, spanGaps: true, points: { show: false },
          value: v })),
        ...modes.map((m) => ({ label: `plant ${m + 1}`, stroke: kModeColors[m], width: 0, paths: () => null,
          points: marker(kModeColors[m]), value: v })),
      ],
    }, data, chart);
    this.plots_.set(i, plot);
    this.drawn_.set(i, { delay: summary.delay, modes: summary.modes });
  }
}
