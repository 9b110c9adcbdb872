// Per-law sample buffers (web/js/run_data.js): the page holds exactly what
// the server sent for each law, whatever spans the laws of a frame cover.
import { test } from "node:test";
import assert from "node:assert/strict";
import { RunData, join_tables, pose_at, run_from_result } from "../../../web/js/run_data.js";

function law(label, t_s, value, status = "running") {
  return {
    label, status,
    samples: { t_s, e1_rad: t_s.map((t) => value * t), e2_rad: t_s.map(() => -value),
      ex_m: t_s.map(() => value * 1e-3), ey_m: t_s.map(() => null) },
  };
}

test("join_tables aligns tables on the union of their times with nulls", () => {
  const joined = join_tables([
    { t: [0.1, 0.3], columns: [[1, 3]] },
    { t: [0.2, 0.3, 0.4], columns: [[20, 30, 40], [-2, -3, -4]] },
  ]);
  assert.deepEqual(joined.t, [0.1, 0.2, 0.3, 0.4]);
  assert.deepEqual(joined.columns, [[1, null, 3, null], [null, 20, 30, 40], [null, -2, -3, -4]]);
});

test("join_tables turns non-finite values into null and survives an unsorted table", () => {
  const joined = join_tables([{ t: [0.2, 0.1], columns: [[NaN, 1]] }]);
  assert.deepEqual(joined.t, [0.1, 0.2]);
  assert.deepEqual(joined.columns, [[1, null]]);
});

test("a law behind the others keeps every sample it is sent later (the bug of one shared last time)", () => {
  // Frame 1: MBC computed up to 0.05 s, Rigid only to 0.01 s. Frame 2 brings Rigid's 0.02..0.05 s.
  const run = new RunData(["MBC", "Rigid"]);
  run.append_frame({ seq: 1, laws: [law("MBC", [0.01, 0.02, 0.03, 0.04, 0.05], 1), law("Rigid", [0.01], 2)] });
  run.append_frame({ seq: 2, laws: [law("MBC", [0.06], 1), law("Rigid", [0.02, 0.03, 0.04, 0.05, 0.06], 2)] });
  const accounting = run.accounting();
  assert.deepEqual(accounting.map((a) => [a.label, a.received, a.held, a.first_t, a.last_t]),
    [["MBC", 6, 6, 0.01, 0.06], ["Rigid", 6, 6, 0.01, 0.06]]);
  assert.deepEqual(run.law(1).t, [0.01, 0.02, 0.03, 0.04, 0.05, 0.06]);
  assert.deepEqual(run.law(1).column("e2_rad"), [-2, -2, -2, -2, -2, -2]);
});

test("joined() puts the laws on the union of their times, null where a law has no sample", () => {
  const run = new RunData(["MBC", "Rigid", "Feedforward"]);
  run.append_frame({ seq: 1, laws: [law("MBC", [0.01, 0.02], 1), law("Rigid", [0.015, 0.02], 2), law("Feedforward", [0.02], 3)] });
  const j = run.joined("e2_rad");
  assert.deepEqual(j.t, [0.01, 0.015, 0.02]);
  assert.deepEqual(j.columns, [[-1, null, -1], [null, -2, -2], [null, null, -3]]);
  assert.deepEqual(run.joined("ey_m").columns[2], [null, null, null], "null samples (non-finite on the wire) stay null");
  assert.strictEqual(run.joined("e2_rad"), j, "cached until the next frame");
  run.append_frame({ seq: 2, laws: [law("MBC", [0.03], 1)] });
  assert.notStrictEqual(run.joined("e2_rad"), j);
});

test("joined() of laws on the same times equals the merge, as copies, and merges again once one law stops", () => {
  const run = new RunData(["MBC", "Rigid"]);
  run.append_frame({ seq: 1, laws: [law("MBC", [0.01, 0.02], 1), law("Rigid", [0.01, 0.02], 2)] });
  const j = run.joined("e1_rad");
  const merged = join_tables([0, 1].map((i) => ({ t: run.law(i).t, columns: [run.law(i).column("e1_rad")] })));
  assert.deepEqual(j, merged);
  assert.notStrictEqual(j.columns[0], run.law(0).column("e1_rad"), "a copy: the law's buffer grows at the next frame");
  assert.notStrictEqual(j.t, run.law(0).t);
  assert.deepEqual(run.joined("torque1_N_m").columns, [[null, null], [null, null]], "a column no law was sent");
  // Rigid diverged: its frames carry no samples; MBC goes on alone.
  run.append_frame({ seq: 2, laws: [law("MBC", [0.03], 1), { label: "Rigid", status: "diverged", samples: { t_s: [] } }] });
  assert.deepEqual(run.joined("e1_rad"), { t: [0.01, 0.02, 0.03], columns: [[0.01, 0.02, 0.03], [0.02, 0.04, null]] });
});

