// The scenario controls, each a slider with its number box: per law its
// t_r5% (log scale; moving it switches the law to gains from t_r5%), its
// manual gains, its own parameters and its own model errors; the shared
// model errors; the motor inertia; the timing; the move. The law boxes
// follow the law registry (GET /api/v1/laws: labels, gain rule and units,
// parameters), and laws can be added, duplicated and removed. Every edit
// goes through ScenarioState and hands its patch to `on_change(patch,
// phase, key)`: phase "drag" while a slider moves, "commit" when a value is
// final, "typed" when it is final and came from a number box; `key` names the control (the undo history merges a burst of edits
// of one control). A change of the law list calls `on_laws_changed(key)`
// instead, after which the page renders the controls again.
import { el, select_field } from "./dom.js";
import { format_pair } from "./format.js";
import { gain_fields } from "./joint_columns.js";
import { forward_kinematics, inverse_kinematics, reach_annulus, reachability } from "./kinematics.js";
import { add_law_row, law_box_actions } from "./law_list_controls.js";
import { law_parameter_fields } from "./law_parameter_fields.js";
import { law_notch_field, start_modes_Hz } from "./law_notch_field.js";
import { law_shaper_field } from "./law_shaper_field.js";
import { kMaxPageLaws, new_law } from "./law_list.js";
import { LawRegistry, unit_text } from "./law_registry.js";
import { get_modal } from "./rest_api.js";
import { compose_merge_patches } from "./merge_patch.js";
import { slider_field } from "./slider_field.js";

const kDeg = 180 / Math.PI;

/** The model errors a law's model can carry, in %, with the scenario format's limits. */
const kErrorKeys = [["inertia", "Inertia"], ["stiffness", "Stiffness"], ["damping", "Damping"], ["friction", "Friction"]];
const kErrorSpec = { unit: "%", range: [-50, 50], limits: [-90, 200] };

/**
 * Gain slider ranges of a law by its gain rule: the eq. 9 (computed-torque)
 * laws' gains are in 1/s^2 and 1/s, the eq. 10 laws' in N m/rad and N m s/rad;
 * units from the registry (none when it could not be read).
 */
function gain_specs(descriptor) {
  const eq10 = descriptor.gain_rule === "eq10";
  const units = descriptor.gain_units ?? {};
  return {
    kp: { unit: unit_text(units.kp), range: eq10 ? [10, 1e6] : [1, 1e7], limits: [0, 1e12], log: true },
    kd: { unit: unit_text(units.kd), range: eq10 ? [0.1, 1e4] : [0.1, 1e5], limits: [0, 1e9], log: true },
  };
}

/** "Kp = a / b 1/s², Kd = c / d 1/s": a law's gains with the units of its gain rule (none when unknown). */
function gains_text(gains, specs) {
  const pair = (values, unit) => format_pair(values, 6) + (unit ? ` ${unit}` : "");
  return `Kp = ${pair(gains.kp, specs.kp.unit)}, Kd = ${pair(gains.kd, specs.kd.unit)}`;
}

/** " (eq. 9)", or "" when the law's gain rule is unknown (no registry). */
function equation_text(eq) {
  return eq ? ` (eq. ${eq})` : "";
}

let structure_edits = 0;  // each change of the law list is its own undo step (a unique history key)

export class Controls {
  /**
   * @param {HTMLElement} root the element the controls go in
   * @param {{on_change: (patch: object, phase: string, key: string) => void, on_laws_changed: (key: string) => void}} handlers
   */
  constructor(root, handlers) {
    this.root_ = root;
    this.handlers_ = handlers;
    this.state_ = null;
    this.lengths_ = [0.324489, 0.275019];
    this.law_parts_ = [];
    this.colors_ = [];
    // Until GET /api/v1/laws answers: every law under its own label or JSON name, no parameters.
    this.registry_ = new LawRegistry([]);
    this.registry_known_ = false;
    this.laws_section_node_ = null;
    this.last_gains_ = null;  // the laws of the last show_gains, shown again when the law boxes are rebuilt
    this.focus_after_render_ = null;  // id of the control a keyboard user lands on after a change of the law list
  }

