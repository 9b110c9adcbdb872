// The samples of one run as the page received them, one buffer per law: no
// DOM. The live protocol decimates each law on its own and lets a frame's
// laws cover different spans (api/live-protocol.md), so a law's samples are
// appended after that law's own last time, never after another law's: the
// page holds exactly what the server sent for each law. The charts draw the
// laws on the union of their times (joined()), with nulls where a law has no
// sample, which uPlot joins across (spanGaps).

import { kPaperJoints, series_column_names } from "./joint_columns.js";

/** The joints a law's columns hold, 1..n, from the link angles it carries (qe1_rad, qe2_rad, ...). */
export function recorded_joints(law) {
  const joints = [];
  while (law.columns.has(`qe${joints.length + 1}_rad`) || law.columns.has(`e${joints.length + 1}_rad`)) joints.push(joints.length + 1);
  return joints;
}

/**
 * Joins tables that each have a sorted time column: `tables[k] = {t: [..],
 * columns: [[..], ..]}`. Returns {t, columns} with the sorted union of the
 * times and every table's columns, in order, null where a table has no
 * sample at a time. Equal times (to the last bit) are merged.
 */
export function join_tables(tables) {
  // Each table's times are sorted (a law's own samples), so a k-way merge gives their union in
  // O(n k) without sorting; an unsorted table (not from this page) is sorted first.
  const sorted = tables.map((table) => (is_sorted(table.t) ? table : sort_table(table)));
  const t = [];
  const cursors = sorted.map(() => 0);
  for (;;) {
    let next = Infinity;
    for (let k = 0; k < sorted.length; ++k) {
      const times = sorted[k].t;
      while (cursors[k] < times.length && !Number.isFinite(times[cursors[k]])) cursors[k] += 1;
      if (cursors[k] < times.length && times[cursors[k]] < next) next = times[cursors[k]];
    }
    if (next === Infinity) break;
    t.push(next);
    for (let k = 0; k < sorted.length; ++k) while (cursors[k] < sorted[k].t.length && sorted[k].t[cursors[k]] === next) cursors[k] += 1;
  }
  const columns = [];
  for (const table of sorted) {
    const aligned = table.columns.map(() => new Array(t.length).fill(null));
    let row = 0;
    for (let i = 0; i < table.t.length; ++i) {
      const time = table.t[i];
      if (!Number.isFinite(time)) continue;
      while (t[row] < time) row += 1;
      for (let c = 0; c < table.columns.length; ++c) aligned[c][row] = finite_or_null(table.columns[c][i]);
    }
    columns.push(...aligned);
  }
  return { t, columns };
}

/** Whether every law holds the same finite times, to the last bit. */
function shares_times(laws) {
  if (laws.length === 0) return false;
  const first = laws[0].t;
  for (let i = 0; i < first.length; ++i) if (!Number.isFinite(first[i])) return false;
  return laws.every((law) => law.t.length === first.length && law.t.every((time, i) => time === first[i]));
}

function is_sorted(times) {
  for (let i = 1; i < times.length; ++i) if (!(times[i - 1] <= times[i])) return false;
  return true;
}

function sort_table(table) {
  const order = table.t.map((_, i) => i).filter((i) => Number.isFinite(table.t[i])).sort((a, b) => table.t[a] - table.t[b]);
  return { t: order.map((i) => table.t[i]), columns: table.columns.map((column) => order.map((i) => column[i])) };
}

