// Patch building (web/js/merge_patch.js, web/js/scenario_state.js).
import { test } from "node:test";
import assert from "node:assert/strict";
import { apply_merge_patch, compose_merge_patches } from "../../../web/js/merge_patch.js";
import { PatchQueue, ScenarioState, patch_for_path } from "../../../web/js/scenario_state.js";

const paper = {
  robot: "scara-s600",
  move: { space: "joint", start: [1.5707963267948966, -1.5707963267948966], goal: [2.356194490192345, -1.0] },
  timing: { mode: "continuous" },
  laws: [
    { law: "mbc", label: "MBC", tr5_s: 0.0143, gains: { kp: [122500, 122500], kd: [700, 700] } },
    { law: "rigid", label: "Rigid", tr5_s: 0.3846, gains: { kp: [169, 169], kd: [26, 26] } },
    { law: "feedforward_pd", label: "Feedforward", tr5_s: 0.103, gains: { kp: [4441, 4441], kd: [184, 184] } },
  ],
};

test("apply_merge_patch follows RFC 7386: objects merge, arrays replace, null removes", () => {
  const target = { a: { b: 1, c: 2 }, list: [1, 2], gone: true };
  const result = apply_merge_patch(target, { a: { b: 5 }, list: [3], gone: null });
  assert.deepEqual(result, { a: { b: 5, c: 2 }, list: [3] });
  assert.deepEqual(target, { a: { b: 1, c: 2 }, list: [1, 2], gone: true }, "the target is not modified");
});

test("composing two patches has the effect of applying them in turn", () => {
  const first = { timing: { mode: "sampled" }, plant: { motor_inertia_kg_m2: [1, 1] } };
  const second = { timing: { rate_Hz: 1000 }, plant: { motor_inertia_kg_m2: [2, 2] } };
  const composed = compose_merge_patches(first, second);
  assert.deepEqual(composed, { timing: { mode: "sampled", rate_Hz: 1000 }, plant: { motor_inertia_kg_m2: [2, 2] } });
  assert.deepEqual(apply_merge_patch(paper, composed), apply_merge_patch(apply_merge_patch(paper, first), second));
});

test("patch_for_path nests a dotted path", () => {
  assert.deepEqual(patch_for_path("model_error_percent.stiffness", -10), { model_error_percent: { stiffness: -10 } });
});

test("get falls back to the documented defaults", () => {
  const state = new ScenarioState(paper);
  assert.equal(state.get("timing.mode"), "continuous");
  assert.equal(state.get("timing.rate_Hz"), 10000);
  assert.deepEqual(state.get("plant.motor_inertia_kg_m2"), [0, 0]);
  assert.equal(state.get("model_error_percent.damping"), 0);
});

test("setting a law's tr5 sends the whole laws array and drops that law's explicit gains", () => {
  const state = new ScenarioState(paper);
  assert.equal(state.gain_mode(1), "manual");
  const patch = state.set_law_tr5(1, 0.0143);
  assert.deepEqual(Object.keys(patch), ["laws"]);
  assert.equal(patch.laws.length, 3);
  assert.deepEqual(patch.laws[1], { law: "rigid", label: "Rigid", tr5_s: 0.0143 });
  assert.deepEqual(patch.laws[0], paper.laws[0], "the other laws are sent unchanged");
  assert.equal(state.gain_mode(1), "tr5");
  assert.equal(paper.laws[1].gains.kp[0], 169, "the preset object is not modified");
});

test("set_element replaces the whole 2-array (the protocol replaces arrays)", () => {
  const state = new ScenarioState(paper);
  assert.deepEqual(state.set_element("plant.motor_inertia_kg_m2", 1, 0.0001), { plant: { motor_inertia_kg_m2: [0, 0.0001] } });
  assert.deepEqual(state.set_element("plant.motor_inertia_kg_m2", 0, 0.0003), { plant: { motor_inertia_kg_m2: [0.0003, 0.0001] } });
});

test("changing the move's space converts start and goal", () => {
  const state = new ScenarioState(paper);
  const patch = state.set_move_space("cartesian", (q) => [q[0] * 10, q[1] * 10], () => null);
  assert.equal(patch.move.space, "cartesian");
  assert.deepEqual(patch.move.start, [15.707963267948966, -15.707963267948966]);
  assert.deepEqual(state.set_move_space("joint", () => null, () => null), {}, "an unreachable conversion changes nothing");
  assert.equal(state.get("move.space"), "cartesian");
});

function fake_timers() {
  const timers = [];
  return {
    set_timer: (f, ms) => { timers.push({ f, ms }); return timers[timers.length - 1]; },
    clear_timer: (timer) => { timer.f = null; },
    fire: () => { for (const t of timers.splice(0)) if (t.f) t.f(); },
    timers,
  };
}

function setup_queue(delay_ms = 50) {
  const timers = fake_timers();
  const sent = [];
  const clock = { now: 1000 };
  const queue = new PatchQueue((patch, id, changed_at_ms) => sent.push({ patch, id, changed_at_ms }),
    { delay_ms, now: () => clock.now, ...timers });
  return { timers, sent, clock, queue };
}

test("PatchQueue sends a change after a quiet spell at once", () => {
  const { sent, timers, queue } = setup_queue();
  queue.add({ model_error_percent: { stiffness: -5 } });
  assert.deepEqual(sent, [{ patch: { model_error_percent: { stiffness: -5 } }, id: "u1", changed_at_ms: 1000 }]);
  assert.equal(timers.timers.length, 0);
});

test("PatchQueue merges changes in quick succession into one update, at most one per delay", () => {
  const { sent, timers, clock, queue } = setup_queue();
  queue.add({ model_error_percent: { stiffness: -5 } });
  clock.now = 1010;
  queue.add({ model_error_percent: { stiffness: -10 } });
  clock.now = 1030;
  queue.add({ timing: { rate_Hz: 1000 } });
  assert.equal(sent.length, 1);
  assert.equal(timers.timers.length, 1);
  assert.equal(timers.timers[0].ms, 40, "50 ms after the previous update");
  clock.now = 1050;
  timers.fire();
  assert.deepEqual(sent[1], { patch: { model_error_percent: { stiffness: -10 }, timing: { rate_Hz: 1000 } }, id: "u2",
    changed_at_ms: 1010 }, "all unconfirmed changes, timed from the first one not yet sent");
});

test("PatchQueue resends what the server has not confirmed, and forgets it once confirmed", () => {
  const { sent, clock, queue } = setup_queue();
  queue.add({ laws: [{ law: "mbc", tr5_s: -1 }] });
  // The server answers u1 with an error: nothing is confirmed; the next change carries both.
  clock.now = 2000;
  queue.add({ duration_s: 3 });
  assert.deepEqual(sent[1].patch, { laws: [{ law: "mbc", tr5_s: -1 }], duration_s: 3 });
  queue.confirm("u1");
  assert.notEqual(queue.pending(), null, "a reply to an older update confirms nothing");
  queue.confirm("u2");
  assert.equal(queue.pending(), null);
  clock.now = 3000;
  queue.add({ duration_s: 4 });
  assert.deepEqual(sent[2], { patch: { duration_s: 4 }, id: "u3", changed_at_ms: 3000 });
});

test("PatchQueue does not confirm when a change came after the update was sent", () => {
  const { clock, queue } = setup_queue();
  queue.add({ duration_s: 3 });
  clock.now = 1010;
  queue.add({ duration_s: 5 });
  queue.confirm("u1");
  assert.deepEqual(queue.pending(), { duration_s: 5 });
});
