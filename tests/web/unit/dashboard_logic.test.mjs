// The dashboard's non-DOM rules: sliders and number boxes, undo history,
// the preview's latest-wins queue, law statuses, what differs between two
// settings, the modelling line, and chart zoom arithmetic.
import { test } from "node:test";
import assert from "node:assert/strict";
import { SettingsHistory, history_key } from "../../../web/js/history.js";
import { PreviewRunner } from "../../../web/js/preview.js";
import { divergence_words, format_instant, law_status } from "../../../web/js/law_status.js";
import { law_differences, reference_label } from "../../../web/js/settings_diff.js";
import { modelling_line } from "../../../web/js/modelling_line.js";
import { parse_setting, slider_position, slider_value } from "../../../web/js/slider_field.js";
import { linear_range, value_at, zoom_range } from "../../../web/js/charts.js";
import { metric_difference, metric_text, kMetricColumns } from "../../../web/js/metrics_table.js";
import { equal_aspect } from "../../../web/js/tip_path_chart.js";

test("a log slider spans its range and maps back to its position", () => {
  assert.equal(slider_value(0, 0.002, 1, true), 0.002);
  assert.equal(slider_value(1000, 0.002, 1, true), 1);
  const p = slider_position(0.0143, 0.002, 1, true);
  assert.ok(Math.abs(slider_value(p, 0.002, 1, true) - 0.0143) / 0.0143 < 0.01);
  assert.equal(slider_position(1e-6, 0.002, 1, true), 0, "below the range: clamped");
  assert.equal(slider_value(500, -50, 50, false), 0);
});

test("a number box accepts only a complete value inside the limits, and says why not", () => {
  assert.deepEqual(parse_setting(" 0.02 ", [0.0001, 100], "t_r5% (s)"), { value: 0.02 });
  assert.match(parse_setting("0", [0.0001, 100], "t_r5% (s)").error, /t_r5% \(s\) = 0: must be in \[0.0001, 100\]/);
  assert.match(parse_setting("", [0, 1], "x").error, /a number is needed/);
  assert.match(parse_setting("0.0.2", [0, 1], "x").error, /not a number/);
  assert.match(parse_setting("-", [0, 1], "x").error, /not a number/);
});

test("the history merges a burst of one control into one step, and undoes and redoes", () => {
  let now = 0;
  const h = new SettingsHistory({ now: () => now, merge_ms: 800 });
  h.record("A", "tr5");
  now = 100; h.record("A1", "tr5");   // the same drag: merged
  now = 2000; h.record("B", "tr5");   // a pause: a new step
  now = 2100; h.record("C", "damping");
  assert.equal(h.undo("D"), "C");
  assert.equal(h.undo("C"), "B");
  assert.equal(h.undo("B"), "A");
  assert.equal(h.undo("A"), null);
  assert.equal(h.redo("A"), "B");
  h.record("B", "x");
  assert.equal(h.can_redo(), false, "a new change drops the redo steps");
});

test("a typed value is its own undo step after slider steps of the same control", () => {
  let now = 0;
  const h = new SettingsHistory({ now: () => now, merge_ms: 800 });
  h.record("A", history_key("zeta", "commit"));              // arrow-key steps of the slider
  now = 100; h.record("A1", history_key("zeta", "commit"));  // merged with the first
  now = 200; h.record("B", history_key("zeta", "typed"));    // typed 2.5 at once after: a new step
  now = 300; h.record("B1", history_key("zeta", "typed"));   // the rest of the typing: merged
  assert.equal(h.undo("C"), "B", "Ctrl+Z takes back the typed value only");
  assert.equal(h.undo("B"), "A");
  assert.equal(history_key(null, "typed"), null, "an edit without a key never merges");
});

