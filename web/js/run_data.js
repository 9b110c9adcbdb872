// The samples of one run as the page received them, frame by frame, kept as
// one table with a shared time column (what uPlot draws): no DOM.
//
// Each law's samples in a frame are decimated on their own, so the laws'
// times differ. A frame's columns are merged on the union of their times,
// a law without a sample at a time getting null there (uPlot leaves a gap
// or, with spanGaps, joins across it).

/** The per-law quantities the page keeps, as named in the protocol's `samples`. */
export const kQuantities = Object.freeze(["e1_rad", "e2_rad", "ex_m", "ey_m"]);

/**
 * Joins tables that each have a sorted time column: `tables[k] = {t: [..],
 * columns: [[..], ..]}`. Returns {t, columns} with the sorted union of the
 * times and every table's columns, in order, null where a table has no
 * sample at a time. Equal times (to the last bit) are merged.
 */
export function join_tables(tables) {
  const times = [];
  for (const table of tables) for (const t of table.t) if (Number.isFinite(t)) times.push(t);
  times.sort((a, b) => a - b);
  const t = [];
  for (const value of times) if (t.length === 0 || t[t.length - 1] !== value) t.push(value);
  const columns = [];
  for (const table of tables) {
    const aligned = table.columns.map(() => new Array(t.length).fill(null));
    for (let i = 0; i < table.t.length; ++i) {
      // Binary search: a table need not be sorted for this to stay bounded.
      const row = lower_bound(t, table.t[i]);
      if (t[row] !== table.t[i]) continue;
      table.columns.forEach((column, c) => { aligned[c][row] = finite_or_null(column[i]); });
    }
    columns.push(...aligned);
  }
  return { t, columns };
}

function lower_bound(sorted, value) {
  let lo = 0;
  let hi = sorted.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (sorted[mid] < value) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

function finite_or_null(value) {
  return typeof value === "number" && Number.isFinite(value) ? value : null;
}

/** The samples of one run: per law, the quantities of kQuantities, on a shared time column. */
export class RunData {
  /** @param {string[]} labels the laws' labels, in the order of the `started` message */
  constructor(labels) {
    this.labels_ = [...labels];
    this.t_ = [];
    // columns_[law][quantity]: arrays aligned with t_.
    this.columns_ = this.labels_.map(() => kQuantities.map(() => []));
    this.last_seq_ = -1;
  }

  labels() {
    return [...this.labels_];
  }

  size() {
    return this.t_.length;
  }

  /**
   * Appends one `frame` message's samples. Frames must come in order; a
   * frame with a seq not above the last one's is ignored (returns false).
   * Samples at or before the last time already held are dropped, so the time
   * column stays strictly increasing.
   */
  append_frame(frame) {
    if (typeof frame.seq === "number") {
      if (frame.seq <= this.last_seq_) return false;
      this.last_seq_ = frame.seq;
    }
    const last_t = this.t_.length ? this.t_[this.t_.length - 1] : -Infinity;
    const tables = this.labels_.map((label, i) => {
      const law = (frame.laws ?? []).find((l) => l.label === label) ?? frame.laws?.[i];
      const samples = law?.samples;
      if (!samples || !Array.isArray(samples.t_s)) return { t: [], columns: kQuantities.map(() => []) };
      const keep = [];
      samples.t_s.forEach((t, k) => { if (typeof t === "number" && t > last_t) keep.push(k); });
      return {
        t: keep.map((k) => samples.t_s[k]),
        columns: kQuantities.map((q) => keep.map((k) => (samples[q] ?? [])[k])),
      };
    });
    const joined = join_tables(tables);
    for (const t of joined.t) this.t_.push(t);
    this.labels_.forEach((_, law) => {
      kQuantities.forEach((_, q) => {
        const column = joined.columns[law * kQuantities.length + q];
        const target = this.columns_[law][q];
        for (const v of column) target.push(v);
      });
    });
    return true;
  }

  /** The shared time column (s); do not modify. */
  times() {
    return this.t_;
  }

  /** Law `law`'s column of `quantity` (one of kQuantities), aligned with times(); do not modify. */
  column(law, quantity) {
    return this.columns_[law][kQuantities.indexOf(quantity)];
  }

  /** Tip error |p - pd| (m) of law `law` at each time, null where absent. */
  tip_error(law) {
    const ex = this.column(law, "ex_m");
    const ey = this.column(law, "ey_m");
    return ex.map((x, i) => (x === null || ey[i] === null ? null : Math.hypot(x, ey[i])));
  }

  /**
   * The samples as CSV: a header `t_s,<label>_e1_rad,...` (one column per
   * law and quantity), one row per time; an absent sample is an empty field.
   * Numbers use the shortest text that reads back to the same double.
   */
  to_csv() {
    const quote = (text) => (/[",\n]/.test(text) ? `"${text.replaceAll('"', '""')}"` : text);
    const header = ["t_s"];
    for (const label of this.labels_) for (const q of kQuantities) header.push(quote(`${label}_${q}`));
    const lines = [header.join(",")];
    for (let i = 0; i < this.t_.length; ++i) {
      const row = [String(this.t_[i])];
      for (const law of this.columns_) for (const column of law) row.push(column[i] === null ? "" : String(column[i]));
      lines.push(row.join(","));
    }
    return lines.join("\n") + "\n";
  }
}

/** A RunData of a REST result (result.schema.json with series): for overlays. */
export function run_from_result(result) {
  const run = new RunData(result.laws.map((law) => law.label));
  run.append_frame({ laws: result.laws.map((law) => ({ label: law.label, samples: law.series })) });
  return run;
}