test("an old or repeated frame is ignored, and so are a law's samples not after its own last time", () => {
  const run = new RunData(["MBC"]);
  run.append_frame({ seq: 5, laws: [law("MBC", [0.1, 0.2], 1)] });
  assert.equal(run.append_frame({ seq: 5, laws: [law("MBC", [0.3], 1)] }), false);
  assert.equal(run.append_frame({ seq: 4, laws: [law("MBC", [0.3], 1)] }), false);
  run.append_frame({ seq: 6, laws: [law("MBC", [0.2, 0.25], 1)] });
  assert.deepEqual(run.law(0).t, [0.1, 0.2, 0.25]);
  assert.equal(run.accounting()[0].received, 4);
  assert.equal(run.accounting()[0].held, 3);
});

test("a law that has ended sends no samples and keeps its status", () => {
  const run = new RunData(["MBC", "Rigid"]);
  run.append_frame({ seq: 1, laws: [law("MBC", [0.1], 1), { label: "Rigid", status: "diverged" }] });
  assert.equal(run.law(1).t.length, 0);
  assert.equal(run.law(1).status, "diverged");
});

test("to_csv writes one row per law and sample, every column, shortest round-trip numbers, header lines", () => {
  const run = new RunData(["MBC", "Rigid, slow"]);
  run.append_frame({ seq: 1, laws: [
    { label: "MBC", samples: { t_s: [0, 0.1], ex_m: [0.1 + 0.2, 1e-17], torque1_N_m: [1, 2] } },
    { label: "Rigid, slow", samples: { t_s: [0.05], ex_m: [null], torque1_N_m: [-3] } }] });
  const csv = run.to_csv(["scenario: {\"a\": 1}"]);
  const lines = csv.trim().split("\n");
  assert.deepEqual(lines, [
    "# scenario: {\"a\": 1}",
    "t_s,law,ex_m,torque1_N_m",
    "0,MBC,0.30000000000000004,1",
    "0.1,MBC,1e-17,2",
    "0.05,\"Rigid, slow\",,-3",
  ]);
  assert.equal(Number(lines[2].split(",")[2]), 0.1 + 0.2, "reads back to the same double");
});

test("run_from_result holds a REST result's series per law and pose_at gives the pose nearest a time", () => {
  const series = { t_s: [0, 0.5, 1], qd1_rad: [1, 2, 3], qd2_rad: [0, 0, 0], qe1_rad: [1, 2.1, 3], qe2_rad: [0, 0, 0],
    qe_est1_rad: [1, 2, 3], qe_est2_rad: [0, 0, 0], x_m: [0.1, 0.2, 0.3], y_m: [0, 0, 0], xd_m: [0.1, 0.2, 0.3], yd_m: [0, 0, 0] };
  const run = run_from_result({ laws: [{ label: "MBC", status: "ok", series }, { label: "Rigid", status: "diverged",
    series: { t_s: [0, 0.0009], qe1_rad: [1, 1.5] } }] });
  assert.equal(run.size(), 5);
  assert.equal(run.law(1).status, "diverged");
  assert.equal(pose_at(run.law(0), 0.6).qe_rad[0], 2.1);
  assert.equal(pose_at(run.law(0), null).t_s, 1, "no time: the last sample");
  assert.equal(pose_at(run.law(1), null).qe_rad[0], 1.5, "a diverged law: its last computed pose");
});

test("pose_at gives one angle per joint the law's columns hold", () => {
  const series = { t_s: [0, 1], qd1_rad: [1, 2], qd2_rad: [0, 0.5], qd3_rad: [0, -0.5], qe1_rad: [1, 2.1], qe2_rad: [0, 0.4],
    qe3_rad: [0, -0.6], x_m: [0.1, 0.2], y_m: [0, 0.1], xd_m: [0.1, 0.2], yd_m: [0, 0.1] };
  const pose = pose_at(run_from_result({ laws: [{ label: "MBC", status: "ok", series }] }).law(0), null);
  assert.deepEqual(pose.qd_rad, [2, 0.5, -0.5]);
  assert.deepEqual(pose.qe_rad, [2.1, 0.4, -0.6]);
  assert.deepEqual(pose.qe_est_rad, [null, null, null], "not asked for: no estimate");
  assert.deepEqual(pose.tip_m, [0.2, 0.1]);
});
