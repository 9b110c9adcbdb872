// The series columns a preview asks for (no DOM): the shown charts'
// quantities, then the top views' poses and the tip path's points, which
// are always drawn. index.html's first script asks the same for the first
// preview before this module loads (tests/web/unit/early_requests.test.mjs).
import { kChartKinds } from "./charts.js";
import { kPageJoints, pose_column_names } from "./joint_columns.js";

/** Columns of the top views (poses at the cursor) and of the tip path. */
export const kAlwaysDrawnColumns = Object.freeze(pose_column_names(kPageJoints));

/** The charts a stored view ({charts: [ids]}, see app.js) shows: its known ids, or the defaults. */
export function shown_charts(view) {
  const ids = Array.isArray(view?.charts) ? view.charts : kChartKinds.filter((k) => k.shown).map((k) => k.id);
  return ids.filter((id) => kChartKinds.some((k) => k.id === id));
}

/** The columns to ask for when the charts `shown_ids` (ids of kChartKinds) are shown, in kChartKinds' order. */
export function preview_columns(shown_ids) {
  const columns = new Set(kChartKinds.filter((k) => shown_ids.includes(k.id)).map((k) => k.quantity));
  for (const c of kAlwaysDrawnColumns) columns.add(c);
  return [...columns];
}
