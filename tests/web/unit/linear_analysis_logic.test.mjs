// The non-DOM parts of the linear-analysis views: verdicts and margins in
// words, the pole plot's geometry, the Bode plot's interpolation, the map's
// colours, cells and ticks, and loading a map cell into the settings.
import { test } from "node:test";
import assert from "node:assert/strict";
import { dominant_states_text, format_complex, least_stable_pole, margins_cells, verdict } from "../../../web/js/analysis_format.js";
import { analysis_body, apply_setting, current_setting, law_map_parameters, map_axis } from "../../../web/js/analysis_request.js";
import { nice_step, pole_layout } from "../../../web/js/pole_plot.js";
import { phase_references, value_at_log } from "../../../web/js/bode_plot.js";
import { axis_fraction, axis_ticks, boundary_distance, cell_at, map_color } from "../../../web/js/stability_map_view.js";
import { ScenarioState } from "../../../web/js/scenario_state.js";

const pole = (z, s, stable, states = []) => ({ z, s, stable, frequency_Hz: Math.hypot(...s) / (2 * Math.PI), damping_ratio: -s[0] / Math.hypot(...s),
  dominant_states: states.map((state) => ({ state, share: 0.4 })) });
const rigid = { law: "Rigid", timing: "sampled", tick_s: 1e-4, stable: false, poles: [
  pole([-26.973, 0], [32948, 31416], false, ["held G2 (N m)", "held G1 (N m)"]),
  pole([0.9986, 0.0129], [-13.0, 128.8], true, ["qe2 (rad)"]),
  pole([0.9986, -0.0129], [-13.0, -128.8], true, ["qe2 (rad)"]),
] };
const continuous = { law: "MBC", timing: "continuous", stable: true, poles: [
  pole(null, [-246.9, 109.3], true), pole(null, [-246.9, -109.3], true), pole(null, [-1.5e6, 0], true),
] };

test("the verdict names the pole that decides and the states it lives in", () => {
  assert.equal(least_stable_pole(rigid), rigid.poles[0]);
  assert.deepEqual(verdict(rigid), { stable: false, text: "unstable: pole at z = -26.97 in the held torques" });
  const v = verdict(continuous);
  assert.equal(v.stable, true);
  assert.match(v.text, /^stable; least stable pole s = -246\.9 [+−] 109\.3j 1\/s/);
  assert.equal(dominant_states_text(pole([0, 0], [0, 0], true, ["q2 (rad)", "d^2 (rad)"])), "q2 and d^2");
  assert.equal(format_complex([0.5, 1e-20]), "0.5");
  assert.equal(format_complex([1, -2]), "1 − 2j");
});

test("margins print the server's numbers, a dash for null, and say when there are none", () => {
  const cells = margins_cells({ closed_loop_stable: true, gain_margin_dB: 4.8996, phase_crossover_Hz: 5000, phase_margin_deg: 72.852,
    gain_crossover_Hz: 0.9118, gain_crossovers_Hz: [0.9118], phase_crossovers_Hz: [6.1, 5000], disk_margin: 0.5496,
    disk_margin_Hz: 5000, disk_gain_margin_dB: 4.9, disk_phase_margin_deg: 30.73 });
  assert.equal(cells.gm, "4.9 dB at 5000 Hz");
  assert.equal(cells.pm, "72.9° at 0.912 Hz");
  assert.match(cells.disk, /^α 0\.55 \(±4\.9 dB, ±30\.7°\) at 5000 Hz$/);
  assert.equal(cells.note, "2 phase crossovers");
  assert.equal(margins_cells({ closed_loop_stable: true, gain_margin_dB: null, phase_margin_deg: null, disk_margin: null }).gm, "—");
  assert.equal(margins_cells({ closed_loop_stable: false }).note, "closed loop unstable: no margins");
});

test("the linear z-plane keeps the unit circle and sends far poles to the border; the log scale places all", () => {
  const linear = pole_layout([rigid]);
  assert.equal(linear.plane, "z");
  assert.equal(linear.points.length, 3);
  assert.equal(linear.off_scale, 1);
  const [x0, x1, y0, y1] = linear.window;
  assert.ok(x0 < -1 && x1 > 1 && y0 < -1 && y1 > 1);
  const far = linear.points.find((p) => p.off_scale);
  assert.ok(far.x >= x0 && far.x < -1, `off-scale pole at x = ${far.x}`);
  assert.equal(pole_layout([rigid], { include_all: true }).off_scale, 0);
  const log = pole_layout([rigid], { scale: "log" });
  assert.equal(log.off_scale, 0);
  const unit = log.rings.find((r) => r.value === 1);
  assert.ok(Math.hypot(log.points[0].x, log.points[0].y) > unit.r, "the unstable pole is not outside the unit ring");
  assert.ok(Math.hypot(log.points[1].x, log.points[1].y) < unit.r);
  assert.equal(pole_layout([rigid], { scale: "s-log" }).plane, "s");
});

test("the linear s-plane zooms to the poles under the cutoff", () => {
  const layout = pole_layout([continuous], { cutoff_Hz: 1000 });
  assert.equal(layout.plane, "s");
  assert.equal(layout.off_scale, 1);
  assert.ok(layout.window[0] > -1000 && layout.window[1] > 0, `window ${layout.window}`);
  assert.equal(nice_step(0.27), 0.2);
  assert.equal(nice_step(700), 500);
});

test("Bode helpers: log interpolation and the phase crossover lines", () => {
  assert.equal(value_at_log([1, 10, 100], [0, -20, -40], 10), -20);
  assert.ok(Math.abs(value_at_log([1, 100], [0, -40], 10) + 20) < 1e-12);
  assert.equal(value_at_log([1, 100], [0, -40], 1000), null);
  assert.deepEqual(phase_references(-600, 200), [-540, -180, 180]);
});

