// Top view of the arm for each law (canvas), and a side view for a robot
// whose tip leaves the x-y plane: the desired pose faint, the true link pose
// in the law's colour and, for MBC, the link pose the law estimates
// (qe_est) dashed. The joints' positions are the server's when a pose
// carries them (a frame's pose.points_m, or POST /robots/{id}/joint_positions
// for the cursor's pose); a planar arm's are else computed here from the link
// lengths the server ran (a result's or a `started`'s robot.lengths_m).
import { joint_positions, reach_annulus } from "./kinematics.js";
import { format_um } from "./format.js";

const kSize = 180;  // CSS px of each square view

export class ArmViews {
  /** @param {HTMLElement} container */
  constructor(container) {
    this.container_ = container;
    this.views_ = [];
    this.lengths_ = [0.325, 0.275];
    this.spatial_ = false;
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

  /**
   * A new run: one view per law. `laws` are the `started` message's laws;
   * `spatial` (the robot summary's) adds a side view (x, z) beside the top (x, y).
   */
  set_run(laws, lengths_m, colors, spatial = false) {
    this.lengths_ = lengths_m;
    this.spatial_ = spatial;
    this.container_.replaceChildren();
    this.views_ = laws.map((law, i) => {
      const figure = document.createElement("figure");
      figure.className = spatial ? "arm spatial" : "arm";
      const canvas = make_canvas(`Top view of the arm under ${law.label}`);
      const side = spatial ? make_canvas(`Side view of the arm under ${law.label}`) : null;
      const caption = document.createElement("figcaption");
      const swatch = document.createElement("span");
      swatch.className = "swatch";
      swatch.style.setProperty("--swatch", colors[i]);
      const text = document.createElement("span");
      caption.append(swatch, text);
      const views = document.createElement("div");
      views.className = "arm-views";
      views.append(canvas, ...(side ? [side] : []));
      figure.append(views, caption);
      this.container_.append(figure);
      const view = { label: law.label, law: law.law, canvas, side, text, color: colors[i], pose: null, status: "running" };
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

  /**
   * Law i's pose ({t_s, qd_rad, qe_rad, qe_est_rad, tip_m, tip_desired_m}, and
   * points_m {desired, link, estimate} when the server sent them) and status, e.g. at the cursor time.
   */
  set_pose(i, pose, status) {
    const view = this.views_[i];
    if (!view) return;
    view.pose = pose;
    if (status) view.status = status;
    if (this.visible_) this.draw_(view);
  }

  /** For tests: each view's label, pose time, side view or not, and the points its pose draws (drawn once on screen). */
  drawn() {
    return this.views_.map((v) => ({ label: v.label, t_s: v.pose?.t_s ?? null, side: v.side !== null,
      points: v.pose ? this.points_of_(v.pose) : null }));
  }

  draw_(view) {
    const reach = Math.max(1e-3, reach_annulus(this.lengths_)[1]);
    const points = view.pose ? this.points_of_(view.pose) : null;
    this.draw_projection_(view, view.canvas, points, 0, 1, reach);
    if (view.side) this.draw_projection_(view, view.side, points, 0, 2, reach);
    const pose = view.pose;
    let text = `${view.label}: ${view.status}`;
    if (pose && valid(pose.tip_m) && valid(pose.tip_desired_m)) {
      const error = Math.hypot(...pose.tip_m.map((v, k) => v - (pose.tip_desired_m[k] ?? 0)));
      text += `, t = ${pose.t_s.toFixed(4)} s, |p - pd| = ${format_um(error, 3)} µm`;
    }
    view.text.textContent = text;
    view.canvas.dataset.status = view.status;
  }

  /** {desired, link, estimate}: lists of [x, y, z] (m), the server's, or from the angles for a planar arm; null parts are not drawn. */
  points_of_(pose) {
    const sent = pose.points_m;
    const planar = (q) => (valid(q) && q.length === this.lengths_.length
      ? [[0, 0, 0], ...joint_positions(q, this.lengths_).slice(1).map(([x, y]) => [x, y, 0])] : null);
    const as_3d = (list) => (Array.isArray(list) && list.length > 1 && list.every(valid)
      ? list.map(([x, y, z]) => [x, y, z ?? 0]) : null);
    if (sent) return { desired: as_3d(sent.desired), link: as_3d(sent.link), estimate: as_3d(sent.estimate) };
    // A spatial arm's positions come from the server only: nothing to draw until they do.
    if (this.spatial_) return { desired: null, link: null, estimate: null };
    return { desired: planar(pose.qd_rad), link: planar(pose.qe_rad), estimate: planar(pose.qe_est_rad) };
  }

  /** One projection of the poses onto the axes `u` and `v` (0: x, 1: y, 2: z), the base at the centre. */
  draw_projection_(view, canvas, points, u, v, reach) {
    const ctx = canvas.getContext("2d");
    const ratio = canvas.width / kSize;
    const scale = (kSize / 2 - 12) / reach;  // px per m
    ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
    ctx.clearRect(0, 0, kSize, kSize);
    ctx.fillStyle = "#fff";
    ctx.fillRect(0, 0, kSize, kSize);
    ctx.fillStyle = "#888";
    ctx.font = "11px sans-serif";
    if (this.spatial_) ctx.fillText(v === 2 ? "side (x, z)" : "top (x, y)", 4, 12);
    // Origin at the centre, the second axis up.
    ctx.translate(kSize / 2, kSize / 2);
    ctx.scale(scale, -scale);
    ctx.lineCap = "round";
    ctx.lineJoin = "round";
    ctx.strokeStyle = "#ddd";
    ctx.lineWidth = 1 / scale;
    if (v === 2) {
      // The floor through the base.
      ctx.beginPath();
      ctx.moveTo(-reach, 0);
      ctx.lineTo(reach, 0);
      ctx.stroke();
    } else {
      // The workspace annulus (|L1 - L2| <= |p| <= L1 + L2 for two links).
      for (const r of reach_annulus(this.lengths_)) {
        ctx.beginPath();
        ctx.arc(0, 0, r, 0, 2 * Math.PI);
        ctx.stroke();
      }
    }
    if (points) {
      const line = (list, color, width, dash) => {
        if (!list) return;
        ctx.strokeStyle = color;
        ctx.lineWidth = width;
        ctx.setLineDash(dash);
        ctx.beginPath();
        list.forEach((p, k) => (k === 0 ? ctx.moveTo(p[u], p[v]) : ctx.lineTo(p[u], p[v])));
        ctx.stroke();
        ctx.setLineDash([]);
      };
      line(points.desired, "#bbb", 7 / scale, []);
      line(points.link, view.color, 4 / scale, []);
      if (view.law === "mbc") line(points.estimate, "#222", 1.5 / scale, [5 / scale, 4 / scale]);
    }
    // The base.
    ctx.fillStyle = "#444";
    ctx.beginPath();
    ctx.arc(0, 0, 8 / scale, 0, 2 * Math.PI);
    ctx.fill();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
  }
}

function make_canvas(label) {
  const canvas = document.createElement("canvas");
  const ratio = window.devicePixelRatio || 1;
  canvas.width = kSize * ratio;
  canvas.height = kSize * ratio;
  canvas.style.width = `${kSize}px`;
  canvas.style.height = `${kSize}px`;
  canvas.setAttribute("role", "img");
  canvas.setAttribute("aria-label", label);
  return canvas;
}

/** An array of finite numbers (a pose's angles, one per joint, or a point). */
function valid(values) {
  return Array.isArray(values) && values.length > 0 && values.every((v) => typeof v === "number" && Number.isFinite(v));
}