  /** The law list the boxes follow (until GET /api/v1/laws answers, one without parameters). */
  registry() {
    return this.registry_;
  }

  /** The law registry arrived (or its fallback): the law boxes are built again from it. */
  set_registry(registry) {
    this.registry_ = registry;
    this.registry_known_ = true;
    if (!this.state_ || !this.laws_section_node_) return;
    const section = this.laws_section_();
    this.laws_section_node_.replaceWith(section);
    this.laws_section_node_ = section;
    this.sync_noise_();
    if (this.last_gains_) this.show_gains(this.last_gains_);
  }

  /**
   * Link lengths (m) of the robot the server ran, one per joint: the move's
   * kinematics, and the per-joint fields (gains, motor inertias, the move's
   * angles, notch centres), which are built again when the joint count
   * changes. True when it did.
   */
  set_lengths(lengths_m) {
    const rebuilt = lengths_m.length !== this.lengths_.length;
    this.lengths_ = lengths_m;
    if (rebuilt && this.state_) this.render(this.state_, this.colors_);
    else if (this.state_) this.update_reach_();
    return rebuilt;
  }

  /** The robot's joint count (that of the lengths last set). */
  joints_() {
    return this.lengths_.length;
  }

  /** Builds every control from a ScenarioState; `colors[i]` is law i's colour. */
  render(state, colors) {
    this.state_ = state;
    this.colors_ = colors;
    this.last_gains_ = null;
    this.laws_section_node_ = this.laws_section_();
    this.root_.replaceChildren(this.laws_section_node_, this.errors_section_(), this.plant_section_(), this.timing_section_(),
      this.move_section_());
    this.sync_noise_();
    this.update_reach_();
    if (this.focus_after_render_) document.getElementById(this.focus_after_render_)?.focus();
    this.focus_after_render_ = null;
  }

  /** The gains each law uses (from a result or `started`): shown under its t_r5%. */
  show_gains(laws) {
    this.last_gains_ = laws;
    laws.forEach((law, i) => {
      const parts = this.law_parts_[i];
      if (!parts || !law.gains) return;
      parts.gains = law.gains;
      const manual = this.state_.gain_mode(i) === "manual";
      const name = this.state_.laws()[i]?.law;
      const eq = equation_text(this.registry_.equation(name));
      const values = gains_text(law.gains, gain_specs(this.registry_.describe(name)));
      parts.derived.textContent = manual
        ? `Gains given: ${values}. t_r5% is not used; move it to take the gains from t_r5%${eq}.`
        : `Gains from t_r5%${eq}: ${values}.`;
      parts.derived.dataset.mode = manual ? "manual" : "tr5";
      parts.tr5.row.classList.toggle("unused", manual);
      if (!manual) {
        for (const { key, gain, joint } of gain_fields(this.joints_())) parts.fields[key]?.set(law.gains[gain][joint]);
      }
    });
  }

  emit_(patch, phase, key) {
    if (patch && Object.keys(patch).length) this.handlers_.on_change(patch, phase, key);
  }

  laws_section_() {
    const section = el("fieldset", { class: "group laws" }, [el("legend", { text: "Control laws" })]);
    if (this.registry_known_ && !this.registry_.available()) {
      section.append(el("p", { id: "law-registry-status", class: "note error", role: "status",
        text: `The law list could not be read (${this.registry_.problem()}): the laws are named by their JSON names, ` +
          "without their own parameters; the runs are not affected." }));
    }
    this.law_parts_ = this.state_.laws().map((law, i) => {
      const box = el("fieldset", { class: "law", "data-law-index": String(i), "data-law": law.law });
      const parts = this.fill_law_(box, i);
      section.append(box);
      return parts;
    });
    section.append(this.add_law_row_());
    return section;
  }

  /** The laws the Add picker offers: the registry's, or without one the kinds on the page. */
  addable_laws_() {
    const kinds = this.registry_.available() && this.registry_.laws().length
      ? this.registry_.laws().map((law) => law.name)
      : [...new Set(this.state_.laws().map((law) => law.law))];
    return kinds.map((name) => {
      const law = this.registry_.describe(name);
      return [name, law.label, law.summary];
    });
  }

