// Undo and redo of setting changes (no DOM). The history holds scenario
// snapshots (JSON text); a burst of changes to one control (a slider being
// dragged, a held arrow key) is one step: a change with the same key
// within `merge_ms` of the previous one does not push a new step.

/**
 * The history key of an edit of control `key` in `phase`: a typed value is
 * a step apart from the slider steps just before it (and they from it), so
 * Ctrl+Z after typing takes back the typed value only.
 */
export function history_key(key, phase) {
  return phase === "typed" && key !== null ? `${key}:typed` : key;
}

export class SettingsHistory {
  /** @param {{limit?: number, merge_ms?: number, now?: () => number}} options */
  constructor(options = {}) {
    this.limit_ = options.limit ?? 200;   // steps kept: a bounded memory
    this.merge_ms_ = options.merge_ms ?? 800;
    this.now_ = options.now ?? (() => performance.now());
    this.undo_ = [];
    this.redo_ = [];
    this.last_key_ = null;
    this.last_at_ = -Infinity;
  }

  /**
   * Records that the settings are about to change from `before` (a
   * snapshot) by an edit of control `key`.
   */
  record(before, key) {
    const now = this.now_();
    const merge = key !== null && key === this.last_key_ && now - this.last_at_ < this.merge_ms_;
    this.last_key_ = key;
    this.last_at_ = now;
    if (merge) return;
    if (this.undo_.length && this.undo_[this.undo_.length - 1] === before) return;
    this.undo_.push(before);
    if (this.undo_.length > this.limit_) this.undo_.shift();
    this.redo_ = [];
  }

  /** The snapshot to go back to from `current`, or null when there is none. */
  undo(current) {
    if (!this.undo_.length) return null;
    this.redo_.push(current);
    this.last_key_ = null;
    return this.undo_.pop();
  }

  /** The snapshot to go forward to from `current`, or null. */
  redo(current) {
    if (!this.redo_.length) return null;
    this.undo_.push(current);
    this.last_key_ = null;
    return this.redo_.pop();
  }

  can_undo() {
    return this.undo_.length > 0;
  }

  can_redo() {
    return this.redo_.length > 0;
  }

  clear() {
    this.undo_ = [];
    this.redo_ = [];
    this.last_key_ = null;
  }
}
