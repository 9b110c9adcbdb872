// The metrics table (the columns of the paper's Table 4) for each law of
// the current run and, when a run is pinned as the reference, the
// reference's row and the difference under each law. A diverged law's
// metrics are never shown as numbers (they would read as good tracking):
// its row says "diverged at t".
import { el } from "./dom.js";
import { format_number, format_pair } from "./format.js";
import { law_status } from "./law_status.js";
import { checked_metric } from "./converged_number.js";

/** The columns: header, unit, the result's metric, its display scale, value of a result law (in display units). */
const column = (name, unit, metric, scale, extra = {}) =>
  ({ name, unit, metric, scale, value: (l) => l.metrics?.[metric] * scale, ...extra });
export const kMetricColumns = Object.freeze([
  column("max |ex|", "mm", "max_abs_ex_m", 1e3),
  column("max |ey|", "mm", "max_abs_ey_m", 1e3),
  column("mean |p − pd|", "µm", "mean_tip_error_m", 1e6),
  column("std |p − pd|", "µm", "std_tip_error_m", 1e6),
  column("time to 1 µm", "s", "time_to_goal_precision_s", 1, { never: true,
    value: (l) => l.metrics?.time_to_goal_precision_s }),
  column("final |p − pd|", "µm", "final_tip_error_m", 1e6),
]);

/** A spatial robot's (its metrics have max_abs_ez_m): max |ez| after max |ey|. */
const kSpatialMetricColumns = Object.freeze([...kMetricColumns.slice(0, 2), column("max |ez|", "mm", "max_abs_ez_m", 1e3),
  ...kMetricColumns.slice(2)]);

/** The columns for these result laws. */
export function metric_columns(laws) {
  return laws?.some((l) => typeof l?.metrics?.max_abs_ez_m === "number") ? kSpatialMetricColumns : kMetricColumns;
}

/** Joint 1 / joint 2 gains; one number when both joints have the same (the paper's tables). */
export function gains_text(pair) {
  if (Array.isArray(pair) && pair.length === 2 && pair[0] === pair[1]) return format_number(pair[0], 6);
  return format_pair(pair);
}

/** The text of one metric cell of a result law. */
export function metric_text(law, column) {
  return metric_cell(law, column).text;
}

/**
 * The text and tooltip of one metric cell: once the server has checked the
 * run (law.convergence), "< bound" for integration noise and "*" for a
 * number that did not converge (converged_number.js).
 */
export function metric_cell(law, column) {
  const dash = { text: "–", title: "", verdict: "unchecked" };
  if (law.status === "diverged") return dash;
  const v = column.value(law);
  const never = column.never && (v === null || v === undefined);
  if (!never && (typeof v !== "number" || !Number.isFinite(v))) return dash;
  return checked_metric(law, column.metric, never ? null : law.metrics[column.metric],
    { scale: column.scale, digits: 4, unit: column.unit, never: column.never });
}

/** The difference live − reference of one metric, signed, or "" when either is not a number. */
export function metric_difference(live, reference, column) {
  if (live.status === "diverged" || reference.status === "diverged") return "";
  const a = column.value(live);
  const b = column.value(reference);
  if (typeof a !== "number" || typeof b !== "number" || !Number.isFinite(a) || !Number.isFinite(b)) return "";
  const d = a - b;
  return d === 0 ? "0" : `${d > 0 ? "+" : "−"}${format_number(Math.abs(d), 3)}`;
}

export class MetricsTable {
  /** @param {HTMLTableElement} table @param {HTMLElement} note */
  constructor(table, note) {
    this.table_ = table;
    this.note_ = note;
  }

  /**
   * Fills the table: `laws` are result laws (REST or `finished`) or null
   * while a run plays; `reference` = {name, laws, labels} or null.
   */
  show({ laws, labels, colors, band_m, duration_s, reference }) {
    const band = `${format_number((band_m ?? 1e-6) * 1e6, 3)} µm`;
    const columns = metric_columns(laws);
    this.columns_ = columns;
    const head = el("thead", {}, [el("tr", {}, [
      el("th", { scope: "col", text: "Law" }), el("th", { scope: "col", text: "Status" }),
      ...columns.map((c) => el("th", { scope: "col", text: `${c.name.replace("1 µm", band)} (${c.unit})` })),
      el("th", { scope: "col", text: "tr5% (s)" }), el("th", { scope: "col", text: "Kp" }), el("th", { scope: "col", text: "Kd" }),
    ])]);
    const body = el("tbody");
    labels.forEach((label, i) => {
      const law = laws?.[i] ?? null;
      body.append(this.row_(label, colors[i], law, duration_s, false));
      const ref = reference?.laws.find((l) => l.label === label);
      if (ref) {
        body.append(this.row_(`${label} (${reference.name})`, colors[i], ref, duration_s, true));
        if (law) {
          body.append(el("tr", { class: "difference", "data-label": `${label} difference` }, [
            el("th", { scope: "row", text: "difference" }), el("td", {}),
            ...columns.map((c) => el("td", { class: "num", text: metric_difference(law, ref, c) })),
            el("td", {}), el("td", {}), el("td", {})]));
        }
      }
    });
    this.table_.replaceChildren(head, body);
    this.table_.dataset.filled = laws ? "true" : "false";
    this.note_.textContent = laws
      ? `Metrics over the whole run. Time to ${band}: when the tip enters the precision band around the goal for good, ` +
        "the move included, as in the paper's Table 4 (never: it did not). A diverged law has no metrics."
      : "Playing: the metrics come when the run has been played to its end.";
  }

  row_(label, color, law, duration_s, is_reference) {
    const status = law ? law_status(law, duration_s) : { state: "running", text: "running", detail: "" };
    const swatch = el("span", { class: `swatch${is_reference ? " dashed" : ""}`, style: `--swatch:${color}` });
    const cells = [el("th", { scope: "row" }, [swatch, document.createTextNode(label)]),
      el("td", { class: `status state-${status.state}`, text: status.text, title: status.detail })];
    for (const c of this.columns_ ?? kMetricColumns) {
      const cell = law ? metric_cell(law, c) : { text: "…", title: "", verdict: "unchecked" };
      cells.push(el("td", { class: `num verdict-${cell.verdict}`, text: cell.text, title: cell.title }));
    }
    const tr5 = law?.settings?.tr5_s ?? law?.tr5_s;
    cells.push(el("td", { class: "num", text: typeof tr5 === "number" ? format_number(tr5, 4) : "–" }));
    cells.push(el("td", { class: "num", text: gains_text(law?.gains?.kp) }));
    cells.push(el("td", { class: "num", text: gains_text(law?.gains?.kd) }));
    return el("tr", { "data-label": label, "data-status": law?.status ?? "running", class: is_reference ? "reference" : "" }, cells);
  }
}
