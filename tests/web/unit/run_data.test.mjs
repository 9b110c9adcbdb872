// Decimated-frame appending (web/js/run_data.js).
import { test } from "node:test";
import assert from "node:assert/strict";
import { RunData, join_tables, run_from_result } from "../../../web/js/run_data.js";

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

test("frames whose laws were decimated at different times append on one time column", () => {
  const run = new RunData(["MBC", "Rigid", "Feedforward"]);
  assert.equal(run.append_frame({ seq: 1, laws: [law("MBC", [0.01, 0.02], 1), law("Rigid", [0.015, 0.02], 2),
    law("Feedforward", [0.02], 3)] }), true);
  assert.deepEqual(run.times(), [0.01, 0.015, 0.02]);
  assert.deepEqual(run.column(0, "e2_rad"), [-1, null, -1]);
  assert.deepEqual(run.column(1, "e2_rad"), [null, -2, -2]);
  assert.deepEqual(run.column(2, "ex_m"), [null, null, 0.003]);
  assert.deepEqual(run.column(2, "ey_m"), [null, null, null], "null samples (non-finite on the wire) stay null");
  run.append_frame({ seq: 2, laws: [law("MBC", [0.03], 1), law("Rigid", [0.04], 2), law("Feedforward", [], 3)] });
  assert.deepEqual(run.times(), [0.01, 0.015, 0.02, 0.03, 0.04]);
  for (let i = 0; i < 3; ++i) assert.equal(run.column(i, "e1_rad").length, 5);
});

test("an old or repeated frame is ignored, and so are samples not after the last time", () => {
  const run = new RunData(["MBC"]);
  run.append_frame({ seq: 5, laws: [law("MBC", [0.1, 0.2], 1)] });
  assert.equal(run.append_frame({ seq: 5, laws: [law("MBC", [0.3], 1)] }), false);
  assert.equal(run.append_frame({ seq: 4, laws: [law("MBC", [0.3], 1)] }), false);
  run.append_frame({ seq: 6, laws: [law("MBC", [0.2, 0.25], 1)] });
  assert.deepEqual(run.times(), [0.1, 0.2, 0.25]);
});

test("a law that has ended sends no samples and keeps its place", () => {
  const run = new RunData(["MBC", "Rigid"]);
  run.append_frame({ seq: 1, laws: [law("MBC", [0.1], 1), { label: "Rigid", status: "diverged" }] });
  assert.deepEqual(run.column(1, "e1_rad"), [null]);
});

test("tip_error is |(ex, ey)| where both are present", () => {
  const run = new RunData(["A"]);
  run.append_frame({ seq: 1, laws: [{ label: "A", samples: { t_s: [0, 1], e1_rad: [0, 0], e2_rad: [0, 0],
    ex_m: [3e-6, 1], ey_m: [4e-6, null] } }] });
  assert.deepEqual(run.tip_error(0).map((v) => (v === null ? null : Number(v.toPrecision(12)))), [5e-6, null]);
});

test("to_csv writes one row per time and one column per law and quantity", () => {
  const run = new RunData(["MBC", "Rigid, fast"]);
  run.append_frame({ seq: 1, laws: [law("MBC", [0.5], 2), law("Rigid, fast", [0.25], 4)] });
  const lines = run.to_csv().trimEnd().split("\n");
  assert.equal(lines[0], 't_s,MBC_e1_rad,MBC_e2_rad,MBC_ex_m,MBC_ey_m,"Rigid, fast_e1_rad","Rigid, fast_e2_rad",' +
    '"Rigid, fast_ex_m","Rigid, fast_ey_m"');
  assert.deepEqual(lines.slice(1), ["0.25,,,,,1,-4,0.004,", "0.5,1,-2,0.002,,,,,"]);
});

test("run_from_result reads a REST result's series", () => {
  const run = run_from_result({ laws: [{ label: "MBC", series: { t_s: [0, 0.001], e1_rad: [0, 1e-9], e2_rad: [0, 2e-9],
    ex_m: [0, 3e-9], ey_m: [0, 4e-9] } }] });
  assert.deepEqual(run.labels(), ["MBC"]);
  assert.deepEqual(run.column(0, "ey_m"), [0, 4e-9]);
});
