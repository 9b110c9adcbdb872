// Planar kinematics of the two-axis SCARA (no DOM). Angles in rad, lengths
// and points in m; q1 is measured from the x axis, q2 relative to link 1.

/** Tip position [x, y] (m) of link lengths [L1, L2] (m) at joint angles q (rad). */
export function forward_kinematics(q, lengths) {
  const [l1, l2] = lengths;
  return [l1 * Math.cos(q[0]) + l2 * Math.cos(q[0] + q[1]), l1 * Math.sin(q[0]) + l2 * Math.sin(q[0] + q[1])];
}

/** The elbow position [x, y] (m). */
export function elbow_position(q, lengths) {
  return [lengths[0] * Math.cos(q[0]), lengths[0] * Math.sin(q[0])];
}

/**
 * Whether a Cartesian point is reachable: |L1 - L2| <= |p| <= L1 + L2 (the
 * scenario's rule). Returns {ok, message}, the message naming the distance
 * and the annulus in mm.
 */
export function reachability(point, lengths) {
  const [l1, l2] = lengths;
  if (!point.every(Number.isFinite)) return { ok: false, message: "not a point" };
  const r = Math.hypot(point[0], point[1]);
  const inner = Math.abs(l1 - l2);
  const outer = l1 + l2;
  const mm = (v) => (v * 1e3).toFixed(1);
  if (r < inner || r > outer) {
    return { ok: false, message: `|p| = ${mm(r)} mm: must be in [${mm(inner)}, ${mm(outer)}] mm` };
  }
  return { ok: true, message: `|p| = ${mm(r)} mm: reachable` };
}

/**
 * Joint angles (rad) reaching a Cartesian point (m) on the given elbow branch
 * ("negative": q2 <= 0, "positive": q2 >= 0), or null when out of reach.
 */
export function inverse_kinematics(point, lengths, elbow = "negative") {
  const [l1, l2] = lengths;
  const [x, y] = point;
  const c2 = (x * x + y * y - l1 * l1 - l2 * l2) / (2 * l1 * l2);
  if (!(c2 >= -1 - 1e-12 && c2 <= 1 + 1e-12)) return null;
  const s2 = (elbow === "positive" ? 1 : -1) * Math.sqrt(Math.max(0, 1 - c2 * c2));
  const q2 = Math.atan2(s2, Math.min(1, Math.max(-1, c2)));
  const q1 = Math.atan2(y, x) - Math.atan2(l2 * s2, l1 + l2 * Math.min(1, Math.max(-1, c2)));
  return [q1, q2];
}
