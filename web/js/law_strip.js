// The strip above the charts: one row per law with its colour (a button
// that hides or shows the law on every chart), its status (settled at t,
// not settled, diverged at t, with the reason in plain words), the key
// metrics, and the values of every chart's quantity under the cursor.
// The reference run's laws follow, dashed.
import { el } from "./dom.js";
import { format_number } from "./format.js";
import { law_status } from "./law_status.js";
import { value_at } from "./charts.js";
import { checked_metric } from "./converged_number.js";
import { cursor_columns, kPaperJoints } from "./joint_columns.js";

export class LawStrip {
  /** @param {HTMLTableElement} table; handlers {on_toggle(key), is_hidden(key), on_zoom(t_s): show the time up to a divergence} */
  constructor(table, handlers) {
    this.table_ = table;
    this.handlers_ = handlers;
    this.rows_ = [];   // {key, cells, run, law}
    this.cursor_t_ = null;
    this.columns_ = cursor_columns(kPaperJoints);  // [column, heading, factor] under the cursor
  }

  /**
   * The robot's joint count: one cursor column per joint's error. The rows are built again at once, with the
   * entries they show, so that no cursor move or frame meets rows of the old column count. True when it changed.
   */
  set_joint_count(n) {
    const columns = cursor_columns(n);
    if (columns.length === this.columns_.length) return false;
    this.columns_ = columns;
    // More than two joints' columns: narrower law and status columns where the page is narrow (style.css).
    this.table_.classList.toggle("many-joints", n > 2);
    if (this.rows_.length) this.set_rows(this.rows_.map((r) => r.entry));
    return true;
  }

  /**
   * The laws to show: entries {key, label, color, dashed, laws_run (RunData), index, result_law (or null),
   * duration_s, playing}.
   */
  set_rows(entries) {
    const first = (text) => el("th", { scope: "col", rowSpan: 2, text });
    const head = el("thead", {}, [
      el("tr", {}, [first("Law"), first("Status"), first("max |ex| (mm)"), first("max |ey| (mm)"), first("final |p − pd| (µm)"),
        el("th", { scope: "colgroup", class: "cursor-head", colSpan: this.columns_.length, id: "cursor-head", text: "last sample" })]),
      el("tr", {}, this.columns_.map(([, title]) => el("th", { scope: "col", class: "cursor-unit", text: title }))),
    ]);
    const body = el("tbody");
    this.rows_ = entries.map((entry) => {
      const toggle = el("button", { type: "button", class: "law-toggle", "aria-pressed": "true",
        title: "show or hide this law on every chart" }, [
        el("span", { class: `swatch${entry.dashed ? " dashed" : ""}`, style: `--swatch:${entry.color}` }),
        document.createTextNode(entry.label)]);
      toggle.title = `${entry.label}: show or hide on every chart`;
      toggle.addEventListener("click", () => this.handlers_.on_toggle(entry.key));
      const cells = {
        law: el("th", { scope: "row" }, [toggle]),
        status: el("td", { class: "status" }),
        ex: el("td", { class: "num" }), ey: el("td", { class: "num" }), final: el("td", { class: "num" }),
        cursor: this.columns_.map(() => el("td", { class: "num cursor" })),
      };
      const row = el("tr", { "data-key": entry.key, "data-label": entry.label }, [cells.law, cells.status, cells.ex, cells.ey,
        cells.final, ...cells.cursor]);
      body.append(row);
      const r = { entry, row, cells, toggle };
      this.fill_(r);
      return r;
    });
    this.table_.replaceChildren(head, body);
    this.sync_visibility();
    this.show_cursor(this.cursor_t_);
  }

  /**
   * Refreshes statuses and metrics (a frame or a result arrived), and, unless `last_sample` is false,
   * the values at the last sample while no cursor is on a chart (a playing run's last sample moves on).
   */
  refresh(entries, { last_sample = true } = {}) {
    entries.forEach((entry, i) => {
      const r = this.rows_[i];
      if (!r || r.entry.key !== entry.key) return;
      r.entry = entry;
      this.fill_(r);
      if (last_sample && this.cursor_t_ === null) this.fill_cursor_(r, null);
    });
  }

