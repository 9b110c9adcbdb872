// The scenario being edited and the live-protocol patches that edits make
// (no DOM). The scenario is the JSON of docs/scenario-format.md; edits go
// through the set_* methods, each of which returns the JSON Merge Patch that
// brings the server's copy to the same state.
import { copy_label, effective_label, kMaxPageLaws, unique_label } from "./law_list.js";
import { apply_merge_patch, compose_merge_patches } from "./merge_patch.js";

/** Defaults of docs/scenario-format.md for the fields the controls show (SI units). */
export const kScenarioDefaults = Object.freeze({
  "duration_s": 2,
  "plant.motor_inertia_kg_m2": [0, 0],
  "plant.dry_friction": true,
  "move.space": "joint",
  "move.elbow": "negative",
  "move.profile": "quintic",
  "timing.mode": "sampled",
  "timing.rate_Hz": 10000,
  "timing.delay_samples": 0,
  "model_error_percent.inertia": 0,
  "model_error_percent.stiffness": 0,
  "model_error_percent.damping": 0,
  "model_error_percent.friction": 0,
  "precision_band_m": 1e-6,
});

/** Builds {a: {b: value}} from "a.b". */
export function patch_for_path(path, value) {
  const keys = path.split(".");
  const patch = {};
  let node = patch;
  keys.forEach((key, i) => {
    if (i === keys.length - 1) node[key] = value;
    else node = node[key] = {};
  });
  return patch;
}

export class ScenarioState {
  /** @param {object} scenario a scenario document (copied). */
  constructor(scenario) {
    this.scenario_ = structuredClone(scenario);
  }

  /** A deep copy of the scenario as edited. */
  scenario() {
    return structuredClone(this.scenario_);
  }

  /** The value at a dotted path, or its documented default when absent. */
  get(path) {
    let node = this.scenario_;
    for (const key of path.split(".")) {
      if (node === null || typeof node !== "object" || !(key in node)) return structuredClone(kScenarioDefaults[path]);
      node = node[key];
    }
    return structuredClone(node);
  }

  /** Sets the value at a dotted path; returns the patch. */
  set(path, value) {
    return this.apply_(patch_for_path(path, value));
  }

  /**
   * Sets element `index` of a per-joint array at `path` (e.g. move.start) of
   * `length` entries (the robot's joints; a default or shorter array is
   * padded with zeros); returns the patch (the whole array).
   */
  set_element(path, index, value, length = 2) {
    const array = this.get(path) ?? [];
    while (array.length < length) array.push(0);
    array[index] = value;
    return this.set(path, array);
  }

  laws() {
    return structuredClone(this.scenario_.laws ?? []);
  }

  /** "tr5" when law i's gains come from tr5_s, "manual" when it gives gains. */
  gain_mode(i) {
    return this.scenario_.laws[i].gains ? "manual" : "tr5";
  }

  /**
   * Law i takes its gains from tr5_s (s): explicit gains are removed, since
   * they would override tr5_s. The patch carries the whole laws array (the
   * protocol replaces arrays).
   */
  set_law_tr5(i, tr5_s) {
    const laws = this.laws();
    laws[i].tr5_s = tr5_s;
    delete laws[i].gains;
    return this.apply_({ laws });
  }

  /** Law i uses explicit gains {kp: [2], kd: [2]}; tr5_s is kept for reference. */
  set_law_gains(i, gains) {
    const laws = this.laws();
    laws[i].gains = structuredClone(gains);
    return this.apply_({ laws });
  }

  /**
   * Law i's own model errors ({inertia, stiffness, damping, friction} in %),
   * or null to use the scenario's shared ones again.
   */
  set_law_errors(i, errors) {
    const laws = this.laws();
    if (errors) laws[i].model_error_percent = structuredClone(errors);
    else delete laws[i].model_error_percent;
    return this.apply_({ laws });
  }

  /** Switches law i between "tr5" and "manual"; `gains` seeds the manual gains (e.g. the derived ones). */
  set_gain_mode(i, mode, gains) {
    if (mode === "manual") return this.set_law_gains(i, gains);
    const laws = this.laws();
    return this.set_law_tr5(i, laws[i].tr5_s ?? 0.1);
  }

  /**
   * Law i's own parameter `name` (registry units) takes `value`; the others
   * keep theirs (absent ones: the registry's defaults).
   */
  set_law_parameter(i, name, value) {
    const laws = this.laws();
    laws[i].parameters = { ...laws[i].parameters, [name]: value };
    return this.apply_({ laws });
  }

  /**
   * Law i's input shaper: "none" removes it; "zv", "zvd" or "ei" keeps the
   * law's other shaper settings (modes, vibration_tolerance) if it had any.
   */
  set_law_shaper(i, type) {
    const laws = this.laws();
    if (type === "none") delete laws[i].input_shaper;
    else laws[i].input_shaper = { ...laws[i].input_shaper, type };
    return this.apply_({ laws });
  }

  /** Law i's shaper tuning pose ("start" or "goal", laws[].input_shaper.pose); the law has a shaper. */
  set_law_shaper_pose(i, pose) {
    const laws = this.laws();
    laws[i].input_shaper = { ...laws[i].input_shaper, pose };
    return this.apply_({ laws });
  }

  /** Law i's notch filter ({frequency_Hz, depth_dB, width}, laws[].notch); null removes it. */
  set_law_notch(i, notch) {
    const laws = this.laws();
    if (notch === null) delete laws[i].notch;
    else laws[i].notch = structuredClone(notch);
    return this.apply_({ laws });
  }

  /**
   * The laws' labels as the server names them: a law's own, or
   * `registry_label(law name)` (the server's default) when it has none.
   */
  law_labels(registry_label = (name) => name) {
    return this.laws().map((law) => effective_label(law, registry_label));
  }