test("the history keeps a bounded number of steps", () => {
  let now = 0;
  const h = new SettingsHistory({ now: () => now, limit: 3 });
  for (const s of ["a", "b", "c", "d", "e"]) { now += 1000; h.record(s, s); }
  assert.equal(h.undo("f"), "e");
  assert.equal(h.undo("e"), "d");
  assert.equal(h.undo("d"), "c");
  assert.equal(h.undo("c"), null);
});

test("with one request out at a time, the changes made meanwhile are folded into the next", async () => {
  const sent = [];
  const replies = [];
  let resolve_first;
  let clock = 0;
  const runner = new PreviewRunner((scenario) => {
    sent.push(scenario.v);
    return sent.length === 1 ? new Promise((r) => { resolve_first = r; }) : Promise.resolve({ v: scenario.v });
  }, { on_result: (result, info) => replies.push([result.v, info.requested_at.length]), on_error: () => {} }, () => clock, 1);
  runner.request({ v: 1 }, clock++);
  runner.request({ v: 2 }, clock++);
  runner.request({ v: 3 }, clock++);
  assert.deepEqual(sent, [1], "one in flight");
  resolve_first({ v: 1 });
  await new Promise((r) => setTimeout(r, 0));
  await new Promise((r) => setTimeout(r, 0));
  assert.deepEqual(sent, [1, 3], "the latest settings go next; 2 is never simulated");
  assert.deepEqual(replies, [[1, 1], [3, 2]], "the second reply answers both changes made while the first ran");
});

test("with two requests out, a reply older than the one shown is dropped and its changes count as answered", async () => {
  const resolvers = [];
  const replies = [];
  let clock = 0;
  const runner = new PreviewRunner((scenario) => new Promise((r) => resolvers.push(() => r({ v: scenario.v }))),
    { on_result: (result, info) => replies.push([result.v, info.requested_at]), on_error: () => {} }, () => clock, 2);
  runner.request({ v: 1 }, clock++);  // sent at 1
  runner.request({ v: 2 }, clock++);  // sent at 2
  runner.request({ v: 3 }, clock++);  // waits
  assert.equal(resolvers.length, 2, "two out at once");
  resolvers[1]();                     // the newer reply first
  await new Promise((r) => setTimeout(r, 0));
  await new Promise((r) => setTimeout(r, 0));
  assert.deepEqual(replies, [[2, [0, 1]]], "the reply to 2 answers the changes at 0 and 1");
  assert.equal(resolvers.length, 3, "3 went out when a place was free");
  resolvers[0]();                     // the older reply: dropped
  resolvers[2]();
  await new Promise((r) => setTimeout(r, 0));
  await new Promise((r) => setTimeout(r, 0));
  assert.deepEqual(replies, [[2, [0, 1]], [3, [2]]]);
  assert.equal(runner.busy(), false);
});

test("a cancelled preview's reply is dropped", async () => {
  const replies = [];
  const runner = new PreviewRunner(async (s) => s, { on_result: (r) => replies.push(r), on_error: () => {} }, () => 0, 1);
  runner.request({ v: 1 });
  runner.cancel();
  await new Promise((r) => setTimeout(r, 0));
  assert.deepEqual(replies, []);
});

test("law statuses: settled with its time, not settled, diverged with the reason in words", () => {
  const settled = law_status({ status: "ok", metrics: { time_to_goal_precision_s: 0.8153, final_tip_error_m: 1e-12 } }, 2);
  assert.equal(settled.state, "settled");
  assert.equal(settled.text, "settled at 0.8153 s");
  const moving = law_status({ status: "ok", metrics: { time_to_goal_precision_s: null, final_tip_error_m: 5.4e-6 } }, 2);
  assert.equal(moving.state, "moving");
  assert.equal(moving.text, "not settled by 2 s");
  assert.match(moving.detail, /5\.4 µm/);
  const diverged = law_status({ status: "diverged", end_time_s: 0.000927, diverged_reason: "CVODE: CV_TOO_MUCH_WORK mxstep",
    divergence: { kind: "unstable", summary: "Unstable: the tip error grew 1000-fold." }, metrics: {} }, 2);
  assert.equal(diverged.text, "diverged at 0.927 ms");
  // A frame before its law's end time is known says no "at –".
  assert.equal(law_status({ status: "diverged" }, 2).text, "diverged");
  assert.equal(diverged.detail, "Unstable: the tip error grew 1000-fold.");
  assert.match(diverged.technical, /CV_TOO_MUCH_WORK/);
  assert.equal(law_status({ status: "running" }, 2).state, "running");
  assert.match(divergence_words({ diverged_reason: "wall-clock budget of 1 s exceeded" }), /budget/);
  assert.equal(format_instant(1.3284), "1.328 s");
});