  add_law_row_() {
    return add_law_row({ options: this.addable_laws_(), count: this.state_.laws().length, max: kMaxPageLaws,
      on_add: (name) => this.change_laws_(this.state_.add_law(new_law(this.registry_.describe(name)), this.label_of_), "law-add",
        `law-${this.state_.laws().length - 1}-tr5-slider`) });
  }

  /** The server's default label of a law without one. */
  label_of_ = (name) => this.registry_.label(name);

  /** After an edit of the law list: the page renders the controls again, and the focus goes to `focus_id` (the law's t_r5%). */
  change_laws_(patch, what, focus_id) {
    if (!patch) return;
    structure_edits += 1;
    this.focus_after_render_ = focus_id;
    this.handlers_.on_laws_changed?.(`${what}-${structure_edits}`);
  }

  fill_law_(box, i) {
    const law = this.state_.laws()[i];
    const prefix = `law-${i}`;
    const descriptor = this.registry_.describe(law.law);
    const name = descriptor.label;
    const label = law.label || name;
    const count = this.state_.laws().length;
    const actions = law_box_actions({ prefix, label, count, max: kMaxPageLaws,
      on_duplicate: () => this.change_laws_(this.state_.duplicate_law(i, this.label_of_), "law-duplicate", `law-${i + 1}-tr5-slider`),
      on_remove: () => this.change_laws_(this.state_.remove_law(i), "law-remove",
        `law-${Math.min(i, this.state_.laws().length - 1)}-tr5-slider`) });
    const legend = el("legend", {}, [el("span", { class: "swatch", style: `--swatch:${this.colors_[i]}` }),
      // The registry's name after a label that does not say it ("Feedforward (Feedforward + PD)", not "Composite 2 (Composite)").
      el("span", { class: "law-name", text: label.startsWith(name) ? label : `${label} (${name})` })]);
    // Duplicate and Remove at the right, what the law does beside and under them (its source in the tooltip;
    // no summary without the registry).
    const head = el("div", { class: "law-head" }, [actions]);
    if (descriptor.summary) {
      head.append(el("p", { class: "law-summary", text: descriptor.summary,
        title: descriptor.source ? `${descriptor.summary} (source: ${descriptor.source})` : descriptor.summary }));
    }
    const parameters = law_parameter_fields({ prefix, descriptor, values: law.parameters ?? {},
      on_change: (parameter, value, phase) =>
        this.emit_(this.state_.set_law_parameter(i, parameter, value), phase, `${prefix}-param-${parameter}`) });
    const shaper = law_shaper_field({ prefix, value: law.input_shaper?.type ?? "none", pose: law.input_shaper?.pose ?? "start",
      on_change: (type) => {
        shaper.tuned_at.row.hidden = type === "none";
        this.emit_(this.state_.set_law_shaper(i, type), "commit", `${prefix}-shaper`);
      },
      on_pose_change: (pose) => this.emit_(this.state_.set_law_shaper_pose(i, pose), "commit", `${prefix}-shaper-pose`) });
    const notch = law_notch_field({ prefix, value: law.notch, modes: () => start_modes_Hz(this.state_.scenario(), this.lengths_, get_modal),
      on_change: (value, phase, key) => this.emit_(this.state_.set_law_notch(i, value), phase, key), joints: this.joints_() });
    const tr5 = slider_field({ id: `${prefix}-tr5`, label: "t_r5%", unit: "s", value: law.tr5_s ?? 0.1, range: [0.002, 1],
      limits: [0.0001, 100], log: true }, (value, phase) => {
      const was_manual = this.state_.gain_mode(i) === "manual";
      this.emit_(this.state_.set_law_tr5(i, value), phase, `${prefix}-tr5`);
      if (was_manual) {
        this.law_parts_[i].derived.textContent = `Gains from t_r5%${equation_text(this.registry_.equation(law.law))}: computing…`;
        this.law_parts_[i].derived.dataset.mode = "tr5";
        this.law_parts_[i].tr5.row.classList.remove("unused");
      }
    });
    const derived = el("output", { id: `${prefix}-derived`, for: `${prefix}-tr5`, class: "derived", "aria-live": "polite" });
    const specs = gain_specs(descriptor);
    const seed = law.gains ?? { kp: Array(this.joints_()).fill(1), kd: Array(this.joints_()).fill(1) };
    const fields = {};
    const manual = el("details", { class: "manual-gains" }, [el("summary", { text: "Gains (manual)" })]);
    for (const { key, label, gain: k, joint: j } of gain_fields(this.joints_())) {
      fields[key] = slider_field({ id: `${prefix}-${key}`, label, ...specs[k], value: seed[k][j] }, (value, phase) => {
        const gains = structuredClone(this.state_.laws()[i].gains ?? this.law_parts_[i].gains ?? seed);
        gains[k][j] = value;
        this.emit_(this.state_.set_law_gains(i, gains), phase, `${prefix}-${key}`);
      });
      manual.append(fields[key].row);
    }
    const own = this.state_.laws()[i].model_error_percent;
    const own_box = el("input", { type: "checkbox", id: `${prefix}-own-errors`, checked: Boolean(own) });
    const errors = el("div", { class: "own-errors", hidden: !own });
    const error_fields = {};
    for (const [key, label] of kErrorKeys) {
      error_fields[key] = slider_field({ id: `${prefix}-error-${key}`, label, ...kErrorSpec, value: own?.[key] ?? 0 },
        (value, phase) => {
          const current = { inertia: 0, stiffness: 0, damping: 0, friction: 0, ...this.state_.laws()[i].model_error_percent };
          current[key] = value;
          this.emit_(this.state_.set_law_errors(i, current), phase, `${prefix}-error-${key}`);
        });
      errors.append(error_fields[key].row);
    }
    own_box.addEventListener("change", () => {
      errors.hidden = !own_box.checked;
      const shared = Object.fromEntries(kErrorKeys.map(([key]) => [key, this.state_.get(`model_error_percent.${key}`)]));
      if (own_box.checked) for (const [key] of kErrorKeys) error_fields[key].set(shared[key]);
      this.emit_(this.state_.set_law_errors(i, own_box.checked ? shared : null), "commit", `${prefix}-own-errors`);
    });
    const own_row = el("div", { class: "check" }, [own_box,
      el("label", { for: `${prefix}-own-errors`, text: "Own model errors (instead of the shared ones)" })]);
    box.replaceChildren(legend, head, tr5.row, derived, ...parameters.rows, shaper.row, notch.row, manual, own_row, errors);
    return { derived, tr5, fields, gains: law.gains ?? null, parameters };
  }

