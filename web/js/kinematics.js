// Planar kinematics of a serial arm (no DOM): forward kinematics for any
// number of links, the reach and inverse kinematics for the two-axis SCARA.
// Angles in rad, lengths and points in m; q1 is measured from the x axis,
// each further angle relative to the link before (as core's PlanarSerialArm).

/** Every joint's position and the tip's, [[0, 0], [x1, y1], ..., tip] (m), at joint angles q (rad). */
export function joint_positions(q, lengths) {
  const points = [[0, 0]];
  let angle = 0;
  let [x, y] = [0, 0];
  lengths.forEach((length, j) => {
    angle += q[j];
    x += length * Math.cos(angle);
    y += length * Math.sin(angle);
    points.push([x, y]);
  });
  return points;
}

/** Tip position [x, y] (m) of link lengths [L1, ..., Ln] (m) at joint angles q (rad). */
export function forward_kinematics(q, lengths) {
  return joint_positions(q, lengths)[lengths.length];
}

/** The radii (m) the tip of links `lengths` can reach: [max(0, 2 Lmax - sum L), sum L]; |L1 - L2| to L1 + L2 for two. */
export function reach_annulus(lengths) {
  const outer = lengths.reduce((a, b) => a + b, 0);
  return [Math.max(0, 2 * Math.max(...lengths) - outer), outer];
}

/**
 * Whether a Cartesian point is reachable: |L1 - L2| <= |p| <= L1 + L2 (the
 * scenario's rule). Returns {ok, message}, the message naming the distance
 * and the annulus in mm.
 */
export function reachability(point, lengths) {
  if (!point.every(Number.isFinite)) return { ok: false, message: "not a point" };
  const r = Math.hypot(point[0], point[1]);
  const [inner, outer] = reach_annulus(lengths);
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