test("a diverged law's metrics are never shown as numbers, and differences are signed", () => {
  const time = kMetricColumns.find((c) => c.name === "time to 1 µm");
  const ex = kMetricColumns.find((c) => c.name === "max |ex|");
  const diverged = { status: "diverged", metrics: { max_abs_ex_m: 0, time_to_goal_precision_s: 0 } };
  assert.equal(metric_text(diverged, ex), "–");
  assert.equal(metric_text(diverged, time), "–");
  assert.equal(metric_text({ status: "ok", metrics: { time_to_goal_precision_s: null } }, time), "never");
  const a = { status: "ok", metrics: { max_abs_ex_m: 0.002 } };
  const b = { status: "ok", metrics: { max_abs_ex_m: 0.0015 } };
  assert.equal(metric_difference(a, b, ex), "+0.5");
  assert.equal(metric_difference(b, a, ex), "−0.5");
  assert.equal(metric_difference(a, diverged, ex), "");
});

test("a pinned run is named by what differs from the current settings", () => {
  const base = { timing: { mode: "continuous" }, laws: [{ law: "mbc", label: "MBC", tr5_s: 0.0143 }] };
  const damped = { ...structuredClone(base), model_error_percent: { damping: -10 } };
  assert.equal(reference_label(damped, base, "MBC"), "MBC, damping −10 %");
  assert.equal(reference_label(base, base, "MBC"), "MBC, same settings");
  const own = structuredClone(base);
  own.laws[0].model_error_percent = { stiffness: 5 };
  assert.deepEqual(law_differences(own, base, "MBC"), ["stiffness +5 %"]);
  const sampled = { ...structuredClone(base), timing: { mode: "sampled", rate_Hz: 1000, delay_samples: 1 } };
  sampled.laws[0].tr5_s = 0.02;
  assert.deepEqual(law_differences(sampled, base, "MBC"), ["t_r5% 0.02 s", "sampled 1 kHz, delay 1"]);
  // A law's own parameters, its shaper and its notch are named too (the reference's values).
  const composite = { laws: [{ law: "composite", label: "C", tr5_s: 0.05 }] };
  const tuned = { laws: [{ ...composite.laws[0], parameters: { deflection_damping_ratio: 2.5 },
    input_shaper: { type: "zvd", pose: "goal" }, notch: { frequency_Hz: [22.83, 62.23], depth_dB: -20, width: 0.3 } }] };
  assert.deepEqual(law_differences(tuned, composite, "C"),
    ["deflection damping ratio 2.5", "ZVD shaper tuned at the goal", "notch 22.8 / 62.2 Hz, −20 dB, width 0.3"]);
  assert.deepEqual(law_differences(composite, tuned, "C"), ["deflection damping ratio default", "no shaper", "no notch"]);
  assert.deepEqual(law_differences(tuned, structuredClone(tuned), "C"), []);
  const scheduled = structuredClone(tuned);
  scheduled.laws[0].input_shaper.pose = "scheduled";
  assert.deepEqual(law_differences(scheduled, tuned, "C"), ["ZVD shaper scheduled along the move"]);
});

