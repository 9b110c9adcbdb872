// The non-DOM parts of the shapers' robustness view (web/js/shaper_robustness.js).
import { test } from "node:test";
import assert from "node:assert/strict";
import { frequency_error_percent, has_shaper, robustness_data, shaper_settings_key, shaper_summary }
  from "../../../web/js/shaper_robustness.js";

const mode = (f, plant_f, ratio, plant_v, vibration) => ({ design: { frequency_Hz: f, damping_ratio: 0.02 },
  plant: { frequency_Hz: plant_f, damping_ratio: 0.02 }, plant_frequency_ratio: ratio, plant_vibration: plant_v, vibration });

test("has_shaper: some law's input_shaper other than none", () => {
  assert.equal(has_shaper({ laws: [{ law: "mbc" }] }), false);
  assert.equal(has_shaper({ laws: [{ law: "mbc", input_shaper: { type: "none" } }] }), false);
  assert.equal(has_shaper({ laws: [{ law: "mbc" }, { law: "rigid", input_shaper: { type: "zv" } }] }), true);
  assert.equal(has_shaper({}), false);
});

test("the settings key follows what a shaper depends on, not the gains", () => {
  const s = { robot: "scara-s600", move: { start: [0, 0] }, laws: [{ law: "mbc", tr5_s: 0.01, input_shaper: { type: "zv" } }] };
  const key = shaper_settings_key(s);
  assert.equal(shaper_settings_key({ ...s, laws: [{ ...s.laws[0], tr5_s: 0.02 }] }), key, "t_r5% changes no shaper");
  assert.notEqual(shaper_settings_key({ ...s, model_error_percent: { stiffness: 10 } }), key);
  assert.notEqual(shaper_settings_key({ ...s, move: { start: [0, 1] } }), key);
  assert.notEqual(shaper_settings_key({ ...s, laws: [{ ...s.laws[0], input_shaper: { type: "zvd" } }] }), key);
  assert.notEqual(shaper_settings_key({ ...s, laws: [{ ...s.laws[0], model_error_percent: { inertia: 12 } }] }), key);
});

test("robustness_data: V in % over the errors, the plant's markers merged in", () => {
  const ratios = [0.9, 1, 1.1];
  const law = { mode_reports: [mode(20, 19, 0.95, 0.2, [0.3, 0, 0.3]), mode(80, 80, 1, 0, [0.5, 0, null])] };
  const [xs, v1, v2, p1, p2] = robustness_data(ratios, law);
  assert.deepEqual(xs.map((x) => Math.round(x * 1e9) / 1e9), [-10, -5, 0, 10]);
  assert.deepEqual(v1, [30, null, 0, 30]);
  assert.deepEqual(v2, [50, null, 0, null]);
  assert.deepEqual(p1, [null, 20, null, null]);
  assert.deepEqual(p2, [null, null, 0, null], "a plant on the grid marks its grid point");
  assert.ok(Math.abs(frequency_error_percent(1 / Math.sqrt(1.1)) - -4.653) < 1e-3);
});

test("shaper_summary: the delay in ms and each mode's error and V", () => {
  const law = { delay_s: 0.0244321, impulses: [{}, {}, {}, {}],
    mode_reports: [mode(21.02, 20.04, 0.9534, 0.123, []), mode(82.37, 78.53, 0.9534, null, [])] };
  const text = shaper_summary(law);
  assert.equal(text.delay, "Delay 24.43 ms (4 impulses)");
  assert.match(text.modes, /21\.02 and 82\.37 Hz/);
  assert.match(text.modes, /20\.04 and 78\.53 Hz/);
  assert.match(text.modes, /-4\.66 % and -4\.66 %/);
  assert.match(text.modes, /V there 12\.30 % and –/);
  const exact = shaper_summary({ ...law, mode_reports: [mode(20, 20, 1, 3e-17, []), mode(80, 80, 1, 0, [])] });
  assert.match(exact.modes, /frequency error 0\.00 % and 0\.00 %, V there 0\.00 % and 0\.00 %/, "no 3e-15 %");
});

test("a one-joint arm's report has one mode: one curve, one marker, one mode in the text", () => {
  const law = { delay_s: 0.01, impulses: [{}, {}], mode_reports: [mode(30, 29, 0.9667, 0.05, [0.4, 0, 0.4])] };
  const series = robustness_data([0.9, 1, 1.1], law);
  assert.equal(series.length, 3, "x, the mode's V, its plant marker");
  const text = shaper_summary(law);
  assert.match(text.modes, /^Tuned on 30 Hz \(the law's model\); the plant has 29 Hz: frequency error -3\.33 %, V there 5\.00 %\.$/);
});
