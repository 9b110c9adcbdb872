// The identification page: upload a CSV, POST it to
// /api/v1/identification/{kind}, show the estimates, the fit and its
// residuals, say in plain words whether the residuals are small enough to
// trust the fit, and save the identified robot as a preset for tuning.
import { chart, circlesFigure } from "./js/identify_plots.js";

const $ = (id) => document.getElementById(id);
let last = null;  // the last successful result

// When a fit's residuals are "large" (docs/identification.md, "Is the fit
// good enough?"). Each threshold compares the residuals with what the
// measurement alone would leave:
//
// - Modal: |fitted - measured| above 5 % of the measured frequency, at any
//   row and mode. The stiffness goes as f^2, so 5 % in frequency is about
//   10 % in k at that configuration, while a modal test resolves frequencies
//   to a fraction of a percent (the generated example, 0.05 Hz of noise,
//   leaves 0.024 Hz, 0.1 %). The paper's Table 1 leaves up to 11.9 Hz
//   (14.5 %), and 25.7 % at q2 = 90 deg.
const kModalRelativeLimit = 0.05;
// - Geometric: the rms of each circle's radial residuals and the rms distance
//   to the plane, above 3 times the tracker's stated accuracy (the form's
//   field; 15 um, the paper's Leica AT901). Tracker noise alone gives an rms
//   near the accuracy (the example: 12.7 and 10.6 um on the circles, 14.1 um
//   to the plane), and the rms of 14 to 34 residuals scatters by about 20 %;
//   3 times is noise no tracker of that class makes: a point in the wrong
//   set, a joint that moved, a tool that slipped (one point moved by 0.5 mm
//   gives 81 um).
const kGeometricNoiseFactor = 3;
// - Dynamic: per joint, the rms of the unfiltered torque residual above 10 %
//   of the rms of the measured torque K i over the fast motions (those of
//   the fit): eq. 2 then leaves more than 1 % of the torque's mean square
//   unexplained. Current noise and encoder quantisation alone leave far less
//   (the example: 0.0652 N m of 33.3 N m, 0.2 %, and 0.0507 of 17.3 N m,
//   0.3 %), so the excess is a model error (friction not Coulomb + viscous,
//   flexibility, a wrong torque constant).
const kDynamicRelativeLimit = 0.10;

function showError(message) {
  const box = $("errors");
  box.textContent = message;
  box.hidden = !message;
}

/// A problem+json body as text: detail and every "field = value: limit".
async function problemText(response) {
  try {
    const p = await response.json();
    const issues = (p.errors ?? []).map((e) => `${e.field} = ${e.value}: ${e.limit}`);
    return [p.detail ?? response.statusText, ...issues].join("\n");
  } catch {
    return `${response.status} ${response.statusText}`;
  }
}

const fmt = (v) => (typeof v === "number" ? Number(v.toPrecision(7)).toString() : "null");

async function loadRobots() {
  const response = await fetch("/api/v1/robots");
  if (!response.ok) throw new Error(await problemText(response));
  const { robots } = await response.json();
  const select = $("base");
  for (const r of robots) {
    // The name only: with the id it would not fit the form's column; the hint gives the id.
    const option = new Option(r.name, r.id, r.id === "scara-s600", r.id === "scara-s600");
    option.title = `${r.name} (${r.id})`;
    select.append(option);
  }
  showBaseHint();
}

function showBaseHint() {
  $("base-hint").textContent = `Robot file "${$("base").value}": gives every parameter the data do not identify.`;
}

function statistics(label, s, unit, scale = 1) {
  const p = document.createElement("p");
  p.textContent = `${label}: mean ${fmt(s.mean * scale)}, standard deviation ${fmt(s.standard_deviation * scale)}, ` +
    `mean |r| ${fmt(s.mean_abs * scale)}, max |r| ${fmt(s.max_abs * scale)} ${unit} (${s.count} values)`;
  $("statistics").append(p);
}

function showDynamicMotion(result, index) {
  const plots = $("plots");
  plots.replaceChildren();
  const t = result.traces[index];
  for (const j of [1, 2]) {
    const measured = t[`measured${j}_N_m`], model = t[`model${j}_N_m`], filtered = t[`filtered${j}_N_m`];
    chart(plots, `Motion ${t.motion} (${t.kind}), joint ${j}: measured and model torque (eq. 2)`, "t (s)", "N m", t.t_s, [
      { label: "measured (K i)", values: measured },
      { label: "filtered", values: filtered },
      { label: "model", values: model },
    ]);
    chart(plots, `Motion ${t.motion}, joint ${j}: residual, measured - model`, "t (s)", "N m", t.t_s, [
      { label: "residual", values: measured.map((m, i) => m - model[i]) },
    ]);
  }
}

