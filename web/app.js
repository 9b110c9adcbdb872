// The live tuning dashboard: wires the REST API, the live protocol
// (api/live-protocol.md) and the views. State lives in ScenarioState (what
// is edited), RunData (what was received) and the messages of the run; only
// the view modules touch the DOM.
import { ArmViews } from "./js/arm_view.js";
import { ErrorCharts } from "./js/charts.js";
import { Controls } from "./js/controls.js";
import { export_bundle_json, export_png, export_samples_csv, export_table_csv } from "./js/export.js";
import { format_number } from "./js/format.js";
import { law_color } from "./js/law_colors.js";
import { LiveClient, live_url } from "./js/live_client.js";
import { MetricsTable } from "./js/metrics_table.js";
import { ModalView } from "./js/modal_view.js";
import { PresetPicker } from "./js/presets.js";
import { post_comparison } from "./js/rest_api.js";
import { RunData, run_from_result } from "./js/run_data.js";
import { PatchQueue, ScenarioState } from "./js/scenario_state.js";
import { SensitivityView } from "./js/sensitivity_view.js";

const $ = (id) => document.getElementById(id);
const kDefaultPreset = "paper-table4";

const page = {
  state: null,          // ScenarioState being edited
  name: kDefaultPreset, // the preset it came from (file names of exports)
  run_id: null,         // `run` of the current `started`
  run: null,            // RunData of the current run
  started: null,
  finished: false,
  paused: false,
  sent_at: new Map(),   // message id -> performance.now() when sent
  latency_run: null,    // {run, id, t0}: waiting for the first frame of the run an update started
  connected_once: false,
};

const charts = new ErrorCharts($("charts"));
const arms = new ArmViews($("arms"));
const table = new MetricsTable($("metrics"), $("metrics-note"));
const controls = new Controls($("scenario-controls"), { on_patch: (patch) => patches.add(patch) });
const client = new LiveClient(live_url(window.location), {
  on_open: () => on_open(),
  on_close: ({ attempt, delay_ms }) => on_close(attempt, delay_ms),
  on_message: (message) => on_message(message),
});
const patches = new PatchQueue((patch, id, changed_at_ms) => {
  // From the change in the control, so the debounce counts.
  page.sent_at.set(id, changed_at_ms);
  client.send("update", { patch, id });
});
const presets = new PresetPicker(
  { select: $("preset"), start: $("preset-start"), name: $("preset-name"), save: $("preset-save"),
    status: $("preset-status"), overlay_select: $("overlay-preset") },
  { on_load: (name, scenario) => load_scenario(name, scenario), current_scenario: () => page.state.scenario() });
new ModalView({ from: $("modal-from"), to: $("modal-to"), step: $("modal-step"), run: $("modal-run"),
  status: $("modal-status"), chart: $("modal-chart"), table: $("modal-table") });
const sensitivity = new SensitivityView({ law: $("sens-law"), tr5_min: $("sens-tr5-min"), tr5_max: $("sens-tr5-max"),
  run: $("sens-run"), status: $("sens-status"), table: $("sens-table") }, () => page.state.scenario());

// ---- status and errors ----

function show_connection(text, kind) {
  const banner = $("connection");
  banner.textContent = text;
  banner.className = `connection ${kind}`;
  document.body.classList.toggle("offline", kind === "offline");
}

function show_errors(title, problems = []) {
  const box = $("errors");
  box.replaceChildren();
  if (!title) {
    box.hidden = true;
    return;
  }
  const strong = document.createElement("strong");
  strong.textContent = title;
  box.append(strong);
  if (problems.length) {
    const list = document.createElement("ul");
    for (const p of problems) {
      const item = document.createElement("li");
      item.textContent = `${p.field} = ${p.value}: ${p.limit}`;
      list.append(item);
    }
    box.append(list);
  }
  const close = document.createElement("button");
  close.type = "button";
  close.textContent = "Dismiss";
  close.addEventListener("click", () => show_errors(null));
  box.append(close);
  box.hidden = false;
}

// ---- the session ----

function load_scenario(name, scenario) {
  page.name = name;
  page.state = new ScenarioState(scenario);
  patches.clear();
  controls.render(page.state);
  sensitivity.set_laws(page.state.laws());
  show_errors(null);
  start_session();
}

/** Sends `start` with the whole scenario as edited (after loading a preset, or after a reconnection). */
function start_session() {
  if (!page.state) return;
  patches.clear();
  const id = `s${Date.now()}`;
  page.sent_at.set(id, performance.now());
  const speed = $("speed").value;
  // 100 points per law and frame (the protocol's default is 20): at high speed a frame spans a long
  // interval, and the settling tail needs the detail.
  client.send("start", { scenario: page.state.scenario(), id, speed: speed === "max" ? "max" : Number(speed),
    max_points_per_frame: 100 });
}

function on_open() {
  show_connection(page.connected_once ? "Reconnected: the session was restarted." : "Connected.", "online");
  page.connected_once = true;
  page.paused = false;
  sync_pause_button();
  start_session();
}

function on_close(attempt, delay_ms) {
  const seconds = (delay_ms / 1000).toFixed(1);
  show_connection(`The server went away (connection lost). Reconnecting in ${seconds} s (attempt ${attempt})…; your settings are kept and the run restarts when it is back.`, "offline");
}

function on_message(message) {
  switch (message.type) {
    case "hello": break;
    case "started": on_started(message); break;
    case "frame": on_frame(message); break;
    case "finished": on_finished(message); break;
    case "state": on_state(message); break;
    case "error": on_error(message); break;
    default: break;
  }
}