test("the modelling line names timing, motor inertia, friction and model errors", () => {
  assert.equal(modelling_line({ timing: { mode: "sampled", rate_Hz: 10000 }, plant: { motor_inertia_kg_m2: [0, 0], dry_friction: false }, laws: [] }),
    "sampled at 10 kHz (zero-order hold, no delay), no motor inertia (paper eq. 3), no dry friction, exact controller model");
  assert.equal(modelling_line({ timing: { mode: "continuous" }, model_error_percent: { damping: -10 }, laws: [] }),
    "continuous-time control, no motor inertia (paper eq. 3), dry friction, model errors damping -10 %");
});

test("zoom and range arithmetic of the charts", () => {
  assert.deepEqual(zoom_range([0, 2], 1, 0.5), [0.5, 1.5]);
  assert.deepEqual(linear_range(0, 10), [-0.5, 10.5]);
  const [lo, hi] = linear_range(3, 3);
  assert.ok(lo < 3 && hi > 3, "a flat series gets a range around it");
  const law = { t: [0, 0.1, 0.2], columns: new Map([["e1_rad", [1, 2, 3]]]) };
  assert.equal(value_at(law, "e1_rad", 0.14), 2);
  assert.equal(value_at(law, "e1_rad", 0.16), 3);
  assert.equal(value_at(law, "e1_rad", 5), 3);
  assert.equal(value_at(law, "e1_rad", null), null);
  const fit = equal_aspect([0, 1], [0, 0.1], 400, 200);
  assert.ok(Math.abs((fit.x[1] - fit.x[0]) / 400 - (fit.y[1] - fit.y[0]) / 200) < 1e-12, "equal metres per pixel");
});

test("a sampled scenario's laws are simulated in two requests sent together, and put back in order", async () => {
  const { simulate_laws_in_parallel } = await import("../../../web/js/preview.js");
  let in_flight = 0;
  let most = 0;
  const post = async (scenario) => {
    in_flight += 1;
    most = Math.max(most, in_flight);
    await new Promise((r) => setTimeout(r, 5));
    in_flight -= 1;
    sizes.push(scenario.laws.length);
    return { move_duration_s: 0.82, laws: scenario.laws.map((l) => ({ label: l.label, status: "ok" })) };
  };
  const sizes = [];
  const scenario = { duration_s: 2, laws: ["A", "B", "C", "D", "E"].map((label) => ({ law: "mbc", label, tr5_s: 0.1 })) };
  const result = await simulate_laws_in_parallel(scenario, 600, null, post);
  assert.deepEqual(result.laws.map((l) => l.label), ["A", "B", "C", "D", "E"]);
  assert.equal(result.move_duration_s, 0.82);
  assert.equal(most, 2);
  assert.deepEqual(sizes.sort(), [2, 3]);
  sizes.length = 0;
  await simulate_laws_in_parallel({ ...scenario, timing: { mode: "continuous" } }, 600, null, post);
  assert.deepEqual(sizes, [5], "continuous laws take milliseconds: one request");
});

test("a problem of one law's request names the law by its place in the scenario", async () => {
  const { simulate_laws_in_parallel } = await import("../../../web/js/preview.js");
  const { ApiError } = await import("../../../web/js/rest_api.js");
  const scenario = { laws: ["A", "B", "C"].map((label) => ({ law: "mbc", label, tr5_s: 0.1 })) };
  const post_two = async (s) => {
    if (s.laws.some((l) => l.label === "C")) {
      throw new ApiError(422, { title: "invalid", errors: [{ field: "laws[0].tr5_s", value: "-1", limit: "must be in [0.0001, 100]" }] });
    }
    return { laws: s.laws };
  };
  await assert.rejects(simulate_laws_in_parallel(scenario, 600, null, post_two), (error) => {
    assert.equal(error.problem.errors[0].field, "laws[2].tr5_s");
    assert.match(error.message, /laws\[2\]\.tr5_s = -1: must be in/);
    return true;
  });
});