  /** Sets every noise parameter to 0 (continuous timing refuses noise); returns the patch ({} when none was set). */
  zero_noise_() {
    let patch = {};
    this.state_.laws().forEach((law, i) => {
      for (const parameter of this.registry_.describe(law.law).parameters) {
        if (!parameter.noise || !law.parameters?.[parameter.name]) continue;
        patch = compose_merge_patches(patch, this.state_.set_law_parameter(i, parameter.name, 0));
        this.law_parts_[i]?.parameters.set(parameter.name, 0);
      }
    });
    return patch;
  }

  /** Noise parameters are editable with sampled timing only. */
  sync_noise_() {
    const sampled = this.state_.get("timing.mode") === "sampled";
    for (const parts of this.law_parts_) parts.parameters.sync_timing(sampled);
  }

  errors_section_() {
    const section = el("fieldset", { class: "group" }, [el("legend", { text: "Model errors (shared)" })]);
    section.append(el("p", { class: "hint", text: "The controllers' parameter is the true one times (1 + e/100), for every law without its own." }));
    for (const [key, label] of kErrorKeys) {
      const path = `model_error_percent.${key}`;
      const field = slider_field({ id: `error-${key}`, label, ...kErrorSpec, value: this.state_.get(path) },
        (value, phase) => this.emit_(this.state_.set(path, value), phase, `error-${key}`));
      section.append(field.row);
    }
    return section;
  }

