// A law box's notch filter (laws[i].notch, docs/model.md section 4): off, or
// on with a centre frequency per joint (Hz; 0: no notch on that joint), a
// depth (dB) and a width, the server's limits (core/src/scenario.cpp). When
// it is turned on the centres start at the robot's first and second natural
// frequency at the move's start pose (motors locked, GET /api/v1/modal):
// joint 1 at mode 1, joint 2 at mode 2. The pure rules first, then the DOM.
import { el } from "./dom.js";
import { format_number } from "./format.js";
import { inverse_kinematics } from "./kinematics.js";
import { slider_field } from "./slider_field.js";

/** The scenario format's limits (docs/scenario-format.md, laws[].notch); `open` marks an excluded end. */
export const kNotchLimits = Object.freeze({
  frequency_Hz: { limits: [0, 1e4], open: [false, false] },
  depth_dB: { limits: [-60, 0], open: [false, true] },
  width: { limits: [0, 2], open: [true, false] },
});

/** The server's defaults of depth and width (core/include/flextune/notch_filter.hpp). */
export const kNotchDefaults = Object.freeze({ depth_dB: -20, width: 0.5 });

const kDeg = 180 / Math.PI;

/** A notch is on when it is given with a centre above 0 on a joint (the server writes [0, 0] for none). */
export function notch_is_on(notch) {
  return Boolean(notch?.frequency_Hz?.some((f) => f > 0));
}

/**
 * The elbow angle q2 (deg) of the move's start pose: the joint start's, or
 * for a Cartesian start its inverse kinematics on the move's elbow branch;
 * null when the start is out of reach.
 */
export function start_q2_deg(move, lengths_m) {
  const start = move?.start;
  if (!Array.isArray(start) || start.length !== 2) return null;
  if ((move.space ?? "joint") === "joint") return start[1] * kDeg;
  const q = inverse_kinematics(start, lengths_m, move.elbow ?? "negative");
  return q ? q[1] * kDeg : null;
}

/** A notch on at `frequencies_Hz` (4 significant digits, as the sliders show) with the server's depth and width. */
export function default_notch(frequencies_Hz) {
  return { frequency_Hz: frequencies_Hz.map((f) => Number(f.toPrecision(4))), ...kNotchDefaults };
}

/**
 * The robot's natural frequencies (Hz), one per joint, at the scenario's
 * start pose. Two links: {q2_deg, frequencies_Hz}, the modes depending on
 * the elbow only; any other arm: {pose_deg, frequencies_Hz} from its joint
 * start. `get_modal(angle, robot_id)` is rest_api.js's. Throws an Error
 * saying why when there is no robot id or no start pose.
 */
export async function start_modes_Hz(scenario, lengths_m, get_modal) {
  if (typeof scenario.robot !== "string") throw new Error("the robot is given inline, and the modal view needs a robot id");
  if (lengths_m.length !== 2) {
    const start = scenario.move?.start;
    if (!Array.isArray(start) || start.length !== lengths_m.length) throw new Error("the start pose has no angle per joint");
    const pose_deg = start.map((q) => Number((q * kDeg).toPrecision(8)));
    const answer = await get_modal(pose_deg, scenario.robot);
    return { pose_deg, frequencies_Hz: answer.frequencies_Hz };
  }
  const q2_deg = start_q2_deg(scenario.move, lengths_m);
  if (q2_deg === null) throw new Error("the start pose is out of reach");
  const answer = await get_modal(Number(q2_deg.toPrecision(8)), scenario.robot);
  return { q2_deg, frequencies_Hz: answer.frequencies_Hz };
}

/** "a", "a and b", "a, b and c". */
function spoken_list(items) {
  return items.length < 2 ? items.join("") : `${items.slice(0, -1).join(", ")} and ${items.at(-1)}`;
}

/** The hint under the frequencies: where the centres came from. */
export function modes_hint(modes) {
  if (!modes) return "0: no notch on that joint";
  if (modes.error) return `The modes could not be read (${modes.error}): enter the centres; 0: no notch on that joint`;
  const pose = modes.pose_deg ? `q = ${modes.pose_deg.map((q) => format_number(q, 4)).join(", ")}°`
    : `q2 = ${format_number(modes.q2_deg, 4)}°`;
  return `Started at the modes at the start pose (${pose}, motors locked): ` +
    `${spoken_list(modes.frequencies_Hz.map((f) => format_number(f, 4)))} Hz; 0: no notch on that joint`;
}

