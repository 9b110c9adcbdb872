// The scenario controls: laws (tr5% with the derived gains, or manual
// gains), model errors, timing (with the run's duration), motor inertia, the move (with a reachability
// check) and the playback speed. Every edit goes through ScenarioState and
// hands its patch to `on_patch`; the caller debounces and sends it.
import { el, number_field, read_number, select_field } from "./dom.js";
import { format_pair, input_text } from "./format.js";
import { forward_kinematics, inverse_kinematics, reachability } from "./kinematics.js";
import { law_color } from "./law_colors.js";
import { kLawNames } from "./scenario_state.js";

const kDeg = 180 / Math.PI;

export class Controls {
  /**
   * @param {HTMLElement} root the element the controls go in
   * @param {{on_patch: (patch: object) => void, on_speed: (speed) => void}} handlers
   */
  constructor(root, handlers) {
    this.root_ = root;
    this.handlers_ = handlers;
    this.state_ = null;
    this.lengths_ = [0.324489, 0.275019];
    this.derived_ = [];  // per law: the gains of the last `started`
    this.law_parts_ = [];
  }

  /** Link lengths (m) of the robot, for the move's kinematics. */
  set_lengths(lengths_m) {
    this.lengths_ = lengths_m;
    if (this.state_) this.update_reach_();
  }

  /** Builds every control from a ScenarioState (a preset was loaded). */
  render(state) {
    this.state_ = state;
    this.root_.replaceChildren(
      this.laws_section_(), this.errors_section_(), this.timing_section_(), this.plant_section_(), this.move_section_());
    this.update_reach_();
  }

  /** The `started` message: the gains each law uses (derived from tr5 or given). */
  show_started(started) {
    this.derived_ = started.laws.map((law) => law.gains);
    started.laws.forEach((law, i) => {
      const parts = this.law_parts_[i];
      if (!parts) return;
      parts.derived.textContent = `Kp = ${format_pair(law.gains?.kp, 6)}, Kd = ${format_pair(law.gains?.kd, 6)}` +
        (this.state_.gain_mode(i) === "tr5" ? " (from tr5%)" : " (given)");
    });
  }

  emit_(patch) {
    if (patch && Object.keys(patch).length) this.handlers_.on_patch(patch);
  }

  laws_section_() {
    const section = el("fieldset", { class: "group" }, [el("legend", { text: "Control laws" })]);
    this.law_parts_ = this.state_.laws().map((law, i) => {
      const box = el("fieldset", { class: "law", "data-law-index": String(i) });
      this.fill_law_(box, i);
      section.append(box);
      return box.parts;
    });
    return section;
  }

