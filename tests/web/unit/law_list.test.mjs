// The page's law list (web/js/law_list.js, ScenarioState's law operations,
// web/js/law_registry.js): add, duplicate, remove, a law's own parameters,
// the cap of 8 and unique labels.
import { test } from "node:test";
import assert from "node:assert/strict";
import { apply_merge_patch } from "../../../web/js/merge_patch.js";
import { copy_label, kMaxPageLaws, kStartTr5ByRule, new_law, unique_label } from "../../../web/js/law_list.js";
import { LawRegistry, fetch_law_registry, parameter_is_integer, parameter_slider_range } from "../../../web/js/law_registry.js";
import { ScenarioState } from "../../../web/js/scenario_state.js";

// The shape of GET /api/v1/laws (two of its five laws).
const kComposite = { name: "composite", label: "Composite", summary: "Rigid computed torque on the measured link angles",
  source: "Spong 1987", gain_rule: "eq9", gain_units: { kp: "1/s^2", kd: "1/s" }, sensors: "motor_and_link",
  parameters: [{ name: "deflection_damping_ratio", unit: "", default: 1, min: 0, max: 1000, description: "lambda", noise: false }] };
const kTorqueFeedback = { name: "torque_feedback", label: "Torque feedback", summary: "Motor PD with joint-torque feedback",
  source: "DLR", gain_rule: "eq10", gain_units: { kp: "N m/rad", kd: "N m s/rad" }, sensors: "motor_and_torque",
  parameters: [
    { name: "torque_gain", unit: "", default: 2, min: 0, max: 1000, description: "K_T", noise: false },
    { name: "torque_noise_N_m", unit: "N m", default: 0, min: 0, max: 1000, description: "sigma", noise: true },
    { name: "noise_seed", unit: "", default: 1, min: 0, max: 4294967295, description: "seed of the torque noise (an integer)", noise: false },
  ] };
const kMbc = { name: "mbc", label: "MBC", summary: "", source: "", gain_rule: "eq9", gain_units: { kp: "1/s^2", kd: "1/s" },
  sensors: "motor", parameters: [] };
const registry = new LawRegistry([kMbc, kComposite, kTorqueFeedback]);
const label_of = (name) => registry.label(name);

function three_laws() {
  return new ScenarioState({ robot: "scara-s600", move: { start: [0, 0], goal: [1, 1] }, laws: [
    { law: "mbc", label: "MBC", tr5_s: 0.0143 },
    { law: "rigid", label: "Rigid", tr5_s: 0.3846, gains: { kp: [169, 169], kd: [26, 26] } },
    { law: "feedforward_pd", label: "Feedforward", tr5_s: 0.103 },
  ] });
}

test("a new law starts from the paper's t_r5% of its gain rule and its default parameters", () => {
  assert.deepEqual(new_law(kComposite), { law: "composite", label: "Composite", tr5_s: 0.0143,
    parameters: { deflection_damping_ratio: 1 } });
  assert.deepEqual(new_law(kTorqueFeedback), { law: "torque_feedback", label: "Torque feedback", tr5_s: 0.103,
    parameters: { torque_gain: 2, torque_noise_N_m: 0, noise_seed: 1 } });
  assert.deepEqual(new_law(kMbc), { law: "mbc", label: "MBC", tr5_s: kStartTr5ByRule.eq9 });
});

test("labels stay unique: a number after a taken label, ' (copy)' for a copy", () => {
  assert.equal(unique_label("Composite", ["MBC"]), "Composite");
  assert.equal(unique_label("MBC", ["MBC"]), "MBC 2");
  assert.equal(unique_label("MBC", ["MBC", "MBC 2"]), "MBC 3");
  assert.equal(copy_label("MBC", ["MBC"]), "MBC (copy)");
  assert.equal(copy_label("MBC", ["MBC", "MBC (copy)"]), "MBC (copy) 2");
});

test("add_law appends the law with a unique label and returns the patch that brings a copy to the same state", () => {
  const state = three_laws();
  const before = state.scenario();
  const patch = state.add_law(new_law(kComposite), label_of);
  assert.deepEqual(state.laws().map((l) => l.label), ["MBC", "Rigid", "Feedforward", "Composite"]);
  assert.deepEqual(apply_merge_patch(before, patch), state.scenario());
  state.add_law(new_law(kMbc), label_of);
  assert.equal(state.laws()[4].label, "MBC 2", "a second MBC");
});

test("an unlabelled law counts under the server's default label (the registry's)", () => {
  const state = new ScenarioState({ laws: [{ law: "mbc", tr5_s: 0.0143 }] });
  assert.deepEqual(state.law_labels(label_of), ["MBC"]);
  state.add_law({ law: "mbc", tr5_s: 0.02 }, label_of);
  assert.equal(state.laws()[1].label, "MBC 2");
  state.duplicate_law(0, label_of);
  assert.equal(state.laws()[1].label, "MBC (copy)");
});

test("the page holds at most 8 laws: add and duplicate refuse beyond, the scenario unchanged", () => {
  assert.equal(kMaxPageLaws, 8);
  const state = three_laws();
  for (let n = 3; n < kMaxPageLaws; ++n) assert.ok(state.add_law(new_law(kComposite), label_of));
  assert.equal(state.laws().length, 8);
  const full = state.scenario();
  assert.equal(state.add_law(new_law(kComposite), label_of), null);
  assert.equal(state.duplicate_law(0, label_of), null);
  assert.deepEqual(state.scenario(), full);
  const labels = state.law_labels(label_of);
  assert.equal(new Set(labels).size, labels.length, `labels unique: ${labels}`);
  assert.deepEqual(labels.slice(3), ["Composite", "Composite 2", "Composite 3", "Composite 4", "Composite 5"]);
});