export const kNotchTooltip = "A notch filter (a biquad) on this law's torque output, per joint: " +
  "H(s) = (s² + 2 ζz ω s + ω²) / (s² + 2 ζp ω s + ω²), ω = 2π × centre, ζp = width, ζz = ζp 10^(D/20), " +
  "so the gain is 10^(D/20) at the centre (−20 dB: × 0.1) and 1 far from it. Continuous timing integrates H; " +
  "sampled timing runs its bilinear biquad prewarped at the centre. The law's own model does not see it. " +
  "It adds phase lag around its centre: inside the loop's bandwidth it costs stability (docs/model.md section 4).";

/**
 * @param {{prefix: string, value: object|undefined, modes: () => Promise<{q2_deg, frequencies_Hz}>,
 *   on_change: (notch: object|null, phase: string, key: string) => void, joints: number}} spec
 *   value the law's notch (absent or all centres 0: off); modes the robot's modes at the start pose;
 *   joints the robot's joint count (one centre each; 2 by default)
 * Returns {row}.
 */
export function law_notch_field({ prefix, value, modes, on_change, joints = 2 }) {
  const on = notch_is_on(value);
  let notch = on ? { ...kNotchDefaults, ...structuredClone(value) } : null;
  const box = el("input", { type: "checkbox", id: `${prefix}-notch`, checked: on });
  const label = el("label", { for: `${prefix}-notch`, text: "Notch filter on the torque", title: kNotchTooltip });
  const status = el("small", { class: "hint", "aria-live": "polite" });
  const fields = el("div", { class: "notch-fields", hidden: !on });
  const send = (phase, key) => on_change(structuredClone(notch), phase, `${prefix}-notch-${key}`);
  const frequency = Array.from({ length: joints }, (_, j) => j).map((j) => slider_field({ id: `${prefix}-notch-f${j + 1}`, label: `Notch centre, joint ${j + 1}`,
    unit: "Hz", value: notch?.frequency_Hz[j] ?? 0, range: [1, 1000], log: true, ...kNotchLimits.frequency_Hz,
    hint: j === joints - 1 ? modes_hint(null) : undefined }, (v, phase) => {
    notch.frequency_Hz[j] = v;
    send(phase, `f${j + 1}`);
  }));
  const depth = slider_field({ id: `${prefix}-notch-depth`, label: "Notch depth", unit: "dB", value: notch?.depth_dB ?? kNotchDefaults.depth_dB,
    range: [-60, -1], ...kNotchLimits.depth_dB, hint: "the gain at the centre, 10^(D/20); accepted [-60, 0)" }, (v, phase) => {
    notch.depth_dB = v;
    send(phase, "depth");
  });
  const width = slider_field({ id: `${prefix}-notch-width`, label: "Notch width", unit: "", value: notch?.width ?? kNotchDefaults.width,
    range: [0.02, 2], log: true, ...kNotchLimits.width, hint: "ζp, the poles' damping ratio; accepted (0, 2]" }, (v, phase) => {
    notch.width = v;
    send(phase, "width");
  });
  for (const field of [...frequency, depth, width]) field.row.querySelector("label").title = kNotchTooltip;
  fields.append(...frequency.map((f) => f.row), depth.row, width.row);
  const show = (n) => {
    frequency.forEach((f, j) => f.set(n.frequency_Hz[j]));
    depth.set(n.depth_dB);
    width.set(n.width);
  };
  let last = notch;  // what turning the notch on again restores, without asking for the modes again
  box.addEventListener("change", async () => {
    if (!box.checked) {
      last = notch;
      notch = null;
      fields.hidden = true;
      on_change(null, "commit", `${prefix}-notch`);
      return;
    }
    if (!last) {
      box.disabled = true;
      status.textContent = "Reading the modes at the start pose…";
      let found = null;
      try {
        found = await modes();
        last = default_notch(found.frequencies_Hz);
      } catch (error) {
        found = { error: error.message };
        last = default_notch(Array(joints).fill(0));
      }
      frequency[joints - 1].set_hint(modes_hint(found));
      status.textContent = "";
      box.disabled = false;
      if (!box.checked) return;  // turned off again meanwhile
    }
    notch = structuredClone(last);
    show(notch);
    fields.hidden = false;
    send("commit", "on");
  });
  const row = el("div", { class: "notch" }, [el("div", { class: "check" }, [box, label]), status, fields]);
  return { row };
}