  fill_law_(box, i) {
    const law = this.state_.laws()[i];
    const prefix = `law-${i}`;
    const legend = el("legend", {}, [el("span", { class: "swatch", style: `background:${law_color(i)}` }),
      document.createTextNode(law.label && law.label !== kLawNames[law.law] && law.label !== law.law
        ? `${law.label} (${kLawNames[law.law] ?? law.law})` : kLawNames[law.law] ?? law.law)]);
    const mode = select_field(`${prefix}-mode`, "Gains", [["tr5", "from tr5%"], ["manual", "manual"]],
      this.state_.gain_mode(i));
    const tr5 = number_field(`${prefix}-tr5`, "tr5%", "s", input_text(law.tr5_s ?? 0.1),
      { min: 0.0001, max: 100, step: 0.0001,
        hint: `response time at 5 %; the gains follow from it by eq. ${law.law === "feedforward_pd" ? 10 : 9}` });
    const derived = el("output", { id: `${prefix}-derived`, for: `${prefix}-tr5`, class: "derived", "aria-live": "polite", text: "" });
    const gains = law.gains ?? this.derived_[i] ?? { kp: [0, 0], kd: [0, 0] };
    const unit_kp = law.law === "feedforward_pd" ? "N m/rad" : "1/s²";
    const unit_kd = law.law === "feedforward_pd" ? "N m s/rad" : "1/s";
    const fields = {
      kp1: number_field(`${prefix}-kp1`, "Kp joint 1", unit_kp, input_text(gains.kp[0]), { min: 0 }),
      kp2: number_field(`${prefix}-kp2`, "Kp joint 2", unit_kp, input_text(gains.kp[1]), { min: 0 }),
      kd1: number_field(`${prefix}-kd1`, "Kd joint 1", unit_kd, input_text(gains.kd[0]), { min: 0 }),
      kd2: number_field(`${prefix}-kd2`, "Kd joint 2", unit_kd, input_text(gains.kd[1]), { min: 0 }),
    };
    const manual = el("div", { class: "gains", hidden: this.state_.gain_mode(i) !== "manual" },
      Object.values(fields).map((f) => f.row));
    tr5.input.disabled = this.state_.gain_mode(i) === "manual";
    box.replaceChildren(legend, mode.row, tr5.row, derived, manual);
    box.parts = { derived };
    if (this.law_parts_[i]) this.law_parts_[i] = box.parts;

    mode.select.addEventListener("change", () => {
      const seed = this.state_.laws()[i].gains ?? this.derived_[i] ?? { kp: [1, 1], kd: [1, 1] };
      this.emit_(this.state_.set_gain_mode(i, mode.select.value, seed));
      this.fill_law_(box, i);
      box.querySelector(`#${prefix}-mode`).focus();
    });
    tr5.input.addEventListener("input", () => {
      const value = read_number(tr5.input);
      if (value !== null) this.emit_(this.state_.set_law_tr5(i, value));
    });
    for (const input of Object.values(fields).map((f) => f.input)) {
      input.addEventListener("input", () => {
        const v = Object.fromEntries(Object.entries(fields).map(([k, f]) => [k, read_number(f.input)]));
        if (Object.values(v).some((x) => x === null)) return;
        this.emit_(this.state_.set_law_gains(i, { kp: [v.kp1, v.kp2], kd: [v.kd1, v.kd2] }));
      });
    }
  }

  errors_section_() {
    const section = el("fieldset", { class: "group" }, [el("legend", { text: "Model errors of the controllers" })]);
    section.append(el("p", { class: "hint", text: "The controllers' parameter is the true one times (1 + e/100); a law's own errors, when it has them, replace these." }));
    for (const [key, label] of [["inertia", "Inertia"], ["stiffness", "Stiffness"], ["damping", "Damping"], ["friction", "Friction"]]) {
      const path = `model_error_percent.${key}`;
      const field = number_field(`error-${key}`, label, "%", input_text(this.state_.get(path)), { min: -90, max: 200, step: 1 });
      field.input.addEventListener("input", () => {
        const value = read_number(field.input);
        if (value !== null) this.emit_(this.state_.set(path, value));
      });
      section.append(field.row);
    }
    return section;
  }

  timing_section_() {
    const section = el("fieldset", { class: "group" }, [el("legend", { text: "Timing" })]);
    const mode = select_field("timing-mode", "Control", [["continuous", "continuous"], ["sampled", "sampled (zero-order hold)"]],
      this.state_.get("timing.mode"));
    const rate = number_field("timing-rate", "Rate", "Hz", input_text(this.state_.get("timing.rate_Hz")), { min: 10, max: 1e6, step: 100 });
    const delay = number_field("timing-delay", "Delay", "samples", input_text(this.state_.get("timing.delay_samples")), { min: 0, max: 1000, step: 1 });
    // The simulated time (s). The move's own length comes from the robot's
    // limits; a run shorter than it ends before the goal, and the run line
    // above the charts shows both.
    const duration = number_field("duration", "Duration", "s", input_text(this.state_.get("duration_s")),
      { min: 0.01, max: 60, step: 0.1, hint: "simulated time, the move included" });
    const sync = () => {
      const sampled = mode.select.value === "sampled";
      rate.input.disabled = !sampled;
      delay.input.disabled = !sampled;
    };
    sync();
    mode.select.addEventListener("change", () => {
      // Continuous timing requires delay 0 (docs/scenario-format.md).
      const patch = mode.select.value === "continuous"
        ? this.state_.set("timing", { ...this.state_.get("timing"), mode: "continuous", delay_samples: 0 })
        : this.state_.set("timing.mode", "sampled");
      if (mode.select.value === "continuous") delay.input.value = "0";
      sync();
      this.emit_(patch);
    });
    rate.input.addEventListener("input", () => {
      const value = read_number(rate.input);
      if (value !== null) this.emit_(this.state_.set("timing.rate_Hz", value));
    });
    delay.input.addEventListener("input", () => {
      const value = read_number(delay.input);
      if (value !== null) this.emit_(this.state_.set("timing.delay_samples", Math.round(value)));
    });
    duration.input.addEventListener("input", () => {
      const value = read_number(duration.input);
      if (value !== null) this.emit_(this.state_.set("duration_s", value));
    });
    section.append(duration.row, mode.row, rate.row, delay.row);
    return section;
  }

