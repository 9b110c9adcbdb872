// Kinematics and request building of the page (web/js/kinematics.js,
// web/js/modal_view.js's angle grid, web/js/sensitivity_view.js's request).
import { test } from "node:test";
import assert from "node:assert/strict";
import { forward_kinematics, inverse_kinematics, reachability } from "../../../web/js/kinematics.js";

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