test("map colours: blue stable, red unstable, null for no solution; cells and the current mark", () => {
  assert.equal(boundary_distance(1, "sampled"), 0);
  assert.ok(boundary_distance(0.9, "sampled") < 0 && boundary_distance(2, "sampled") > 0);
  assert.ok(boundary_distance(-66, "continuous") < 0 && boundary_distance(null, "continuous") === null);
  const blue = map_color(-0.5, [1, 1]).match(/\d+/g).map(Number);
  const red = map_color(0.5, [1, 1]).match(/\d+/g).map(Number);
  assert.ok(blue[2] > blue[0] && red[0] > red[2]);
  assert.equal(map_color(null, 1), null);
  assert.deepEqual(cell_at(0, 0.999, 40, 40), [0, 0]);
  assert.deepEqual(cell_at(0.999, 0, 40, 40), [39, 39]);
  assert.equal(cell_at(1, 0.5, 40, 40), null);
  const axis = { from: 0.005, to: 0.2, log: true, values: Array.from({ length: 40 }, (_, k) => 0.005 * 40 ** (k / 39)) };
  assert.ok(Math.abs(axis_fraction(axis, 0.005) - 0.5 / 40) < 1e-12);
  assert.deepEqual(axis_ticks(axis), [0.005, 0.01, 0.02, 0.05, 0.1, 0.2]);
  assert.deepEqual(axis_ticks({ from: -20, to: 20, log: false }), [-20, -10, 0, 10, 20]);
});

test("map axes are checked before they are sent", () => {
  assert.deepEqual(map_axis("tr5_s", 0.005, 0.2, 40, true).axis, { parameter: "tr5_s", from: 0.005, to: 0.2, points: 40, log: true });
  assert.match(map_axis("tr5_s", 0.2, 0.005, 40, true).error, /must be above/);
  assert.match(map_axis("tr5_s", 0.005, 0.2, 201, false).error, /\[2, 200\]/);
  assert.match(map_axis("model_error_percent.damping", -20, 20, 40, true).error, /log axis/);
  assert.deepEqual(analysis_body({ name: "x" }, 2).frequency_response, { joints: [2], points: 400 });
});

test("a map cell loads as the map computed it: the law's own tr5 and model errors", () => {
  const state = new ScenarioState({ model_error_percent: { stiffness: 5 }, laws: [{ law: "mbc", label: "MBC", tr5_s: 0.0143 },
    { law: "rigid", label: "Rigid", tr5_s: 0.3846 }] });
  apply_setting(state, 0, "tr5_s", 0.02);
  apply_setting(state, 0, "model_error_percent.damping", -10);
  const laws = state.laws();
  assert.equal(laws[0].tr5_s, 0.02);
  assert.deepEqual(laws[0].model_error_percent, { inertia: 0, stiffness: 5, damping: -10, friction: 0 });
  assert.equal(laws[1].model_error_percent, undefined);
  assert.equal(current_setting(state, 0, "model_error_percent.damping"), -10);
  assert.equal(current_setting(state, 1, "model_error_percent.stiffness"), 5);
  apply_setting(state, 1, "gains.kp", 1000, { kp: [169, 169], kd: [26, 26] });
  assert.deepEqual(state.laws()[1].gains, { kp: [1000, 1000], kd: [26, 26] });
  assert.equal(current_setting(state, 1, "tr5_s"), null);
  apply_setting(state, 0, "timing.rate_Hz", 5000);
  assert.deepEqual(state.get("timing"), { mode: "sampled", rate_Hz: 5000 });
  apply_setting(state, 0, "plant.motor_inertia_kg_m2", 1e-3);
  assert.deepEqual(state.get("plant.motor_inertia_kg_m2"), [1e-3, 1e-3]);
});

test("a law's own parameters are map axes: offered from its registry entry, read and loaded by name", () => {
  const composite = { name: "composite", parameters: [{ name: "deflection_damping_ratio", unit: "", default: 1, min: 0, max: 1000 }] };
  const torque = { name: "torque_feedback", parameters: [{ name: "torque_gain", unit: "", default: 2, min: 0, max: 100 },
    { name: "torque_noise_N_m", unit: "N m", default: 0, min: 0, max: 100, noise: true }] };
  const own = law_map_parameters(composite);
  assert.deepEqual(own.map((p) => [p.parameter, p.range, p.default]), [["parameters.deflection_damping_ratio", [0, 10], 1]]);
  assert.deepEqual(law_map_parameters(torque).map((p) => p.parameter), ["parameters.torque_gain"], "a noise level is no axis");
  assert.deepEqual(law_map_parameters(null), []);
  assert.match(map_axis("parameters.deflection_damping_ratio", 0, 5, 20, false).error, /unknown setting/, "not without the law's list");
  assert.equal(map_axis("parameters.deflection_damping_ratio", 0, 5, 20, false, own).axis.parameter, "parameters.deflection_damping_ratio");
  const state = new ScenarioState({ laws: [{ law: "composite", label: "Composite", tr5_s: 0.05 }] });
  assert.equal(current_setting(state, 0, "parameters.deflection_damping_ratio", null, own), 1, "absent: the default");
  apply_setting(state, 0, "parameters.deflection_damping_ratio", 2.5);
  assert.deepEqual(state.laws()[0].parameters, { deflection_damping_ratio: 2.5 });
  assert.equal(current_setting(state, 0, "parameters.deflection_damping_ratio", null, own), 2.5);
});