  plant_section_() {
    const section = el("fieldset", { class: "group" }, [el("legend", { text: "Motors" })]);
    const jm = this.state_.get("plant.motor_inertia_kg_m2");
    const last = this.joints_() - 1;
    for (let j = 0; j <= last; ++j) {
      const all = last === 1 ? "both" : "all";
      const field = slider_field({ id: `motor-inertia-${j + 1}`, label: `Motor inertia ${j + 1}`, unit: "kg m²", value: jm[j] ?? 0,
        range: [0, 0.003], limits: [0, 1000],
        hint: j === last ? `${all} 0: the reduced-order plant (paper eq. 3); ${all} > 0: full order` : undefined },
      (value, phase) => this.emit_(this.state_.set_element("plant.motor_inertia_kg_m2", j, value, this.joints_()), phase, `motor-inertia-${j + 1}`));
      section.append(field.row);
    }
    return section;
  }

  timing_section_() {
    const section = el("fieldset", { class: "group" }, [el("legend", { text: "Timing" })]);
    const duration = slider_field({ id: "duration", label: "Duration", unit: "s", value: this.state_.get("duration_s"),
      range: [0.5, 10], limits: [0.001, 60], hint: "simulated time, the move included" },
    (value, phase) => this.emit_(this.state_.set("duration_s", value), phase, "duration"));
    const mode = select_field("timing-mode", "Control", [["continuous", "continuous"], ["sampled", "sampled (zero-order hold)"]],
      this.state_.get("timing.mode"));
    const rate = slider_field({ id: "timing-rate", label: "Rate", unit: "Hz", value: this.state_.get("timing.rate_Hz"),
      range: [100, 100000], limits: [10, 1e6], log: true },
    (value, phase) => this.emit_(this.state_.set("timing.rate_Hz", value), phase, "timing-rate"));
    const delay = slider_field({ id: "timing-delay", label: "Delay", unit: "samples", value: this.state_.get("timing.delay_samples"),
      range: [0, 10], limits: [0, 1000], integer: true },
    (value, phase) => this.emit_(this.state_.set("timing.delay_samples", value), phase, "timing-delay"));
    const sync = () => {
      const sampled = mode.select.value === "sampled";
      rate.set_disabled(!sampled);
      delay.set_disabled(!sampled);
    };
    sync();
    mode.select.addEventListener("change", () => {
      // Continuous timing requires delay 0 and no sensor noise (docs/scenario-format.md).
      let patch = mode.select.value === "continuous"
        ? this.state_.set("timing", { ...this.state_.get("timing"), mode: "continuous", delay_samples: 0 })
        : this.state_.set("timing", { mode: "sampled", rate_Hz: this.state_.get("timing.rate_Hz"), delay_samples: this.state_.get("timing.delay_samples") });
      if (mode.select.value === "continuous") {
        delay.set(0);
        patch = compose_merge_patches(patch, this.zero_noise_());
      }
      sync();
      this.sync_noise_();
      this.emit_(patch, "commit", "timing-mode");
    });
    section.append(duration.row, mode.row, rate.row, delay.row);
    return section;
  }