const pct = (x) => `${(100 * x).toFixed(1)} %`;
const pctLimit = (x) => `${Number((100 * x).toPrecision(3))} %`;  // a threshold: 5 %, not 5.0 %
const hz = (x) => `${x.toFixed(2)} Hz`;

/// Fills the fit-quality box: {warn, title, lines[]}.
function showQuality({ warn, title, lines }) {
  const box = $("fit-quality");
  box.className = `fit-quality ${warn ? "warn" : "ok"}`;
  const head = Object.assign(document.createElement("p"), { className: "title", textContent: title });
  box.replaceChildren(head, ...lines.map((text) => Object.assign(document.createElement("p"), { textContent: text })));
}

function modalQuality(result) {
  const items = [];
  for (const row of result.rows) {
    for (const i of [0, 1]) {
      const measured = row.measured_Hz[i], fitted = row.fitted_Hz[i];
      if (typeof measured !== "number" || typeof fitted !== "number") continue;
      items.push({ q2: row.q2_deg, mode: i + 1, measured, fitted, abs: Math.abs(fitted - measured),
        rel: Math.abs(fitted - measured) / measured });
    }
  }
  if (!items.length) return { warn: false, title: "No frequencies to compare.", lines: [] };
  const worst = items.reduce((a, b) => (b.abs > a.abs ? b : a));
  const worstRel = items.reduce((a, b) => (b.rel > a.rel ? b : a));
  const over = items.filter((x) => x.rel > kModalRelativeLimit);
  const at = (x) => `q2 = ${fmt(x.q2)} deg (mode ${x.mode}: measured ${hz(x.measured)}, eq. 4 gives ${hz(x.fitted)})`;
  const limit = `Threshold: ${pctLimit(kModalRelativeLimit)} of the measured frequency (5 % in frequency is about 10 % in ` +
    "stiffness, since k goes as f²; a modal test resolves frequencies far better).";
  if (!over.length) {
    return { warn: false, title: "The fit follows the measurements.",
      lines: [`Largest residual ${worst.abs.toFixed(3)} Hz (${pct(worst.rel)} of the measured frequency) at ${at(worst)}; ` +
        `every frequency within ${pctLimit(kModalRelativeLimit)}.`, limit] };
  }
  const lines = [`The fit leaves residuals up to ${worst.abs.toFixed(1)} Hz (${pct(worst.rel)} of the measured frequency) ` +
    `at ${at(worst)}.`];
  if (worstRel !== worst) lines.push(`The largest relative residual is ${pct(worstRel.rel)}, at ${at(worstRel)}.`);
  lines.push(`${over.length} of the ${items.length} frequencies are off by more than ${pctLimit(kModalRelativeLimit)}: eq. 4 with ` +
    "these parameters does not follow the measurements; treat k and c with care (their standard deviations assume " +
    "that it does).", limit);
  return { warn: true, title: "Warning: large residuals", lines };
}

function geometricQuality(result) {
  const accuracy_um = Number($("tracker").value);
  if (!(accuracy_um > 0)) {
    return { warn: false, title: "Residuals not judged.", lines: ["Give the tracker's accuracy (µm) to judge them."] };
  }
  const limit_um = kGeometricNoiseFactor * accuracy_um;
  const checks = [
    ...result.circles.map((c) => ({ what: `${c.set}: rms of |p - O| - R`, um: 1e6 * c.rms_residual_m })),
    { what: "circle points: rms distance to the fitted plane", um: 1e6 * result.plane.rms_distance_m },
  ];
  const over = checks.filter((c) => c.um > limit_um);
  const list = checks.map((c) => `${c.what} = ${c.um.toFixed(1)} µm`).join("; ");
  const limit = `Threshold: ${kGeometricNoiseFactor} times the tracker's accuracy, ${fmt(limit_um)} µm ` +
    `(tracker noise alone gives about ${fmt(accuracy_um)} µm).`;
  if (!over.length) {
    return { warn: false, title: "The residuals are at the tracker's noise.", lines: [`${list}.`, limit] };
  }
  return { warn: true, title: "Warning: large residuals", lines: [
    `The fit leaves residuals up to ${Math.max(...over.map((c) => c.um)).toFixed(1)} µm, ` +
    `${(Math.max(...over.map((c) => c.um)) / accuracy_um).toFixed(1)} times the tracker's accuracy of ${fmt(accuracy_um)} µm ` +
    `(${over.map((c) => c.what).join(", ")}): the points do not lie on two circles in one plane as the model ` +
    "says; look for a point in the wrong set or taken while the arm moved, and treat L1 and L2 with care.", `${list}.`, limit] };
}

