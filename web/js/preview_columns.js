// The series columns a preview asks for (no DOM): the shown charts'
// quantities, then the top views' poses and the tip path's points, which
// are always drawn, for the robot's joint count (joint_columns.js).
// index.html's first script asks the same for the first preview of the
// paper's two joints before this module loads
// (tests/web/unit/early_requests.test.mjs).
import { chart_kinds, kPaperJoints, pose_column_names } from "./joint_columns.js";

/** Columns of the top views (poses at the cursor) and of the tip path, for `joints` joints (and z for a spatial robot). */
export function always_drawn_columns(joints = kPaperJoints, spatial = false) {
  return pose_column_names(joints, spatial);
}

/** The charts a stored view ({charts: [ids]}, see app.js) shows for `joints` joints: its known ids, or the defaults. */
export function shown_charts(view, joints = kPaperJoints, spatial = false) {
  const kinds = chart_kinds(joints, spatial);
  const ids = Array.isArray(view?.charts) ? view.charts : kinds.filter((k) => k.shown).map((k) => k.id);
  return ids.filter((id) => kinds.some((k) => k.id === id));
}

/** The columns to ask for when the charts `shown_ids` are shown, in chart_kinds(joints)' order. */
export function preview_columns(shown_ids, joints = kPaperJoints, spatial = false) {
  const columns = new Set(chart_kinds(joints, spatial).filter((k) => shown_ids.includes(k.id)).map((k) => k.quantity));
  for (const c of always_drawn_columns(joints, spatial)) columns.add(c);
  return [...columns];
}
