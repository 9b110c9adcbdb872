// A law box's input-shaper choice (laws[i].input_shaper, docs/model.md
// section 4): none, ZV, ZVD or EI, timed by the server on both modes of the
// law's own model at the start or goal pose, or scheduled along the move ("Tuned at";
// the server refuses "scheduled" for the flatness law, and the page shows why). The shaper delays the reference by up
// to a period of the first mode, which the charts show. Under the select, a
// place (hidden until a shaper is chosen) where shaper_robustness.js shows
// the delay and the robustness to a frequency error. DOM only.
import { el, select_field } from "./dom.js";

export const kShaperChoices = Object.freeze([
  ["none", "None"],
  ["zv", "ZV (zero vibration)"],
  ["zvd", "ZVD (zero vibration and derivative)"],
  ["ei", "EI (extra-insensitive, 5 %)"],
]);

const kShaperTooltip = "Shapes this law's reference on the modes of its own model at the start (or goal) pose " +
  "(Singer and Seering): less residual vibration, and a delay of up to one period of the first mode. " +
  "A model error is a frequency error of the shaper.";

export const kShaperPoses = Object.freeze([["start", "start pose"], ["goal", "goal pose"], ["scheduled", "along the move"]]);

const kPoseTooltip = "Whose modes time the shaper: those at the move's start pose, at its goal pose " +
  "(where the vibration left after the move rings), or at every instant those at the elbow angle " +
  "the move has then (the modes change with q2).";

/**
 * @param {{prefix: string, value: string, pose: string, on_change: (type: string) => void,
 *   on_pose_change: (pose: string) => void}} spec
 *   prefix of the ids (law-<i>); value the law's input_shaper.type (absent: "none"); pose its
 *   input_shaper.pose (absent: "start")
 */
export function law_shaper_field({ prefix, value = "none", pose = "start", on_change, on_pose_change }) {
  const field = select_field(`${prefix}-shaper`, "Input shaper", kShaperChoices, value);
  field.row.querySelector("label").title = kShaperTooltip;
  field.select.addEventListener("change", () => on_change(field.select.value));
  const tuned_at = select_field(`${prefix}-shaper-pose`, "Tuned at", kShaperPoses, pose);
  tuned_at.row.querySelector("label").title = kPoseTooltip;
  tuned_at.row.classList.add("shaper-pose");
  tuned_at.row.hidden = value === "none";
  tuned_at.select.addEventListener("change", () => on_pose_change(tuned_at.select.value));
  const robustness = el("div", { id: `${prefix}-shaper-robustness`, class: "shaper-robustness", hidden: true, "aria-live": "polite" });
  field.row.append(tuned_at.row, robustness);
  return { ...field, tuned_at, robustness };
}