function dynamicQuality(result) {
  const fast = result.traces.filter((t) => t.kind === "fast");
  const checks = [1, 2].map((j) => {
    const values = fast.flatMap((t) => t[`measured${j}_N_m`]).filter((v) => typeof v === "number");
    const scale = Math.sqrt(values.reduce((a, v) => a + v * v, 0) / Math.max(1, values.length));
    const rms = result.residual_N_m[`joint${j}`].rms;
    return { joint: j, rms, scale, rel: scale > 0 ? rms / scale : Infinity };
  });
  const nm = (v) => `${Number(v.toPrecision(3))} N m`;
  const list = checks.map((c) => `joint ${c.joint}: residual rms ${nm(c.rms)}, ${pct(c.rel)} of the torque's rms ` +
    `${nm(c.scale)}`).join("; ");
  const limit = `Threshold: ${pctLimit(kDynamicRelativeLimit)} of the rms of the measured torque K i over the fast motions.`;
  const over = checks.filter((c) => c.rel > kDynamicRelativeLimit);
  if (!over.length) return { warn: false, title: "The model follows the measured torques.", lines: [`${list}.`, limit] };
  return { warn: true, title: "Warning: large residuals", lines: [
    `The fit leaves torque residuals of ${over.map((c) => `${pct(c.rel)} of the torque (joint ${c.joint})`).join(" and ")}: ` +
    "eq. 2 with these parameters does not follow the measured torques; check the torque constants and treat the " +
    "estimates with care.", `${list}.`, limit] };
}

function quality(result) {
  const residuals = result.kind === "geometric" ? geometricQuality(result)
    : result.kind === "dynamic" ? dynamicQuality(result) : modalQuality(result);
  const warnings = result.warnings ?? [];
  if (!warnings.length) return residuals;
  // The fit's own warnings (two answers, an ill-conditioned fit) make the box a
  // warning even when the residuals are small: small residuals are then no proof.
  return {
    warn: true,
    title: residuals.warn ? residuals.title : "The fit matches the data, but read this before using it.",
    lines: [...warnings.map((w) => `Warning: ${w}`), ...residuals.lines],
  };
}

/// The plots of `result`, drawn at the current width of their column.
function renderPlots(result) {
  const plots = $("plots");
  plots.replaceChildren();
  if (result.kind === "geometric") {
    circlesFigure(plots, result);
    result.circles.forEach((c) => {
      chart(plots, `${c.set}: residual |p - O| - R of each point (µm)`, "point", "µm",
        c.residuals_m.map((_, i) => i + 1), [{ label: "residual", values: c.residuals_m.map((r) => 1e6 * r), points: true }],
        { integerX: true });
    });
    const v = result.validation.points;
    if (v.length) {
      chart(plots, "Validation points: position error (µm)", "point", "µm", v.map((_, i) => i + 1),
        [{ label: "|p - p(eq. 1)|", values: v.map((p) => 1e6 * p.error_m), points: true }], { integerX: true });
    }
  } else if (result.kind === "dynamic") {
    showDynamicMotion(result, Number($("motion").value));
  } else {
    const q2 = result.rows.map((r) => r.q2_deg);
    for (const i of [0, 1]) {
      chart(plots, `Mode ${i + 1}: measured and fitted (eq. 4) natural frequency`, "q2 (deg)", "Hz", q2, [
        { label: "measured", values: result.rows.map((r) => r.measured_Hz[i]), points: true },
        { label: "fitted", values: result.rows.map((r) => r.fitted_Hz[i]), points: true },
      ]);
    }
    chart(plots, "Residual, fitted - measured (Hz)", "q2 (deg)", "Hz", q2, [
      { label: "mode 1", values: result.rows.map((r) => r.fitted_Hz[0] - r.measured_Hz[0]), points: true },
      { label: "mode 2", values: result.rows.map((r) => r.fitted_Hz[1] - r.measured_Hz[1]), points: true },
    ]);
  }
}