  plant_section_() {
    const section = el("fieldset", { class: "group" }, [el("legend", { text: "Motors" })]);
    const jm = this.state_.get("plant.motor_inertia_kg_m2");
    const hint = "both 0: the reduced-order plant (paper eq. 3); both > 0: full order";
    const fields = [0, 1].map((j) => number_field(`motor-inertia-${j + 1}`, `Motor inertia ${j + 1}`, "kg m²",
      input_text(jm[j]), { min: 0, max: 1000, step: 0.0001, hint: j === 1 ? hint : undefined }));
    for (const [j, field] of fields.entries()) {
      field.input.addEventListener("input", () => {
        const value = read_number(field.input);
        if (value !== null) this.emit_(this.state_.set_element("plant.motor_inertia_kg_m2", j, value));
      });
      section.append(field.row);
    }
    return section;
  }

  move_section_() {
    const section = el("fieldset", { class: "group" }, [el("legend", { text: "Move" })]);
    const space = select_field("move-space", "Space", [["joint", "joint (deg)"], ["cartesian", "Cartesian (mm)"]],
      this.state_.get("move.space"));
    const elbow = select_field("move-elbow", "Elbow", [["negative", "negative (q2 < 0)"], ["positive", "positive (q2 > 0)"]],
      this.state_.get("move.elbow"));
    const points = el("div", { class: "points" });
    const reach = el("output", { id: "move-reach", "aria-live": "polite", class: "reach" });
    this.move_parts_ = { space, elbow, points, reach };
    this.fill_points_();
    space.select.addEventListener("change", () => {
      const to_cartesian = (q) => forward_kinematics(q, this.lengths_);
      const to_joint = (p, branch) => inverse_kinematics(p, this.lengths_, branch);
      this.emit_(this.state_.set_move_space(space.select.value, to_cartesian, to_joint));
      this.fill_points_();
      this.update_reach_();
    });
    elbow.select.addEventListener("change", () => this.emit_(this.state_.set("move.elbow", elbow.select.value)));
    section.append(space.row, elbow.row, points, reach);
    return section;
  }

  fill_points_() {
    const cartesian = this.state_.get("move.space") === "cartesian";
    // Shown in deg (joint) or mm (Cartesian); the scenario holds rad or m.
    const factor = cartesian ? 1e3 : kDeg;
    const unit = cartesian ? "mm" : "deg";
    const names = cartesian ? ["x", "y"] : ["q1", "q2"];
    const { points } = this.move_parts_;
    points.replaceChildren();
    for (const which of ["start", "goal"]) {
      const values = this.state_.get(`move.${which}`);
      for (const j of [0, 1]) {
        const field = number_field(`move-${which}-${j + 1}`, `${which === "start" ? "Start" : "Goal"} ${names[j]}`, unit,
          input_text(values[j] * factor, 8), { step: cartesian ? 1 : 0.5 });
        field.input.addEventListener("input", () => {
          const value = read_number(field.input);
          if (value === null) return;
          this.emit_(this.state_.set_element(`move.${which}`, j, value / factor));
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
