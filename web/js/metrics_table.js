// The metrics table (the columns of the paper's Table 4) for each law,
// filled from the `finished` message; while a run plays it shows each law's
// status (a diverged law is marked at once).
import { format_number, format_pair, format_time_s, format_um } from "./format.js";
import { law_color } from "./law_colors.js";

const kHeaders = [
  ["Law", ""], ["Status", ""], ["max |ex|", "mm"], ["max |ey|", "mm"], ["mean |p - pd|", "µm"],
  ["std |p - pd|", "µm"], ["time to 1 µm", "s"], ["final |p - pd|", "µm"], ["tr5%", "s"], ["Kp", ""], ["Kd", ""],
];

export class MetricsTable {
  /** @param {HTMLTableElement} table */
  constructor(table, note) {
    this.table_ = table;
    this.note_ = note;
    this.rows_ = [];
  }

  /** A new run: one row per law, metrics pending. */
  set_run(started) {
    const head = this.table_.createTHead();
    head.replaceChildren();
    const header_row = head.insertRow();
    const band_um = (started.precision_band_m ?? 1e-6) * 1e6;
    for (const [name, unit] of kHeaders) {
      const th = document.createElement("th");
      th.scope = "col";
      th.textContent = name.replace("1 µm", `${format_number(band_um, 3)} µm`) + (unit ? ` (${unit})` : "");
      header_row.append(th);
    }
    for (const body of [...this.table_.tBodies]) body.remove();
    const body = this.table_.createTBody();
    this.rows_ = started.laws.map((law, i) => {
      const row = body.insertRow();
      row.dataset.label = law.label;
      const cells = kHeaders.map(() => row.insertCell());
      const swatch = document.createElement("span");
      swatch.className = "swatch";
      swatch.style.background = law_color(i);
      cells[0].replaceChildren(swatch, document.createTextNode(law.label));
      cells[8].textContent = law.tr5_s === undefined || law.tr5_s === null ? "–" : format_number(law.tr5_s);
      cells[9].textContent = gains_text(law.gains?.kp);
      cells[10].textContent = gains_text(law.gains?.kd);
      this.set_status_(row, cells, "running");
      for (let c = 2; c <= 7; ++c) cells[c].textContent = "…";
      return { label: law.label, row, cells };
    });
    this.note_.textContent = "Running; the metrics come when the run has been played to its end.";
    this.table_.dataset.filled = "false";
  }

  /** Per-law status from a frame. */
  update_status(frame_laws) {
    for (const law of frame_laws) {
      const entry = this.rows_.find((r) => r.label === law.label);
      if (entry && law.status) this.set_status_(entry.row, entry.cells, law.status);
    }
  }

  /** The `finished` message: every column. */
  fill(finished) {
    for (const law of finished.laws) {
      const entry = this.rows_.find((r) => r.label === law.label);
      if (!entry) continue;
      const m = law.metrics ?? {};
      const c = entry.cells;
      this.set_status_(entry.row, c, law.status, law.diverged_reason, law.end_time_s);
      c[2].textContent = format_number(scale(m.max_abs_ex_m, 1e3));
      c[3].textContent = format_number(scale(m.max_abs_ey_m, 1e3));
      c[4].textContent = format_um(m.mean_tip_error_m);
      c[5].textContent = format_um(m.std_tip_error_m);
      // A law that diverged never settles for good, whatever its samples before it ended say.
      c[6].textContent = law.status === "diverged" ? "never (diverged)" : format_time_s(m.time_to_goal_precision_s);
      c[7].textContent = format_um(m.final_tip_error_m);
      if (law.gains) {
        c[9].textContent = gains_text(law.gains.kp);
        c[10].textContent = gains_text(law.gains.kd);
      }
    }
    const reasons = finished.laws.filter((law) => law.status === "diverged" && law.diverged_reason)
      .map((law) => `${law.label} diverged: ${law.diverged_reason}.`);
    this.note_.textContent = "Metrics over the whole run; a diverged law's metrics cover the time until it diverged. " +
      "Time to 1 µm: when the tip enters the precision band around the goal for good, the move included, as in the paper's Table 4 (never: it did not). " + reasons.join(" ");
    this.table_.dataset.filled = "true";
  }

  /** The status; a diverged law's reason (often long: a CVODE message) goes in the cell's tooltip. */
  set_status_(row, cells, status, reason = "", end_time_s = null) {
    row.dataset.status = status;
    const at = typeof end_time_s === "number" ? ` at ${format_number(end_time_s, 3)} s` : "";
    cells[1].textContent = status === "diverged" ? `diverged (unstable)${at}` : status;
    cells[1].title = reason || "";
    cells[1].className = `status status-${status}`;
  }
}

/** Joint 1 / joint 2 gains; one number when both joints have the same (the paper's tables). */
function gains_text(pair) {
  if (Array.isArray(pair) && pair.length === 2 && pair[0] === pair[1]) return format_number(pair[0], 6);
  return format_pair(pair);
}

function scale(value, factor) {
  return typeof value === "number" ? value * factor : value;
}
