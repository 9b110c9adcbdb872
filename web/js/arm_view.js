// Top view of the arm for each law (canvas): the desired pose faint, the
// true link pose in the law's colour and, for MBC, the link pose the law
// estimates (qe_est) dashed. Link lengths, one per joint, come from the
// robot the server ran (a result's or a `started`'s robot.lengths_m).
import { joint_positions, reach_annulus } from "./kinematics.js";
import { format_um } from "./format.js";

const kSize = 180;  // CSS px of each square view

export class ArmViews {
  /** @param {HTMLElement} container */
  constructor(container) {
    this.container_ = container;
    this.views_ = [];
    this.lengths_ = [0.325, 0.275];
    // Drawn only while on screen: during a playback the poses change 50 times a second, and the
    // top view is below the first screen (drawing it unseen took a fifth of the main thread).
    this.visible_ = true;
    if (typeof IntersectionObserver !== "undefined") {
      new IntersectionObserver((entries) => {
        this.visible_ = entries.some((e) => e.isIntersecting);
        if (this.visible_) for (const view of this.views_) this.draw_(view);
      }).observe(container);
    }
  }

  /** A new run: one view per law. `laws` are the `started` message's laws. */
  set_run(laws, lengths_m, colors) {
    this.lengths_ = lengths_m;
    this.container_.replaceChildren();
    this.views_ = laws.map((law, i) => {
      const figure = document.createElement("figure");
      figure.className = "arm";
      const canvas = document.createElement("canvas");
      const ratio = window.devicePixelRatio || 1;
      canvas.width = kSize * ratio;
      canvas.height = kSize * ratio;
      canvas.style.width = `${kSize}px`;
      canvas.style.height = `${kSize}px`;
      canvas.setAttribute("role", "img");
      canvas.setAttribute("aria-label", `Top view of the arm under ${law.label}`);
      const caption = document.createElement("figcaption");
      const swatch = document.createElement("span");
      swatch.className = "swatch";
      swatch.style.setProperty("--swatch", colors[i]);
      const text = document.createElement("span");
      caption.append(swatch, text);
      figure.append(canvas, caption);
      this.container_.append(figure);
      const view = { label: law.label, law: law.law, canvas, text, color: colors[i], pose: null, status: "running" };
      text.textContent = `${law.label}: waiting`;
      return view;
    });
    for (const view of this.views_) this.draw_(view);
  }

  /** The laws of a `frame`: each law's pose and status. */
  update(frame_laws) {
    frame_laws.forEach((law, i) => {
      const view = this.views_.find((v) => v.label === law.label) ?? this.views_[i];
      if (!view) return;
      if (law.pose) view.pose = law.pose;
      view.status = law.status ?? view.status;
      if (this.visible_) this.draw_(view);
    });
  }

  /** Law i's pose ({t_s, qd_rad, qe_rad, qe_est_rad, tip_m, tip_desired_m}) and status, e.g. at the cursor time. */
  set_pose(i, pose, status) {
    const view = this.views_[i];
    if (!view) return;
    view.pose = pose;
    if (status) view.status = status;
    if (this.visible_) this.draw_(view);
  }

  draw_(view) {
    const ctx = view.canvas.getContext("2d");
    const ratio = view.canvas.width / kSize;
    const [inner, reach] = reach_annulus(this.lengths_);
    const scale = (kSize / 2 - 12) / reach;  // px per m
    ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
    ctx.clearRect(0, 0, kSize, kSize);
    ctx.fillStyle = "#fff";
    ctx.fillRect(0, 0, kSize, kSize);
    // Origin at the centre, y up.
    ctx.translate(kSize / 2, kSize / 2);
    ctx.scale(scale, -scale);
    ctx.lineCap = "round";
    ctx.lineJoin = "round";
    // The workspace annulus (|L1 - L2| <= |p| <= L1 + L2 for two links).
    ctx.strokeStyle = "#ddd";
    ctx.lineWidth = 1 / scale;
    for (const r of [reach, inner]) {
      ctx.beginPath();
      ctx.arc(0, 0, r, 0, 2 * Math.PI);
      ctx.stroke();
    }
    const pose = view.pose;
    if (pose) {
      if (valid(pose.qd_rad)) this.draw_links_(ctx, pose.qd_rad, "#bbb", 7 / scale, []);
      if (valid(pose.qe_rad)) this.draw_links_(ctx, pose.qe_rad, view.color, 4 / scale, []);
      if (view.law === "mbc" && valid(pose.qe_est_rad)) {
        this.draw_links_(ctx, pose.qe_est_rad, "#222", 1.5 / scale, [5 / scale, 4 / scale]);
      }
    }
    // The base.
    ctx.fillStyle = "#444";
    ctx.beginPath();
    ctx.arc(0, 0, 8 / scale, 0, 2 * Math.PI);
    ctx.fill();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    let text = `${view.label}: ${view.status}`;
    if (pose && Array.isArray(pose.tip_m) && Array.isArray(pose.tip_desired_m) && valid(pose.tip_m) && valid(pose.tip_desired_m)) {
      const error = Math.hypot(pose.tip_m[0] - pose.tip_desired_m[0], pose.tip_m[1] - pose.tip_desired_m[1]);
      text += `, t = ${pose.t_s.toFixed(4)} s, |p - pd| = ${format_um(error, 3)} µm`;
    }
    view.text.textContent = text;
    view.canvas.dataset.status = view.status;
  }

  draw_links_(ctx, q, color, width, dash) {
    if (q.length !== this.lengths_.length) return;  // a pose of another robot, before its run's lengths came
    ctx.strokeStyle = color;
    ctx.lineWidth = width;
    ctx.setLineDash(dash);
    ctx.beginPath();
    ctx.moveTo(0, 0);
    for (const [x, y] of joint_positions(q, this.lengths_).slice(1)) ctx.lineTo(x, y);
    ctx.stroke();
    ctx.setLineDash([]);
  }
}

/** An array of finite numbers (a pose's angles, one per joint, or a point). */
function valid(values) {
  return Array.isArray(values) && values.length > 0 && values.every((v) => typeof v === "number" && Number.isFinite(v));
}
