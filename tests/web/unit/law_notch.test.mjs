// A law's notch filter on the page (web/js/law_notch_field.js's rules,
// ScenarioState.set_law_notch, the open limits of slider_field.js's
// parse_setting): on or off, the start pose's q2, the default centres from
// the modal answer, the limits of the scenario format.
import { test } from "node:test";
import assert from "node:assert/strict";
import { forward_kinematics } from "../../../web/js/kinematics.js";
import { default_notch, kNotchLimits, modes_hint, notch_is_on, start_modes_Hz, start_q2_deg }
  from "../../../web/js/law_notch_field.js";
import { apply_merge_patch } from "../../../web/js/merge_patch.js";
import { ScenarioState } from "../../../web/js/scenario_state.js";
import { parse_setting } from "../../../web/js/slider_field.js";

const kLengths = [0.324489, 0.275019];  // presets/robots/scara-s600.json (m)

test("a notch is on when a joint has a centre above 0", () => {
  assert.equal(notch_is_on(undefined), false);
  assert.equal(notch_is_on({ frequency_Hz: [0, 0], depth_dB: -20, width: 0.5 }), false, "the server's [0, 0]: none");
  assert.equal(notch_is_on({ frequency_Hz: [0, 62.2] }), true);
  assert.equal(notch_is_on({ frequency_Hz: [22.8, 0] }), true);
});

test("the start pose's q2: the joint start's, or the inverse kinematics of a Cartesian start on its elbow", () => {
  assert.equal(start_q2_deg({ space: "joint", start: [Math.PI / 2, -Math.PI / 2] }, kLengths), -90);
  assert.equal(start_q2_deg({ start: [0, 1] }, kLengths), 180 / Math.PI, "joint space is the default");
  const q = [0.4, -1.1];
  const tip = forward_kinematics(q, kLengths);
  assert.ok(Math.abs(start_q2_deg({ space: "cartesian", start: tip, elbow: "negative" }, kLengths) - (-1.1 * 180 / Math.PI)) < 1e-9);
  assert.ok(Math.abs(start_q2_deg({ space: "cartesian", start: tip, elbow: "positive" }, kLengths) - (1.1 * 180 / Math.PI)) < 1e-9);
  assert.equal(start_q2_deg({ space: "cartesian", start: [1, 1] }, kLengths), null, "out of reach");
  assert.equal(start_q2_deg({}, kLengths), null);
});

test("the default notch: the modes to 4 digits, the server's depth and width", () => {
  assert.deepEqual(default_notch([22.8306, 62.2271]), { frequency_Hz: [22.83, 62.23], depth_dB: -20, width: 0.5 });
});

test("the modes at the start pose come from the modal answer for the scenario's robot", async () => {
  const asked = [];
  const get_modal = async (q2_deg, robot) => {
    asked.push([q2_deg, robot]);
    return { q2_deg, frequencies_Hz: [22.83, 62.23] };
  };
  const scenario = { robot: "scara-s600", move: { space: "joint", start: [1.5707963267948966, -1.5707963267948966] } };
  const modes = await start_modes_Hz(scenario, kLengths, get_modal);
  assert.deepEqual(asked, [[-90, "scara-s600"]]);
  assert.deepEqual(modes, { q2_deg: -90, frequencies_Hz: [22.83, 62.23] });
  assert.match(modes_hint(modes), /q2 = -90°.*22\.83 and 62\.23 Hz/);
  await assert.rejects(start_modes_Hz({ ...scenario, robot: { id: "x" } }, kLengths, get_modal), /inline/);
  await assert.rejects(start_modes_Hz({ robot: "scara-s600", move: { space: "cartesian", start: [2, 0] } }, kLengths, get_modal),
    /out of reach/);
  assert.equal(asked.length, 1, "no request without a pose and a robot id");
  assert.match(modes_hint({ error: "server down" }), /could not be read \(server down\)/);
});

test("on an arm of other than two links the modes are asked at the whole joint start pose", async () => {
  const asked = [];
  const get_modal = async (angle, robot) => {
    asked.push([angle, robot]);
    return { pose_deg: angle, frequencies_Hz: [20.5, 80.25, 310] };
  };
  const scenario = { robot: "three-link", move: { space: "joint", start: [0, Math.PI / 6, -Math.PI / 4] } };
  const modes = await start_modes_Hz(scenario, [0.32, 0.28, 0.12], get_modal);
  assert.deepEqual(asked, [[[0, 30, -45], "three-link"]]);
  assert.deepEqual(modes, { pose_deg: [0, 30, -45], frequencies_Hz: [20.5, 80.25, 310] });
  assert.match(modes_hint(modes), /q = 0, 30, -45°, motors locked\): 20\.5, 80\.25 and 310 Hz/);
  await assert.rejects(start_modes_Hz({ ...scenario, move: { start: [0, 1] } }, [0.32, 0.28, 0.12], get_modal),
    /no angle per joint/);
  assert.equal(asked.length, 1);
  assert.match(modes_hint({ pose_deg: [10], frequencies_Hz: [99] }), /q = 10°, motors locked\): 99 Hz/);
});

test("the notch's limits are the scenario format's, with its open ends", () => {
  const check = (key, text) => parse_setting(text, kNotchLimits[key].limits, key, kNotchLimits[key].open);
  assert.deepEqual(check("depth_dB", "-60"), { value: -60 });
  assert.match(check("depth_dB", "0").error, /depth_dB = 0: must be in \[-60, 0\)/);
  assert.match(check("depth_dB", "-61").error, /must be in \[-60, 0\)/);
  assert.deepEqual(check("width", "2"), { value: 2 });
  assert.match(check("width", "0").error, /width = 0: must be in \(0, 2\]/);
  assert.deepEqual(check("frequency_Hz", "0"), { value: 0 }, "0: no notch on that joint");
  assert.match(check("frequency_Hz", "10001").error, /must be in \[0, 10000\]/);
  assert.deepEqual(parse_setting("0", [0, 1], "x"), { value: 0 }, "both ends closed by default");
  assert.match(parse_setting("1", [0, 1], "x", [false, true]).error, /x = 1: must be in \[0, 1\)/);
});

test("set_law_notch sets and removes a law's notch, and its patch brings the server's copy along", () => {
  const state = new ScenarioState({ robot: "scara-s600", move: { start: [0, 0], goal: [1, 1] },
    laws: [{ law: "mbc", label: "MBC", tr5_s: 0.0143 }, { law: "rigid", label: "Rigid", tr5_s: 0.3846 }] });
  const before = state.scenario();
  const notch = { frequency_Hz: [22.83, 0], depth_dB: -30, width: 0.3 };
  const patch = state.set_law_notch(1, notch);
  notch.depth_dB = -1;  // the state holds its own copy
  assert.deepEqual(state.laws()[1].notch, { frequency_Hz: [22.83, 0], depth_dB: -30, width: 0.3 });
  assert.equal(state.laws()[0].notch, undefined);
  assert.deepEqual(apply_merge_patch(before, patch), state.scenario());
  const on = state.scenario();
  const off = state.set_law_notch(1, null);
  assert.equal("notch" in state.laws()[1], false);
  assert.deepEqual(apply_merge_patch(on, off), state.scenario());
});