test("duplicate_law inserts a copy of every setting after the law, labelled '(copy)'", () => {
  const state = three_laws();
  state.set_law_errors(1, { inertia: 5, stiffness: 0, damping: 0, friction: 0 });
  const patch = state.duplicate_law(1, label_of);
  const laws = state.laws();
  assert.equal(laws.length, 4);
  assert.deepEqual(laws[2], { ...laws[1], label: "Rigid (copy)" });
  assert.equal(laws[3].label, "Feedforward");
  assert.ok(Array.isArray(patch.laws) && patch.laws.length === 4, "the patch carries the whole laws array");
});

test("remove_law removes one law and never the last", () => {
  const state = three_laws();
  state.remove_law(1);
  assert.deepEqual(state.laws().map((l) => l.label), ["MBC", "Feedforward"]);
  state.remove_law(0);
  assert.deepEqual(state.laws().map((l) => l.label), ["Feedforward"]);
  assert.equal(state.remove_law(0), null);
  assert.equal(state.laws().length, 1);
  assert.equal(state.remove_law(5), null, "no such law");
});

test("set_law_parameter sets one parameter and keeps the others", () => {
  const state = three_laws();
  state.add_law(new_law(kTorqueFeedback), label_of);
  const before = state.scenario();
  const patch = state.set_law_parameter(3, "torque_gain", 5);
  assert.deepEqual(state.laws()[3].parameters, { torque_gain: 5, torque_noise_N_m: 0, noise_seed: 1 });
  assert.deepEqual(apply_merge_patch(before, patch), state.scenario());
  state.set_law_parameter(0, "anything", 1);
  assert.deepEqual(state.laws()[0].parameters, { anything: 1 }, "a law without parameters gets the object");
});

test("set_law_shaper sets, keeps and removes a law's input shaper", () => {
  const state = three_laws();
  const before = state.scenario();
  const patch = state.set_law_shaper(2, "zvd");
  assert.deepEqual(state.laws()[2].input_shaper, { type: "zvd" });
  assert.deepEqual(apply_merge_patch(before, patch), state.scenario());
  state.set_law_shaper(2, "none");
  assert.equal(state.laws()[2].input_shaper, undefined);
  const first_mode = new ScenarioState({ robot: "scara-s600", move: { start: [0, 0], goal: [1, 1] }, laws: [
    { law: "rigid", label: "Rigid", tr5_s: 0.3846, input_shaper: { type: "zv", modes: "first" } }] });
  first_mode.set_law_shaper(0, "ei");
  assert.deepEqual(first_mode.laws()[0].input_shaper, { type: "ei", modes: "first" }, "the other settings stay");
});

test("set_law_shaper_pose tunes a law's shaper at the goal and keeps its type", () => {
  const state = three_laws();
  state.set_law_shaper(1, "zv");
  const before = state.scenario();
  const patch = state.set_law_shaper_pose(1, "goal");
  assert.deepEqual(state.laws()[1].input_shaper, { type: "zv", pose: "goal" });
  assert.deepEqual(apply_merge_patch(before, patch), state.scenario());
  state.set_law_shaper(1, "zvd");
  assert.deepEqual(state.laws()[1].input_shaper, { type: "zvd", pose: "goal" }, "a new type keeps the pose");
});

test("the registry: labels, equations, slider spans; the fallback names laws by their JSON names", async () => {
  assert.equal(registry.label("composite"), "Composite");
  assert.equal(registry.equation("torque_feedback"), 10);
  assert.equal(registry.equation("mbc"), 9);
  assert.equal(registry.label("rigid"), "rigid", "a law the list lacks");
  assert.equal(registry.equation("rigid"), null);
  assert.deepEqual(parameter_slider_range(kComposite.parameters[0]), [0, 10]);
  assert.deepEqual(parameter_slider_range(kTorqueFeedback.parameters[0]), [0, 20]);
  assert.equal(parameter_is_integer(kTorqueFeedback.parameters[2]), true);
  assert.equal(parameter_is_integer(kTorqueFeedback.parameters[0]), false);

  const served = await fetch_law_registry(async () => ({ ok: true, json: async () => ({ laws: [kComposite] }) }));
  assert.equal(served.available(), true);
  assert.equal(served.laws()[0].parameters[0].name, "deflection_damping_ratio");
  const failed = await fetch_law_registry(async () => { throw new Error("connection refused"); });
  assert.equal(failed.available(), false);
  assert.match(failed.problem(), /connection refused/);
  assert.equal(failed.label("mbc"), "mbc");
  const refused = await fetch_law_registry(async () => ({ ok: false, status: 404, json: async () => ({}) }));
  assert.match(refused.problem(), /404/);
});

test("a parameter's label drops the unit suffix its field shows beside it", async () => {
  const { parameter_label } = await import("../../../web/js/law_parameter_fields.js");
  assert.equal(parameter_label("deflection_damping_ratio", ""), "Deflection damping ratio");
  assert.equal(parameter_label("torque_noise_N_m", "N m"), "Torque noise");
  assert.equal(parameter_label("motor_inertia_kg_m2", "kg m^2"), "Motor inertia");
  // A name without that suffix keeps every word.
  assert.equal(parameter_label("torque_gain", "N m"), "Torque gain");
});