/** The first index of `sorted` whose value is not below `value`. */
export function lower_bound(sorted, value) {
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

/** One law's samples: its own strictly increasing time column and the columns it was sent. */
class LawSamples {
  constructor(label) {
    this.label = label;
    this.t = [];
    this.columns = new Map();  // name -> values aligned with t (null: not finite on the wire)
    this.received = 0;         // samples the server sent for this law, kept or not
    this.status = "running";   // running | ok | diverged (from the frames)
    this.pose = null;          // the last frame's pose
  }

  column(name) {
    let values = this.columns.get(name);
    if (!values) {
      values = new Array(this.t.length).fill(null);
      this.columns.set(name, values);
    }
    return values;
  }

  /** Appends the samples (protocol/REST columns) after this law's last time; returns how many were kept. */
  append(samples) {
    const times = samples?.t_s;
    if (!Array.isArray(times)) return 0;
    this.received += times.length;
    const names = Object.keys(samples).filter((name) => name !== "t_s" && Array.isArray(samples[name]));
    for (const name of names) this.column(name);
    // The samples kept first, then column by column: a whole-run result is 2000 samples of about
    // 14 columns per law, and a lookup per value made this a tenth of a warm reload.
    const kept = [];
    for (let k = 0; k < times.length; ++k) {
      const t = times[k];
      if (typeof t !== "number" || !(this.t.length === 0 || t > this.t[this.t.length - 1])) continue;
      this.t.push(t);
      kept.push(k);
    }
    for (const [name, values] of this.columns) {
      const source = samples[name];
      for (const k of kept) values.push(finite_or_null(source?.[k]));
    }
    return kept.length;
  }
}

/** The samples of one run, per law. */
export class RunData {
  /** @param {string[]} labels the laws' labels, in the order of the `started` message (or the result) */
  constructor(labels) {
    this.laws_ = labels.map((label) => new LawSamples(label));
    this.last_seq_ = -1;
    this.version_ = 0;        // bumped at every change: joined() caches on it
    this.joined_cache_ = new Map();  // quantity -> {version, value}
    this.union_cache_ = null;
  }

  labels() {
    return this.laws_.map((law) => law.label);
  }

  law_count() {
    return this.laws_.length;
  }

  /** Samples held, all laws together. */
  size() {
    return this.laws_.reduce((sum, law) => sum + law.t.length, 0);
  }

  /** Law `i`'s own samples: {label, t, column(name), received, status, pose}; do not modify. */
  law(i) {
    return this.laws_[i];
  }

  /** Per law: {label, received, held, first_t, last_t}: what the tests compare with what the server sent. */
  accounting() {
    return this.laws_.map((law) => ({ label: law.label, received: law.received, held: law.t.length,
      first_t: law.t.length ? law.t[0] : null, last_t: law.t.length ? law.t[law.t.length - 1] : null }));
  }

  /**
   * Appends one `frame` message's samples. Frames must come in order; a
   * frame with a seq not above the last one's is ignored (returns false).
   * Each law's samples at or before that law's last time are dropped.
   */
  append_frame(frame) {
    if (typeof frame.seq === "number") {
      if (frame.seq <= this.last_seq_) return false;
      this.last_seq_ = frame.seq;
    }
    (frame.laws ?? []).forEach((entry, i) => {
      const law = this.laws_.find((l) => l.label === entry.label) ?? (entry.label === undefined ? this.laws_[i] : null);
      if (!law) return;
      law.append(entry.samples);
      if (entry.status) law.status = entry.status;
      if (entry.pose) law.pose = entry.pose;
    });
    this.version_ += 1;
    return true;
  }

  /**
   * The laws' columns of `quantity` on the union of their times:
   * {t, columns: [law 0, law 1, ..]}, null where a law has no sample;
   * cached until the next change.
   */
  joined(quantity) {
    const cached = this.joined_cache_.get(quantity);
    if (cached && cached.version === this.version_) return cached.value;
    const union = this.union_();
    const columns = this.laws_.map((law, i) => {
      const values = law.columns.get(quantity);
      if (values && !union.rows) return values.slice();  // the laws share their times: a copy is the column
      const out = new Array(union.t.length).fill(null);
      if (!values) return out;
      const rows = union.rows[i];
      for (let k = 0; k < rows.length; ++k) out[rows[k]] = values[k];
      return out;
    });
    const value = { t: union.t, columns };
    this.joined_cache_.set(quantity, { version: this.version_, value });
    return value;
  }

  /**
   * The union of the laws' times and, per law, the row of each of its
   * samples in it: computed once per change and shared by every quantity
   * (a chart per quantity redraws at every frame of a playback).
   */
  union_() {
    if (this.union_cache_?.version === this.version_) return this.union_cache_;
    // Most runs stream every law at the same times (rows: null, each law's sample k is row k): a
    // comparison instead of a merge, and no row tables, at every frame of a playback.
    if (shares_times(this.laws_)) {
      this.union_cache_ = { version: this.version_, t: this.laws_[0].t.slice(), rows: null };
      return this.union_cache_;
    }
    const joined = join_tables(this.laws_.map((law) => ({ t: law.t, columns: [law.t.map((_, k) => k)] })));
    const rows = this.laws_.map((law, i) => {
      const index = joined.columns[i];
      const out = new Array(law.t.length);
      for (let r = 0; r < index.length; ++r) if (index[r] !== null) out[index[r]] = r;
      return out;
    });
    this.union_cache_ = { version: this.version_, t: joined.t, rows };
    return this.union_cache_;
  }

  /**
   * The samples as CSV, one row per law and sample (the layout of the REST
   * API's CSV: `t_s,law,<columns>`), every column any law was sent; an
   * absent or non-finite value is an empty field. Numbers are JavaScript's
   * shortest text that reads back to the same double. `header_lines` go
   * first, each prefixed with "# " (read with a comment character, e.g.
   * pandas.read_csv(comment="#")).
   */
  to_csv(header_lines = []) {
    const quote = (text) => (/[",\n#]/.test(text) ? `"${text.replaceAll('"', '""')}"` : text);
    // In the REST API's series order (api/src/series_columns.cpp) for the laws' joints.
    const joints = Math.max(kPaperJoints, ...this.laws_.map((law) => recorded_joints(law).length));
    const order = series_column_names(joints, true);  // a planar run has no z columns: filtered out below
    const present = order.filter((name) => this.laws_.some((law) => law.columns.has(name)));
    const extra = [...new Set(this.laws_.flatMap((law) => [...law.columns.keys()]))].filter((n) => !order.includes(n));
    const names = [...present, ...extra];
    const lines = header_lines.map((line) => `# ${line.replaceAll("\n", " ")}`);
    lines.push(["t_s", "law", ...names].join(","));
    for (const law of this.laws_) {
      const label = quote(law.label);
      const columns = names.map((name) => law.columns.get(name));
      for (let k = 0; k < law.t.length; ++k) {
        const row = [String(law.t[k]), label];
        for (const values of columns) {
          const v = values ? values[k] : null;
          row.push(v === null || v === undefined ? "" : String(v));
        }
        lines.push(row.join(","));
      }
    }
    return lines.join("\n") + "\n";
  }
}

/** A RunData of a REST result (result.schema.json with series): the preview and overlays. */
export function run_from_result(result) {
  const run = new RunData(result.laws.map((law) => law.label));
  result.laws.forEach((law, i) => {
    const held = run.law(i);
    held.append(law.series ?? { t_s: [] });
    held.status = law.status ?? "ok";
  });
  run.version_ += 1;
  return run;
}

/**
 * The pose of a law's sample nearest to t (s; the last sample when t is
 * null) in the shape of a frame's `pose`, from the columns a REST result
 * carries (qd, qe, qe_est, tip); null when the law has none.
 */
export function pose_at(law, t) {
  if (!law || law.t.length === 0 || !law.columns.has("qe1_rad")) return null;
  let k = t === null ? law.t.length - 1 : Math.min(lower_bound(law.t, t), law.t.length - 1);
  if (k > 0 && t !== null && Math.abs(law.t[k - 1] - t) < Math.abs(law.t[k] - t)) k -= 1;
  const values = (names) => names.map((name) => law.columns.get(name)?.[k] ?? null);
  const joints = recorded_joints(law);
  const angles = (prefix) => values(joints.map((j) => `${prefix}${j}_rad`));
  return { t_s: law.t[k], qd_rad: angles("qd"), qe_rad: angles("qe"), qe_est_rad: angles("qe_est"),
    tip_m: values(law.columns.has("z_m") ? ["x_m", "y_m", "z_m"] : ["x_m", "y_m"]),
    tip_desired_m: values(law.columns.has("zd_m") ? ["xd_m", "yd_m", "zd_m"] : ["xd_m", "yd_m"]) };
}