function show(result) {
  last = result;
  $("result").hidden = false;
  const body = $("estimates").querySelector("tbody");
  body.replaceChildren();
  const rows = [...result.estimates, ...(result.dry_friction_estimates ?? [])];
  for (const e of rows) {
    const tr = document.createElement("tr");
    for (const text of [e.name, fmt(e.value), fmt(e.sigma)]) {
      const td = document.createElement("td");
      td.textContent = text;
      tr.append(td);
    }
    body.append(tr);
  }
  $("statistics").replaceChildren();
  // A fit's own warnings (an ambiguous or ill-conditioned modal fit) are in the fit-quality box above.
  $("notes").replaceChildren(...result.notes.map((n) => Object.assign(document.createElement("li"), { textContent: n })));
  $("motion-field").hidden = result.kind !== "dynamic";
  if (result.kind === "geometric") {
    const plane = document.createElement("p");
    plane.textContent = `Plane: rms distance of the circle points ${fmt(1e6 * result.plane.rms_distance_m)} µm`;
    $("statistics").append(plane);
    statistics("Validation, |p - p(eq. 1)|", result.validation.statistics_m, "µm", 1e6);
  } else if (result.kind === "dynamic") {
    statistics("Joint 1 torque residual", result.residual_N_m.joint1, "N m");
    statistics("Joint 2 torque residual", result.residual_N_m.joint2, "N m");
    statistics("Both joints", result.residual_N_m.all, "N m");
    const select = $("motion");
    select.replaceChildren(...result.traces.map((t, i) => new Option(`motion ${t.motion} (${t.kind})`, String(i))));
    select.value = String(Math.max(0, result.traces.findIndex((t) => t.kind === "fast")));
  } else {
    statistics("Fitted - measured frequency", result.residual_Hz, "Hz");
  }
  showQuality(quality(result));
  renderPlots(result);
}

async function identify(event) {
  event.preventDefault();
  showError("");
  const file = $("file").files[0];
  if (!file) return showError("Choose a CSV file first.");
  const kind = $("kind").value;
  const query = new URLSearchParams({ base: $("base").value });
  if (kind === "dynamic") {
    query.set("torque_constant_1", $("k1").value);
    query.set("torque_constant_2", $("k2").value);
    query.set("cutoff_Hz", $("cutoff").value);
  }
  $("status").textContent = "Identifying…";
  try {
    const response = await fetch(`/api/v1/identification/${kind}?${query}`, {
      method: "POST",
      headers: { "Content-Type": "text/csv" },
      body: await file.text(),
    });
    if (!response.ok) throw new Error(await problemText(response));
    show(await response.json());
    $("status").textContent = "Done.";
  } catch (e) {
    $("status").textContent = "";
    showError(String(e.message ?? e));
  }
}

async function save(event) {
  event.preventDefault();
  if (!last) return;
  const name = $("preset-name").value;
  $("save-status").textContent = "Saving…";
  try {
    const base = await fetch("/api/v1/presets/paper-table4");
    if (!base.ok) throw new Error(await problemText(base));
    const preset = await base.json();
    preset.name = name;
    preset.description = `The paper's comparison (paper-table4) on the robot identified from ${$("file").files[0]?.name ?? "a CSV"} ` +
      `(${last.kind} identification, base ${last.base_robot}). ${last.notes.join("; ")}.`;
    preset.robot = last.robot;
    const response = await fetch(`/api/v1/presets/${encodeURIComponent(name)}`, {
      method: "PUT",
      headers: { "Content-Type": "application/json" },
      body: JSON.stringify(preset),
    });
    if (!response.ok) throw new Error(await problemText(response));
    $("save-status").textContent = `Saved as preset "${name}": pick it on the live-tuning page.`;
  } catch (e) {
    $("save-status").textContent = "";
    showError(String(e.message ?? e));
  }
}

const kKindHints = {
  geometric: "L1, L2 from laser-tracker points of two circular motions (paper 2.3).",
  dynamic: "Inertial constants and friction from encoder angles and motor currents (eq. 2, 5).",
  modal: "Joint stiffness and damping from natural frequencies at several q2 (eq. 4).",
};

function showSettings() {
  $("kind-hint").textContent = kKindHints[$("kind").value];
  $("dynamic-settings").hidden = $("kind").value !== "dynamic";
  $("geometric-settings").hidden = $("kind").value !== "geometric";
}
showSettings();
$("kind").addEventListener("change", showSettings);
$("base").addEventListener("change", showBaseHint);
$("tracker").addEventListener("input", () => { if (last?.kind === "geometric") showQuality(geometricQuality(last)); });
// The plots are drawn at their column's width: draw them again when it changes.
let resizeTimer = 0;
let lastWidth = $("plots").clientWidth;
window.addEventListener("resize", () => {
  clearTimeout(resizeTimer);
  resizeTimer = setTimeout(() => {
    if (!last || $("plots").clientWidth === lastWidth) return;
    lastWidth = $("plots").clientWidth;
    renderPlots(last);
  }, 150);
});
$("motion").addEventListener("change", () => showDynamicMotion(last, Number($("motion").value)));
$("identify-form").addEventListener("submit", identify);
$("save-form").addEventListener("submit", save);
loadRobots().catch((e) => showError(`Cannot list the robots: ${e.message}`));