  sync_visibility() {
    for (const r of this.rows_) {
      const hidden = this.handlers_.is_hidden(r.entry.key);
      r.toggle.setAttribute("aria-pressed", hidden ? "false" : "true");
      r.row.classList.toggle("hidden-law", hidden);
    }
  }

  /** The values at time t (s) under the cursor, or the last ones when t is null. */
  show_cursor(t) {
    this.cursor_t_ = t;
    const head = this.table_.querySelector("#cursor-head");
    if (head) head.textContent = t === null ? "at the last sample (point at a chart for values)" : `under the cursor, t = ${format_number(t, 4)} s`;
    for (const r of this.rows_) this.fill_cursor_(r, t);
  }

  /** Row r's values at time t (s), or at its law's last sample when t is null. */
  fill_cursor_(r, t) {
    const law = r.entry.run?.law(r.entry.index);
    const at = t ?? (law && law.t.length ? law.t[law.t.length - 1] : null);
    // A diverged law's last sample is the runaway state the integrator stopped at (errors of 1e135 rad):
    // it has no value at the end of the run; under the cursor, before the divergence, it has.
    const diverged_at_end = t === null && (r.entry.result_law?.status ?? law?.status) === "diverged";
    this.columns_.forEach(([name, , factor], c) => {
      const v = diverged_at_end ? null : value_at(law, name, at);
      const text = v === null || v === undefined ? "–" : format_number(v * (factor ?? 1), 3);
      // Frames come 50 times a second: touch the DOM only when the text changed.
      if (r.cells.cursor[c].textContent !== text) {
        r.cells.cursor[c].textContent = text;
        r.cells.cursor[c].title = text;  // the whole value where a narrow cell cuts it
      }
    });
  }

  fill_(r) {
    const { entry, cells, row } = r;
    // While a live run plays, a diverged law's frames carry its status only: its last held sample
    // (the last finite state the server sent) is where it diverged.
    const held = entry.run?.law(entry.index);
    const last_t = held?.t?.length ? held.t[held.t.length - 1] : undefined;
    const law = entry.result_law ??
      { status: held?.status ?? "running", end_time_s: held?.status === "diverged" ? last_t : undefined };
    // Frames come 50 times a second: touch the DOM only when something shown changed.
    const signature = JSON.stringify([law.status, law.end_time_s, law.metrics, law.divergence, entry.duration_s,
      law.convergence?.metrics]);
    if (signature === r.signature) return;
    r.signature = signature;
    const status = law_status(law, entry.duration_s);
    row.dataset.status = law.status ?? "running";
    row.dataset.state = status.state;
    cells.status.className = `status state-${status.state}`;
    // A divergence's reason is said in the row; the other states' explanations are tooltips.
    const headline = el("strong", { text: status.text });
    const shown = status.state === "diverged" && Number.isFinite(law.end_time_s) && this.handlers_.on_zoom
      ? el("button", { type: "button", class: "zoom-to", title: "zoom the charts in on the divergence" }, [headline])
      : headline;
    if (shown !== headline) shown.addEventListener("click", () => this.handlers_.on_zoom(law.end_time_s));
    cells.status.replaceChildren(shown,
      status.state === "diverged" && status.detail ? el("span", { class: "why", text: ` ${status.detail}` }) : document.createTextNode(""));
    cells.status.title = status.technical ? `solver: ${status.technical}` : status.detail;
    const m = law.metrics;
    const diverged = law.status === "diverged";
    // A diverged law has no metrics: its reason takes their three columns, so that a long one
    // stays a few lines high where the page is narrow (their cells keep their "–" for the tests' text).
    cells.status.colSpan = diverged ? 4 : 1;
    for (const cell of [cells.ex, cells.ey, cells.final]) cell.hidden = diverged;
    // Once the server has checked the run, noise reads "< bound" and an unconverged number ends in "*".
    const fill = (cell, name, scale, unit) => {
      const shown = m && !diverged ? checked_metric(law, name, m[name], { scale, unit })
        : { text: diverged ? "–" : "…", title: "", verdict: "unchecked" };
      cell.textContent = shown.text;
      cell.title = shown.title;
      cell.className = `num verdict-${shown.verdict}`;
    };
    fill(cells.ex, "max_abs_ex_m", 1e3, "mm");
    fill(cells.ey, "max_abs_ey_m", 1e3, "mm");
    fill(cells.final, "final_tip_error_m", 1e6, "µm");
  }
}
