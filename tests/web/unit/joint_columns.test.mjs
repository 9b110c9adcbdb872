// The page's per-joint lists come from the joint count (web/js/joint_columns.js)
// and, for the paper's two joints, are exactly the server's.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { chart_kinds, cursor_columns, gain_fields, joint_count_of, kPaperJoints, pose_column_names, series_column_names }
  from "../../../web/js/joint_columns.js";

/** The series columns result.schema.json lists, in its order. */
function schema_series_columns() {
  const schema = JSON.parse(readFileSync(new URL("../../../api/schemas/result.schema.json", import.meta.url), "utf8"));
  const find = (node) => {
    if (node && typeof node === "object") {
      if (node.properties?.e1_rad) return Object.keys(node.properties);
      for (const value of Object.values(node)) {
        const found = find(value);
        if (found) return found;
      }
    }
    return null;
  };
  return find(schema);
}

test("the two-joint columns are the server's, in its order", () => {
  assert.equal(kPaperJoints, 2);
  assert.equal(joint_count_of({ lengths_m: [0.3, 0.2, 0.1] }), 3);
  assert.equal(joint_count_of({ joints: [{}] }), 1);
  assert.equal(joint_count_of({ lengths_m: [] }), 2);  // unknown: the paper's two
  assert.equal(joint_count_of(null), 2);
  // The schema names a spatial robot's z columns too, in the server's order (api/src/series_columns.cpp).
  assert.deepEqual(["t_s", ...series_column_names(2, true)], schema_series_columns());
  assert.deepEqual(series_column_names(2), series_column_names(2, true).filter((c) => !["zd_m", "z_m", "ez_m"].includes(c)));
});

test("every per-joint list grows with the joint count", () => {
  const ids = chart_kinds(3).map((k) => k.id);
  assert.deepEqual(ids, ["e1", "e2", "e3", "ex", "ey", "tau1", "tau2", "tau3", "d1", "d2", "d3"]);
  assert.deepEqual(chart_kinds(3).filter((k) => k.shown).map((k) => k.id), ["e1", "e2", "e3", "ex", "ey"]);
  assert.equal(chart_kinds(3)[2].title, "Joint error e3 = qe3 − qd3");
  assert.equal(series_column_names(3).length, 5 * 3 + 6 + 2 * 3);
  assert.ok(series_column_names(3).includes("qe_est3_rad"));
  assert.deepEqual(cursor_columns(1).map(([column]) => column), ["e1_rad", "ex_m", "ey_m"]);
  assert.deepEqual(pose_column_names(1), ["qd1_rad", "qe1_rad", "qe_est1_rad", "x_m", "y_m", "xd_m", "yd_m"]);
  assert.deepEqual(gain_fields(3).map((f) => f.key), ["kp1", "kp2", "kp3", "kd1", "kd2", "kd3"]);
  assert.deepEqual(gain_fields(2)[3], { key: "kd2", label: "Kd joint 2", gain: "kd", joint: 1 });
});

test("every chart's quantity is a series column", () => {
  for (const n of [1, 2, 3]) {
    const columns = new Set(series_column_names(n));
    for (const kind of chart_kinds(n)) assert.ok(columns.has(kind.quantity), `${kind.quantity} for ${n} joints`);
    for (const [column] of cursor_columns(n)) assert.ok(columns.has(column));
    for (const column of pose_column_names(n)) assert.ok(columns.has(column));
  }
});

test("a spatial robot's pose and preview columns have the tip's z, a planar one's none", () => {
  assert.deepEqual(pose_column_names(1, true), ["qd1_rad", "qe1_rad", "qe_est1_rad", "x_m", "y_m", "xd_m", "yd_m", "z_m", "zd_m"]);
  assert.ok(!pose_column_names(3).includes("z_m"));
  assert.ok(series_column_names(3, true).includes("ez_m"));
  assert.ok(!series_column_names(3).includes("ez_m"));
});