  /**
   * Appends `law` (a laws[] entry) with its label made unique among the
   * laws' (`registry_label` as for law_labels); returns the patch, or null
   * when the page holds `max` laws already.
   */
  add_law(law, registry_label = (name) => name, max = kMaxPageLaws) {
    const laws = this.laws();
    if (laws.length >= max) return null;
    const added = structuredClone(law);
    added.label = unique_label(effective_label(added, registry_label), this.law_labels(registry_label));
    laws.push(added);
    return this.apply_({ laws });
  }

  /** Inserts a copy of law i after it, labelled "<label> (copy)" (unique); null at `max` laws. */
  duplicate_law(i, registry_label = (name) => name, max = kMaxPageLaws) {
    const laws = this.laws();
    if (laws.length >= max || !laws[i]) return null;
    const copy = structuredClone(laws[i]);
    copy.label = copy_label(effective_label(laws[i], registry_label), this.law_labels(registry_label));
    laws.splice(i + 1, 0, copy);
    return this.apply_({ laws });
  }

  /** Removes law i; null when it is the only one (a scenario has at least one law). */
  remove_law(i) {
    const laws = this.laws();
    if (laws.length <= 1 || !laws[i]) return null;
    laws.splice(i, 1);
    return this.apply_({ laws });
  }

  /**
   * Changes the move's space, converting start and goal so the move stays
   * the same: joint (rad) <-> Cartesian (m). `to_cartesian(q)` and
   * `to_joint(p, elbow)` are the robot's kinematics.
   */
  set_move_space(space, to_cartesian, to_joint) {
    const current = this.get("move.space");
    if (current === space) return {};
    const start = this.get("move.start");
    const goal = this.get("move.goal");
    const elbow = this.get("move.elbow");
    const convert = space === "cartesian" ? to_cartesian : (p) => to_joint(p, elbow);
    const converted = [convert(start), convert(goal)];
    if (converted.some((p) => p === null)) return {};
    return this.apply_({ move: { space, start: converted[0], goal: converted[1] } });
  }

  apply_(patch) {
    this.scenario_ = apply_merge_patch(this.scenario_, patch);
    return patch;
  }
}

/**
 * Collects patches and sends them as `update`s, at most one every
 * `delay_ms` (the controls' debounce): a change after a quiet spell goes out
 * at once, changes in quick succession (typing, a held arrow key) are merged
 * and go out `delay_ms` after the previous update. Patches not yet confirmed by a `started`
 * are sent again with the next update, so an update the server refused
 * (an `error`) does not leave the server's scenario behind the page's:
 * applying a merge patch twice has the effect of applying it once.
 */
export class PatchQueue {
  /**
   * @param {(patch: object, id: string, changed_at_ms: number) => void} send sends one update;
   *   changed_at_ms is the clock (options.now) at the first change the update carries
   * @param {{delay_ms?: number, set_timer?: Function, clear_timer?: Function, now?: () => number}} options
   */
  constructor(send, options = {}) {
    this.send_ = send;
    this.delay_ms_ = options.delay_ms ?? 50;
    this.set_timer_ = options.set_timer ?? ((f, ms) => setTimeout(f, ms));
    this.clear_timer_ = options.clear_timer ?? ((t) => clearTimeout(t));
    this.now_ = options.now ?? (() => performance.now());
    this.changed_at_ms_ = null;  // when the first change not yet sent was made
    this.last_sent_at_ms_ = null;
    this.unconfirmed_ = null;  // the composed patch not yet confirmed
    this.timer_ = null;
    this.counter_ = 0;
    this.last_sent_id_ = null;
    this.dirty_since_send_ = false;
  }

  /** Adds a patch: sent now, or with any others added meanwhile `delay_ms` after the previous update. */
  add(patch) {
    if (!patch || Object.keys(patch).length === 0) return;
    this.unconfirmed_ = this.unconfirmed_ ? compose_merge_patches(this.unconfirmed_, patch) : structuredClone(patch);
    const now = this.now_();
    if (!this.dirty_since_send_) this.changed_at_ms_ = now;
    this.dirty_since_send_ = true;
    if (this.timer_ !== null) return;
    const wait_ms = this.last_sent_at_ms_ === null ? 0 : this.last_sent_at_ms_ + this.delay_ms_ - now;
    if (wait_ms <= 0) {
      this.flush();
      return;
    }
    this.timer_ = this.set_timer_(() => {
      this.timer_ = null;
      this.flush();
    }, wait_ms);
  }

  /** Sends now; returns the id sent, or null when there was nothing to send. */
  flush() {
    if (this.timer_ !== null) this.clear_timer_(this.timer_);
    this.timer_ = null;
    if (!this.unconfirmed_ || !this.dirty_since_send_) return null;
    this.counter_ += 1;
    const id = `u${this.counter_}`;
    this.last_sent_id_ = id;
    this.dirty_since_send_ = false;
    this.last_sent_at_ms_ = this.now_();
    this.send_(structuredClone(this.unconfirmed_), id, this.changed_at_ms_);
    return id;
  }

  /** A `started` replied to `id`: if it is the last update and nothing changed since, all is confirmed. */
  confirm(id) {
    if (id === this.last_sent_id_ && !this.dirty_since_send_) this.unconfirmed_ = null;
  }

  /** Forgets every pending patch (a `start` sent the whole scenario). */
  clear() {
    if (this.timer_ !== null) this.clear_timer_(this.timer_);
    this.timer_ = null;
    this.unconfirmed_ = null;
    this.dirty_since_send_ = false;
  }

  /** The patch not yet confirmed, or null. */
  pending() {
    return this.unconfirmed_ ? structuredClone(this.unconfirmed_) : null;
  }
}
