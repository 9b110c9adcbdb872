// Kinematics and request building of the page (web/js/kinematics.js,
// web/js/modal_view.js's angle grid, web/js/sensitivity_view.js's request).
import { test } from "node:test";
import assert from "node:assert/strict";
import { forward_kinematics, inverse_kinematics, joint_positions, reach_annulus, reachability } from "../../../web/js/kinematics.js";

const kLengths = [0.324489, 0.275019];  // presets/robots/scara-s600.json

test("forward kinematics at the paper's start pose (q = [90, -90] deg)", () => {
  const [x, y] = forward_kinematics([Math.PI / 2, -Math.PI / 2], kLengths);
  assert.ok(Math.abs(x - 0.275019) < 1e-12);
  assert.ok(Math.abs(y - 0.324489) < 1e-12);
});

test("inverse kinematics returns to the same point on both elbow branches", () => {
  for (const elbow of ["negative", "positive"]) {
    const q = inverse_kinematics([0.3, 0.2], kLengths, elbow);
    assert.ok(elbow === "negative" ? q[1] < 0 : q[1] > 0);
    const p = forward_kinematics(q, kLengths);
    assert.ok(Math.hypot(p[0] - 0.3, p[1] - 0.2) < 1e-12);
  }
  assert.equal(inverse_kinematics([0.7, 0], kLengths), null);
});

test("reachability is the annulus |L1 - L2| <= |p| <= L1 + L2 and names the limit", () => {
  assert.equal(reachability([0.3, 0.2], kLengths).ok, true);
  const far = reachability([0.6, 0.1], kLengths);
  assert.equal(far.ok, false);
  assert.equal(far.message, "|p| = 608.3 mm: must be in [49.5, 599.5] mm");
  assert.equal(reachability([0.01, 0.0], kLengths).ok, false);
});

test("forward kinematics takes any number of links, each angle relative to the link before", () => {
  const lengths = [0.3, 0.2, 0.1];
  const q = [0.4, -0.9, 1.3];
  // By hand: the absolute angles are the running sums of q.
  const a = [0.4, 0.4 - 0.9, 0.4 - 0.9 + 1.3];
  const x = lengths.reduce((s, l, j) => s + l * Math.cos(a[j]), 0);
  const y = lengths.reduce((s, l, j) => s + l * Math.sin(a[j]), 0);
  const [tx, ty] = forward_kinematics(q, lengths);
  assert.ok(Math.hypot(tx - x, ty - y) < 1e-15);
  const points = joint_positions(q, lengths);
  assert.equal(points.length, 4);
  assert.deepEqual(points[0], [0, 0]);
  assert.ok(Math.hypot(points[1][0] - 0.3 * Math.cos(0.4), points[1][1] - 0.3 * Math.sin(0.4)) < 1e-15);
  assert.deepEqual(points[3], [tx, ty]);
  // One link: a circle.
  assert.deepEqual(forward_kinematics([0], [0.5]), [0.5, 0]);
});

test("the reach annulus is |L1 - L2| to L1 + L2 for two links, and opens to the base when no link outreaches the rest", () => {
  const [inner, outer] = reach_annulus(kLengths);
  assert.ok(Math.abs(inner - Math.abs(kLengths[0] - kLengths[1])) < 1e-15);
  assert.ok(Math.abs(outer - (kLengths[0] + kLengths[1])) < 1e-15);
  assert.deepEqual(reach_annulus([0.3, 0.2, 0.15]), [0, 0.3 + 0.2 + 0.15]);
  assert.ok(Math.abs(reach_annulus([0.5, 0.1, 0.1])[0] - 0.3) < 1e-15);
});
