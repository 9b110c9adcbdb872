// The identification page: upload a CSV, POST it to
// /api/v1/identification/{kind}, show the estimates, the fit and its
// residuals, and save the identified robot as a preset for tuning.
import { chart, circlesFigure } from "./js/identify_plots.js";

const $ = (id) => document.getElementById(id);
let last = null;  // the last successful result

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
    const option = new Option(`${r.name} (${r.id})`, r.id, r.id === "scara-s600", r.id === "scara-s600");
    select.append(option);
  }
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
  $("notes").replaceChildren(...result.notes.map((n) => Object.assign(document.createElement("li"), { textContent: n })));
  const plots = $("plots");
  plots.replaceChildren();
  $("motion-field").hidden = result.kind !== "dynamic";
  if (result.kind === "geometric") {
    const plane = document.createElement("p");
    plane.textContent = `Plane: rms distance of the circle points ${fmt(1e6 * result.plane.rms_distance_m)} um`;
    $("statistics").append(plane);
    statistics("Validation, |p - p(eq. 1)|", result.validation.statistics_m, "um", 1e6);
    circlesFigure(plots, result);
    result.circles.forEach((c) => {
      chart(plots, `${c.set}: residual |p - O| - R of each point (um)`, "point", "um",
        c.residuals_m.map((_, i) => i + 1), [{ label: "residual", values: c.residuals_m.map((r) => 1e6 * r), points: true }]);
    });
    const v = result.validation.points;
    if (v.length) {
      chart(plots, "Validation points: position error (um)", "point", "um", v.map((_, i) => i + 1),
        [{ label: "|p - p(eq. 1)|", values: v.map((p) => 1e6 * p.error_m), points: true }]);
    }
  } else if (result.kind === "dynamic") {
    statistics("Joint 1 torque residual", result.residual_N_m.joint1, "N m");
    statistics("Joint 2 torque residual", result.residual_N_m.joint2, "N m");
    statistics("Both joints", result.residual_N_m.all, "N m");
    const select = $("motion");
    select.replaceChildren(...result.traces.map((t, i) => new Option(`motion ${t.motion} (${t.kind})`, String(i))));
    const firstFast = Math.max(0, result.traces.findIndex((t) => t.kind === "fast"));
    select.value = String(firstFast);
    showDynamicMotion(result, firstFast);
  } else {
    statistics("Fitted - measured frequency", result.residual_Hz, "Hz");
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

$("kind").addEventListener("change", () => { $("dynamic-settings").hidden = $("kind").value !== "dynamic"; });
$("motion").addEventListener("change", () => showDynamicMotion(last, Number($("motion").value)));
$("identify-form").addEventListener("submit", identify);
$("save-form").addEventListener("submit", save);
loadRobots().catch((e) => showError(`Cannot list the robots: ${e.message}`));