  move_section_() {
    const section = el("fieldset", { class: "group" }, [el("legend", { text: "Move" })]);
    const space = select_field("move-space", "Space", [["joint", "joint (deg)"], ["cartesian", "Cartesian (mm)"]],
      this.state_.get("move.space"));
    const elbow = select_field("move-elbow", "Elbow", [["negative", "negative (q2 < 0)"], ["positive", "positive (q2 > 0)"]],
      this.state_.get("move.elbow"));
    // Inverse kinematics is the two-link closed form (the server refuses a Cartesian move on other arms).
    if (this.joints_() !== 2) {
      space.select.disabled = true;
      elbow.select.disabled = true;
      space.select.title = `Cartesian moves need a two-joint arm; this robot has ${this.joints_()} joints`;
    }
    // The septic keeps the jerk continuous, which the flatness law's
    // feedforward needs (docs/model.md section 5); the quintic is the paper's.
    const profile = select_field("move-profile", "Profile",
      [["quintic", "quintic (paper)"], ["septic", "septic"]], this.state_.get("move.profile"));
    profile.row.querySelector("label").title = "quintic: s = 10 t^3 - 15 t^4 + 6 t^5, the paper's move, whose jerk " +
      "jumps at both ends; septic: s = 35 t^4 - 84 t^5 + 70 t^6 - 20 t^7, slower for the same limits, with a continuous " +
      "jerk and a bounded fourth derivative, for the flatness law.";
    profile.select.addEventListener("change",
      () => this.emit_(this.state_.set("move.profile", profile.select.value), "commit", "move-profile"));
    const points = el("div", { class: "points" });
    const reach = el("output", { id: "move-reach", "aria-live": "polite", class: "reach" });
    this.move_parts_ = { space, elbow, points, reach };
    this.fill_points_();
    space.select.addEventListener("change", () => {
      const to_cartesian = (q) => forward_kinematics(q, this.lengths_);
      const to_joint = (p, branch) => inverse_kinematics(p, this.lengths_, branch);
      this.emit_(this.state_.set_move_space(space.select.value, to_cartesian, to_joint), "commit", "move-space");
      this.fill_points_();
      this.update_reach_();
    });
    elbow.select.addEventListener("change", () => this.emit_(this.state_.set("move.elbow", elbow.select.value), "commit", "move-elbow"));
    section.append(space.row, elbow.row, profile.row, points, reach);
    return section;
  }

  fill_points_() {
    const cartesian = this.state_.get("move.space") === "cartesian";
    // Shown in deg (joint) or mm (Cartesian); the scenario holds rad or m.
    const factor = cartesian ? 1e3 : kDeg;
    const unit = cartesian ? "mm" : "deg";
    const names = cartesian ? ["x", "y"] : this.lengths_.map((_, j) => `q${j + 1}`);
    const reach_mm = reach_annulus(this.lengths_)[1] * 1e3;
    const { points } = this.move_parts_;
    points.replaceChildren();
    for (const which of ["start", "goal"]) {
      const values = this.state_.get(`move.${which}`);
      for (let j = 0; j < names.length; ++j) {
        const id = `move-${which}-${j + 1}`;
        const range = cartesian ? [-Math.round(reach_mm), Math.round(reach_mm)] : [-180, 180];
        const field = slider_field({ id, label: `${which === "start" ? "Start" : "Goal"} ${names[j]}`, unit,
          value: Number(((values[j] ?? 0) * factor).toPrecision(8)), range, limits: cartesian ? [-1e4, 1e4] : [-360, 360] },
        (value, phase) => {
          this.emit_(this.state_.set_element(`move.${which}`, j, value / factor, names.length), phase, id);
          this.update_reach_();
        });
        points.append(field.row);
      }
    }
  }

  /** The reachability check: Cartesian points in the annulus, or the tip positions of a joint move. */
  update_reach_() {
    if (!this.move_parts_) return;
    const cartesian = this.state_.get("move.space") === "cartesian";
    const lines = [];
    let ok = true;
    for (const which of ["start", "goal"]) {
      const value = this.state_.get(`move.${which}`);
      if (cartesian) {
        const check = reachability(value, this.lengths_);
        ok = ok && check.ok;
        lines.push(`${which}: ${check.message}`);
        for (const j of [1, 2]) {
          this.move_parts_.points.querySelector(`#move-${which}-${j}`)?.setAttribute("aria-invalid", check.ok ? "false" : "true");
        }
      } else {
        const tip = forward_kinematics(value, this.lengths_);
        lines.push(`${which} tip: (${(tip[0] * 1e3).toFixed(1)}, ${(tip[1] * 1e3).toFixed(1)}) mm`);
      }
    }
    const { reach } = this.move_parts_;
    reach.textContent = lines.join("; ");
    reach.className = ok ? "reach" : "reach error";
  }
}