function on_started(message) {
  page.run_id = message.run;
  page.started = message;
  delete $("run-info").dataset.latencyMs;
  page.finished = false;
  if (message.in_reply_to) {
    patches.confirm(message.in_reply_to);
    const t0 = page.sent_at.get(message.in_reply_to);
    if (t0 !== undefined) {
      page.latency_run = { run: message.run, id: message.in_reply_to, t0 };
      $("run-info").dataset.startedMs = (performance.now() - t0).toFixed(1);
    }
    page.sent_at.delete(message.in_reply_to);
  }
  page.run = new RunData(message.laws.map((law) => law.label));
  charts.set_band(message.precision_band_m ?? 1e-6);
  charts.set_run(page.run);
  arms.set_run(message.laws, message.robot?.lengths_m ?? [0.325, 0.275]);
  table.set_run(message);
  controls.set_lengths(message.robot?.lengths_m ?? [0.325, 0.275]);
  controls.show_started(message);
  $("pin-run").disabled = true;
  page.paused = Boolean(message.paused);
  sync_pause_button();
  show_errors(null);
  $("run-info").textContent = `Run ${message.run}: move of ${format_number(message.move_duration_s)} s, ` +
    `simulated for ${format_number(message.duration_s)} s at ${message.speed === "max" ? "full" : message.speed + " ×"} speed.`;
}

function on_frame(message) {
  if (message.run !== page.run_id || !page.run) return;
  page.run.append_frame(message);
  charts.request_draw();
  arms.update(message.laws);
  table.update_status(message.laws);
  if (page.latency_run && page.latency_run.run === message.run) {
    const ms = performance.now() - page.latency_run.t0;
    $("run-info").dataset.latencyMs = ms.toFixed(1);
    $("run-info").textContent = $("run-info").textContent.replace(/ Change to first frame: .*$/, "") +
      ` Change to first frame: ${ms.toFixed(0)} ms.`;
    page.latency_run = null;
  }
  $("charts").dataset.drawnSeries = String(count_drawn_series());
}

function count_drawn_series() {
  if (!page.run) return 0;
  let count = 0;
  page.run.labels().forEach((_, i) => { if (page.run.column(i, "ex_m").some((v) => v !== null)) count += 1; });
  return count;
}

function on_finished(message) {
  if (message.run !== page.run_id) return;
  page.finished = true;
  table.fill(message);
  $("pin-run").disabled = false;
  const diverged = message.laws.filter((law) => law.status === "diverged").map((law) => law.label);
  $("run-info").textContent += diverged.length ? ` Finished; diverged (unstable): ${diverged.join(", ")}.` : " Finished.";
}

function on_state(message) {
  page.paused = message.state === "paused";
  sync_pause_button();
}

function on_error(message) {
  show_errors(`${message.title ?? "Error"}: ${message.detail ?? ""}`, message.errors ?? []);
}

function sync_pause_button() {
  const button = $("pause");
  button.textContent = page.paused ? "Resume" : "Pause";
  button.setAttribute("aria-pressed", page.paused ? "true" : "false");
}

// ---- toolbar ----

$("speed").addEventListener("change", () => {
  const value = $("speed").value;
  client.send("speed", { speed: value === "max" ? "max" : Number(value), id: `v${Date.now()}` });
});
$("pause").addEventListener("click", () => client.send(page.paused ? "resume" : "pause", { id: `p${Date.now()}` }));
$("restart").addEventListener("click", () => client.send("restart", { id: `r${Date.now()}` }));
$("log-scale").addEventListener("change", () => charts.set_log($("log-scale").checked));

$("pin-run").addEventListener("click", () => {
  if (!page.run) return;
  charts.set_overlay({ run: page.run, name: `run ${page.run_id}` });
  $("overlay-clear").disabled = false;
});
$("overlay-clear").addEventListener("click", () => {
  charts.set_overlay(null);
  $("overlay-clear").disabled = true;
});
$("overlay-preset-run").addEventListener("click", async () => {
  const name = $("overlay-preset").value;
  $("run-info").textContent = `Computing the run of ${name} for the overlay…`;
  try {
    const bundle = await post_comparison([name], "bundle", 2000);
    charts.set_overlay({ run: run_from_result(bundle.results[0]), name });
    $("overlay-clear").disabled = false;
    $("run-info").textContent = `Overlay: ${name} (dashed).`;
  } catch (error) {
    show_errors(error.message);
  }
});

async function guarded(action) {
  try {
    await action();
  } catch (error) {
    show_errors(error.message);
  }
}
$("export-csv").addEventListener("click", () => guarded(async () => {
  if (!page.run || page.run.size() === 0) throw new Error("nothing to export yet: no samples received");
  export_samples_csv(page.run, page.name);
}));
$("export-table-csv").addEventListener("click", () => guarded(() => export_table_csv(page.state.scenario(), page.name)));
$("export-json").addEventListener("click", () => guarded(() => export_bundle_json(page.state.scenario(), page.name)));
$("export-png").addEventListener("click", () => guarded(() => export_png(charts.canvases(), page.name,
  (page.run?.labels() ?? []).map((label, i) => ({ label, color: law_color(i) })))));

// ---- start ----

async function main() {
  try {
    await presets.refresh(kDefaultPreset);
    await presets.load(kDefaultPreset);
  } catch (error) {
    show_errors(`Cannot read the presets: ${error.message}`);
  }
  client.connect();
}

main();
