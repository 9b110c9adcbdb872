// Per-joint names generated from the joint count, the way the server
// generates its series columns (api/src/series_columns.cpp,
// make_series_columns): the page's kept columns, its time charts, the law
// strip's cursor columns, the top views' pose columns and the manual gain
// fields all come from here, from the joint count of the robot the server
// ran (a result's or a live `started`'s robot.lengths_m), instead of being
// spelled out in every list (issue 14 point 5). No DOM.

/** The joints assumed until the server names the robot: the paper's SCARA (core's kJoints). */
export const kPaperJoints = 2;

/** The joint count of a robot summary ({lengths_m}) or robot file ({joints}); kPaperJoints when unknown. */
export function joint_count_of(robot) {
  const n = Array.isArray(robot?.lengths_m) ? robot.lengths_m.length : Array.isArray(robot?.joints) ? robot.joints.length : 0;
  return n >= 1 ? n : kPaperJoints;
}

/** The most joints a robot has (core's kMaxJoints). */
export const kMaxJoints = 8;

/**
 * The joint count a scenario's move implies before the server names the robot: one start angle per joint in joint
 * space. kPaperJoints for a Cartesian move (the tip's x and y, on two links only) or a move without a start.
 */
export function move_joint_count(move) {
  const n = move?.space !== "cartesian" && Array.isArray(move?.start) ? move.start.length : 0;
  return n >= 1 && n <= kMaxJoints ? n : kPaperJoints;
}

/** 1..n */
function joints(n) {
  return Array.from({ length: n }, (_, j) => j + 1);
}

/** prefix + j + unit for j = 1..n: "qd1_rad", "qd2_rad". */
function per_joint(n, prefix, unit) {
  return joints(n).map((j) => `${prefix}${j}${unit}`);
}

/** The REST API's series columns for `n` joints, in its order, without t_s; a spatial robot's tips have a z. */
export function series_column_names(n, spatial = false) {
  const point = (x, y, z) => (spatial ? [x, y, z] : [x, y]);
  return [...per_joint(n, "qd", "_rad"), ...per_joint(n, "q", "_rad"), ...per_joint(n, "qe", "_rad"),
    ...per_joint(n, "qe_est", "_rad"), ...per_joint(n, "deflection", "_rad"), ...point("xd_m", "yd_m", "zd_m"),
    ...point("x_m", "y_m", "z_m"), ...point("ex_m", "ey_m", "ez_m"), ...per_joint(n, "e", "_rad"),
    ...per_joint(n, "torque", "_N_m")];
}

/**
 * The columns the top views draw a pose from (desired, true and estimated link angles) and the tip path's points;
 * a spatial robot's tips have a z.
 */
export function pose_column_names(n, spatial = false) {
  return [...per_joint(n, "qd", "_rad"), ...per_joint(n, "qe", "_rad"), ...per_joint(n, "qe_est", "_rad"),
    "x_m", "y_m", "xd_m", "yd_m", ...(spatial ? ["z_m", "zd_m"] : [])];
}

/**
 * The time charts for `n` joints (a spatial robot's tip has a z): each joint's error and the tip's (shown,
 * following the log switch; the tip's with the precision band), then each
 * joint's motor torque and deflection (hidden until chosen).
 */
export function chart_kinds(n, spatial = false) {
  const chart = (id, quantity, title, unit, error, band, shown) => ({ id, quantity, title, unit, error, band, shown });
  return [
    ...joints(n).map((j) => chart(`e${j}`, `e${j}_rad`, `Joint error e${j} = qe${j} − qd${j}`, "rad", true, false, true)),
    chart("ex", "ex_m", "Tip error ex = x − xd", "m", true, true, true),
    chart("ey", "ey_m", "Tip error ey = y − yd", "m", true, true, true),
    ...(spatial ? [chart("ez", "ez_m", "Tip error ez = z − zd", "m", true, true, true)] : []),
    ...joints(n).map((j) => chart(`tau${j}`, `torque${j}_N_m`, `Motor torque τ${j}`, "N m", false, false, false)),
    ...joints(n).map((j) => chart(`d${j}`, `deflection${j}_rad`, `Joint deflection q${j} − qe${j}`, "rad", false, false, false)),
  ];
}

/** The law strip's values under the cursor: [column, heading, factor to the shown unit]. */
export function cursor_columns(n) {
  return [...joints(n).map((j) => [`e${j}_rad`, `e${j} (rad)`]), ["ex_m", "ex (µm)", 1e6], ["ey_m", "ey (µm)", 1e6]];
}

/** The manual gain fields: {key, label, gain ("kp" | "kd"), joint (0-based)}, every Kp, then every Kd. */
export function gain_fields(n) {
  const fields = [];
  for (const [gain, name] of [["kp", "Kp"], ["kd", "Kd"]]) {
    for (const j of joints(n)) fields.push({ key: `${gain}${j}`, label: `${name} joint ${j}`, gain, joint: j - 1 });
  }
  return fields;
}
