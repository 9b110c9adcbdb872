// The modal view: the natural frequencies (Hz) with the motors locked
// (paper eq. 4), one per joint, against joint 2's angle q2 (the others at
// 0), one GET /api/v1/modal per angle, with the robot's measured modes
// (paper Table 1) as points.
import uPlot from "./uplot.js";
import { get_modal, get_robot } from "./rest_api.js";
import { format_number } from "./format.js";

/** The q2 values (deg) from `from` to `to` by `step`, at most `max_count`. */
export function angle_grid(from, to, step, max_count = 73) {
  if (![from, to, step].every(Number.isFinite) || step <= 0 || to < from) return [];
  const count = Math.min(max_count, Math.floor((to - from) / step + 1e-9) + 1);
  return Array.from({ length: count }, (_, k) => from + k * step);
}

/** One index per mode of the answers (one mode per joint of the robot). */
function mode_indices(answers) {
  return Array.from({ length: answers[0]?.frequencies_Hz.length ?? 0 }, (_, i) => i);
}

/** Mode i's colour: Okabe and Ito's palette, the paper's two modes first as before. */
function mode_color(i) {
  return ["#0072b2", "#d55e00", "#009e73", "#cc79a7", "#e69f00", "#56b4e9", "#000000", "#999999"][i % 8];
}

export class ModalView {
  /** @param {object} e {from, to, step, run, status, chart, table} */
  constructor(e) {
    this.e_ = e;
    this.plot_ = null;
    e.run.addEventListener("click", () => this.run());
  }

  async run(robot = "scara-s600") {
    const read = (input) => Number(input.value);
    const grid = angle_grid(read(this.e_.from), read(this.e_.to), read(this.e_.step));
    if (grid.length === 0) {
      this.status_("q2 from, to and step must be numbers with step > 0 and to >= from", true);
      return;
    }
    this.status_(`Computing ${grid.length} angles…`);
    this.e_.run.disabled = true;
    try {
      const [answers, robot_file] = await Promise.all([
        Promise.all(grid.map((q2) => get_modal(q2, robot))),
        get_robot(robot),
      ]);
      this.draw_(answers, robot_file.measured_modes ?? []);
      this.fill_table_(answers, robot_file.measured_modes ?? []);
      this.status_(`${grid.length} angles of ${robot_file.name}; points: measured modes (paper Table 1).`);
    } catch (error) {
      this.status_(error.message, true);
    } finally {
      this.e_.run.disabled = false;
    }
  }

  draw_(answers, measured) {
    // The measured q2 values join the grid so their points line up on the x axis.
    const xs = [...new Set([...answers.map((a) => a.q2_deg), ...measured.map((m) => m.q2_deg)])].sort((a, b) => a - b);
    const at = (list, q2, f) => { const hit = list.find((item) => item.q2_deg === q2); return hit ? f(hit) : null; };
    const modes = mode_indices(answers);
    const measured_modes = modes.filter((i) => measured.some((m) => m.frequencies_Hz.length > i));
    const data = [
      xs,
      ...modes.map((i) => xs.map((q2) => at(answers, q2, (a) => a.frequencies_Hz[i]))),
      ...measured_modes.map((i) => xs.map((q2) => at(measured, q2, (m) => m.frequencies_Hz[i] ?? null))),
    ];
    const point = (color) => ({ show: true, size: 9, stroke: color, fill: "#fff", width: 2 });
    const options = {
      width: Math.max(320, Math.min(760, this.e_.chart.clientWidth || 640)),
      height: 280,
      scales: { x: { time: false } },
      axes: [{ label: "q2 (deg)" }, { label: "frequency (Hz)", size: 56 }],
      legend: { live: false },
      series: [
        { label: "q2 (deg)" },
        ...modes.map((i) => ({ label: `mode ${i + 1} (model)`, stroke: mode_color(i), width: 2, spanGaps: true,
          points: { show: false }, value: (u, v) => (v === null ? "–" : format_number(v, 4)) })),
        ...measured_modes.map((i) => ({ label: `mode ${i + 1} (measured)`, stroke: mode_color(i), width: 0,
          paths: () => null, points: point(mode_color(i)) })),
      ],
    };
    if (this.plot_) this.plot_.destroy();
    this.plot_ = new uPlot(options, data, this.e_.chart);
  }

  fill_table_(answers, measured) {
    const table = this.e_.table;
    table.replaceChildren();
    const modes = mode_indices(answers);
    const head = table.createTHead().insertRow();
    for (const h of ["q2 (deg)", ...modes.map((i) => `f${i + 1} (Hz)`), ...modes.map((i) => `f${i + 1} measured (Hz)`)]) {
      const th = document.createElement("th");
      th.scope = "col";
      th.textContent = h;
      head.append(th);
    }
    const body = table.createTBody();
    for (const m of measured) {
      const model = answers.find((a) => a.q2_deg === m.q2_deg);
      const row = body.insertRow();
      for (const v of [m.q2_deg, ...modes.map((i) => model?.frequencies_Hz[i]), ...modes.map((i) => m.frequencies_Hz[i])]) {
        row.insertCell().textContent = v === undefined ? "(not on the grid)" : format_number(v, 4);
      }
    }
    table.hidden = measured.length === 0;
  }

  status_(text, is_error = false) {
    this.e_.status.textContent = text;
    this.e_.status.classList.toggle("error", is_error);
  }
}
