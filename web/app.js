// The tuning dashboard: wires the REST API, the live protocol
// (api/live-protocol.md) and the views. Two ways to run the settings:
// - the whole-run preview (the default): every change simulates all laws
//   over the whole run (POST /api/v1/simulations) and redraws at once;
// - playback (Play): the live session streams the run at the chosen speed,
//   to watch the arm move; a settings change goes back to the preview.
// State lives in ScenarioState (what is edited), RunData (what was
// received, per law) and the last result; only the view modules touch the DOM.
import { ArmViews } from "./js/arm_view.js";
import { ChartBoard } from "./js/charts.js";
import { Controls } from "./js/controls.js";
import { download, export_bundle_json, export_png, export_table_csv } from "./js/export.js";
import { format_number } from "./js/format.js";
import { SettingsHistory, history_key } from "./js/history.js";
import { law_color, overlay_law_color } from "./js/law_colors.js";
import { fetch_law_registry } from "./js/law_registry.js";
import { LawStrip } from "./js/law_strip.js";
import { LiveClient, live_url } from "./js/live_client.js";
import { MetricsTable } from "./js/metrics_table.js";
import { modelling_line } from "./js/modelling_line.js";
import { ConvergenceCheck } from "./js/convergence_check.js";
import { el } from "./js/dom.js";
import { joint_count_of, move_joint_count } from "./js/joint_columns.js";
import { convergence_summary } from "./js/converged_number.js";
import { ModalView } from "./js/modal_view.js";
import { PresetPicker } from "./js/presets.js";
import { PreviewRunner, simulate_laws_in_parallel } from "./js/preview.js";
import { preview_columns, shown_charts } from "./js/preview_columns.js";
import { drop_early_replies, early_replies_used, fetch_or_early, get_preset, post_comparison, post_shapers, post_simulation } from "./js/rest_api.js";
import { RunData, pose_at, run_from_result } from "./js/run_data.js";
import { ScenarioState } from "./js/scenario_state.js";
import { SensitivityView } from "./js/sensitivity_view.js";
import { reference_label } from "./js/settings_diff.js";
import { ShaperRobustnessView } from "./js/shaper_robustness.js";
import { TipPathChart } from "./js/tip_path_chart.js";

const $ = (id) => document.getElementById(id);
const kDefaultPreset = "paper-claim";
const kSettingsKey = "flextune.settings.v1";  // local storage: {name, scenario} as last edited
const kViewKey = "flextune.view.v1";          // local storage: {hidden: [keys], charts: [ids], log}
// Samples per law of a preview: while a slider is dragged, about one per pixel of a chart (the
// server keeps each interval's largest tip error, so peaks survive); when a value is final, more
// for zooming in. 2000 samples of the 21 columns of three laws are 2.4 MB of JSON, 400 are 0.5 MB.
const kPreviewPoints = 2000;
const kDragPreviewPoints = 400;
// The linear analysis waits this long after a slider's last drag step (ms): a drag sends a preview
// every 40 ms or so, and an analysis sent in a gap between two shares the cores with the next.
const kAnalysisAfterDragMs = 250;
// The convergence check waits this long after the last change (ms): it costs the server two to five runs per law.
const kConvergenceCheckAfterMs = 500;
// The first scenario's controls wait for its first drawn preview, at most this long (ms).
const kControlsAtTheLatestMs = 1000;

const page = {
  state: null,           // ScenarioState being edited
  name: kDefaultPreset,  // the preset it came from (file names of exports)
  snapshot: "",          // JSON of the scenario as last run (the undo history's "before")
  mode: "preview",       // "preview" | "playback"
  run: null,             // RunData the charts show
  result_laws: null,     // result laws of the run shown (REST or `finished`), null while playing
  started: null,         // the live `started` of the playback
  robot: null,           // {id, lengths_m} of the robot the server last ran: the page's joints follow it
  played_scenario: null, // the scenario the playback runs (its finished metrics are checked as a preview's)
  run_id: null,
  paused: false,
  reference: null,       // {name, run, laws, scenario}
  hidden: new Set(),
  cursor_t: null,
  latencies_ms: [],      // preview: change to redrawn charts (the benchmark reads them)
  timings: [],           // preview: where the time went, per result
  connected_once: false,
  strip_rows: "",        // the laws the strip has rows for (rebuilt when they change)
  arm_labels: "",        // the laws the top views are built for
  frame_laws: null,      // the last frame's laws, drawn at the next animation frame
  views_pending: false,
  arms_drawn_at: -Infinity,
  controls_pending: false,     // the first scenario's controls, built after its first drawn preview
  registry_ready: Promise.resolve(),  // settles when the law list (GET /api/v1/laws) is in the controls
  registry_known: false,              // it has settled: the law boxes can be built
  story_description: null,            // the preset description the story line shows
  strip_values_at: -Infinity,  // when the strip's values at the last sample were last written (ms)
  frame_statuses: "",          // the laws' statuses in the last frame drawn, joined
  preview_request: null, // {scenario, points} of the preview shown (the samples export asks again)
  analysis: null,        // the linear-analysis section (js/linear_analysis_page.js), once loaded
  analysis_module: null, // its module
  analysis_loading: false,
  last_drag_at: -Infinity, // performance.now() of a slider's last drag step; -Infinity once it is let go
  analysis_timer: null,    // pumps the analysis when a drag has rested
};

const colors = {
  live: (label, i) => law_color(i),
  reference: (label, i) => overlay_law_color(page.run?.labels() ?? [], label, i),
};
const charts = new ChartBoard($("charts"), {
  colors, is_hidden: (key) => page.hidden.has(key), on_cursor: (t) => on_cursor(t),
});
const tip_path = new TipPathChart($("tip-path"), { colors, is_hidden: (key) => page.hidden.has(key) });
const arms = new ArmViews($("arms"));
const strip = new LawStrip($("law-strip"), { on_toggle: (key) => toggle_law(key), is_hidden: (key) => page.hidden.has(key),
  // A divergence within milliseconds is one pixel wide on a 2 s axis: show three times its time.
  on_zoom: (t_s) => charts.set_x_range([0, Math.max(3 * t_s, 1e-4)]) });
const table = new MetricsTable($("metrics"), $("metrics-note"));
const history = new SettingsHistory();
const controls = new Controls($("scenario-controls"), { on_change: (patch, phase, key) => on_settings_changed(phase, key),
  on_laws_changed: (key) => on_law_list_changed(key) });
const preview = new PreviewRunner((scenario, points, columns) => simulate_laws_in_parallel(scenario, points, columns, post_simulation), {
  on_result: (result, info) => on_preview_result(result, info),
  on_error: (error) => on_preview_error(error),
  on_busy: (busy) => {
    document.body.classList.toggle("computing", busy);
    if (!busy) page.analysis?.pump();
  },
});
// Once the settings rest, the shown run is checked at ten times tighter integration (docs/model.md,
// "Converged numbers"); metrics only, in law groups like the preview, behind the preview and the analysis.
const convergence = new ConvergenceCheck(
  (scenario, signal) => simulate_laws_in_parallel(scenario, 0, null,
    (part, points, columns) => post_simulation(part, points, columns, { check_convergence: true, signal })),
  { on_checked: (laws, scenario) => on_convergence_checked(laws, scenario), on_error: () => {} },
  { rest_ms: kConvergenceCheckAfterMs,
    idle: () => !preview.busy() && performance.now() - page.last_drag_at >= kConvergenceCheckAfterMs });
const client = new LiveClient(live_url(window.location), {
  on_open: () => on_open(),
  on_close: ({ attempt, delay_ms }) => on_close(attempt, delay_ms),
  on_message: (message) => on_message(message),
});
const presets = new PresetPicker(
  { select: $("preset"), start: $("preset-start"), name: $("preset-name"), save: $("preset-save"),
    status: $("preset-status"), overlay_select: $("overlay-preset") },
  { on_load: (name, scenario, preset) => load_scenario(name, scenario, preset), current_scenario: () => page.state.scenario() });
new ModalView({ from: $("modal-from"), to: $("modal-to"), step: $("modal-step"), run: $("modal-run"),
  status: $("modal-status"), chart: $("modal-chart"), table: $("modal-table") });
// Each shaped law's delay and robustness, under its shaper select (rebuilt with the law boxes).
const shapers = new ShaperRobustnessView(post_shapers, (i) => $(`law-${i}-shaper-robustness`), () => page.state?.laws().length ?? 0);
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

// ---- settings ----

function law_colors_of_state() {
  return page.state.laws().map((law, i) => law_color(i));
}

/**
 * Shows a scenario. `controls_after_first_draw` (the page's first scenario): the law boxes and the
 * other controls are built once the first preview is drawn, so the charts are not held up by the
 * ~70 ms the controls take; render_deferred_controls builds them.
 */
function load_scenario(name, scenario, preset = null, { keep_history = false, controls_after_first_draw = false } = {}) {
  page.name = name;
  page.state = new ScenarioState(scenario);
  page.snapshot = JSON.stringify(page.state.scenario());
  if (!keep_history) history.clear();
  page.controls_pending = controls_after_first_draw;
  if (controls_after_first_draw) {
    // Built after the first draw, or after a second if no preview is drawn (a refused scenario).
    setTimeout(render_deferred_controls, kControlsAtTheLatestMs);
  } else {
    controls.render(page.state, law_colors_of_state());
  }
  sensitivity.set_laws(page.state.laws());
  page.analysis?.set_laws(page.state.laws());
  show_story(preset?.description ?? scenario.description ?? "");
  show_errors(null);
  save_settings();
  sync_history_buttons();
  run_preview();
}

/** The controls load_scenario left for after the first draw: built, with the gains drawn and the shapers' reports. */
function render_deferred_controls() {
  if (!page.controls_pending) return;
  if (!page.registry_known) {  // the law boxes are built from the law list: once it is in
    page.registry_ready.then(render_deferred_controls);
    return;
  }
  page.controls_pending = false;
  controls.set_lengths(arm_lengths());
  controls.render(page.state, law_colors_of_state());
  if (page.result_laws && page.mode === "preview") controls.show_gains(page.result_laws);
  shapers.request(page.state.scenario());
}

function show_story(description) {
  page.story_description = description;
  const story = $("story");
  story.replaceChildren();
  const strong = document.createElement("strong");
  strong.textContent = `${page.name}: `;
  // The preset's story, without the modelling choices it lists: the line after it states those of the settings in force.
  const text = document.createTextNode(`${description.split(/ Modelling choices:/)[0]} `);
  const line = document.createElement("span");
  line.className = "modelling";
  line.textContent = `Modelling: ${modelling_line(page.state.scenario())}. `;
  const link = document.createElement("a");
  link.href = "/docs/reproduction.md";
  link.textContent = "Which modelling choices reproduce the paper: docs/reproduction.md";
  story.append(strong, text, line, link);
}

function refresh_modelling_line(scenario) {
  const line = $("story").querySelector(".modelling");
  if (line) line.textContent = `Modelling: ${modelling_line(scenario)}. `;
}

/** A control changed the scenario (ScenarioState already holds the change). */
function on_settings_changed(phase, key) {
  const now = performance.now();
  // One copy of the scenario per change, for the history, the storage, the line and the preview
  // (a dragged slider changes it dozens of times a second).
  const scenario = page.state.scenario();
  history.record(page.snapshot, history_key(key, phase));
  page.snapshot = JSON.stringify(scenario);
  save_settings(scenario);
  sync_history_buttons();
  refresh_modelling_line(scenario);
  if (page.mode === "playback") stop_playback();
  if (phase === "drag") {
    page.last_drag_at = now;
    clearTimeout(page.analysis_timer);
    page.analysis_timer = setTimeout(() => page.analysis?.pump(), kAnalysisAfterDragMs);
  } else {
    page.last_drag_at = -Infinity;
  }
  run_preview(now, phase === "drag" ? kDragPreviewPoints : kPreviewPoints, scenario);
}

/**
 * The series columns the page draws now: the shown charts' quantities and
 * the top views' (which the tip path uses too); a chart shown later asks again. A dragged slider's
 * previews ask for these only (half the response or less: the transfer
 * from the server into the page costs about 50 ms per MB here). The samples
 * export asks the server again for every column of the same samples.
 */
function drawn_columns() {
  return preview_columns(charts.shown(), page_joints(), page_spatial());
}

/** Whether the scenario's robot is the spatial one the server last ran (asking a planar robot for z is an error). */
function page_spatial() {
  return page.robot?.spatial === true && page.robot.id === page.state?.get("robot");
}

/**
 * The joints the scenario's robot has, as far as the page knows before the
 * server answers: an inline robot's, or the robot the server last ran when
 * the scenario names the same id, or else one per start angle of a joint
 * move (a valid scenario has them; index.html's first script counts the
 * same), and the paper's two for a Cartesian move.
 */
function page_joints() {
  const robot = page.state?.get("robot");  // only the robot and the move are copied: this runs at every preview
  if (robot && typeof robot === "object") return joint_count_of(robot);
  if (page.robot && page.robot.id === robot) return page.robot.lengths_m.length;
  return move_joint_count(page.state?.get("move"));
}

/**
 * The robot the server ran ({id, lengths_m}, from a result or a `started`):
 * the charts, the law strip, the top views and the per-joint controls follow
 * its joint count. True when the count changed, so a preview that asked for
 * the columns of another count is asked again.
 */
function apply_robot(robot) {
  if (!robot || !Array.isArray(robot.lengths_m) || robot.lengths_m.length === 0) return false;
  const same = page.robot && JSON.stringify(page.robot) === JSON.stringify(robot);
  if (same) return false;
  const joints = robot.lengths_m.length;
  const before = page_joints();
  const spatial_before = page_spatial();
  page.robot = robot;
  page.arm_labels = "";  // the top views are built again with these lengths
  const charts_changed = set_page_joints(joints);
  if (!page.controls_pending) controls.set_lengths(robot.lengths_m);
  page.analysis?.set_joint_count(joints);
  return joints !== before || charts_changed || page_spatial() !== spatial_before;
}

/** The charts (and their picker) and the strip's cursor columns for `joints` joints; true when the charts changed. */
function set_page_joints(joints) {
  const charts_changed = charts.set_joint_count(joints, page_spatial());
  if (strip.set_joint_count(joints)) page.strip_rows = "";
  if (charts_changed) build_chart_picker();
  return charts_changed;
}

function save_settings(scenario = page.state.scenario()) {
  try {
    localStorage.setItem(kSettingsKey, JSON.stringify({ name: page.name, scenario }));
  } catch {
    // Storage full or disabled: the page works without it.
  }
}

function restore_settings() {
  try {
    const saved = JSON.parse(localStorage.getItem(kSettingsKey) ?? "null");
    if (saved && typeof saved.name === "string" && saved.scenario && Array.isArray(saved.scenario.laws)) return saved;
  } catch {
    // A corrupt entry is ignored.
  }
  return null;
}

function save_view() {
  try {
    localStorage.setItem(kViewKey, JSON.stringify({ hidden: [...page.hidden], charts: charts.shown(), log: $("log-scale").checked,
      tip_path: !$("tip-path").hidden }));
  } catch {
    // As above.
  }
}

function restore_view() {
  try {
    const view = JSON.parse(localStorage.getItem(kViewKey) ?? "null");
    if (!view) return;
    if (Array.isArray(view.hidden)) page.hidden = new Set(view.hidden.filter((k) => typeof k === "string"));
    if (Array.isArray(view.charts)) charts.set_shown(shown_charts(view));
    if (typeof view.log === "boolean") {
      $("log-scale").checked = view.log;
      charts.set_log(view.log);
    }
    if (view.tip_path) $("tip-path").hidden = false;
  } catch {
    // As above.
  }
}

function undo_redo(direction) {
  const current = JSON.stringify(page.state.scenario());
  const target = direction === "undo" ? history.undo(current) : history.redo(current);
  if (target === null) return;
  load_scenario(page.name, JSON.parse(target), null, { keep_history: true });
}

function sync_history_buttons() {
  $("undo").disabled = !history.can_undo();
  $("redo").disabled = !history.can_redo();
}

// ---- the whole-run preview ----

function run_preview(changed_at = performance.now(), points = kPreviewPoints, scenario = page.state.scenario()) {
  page.mode = "preview";
  sync_play_button();
  set_page_joints(page_joints());  // an inline robot's joints are known before the server answers
  preview.request(scenario, changed_at, points, drawn_columns());
  // The linear analysis and the shapers' reports follow the same settings (own runners: latest wins, one request out).
  page.analysis?.request(scenario);
  shapers.request(scenario);
}

/**
 * Loads the linear-analysis section once the first run is drawn: the first
 * screen neither fetches its modules nor waits for its request.
 */
async function start_linear_analysis() {
  if (page.analysis_loading) return;
  page.analysis_loading = true;
  try {
    await page.registry_ready;  // the analysis names the laws' parameters from the law list
    const module = await import("./js/linear_analysis_page.js");
    page.analysis_module = module;
    page.analysis = module.start_linear_analysis({
      scenario: () => page.state.scenario(),
      state: () => page.state,
      gains: (i) => page.result_laws?.[i]?.gains ?? null,
      color: (i) => law_color(i),
      on_pick: (pick) => load_map_cell(pick),
      describe: (law_name) => controls.registry().describe(law_name),
      on_error: () => {},
      // Analyses have server slots of their own (Work::analysis), but the
      // machine's cores are the previews' too: an analysis sent beside a
      // preview tripled the preview's reply time on 2 cores (20 -> 60-73 ms,
      // docs/benchmarks.md), so it waits until no preview is out, and
      // during a drag until the slider has rested kAnalysisAfterDragMs.
      idle: () => !preview.busy() && performance.now() - page.last_drag_at >= kAnalysisAfterDragMs,
    });
    page.analysis.set_laws(page.state.laws());
    page.analysis.set_joint_count(arm_lengths().length);
    page.analysis.request(page.state.scenario());
  } catch (error) {
    show_errors(`The linear analysis could not start: ${error.message}`);
  }
}

/** A click on a stability map's cell: its settings become the page's (one undo step), and the run follows. */
function load_map_cell(pick) {
  try {
    for (const [parameter, value] of pick.settings) {
      page.analysis_module.apply_setting(page.state, pick.law_index, parameter, value, page.result_laws?.[pick.law_index]?.gains ?? null);
    }
  } catch (error) {
    show_errors(`Cannot load the map's cell: ${error.message}`);
    return;
  }
  on_law_list_changed("map-cell");
}

/** ScenarioState changed beyond one control (laws added or removed, a map's cell): every law control is built again. */
function on_law_list_changed(key) {
  controls.render(page.state, law_colors_of_state());
  sensitivity.set_laws(page.state.laws());
  page.analysis?.set_laws(page.state.laws());
  on_settings_changed("commit", key);
}

function on_preview_result(result, info) {
  if (page.mode !== "preview") return;
  let request_ms = info.ms;
  if (performance.getEntriesByName("flextune-first-result").length === 0) {
    performance.mark("flextune-first-result");
    // The first screen's requests are out: what index.html sent early and the page did not ask for is not needed.
    drop_early_replies();
    request_ms = first_preview_request_ms(info.ms);
  }
  show_errors(null);
  if (apply_robot(result.robot) && page.mode === "preview") {
    run_preview();  // asked with another robot's columns: ask again with this one's
    return;
  }
  const t0 = performance.now();
  const run = run_from_result(result);
  page.result_laws = result.laws;
  page.preview_request = { scenario: info.scenario, points: info.points };
  const t1 = performance.now();
  show_run(run, result.laws);
  controls.show_gains(result.laws);
  const t2 = performance.now();
  charts.draw_now();
  const drawn_at = performance.now();
  if (performance.getEntriesByName("flextune-first-draw").length === 0) performance.mark("flextune-first-draw");
  // The controls once the browser has painted these charts (the next frame, then a task after it).
  if (page.controls_pending) requestAnimationFrame(() => setTimeout(render_deferred_controls, 0));
  page.timings.push({ request_ms, hold_ms: t1 - t0, views_ms: t2 - t1, draw_ms: drawn_at - t2 });
  if (page.timings.length > 200) page.timings.shift();
  for (const t of info.requested_at) {
    page.latencies_ms.push(drawn_at - t);
    if (page.latencies_ms.length > 1000) page.latencies_ms.shift();
  }
  const scenario = info.scenario;
  $("run-info").textContent = `Whole run computed in ${format_number(request_ms, 3)} ms: move of ` +
    `${format_number(result.move_duration_s, 4)} s, ${format_number(scenario.duration_s ?? 2, 4)} s simulated. ` +
    "Press Play to watch it in real time.";
  if (info.requested_at.length) $("run-info").dataset.latencyMs = (drawn_at - info.requested_at[info.requested_at.length - 1]).toFixed(1);
  $("pin").disabled = false;
  convergence.request(info.scenario);
  start_linear_analysis();
}

/** The check of the run shown came back: the strip and the table mark what the integration does not back. */
function on_convergence_checked(laws, scenario) {
  const shown = page.mode === "preview" ? page.preview_request?.scenario
    : document.body.dataset.playback === "finished" ? page.played_scenario : null;
  if (!shown || shown !== scenario || !page.result_laws) return;
  if (laws.length !== page.result_laws.length || laws.some((law, i) => law.label !== page.result_laws[i].label)) return;
  laws.forEach((law, i) => { page.result_laws[i].convergence = law.convergence; });
  refresh_tables();
  const summary = convergence_summary(page.result_laws);
  $("convergence-info")?.remove();
  if (summary) $("run-info").append(el("span", { id: "convergence-info", class: "convergence-info", text: ` ${summary}` }));
}

/**
 * How long the first preview's requests took from sent to replied (ms), by
 * the browser's resource timing: index.html may have sent them before the
 * page asked, so the page's own clock would start too late.
 */
function first_preview_request_ms(page_ms) {
  const requests = performance.getEntriesByType("resource").filter((e) => new URL(e.name).pathname === "/api/v1/simulations");
  return requests.length ? Math.max(...requests.map((e) => e.responseEnd - e.startTime)) : page_ms;
}

function on_preview_error(error) {
  render_deferred_controls();  // the settings that cannot run are to be changed in them
  show_errors(error.message.split("\n")[0], error.problem?.errors ?? []);
  $("run-info").textContent = "These settings cannot run (see the message above); the charts show the last run that could.";
}

/** Shows a run (preview, or playback as it arrives) in every view. */
function show_run(run, result_laws) {
  const scenario = page.state.scenario();
  page.run = run;
  const ends = result_laws ? result_laws.map((l) => ({ status: l.status, end_time_s: l.end_time_s })) : [];
  charts.set_run_shape(scenario.duration_s ?? 2, scenario.precision_band_m ?? 1e-6);
  charts.set_live(run, ends);
  tip_path.set_run(run);
  if (page.arm_labels !== JSON.stringify(run.labels())) {
    arms.set_run(page.state.laws().map((law, i) => ({ label: run.labels()[i] ?? law.label, law: law.law })),
      arm_lengths(), run.labels().map((l, i) => law_color(i)), page.robot?.spatial === true);
    $("details-title").textContent = page.robot?.spatial ? "Top and side views" : "Top view";
    page.arm_labels = JSON.stringify(run.labels());
  }
  show_poses();
  refresh_tables();
}

function arm_lengths() {
  return page.robot?.lengths_m ?? [0.324489, 0.275019];
}

function strip_entries() {
  const duration_s = page.state.get("duration_s");
  const entries = page.run ? page.run.labels().map((label, i) => ({
    key: label, label, color: law_color(i), dashed: false, run: page.run, index: i,
    result_law: page.result_laws?.[i] ?? null, duration_s,
  })) : [];
  if (page.reference) {
    const scenario = page.state.scenario();
    page.reference.run.labels().forEach((label, i) => entries.push({
      key: `ref:${label}`, label: `${reference_label(page.reference.scenario, scenario, label)} (reference)`,
      color: colors.reference(label, i), dashed: true, run: page.reference.run, index: i,
      result_law: page.reference.laws[i], duration_s: page.reference.scenario.duration_s ?? 2,
    }));
  }
  return entries;
}

function refresh_tables() {
  const entries = strip_entries();
  const key = JSON.stringify(entries.map((e) => [e.key, e.label]));
  if (key !== page.strip_rows) {
    strip.set_rows(entries);
    page.strip_rows = key;
  } else {
    strip.refresh(entries);
  }
  const labels = page.run?.labels() ?? [];
  table.show({ laws: page.result_laws, labels, colors: labels.map((l, i) => law_color(i)),
    band_m: page.state.get("precision_band_m"), duration_s: page.state.get("duration_s"),
    reference: page.reference ? { name: "reference", laws: page.reference.laws } : null });
  if (page.reference) {
    charts.set_reference({ run: page.reference.run, name: "reference" });
  }
}

function on_cursor(t) {
  page.cursor_t = t;
  strip.show_cursor(t);
  if (page.mode === "preview") show_poses();
}

/** The top (and side) views at the cursor's time, or at each law's last sample. */
function show_poses() {
  if (!page.run || page.mode !== "preview") return;
  const poses = [];
  for (let i = 0; i < page.run.law_count(); ++i) {
    poses.push(pose_at(page.run.law(i), page.cursor_t));
    if (!page.robot?.spatial) arms.set_pose(i, poses[i], page.result_laws?.[i]?.status);
  }
  if (page.robot?.spatial) fetch_pose_points(poses);
}

/**
 * A spatial robot's joint positions at the poses come from the server (POST
 * /robots/{id}/joint_positions, three poses per law): one request at a time;
 * a cursor that moves meanwhile is served by the next, with its latest poses.
 */
async function fetch_pose_points(poses) {
  page.pending_poses = poses;
  if (page.poses_in_flight) return;
  page.poses_in_flight = true;
  try {
    while (page.pending_poses) {
      const asked = page.pending_poses;
      page.pending_poses = null;
      const robot = page.robot?.id;
      const angles = [];  // qd, qe, qe_est of each law with a pose
      const finite = (q) => Array.isArray(q) && q.every((v) => Number.isFinite(v));
      for (const pose of asked) if (pose) angles.push(pose.qd_rad, pose.qe_rad, finite(pose.qe_est_rad) ? pose.qe_est_rad : pose.qe_rad);
      // Poses of the robot the server last ran (not a previous robot's, before its first reply).
      const joints = page.robot?.lengths_m?.length;
      const usable = angles.length > 0 && angles.every((q) => finite(q) && q.length === joints);
      const reply = usable ? await fetch(`/api/v1/robots/${encodeURIComponent(robot)}/joint_positions`, {
        method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify({ q_rad: angles }),
      }) : null;
      const points = reply?.ok ? (await reply.json()).points_m : null;
      if (page.robot?.id !== robot || page.pending_poses) continue;  // another robot, or newer poses to draw
      let k = 0;
      asked.forEach((pose, i) => {
        if (!pose) return;
        const at = points ? { desired: points[k], link: points[k + 1], estimate: points[k + 2] } : null;
        k += 3;
        arms.set_pose(i, at ? { ...pose, points_m: at } : pose, page.result_laws?.[i]?.status);
      });
    }
  } finally {
    page.poses_in_flight = false;
  }
}

function toggle_law(key) {
  if (page.hidden.has(key)) page.hidden.delete(key);
  else page.hidden.add(key);
  charts.apply_visibility();
  tip_path.draw();
  strip.sync_visibility();
  save_view();
}

// ---- playback over the live session ----

function start_playback() {
  if (!client.is_open()) {
    show_errors("Playback needs the live connection, which is down; the preview still works.");
    return;
  }
  preview.cancel();
  convergence.cancel();
  page.mode = "playback";
  page.paused = false;
  delete document.body.dataset.playback;
  sync_play_button();
  const speed = $("speed").value;
  page.played_scenario = page.state.scenario();  // what the finished run's convergence check runs
  client.send("start", { scenario: page.played_scenario, id: `s${Date.now()}`, speed: speed === "max" ? "max" : Number(speed),
    max_points_per_frame: 200, fps: 60 });
}

function stop_playback() {
  client.send("stop", { id: `x${Date.now()}` });
  page.mode = "preview";
  page.started = null;
  page.run_id = null;
  sync_play_button();
}

function sync_play_button() {
  const button = $("play");
  const playing = page.mode === "playback";
  const finished = playing && document.body.dataset.playback === "finished";
  button.textContent = !playing ? "▶ Play" : finished ? "↻ Play again" : page.paused ? "▶ Resume" : "❚❚ Pause";
  button.setAttribute("aria-pressed", playing && !page.paused ? "true" : "false");
  document.body.dataset.mode = page.mode;
}

function on_open() {
  show_connection(page.connected_once ? "Reconnected." : "Connected.", "online");
  page.connected_once = true;
  if (page.mode === "playback") start_playback();
}

function on_close(attempt, delay_ms) {
  const seconds = (delay_ms / 1000).toFixed(1);
  show_connection(`The server went away (connection lost). Reconnecting in ${seconds} s (attempt ${attempt})…; ` +
    "your settings are kept.", "offline");
}

function on_message(message) {
  switch (message.type) {
    case "started": on_started(message); break;
    case "frame": on_frame(message); break;
    case "finished": on_finished(message); break;
    case "state": on_state(message); break;
    case "error": on_error(message); break;
    default: break;
  }
}

function on_started(message) {
  if (page.mode !== "playback") return;
  page.run_id = message.run;
  page.started = message;
  apply_robot(message.robot);
  page.result_laws = null;
  const run = new RunData(message.laws.map((law) => law.label));
  show_run(run, null);
  controls.show_gains(message.laws);
  page.paused = Boolean(message.paused);
  sync_play_button();
  $("run-info").textContent = `Playing at ${message.speed === "max" ? "full" : `${message.speed} ×`} speed: ` +
    `move of ${format_number(message.move_duration_s, 4)} s, ${format_number(message.duration_s, 4)} s simulated.`;
}

function on_frame(message) {
  if (page.mode !== "playback" || message.run !== page.run_id || !page.run) return;
  page.run.append_frame(message);
  mark_live_divergences();
  charts.request_draw();
  page.frame_laws = message.laws;
  // The other views follow at the next animation frame too, once for any number of frames.
  if (!page.views_pending) {
    page.views_pending = true;
    requestAnimationFrame(() => {
      page.views_pending = false;
      if (page.mode !== "playback" || !page.frame_laws) return;
      tip_path.draw();
      // The top views at most 25 times a second: smooth enough to watch the arm, and a fifth of
      // the main thread at every frame (four canvases and their captions).
      const now = performance.now();
      // A law that stops (settled or diverged) is shown at once.
      const statuses = page.frame_laws.map((l) => l.status).join();
      const ended = statuses !== page.frame_statuses;
      page.frame_statuses = statuses;
      if (now - page.arms_drawn_at >= 40 || ended) {
        arms.update(page.frame_laws);
        page.arms_drawn_at = now;
      }
      // The values at the last sample 10 times a second: digits changing faster cannot be read, and
      // each change lays the strip out again.
      const last_sample = now - page.strip_values_at >= 100 || ended;
      if (last_sample) page.strip_values_at = now;
      strip.refresh(strip_entries(), { last_sample });
    });
  }
}

/**
 * A law that diverged while playing gets its marker and leaves the value axes at once, not at the
 * run's end: its last held sample (the last finite state the server sent) is where it diverged.
 */
function mark_live_divergences() {
  const ends = [];
  let changed = false;
  for (let i = 0; i < page.run.law_count(); ++i) {
    const law = page.run.law(i);
    const end = law.status === "diverged" && law.t.length ? { status: "diverged", end_time_s: law.t[law.t.length - 1] } : null;
    ends.push(end ?? { status: law.status });
    if (end && charts.ends()[i]?.status !== "diverged") changed = true;
  }
  if (changed) charts.set_ends(ends);
}

function on_finished(message) {
  if (page.mode !== "playback" || message.run !== page.run_id) return;
  page.result_laws = message.laws;
  charts.set_ends(message.laws.map((l) => ({ status: l.status, end_time_s: l.end_time_s })));
  refresh_tables();
  $("run-info").textContent += " Played to the end.";
  document.body.dataset.playback = "finished";
  sync_play_button();
  convergence.request(page.played_scenario);  // the played run's metrics, checked as a preview's are
}

function on_state(message) {
  page.paused = message.state === "paused";
  // Paused: the strip's values are those of the last sample held, not of up to 100 ms before it.
  if (page.paused && page.run) strip.refresh(strip_entries());
  sync_play_button();
}

function on_error(message) {
  show_errors(`${message.title ?? "Error"}: ${message.detail ?? ""}`, message.errors ?? []);
}

// ---- toolbar ----

$("play").addEventListener("click", () => {
  if (page.mode !== "playback" || document.body.dataset.playback === "finished") start_playback();
  else client.send(page.paused ? "resume" : "pause", { id: `p${Date.now()}` });
});
$("speed").addEventListener("change", () => {
  const value = $("speed").value;
  if (page.mode === "playback") client.send("speed", { speed: value === "max" ? "max" : Number(value), id: `v${Date.now()}` });
});
$("undo").addEventListener("click", () => undo_redo("undo"));
$("redo").addEventListener("click", () => undo_redo("redo"));
$("log-scale").addEventListener("change", () => {
  charts.set_log($("log-scale").checked);
  save_view();
});
$("reset-zoom").addEventListener("click", () => charts.reset_zoom());

function pin(run, laws, scenario) {
  page.reference = { run, laws, scenario };
  $("unpin").disabled = false;
  refresh_tables();
  charts.request_draw();
}
$("pin").addEventListener("click", () => {
  if (!page.run || !page.result_laws) return;
  pin(page.run, page.result_laws, page.state.scenario());
});
$("unpin").addEventListener("click", () => {
  page.reference = null;
  charts.set_reference(null);
  $("unpin").disabled = true;
  refresh_tables();
});
$("overlay-preset-run").addEventListener("click", () => guarded(async () => {
  const name = $("overlay-preset").value;
  $("run-info").textContent = `Computing ${name} to pin it as the reference…`;
  const bundle = await post_comparison([name], "bundle", kPreviewPoints);
  const result = bundle.results[0];
  pin(run_from_result(result), result.laws, bundle.scenarios?.[0] ?? (await (await fetch(`/api/v1/presets/${name}`)).json()));
  $("run-info").textContent = `Pinned ${name} as the reference (dashed).`;
}));

// The chart picker: which quantities are charted.
function build_chart_picker() {
  const box = $("chart-picker");
  box.replaceChildren();
  const add = (id, text, checked, on_change) => {
    const input = document.createElement("input");
    input.type = "checkbox";
    input.id = `chart-${id}`;
    input.checked = checked;
    input.addEventListener("change", () => on_change(input.checked));
    const label = document.createElement("label");
    label.className = "check";
    label.append(input, document.createTextNode(` ${text}`));
    box.append(label);
  };
  for (const kind of charts.kinds()) {
    add(kind.id, kind.title, charts.shown().includes(kind.id), (on) => {
      const shown = new Set(charts.shown());
      if (on) shown.add(kind.id);
      else shown.delete(kind.id);
      charts.set_shown(charts.kinds().filter((k) => shown.has(k.id)).map((k) => k.id));
      save_view();
      // A chart shown now needs its column, which the preview did not ask for.
      if (on && page.mode === "preview") run_preview();
    });
  }
  add("tip-path", "Tip path (y against x)", !$("tip-path").hidden, (on) => {
    $("tip-path").hidden = !on;
    tip_path.redraw();
    save_view();
  });
}

async function guarded(action) {
  try {
    await action();
  } catch (error) {
    show_errors(error.message);
  }
}

$("export-csv").addEventListener("click", () => guarded(async () => {
  if (!page.run || page.run.size() === 0) throw new Error("nothing to export yet: no samples received");
  let run = page.run;
  let scenario = page.state.scenario();
  if (page.mode !== "playback" && page.preview_request) {
    // The preview holds the columns it draws; the same request with every column gives the same
    // samples (the server's decimation depends on the run and the count only) and all their columns.
    ({ scenario } = page.preview_request);
    run = run_from_result(await simulate_laws_in_parallel(scenario, page.preview_request.points, null, post_simulation));
  }
  const header = [`FlexTune samples of ${page.name}, ${page.mode === "playback" ? "as streamed by the live session" : "of the whole-run preview"}`,
    `scenario: ${JSON.stringify(scenario)}`];
  download(new Blob([run.to_csv(header)], { type: "text/csv" }), `${page.name}-samples.csv`);
}));
$("export-table-csv").addEventListener("click", () => guarded(() => export_table_csv(page.state.scenario(), page.name)));
$("export-json").addEventListener("click", () => guarded(() => export_bundle_json(page.state.scenario(), page.name)));
$("export-png").addEventListener("click", () => guarded(() => export_png(charts, page.name,
  (page.run?.labels() ?? []).map((label, i) => ({ label, color: law_color(i) })))));

// Keyboard: Ctrl+Z / Ctrl+Shift+Z (or Ctrl+Y) undo and redo settings; Space plays or pauses.
document.addEventListener("keydown", (event) => {
  const target = event.target;
  const typing = target instanceof HTMLInputElement && target.type !== "range" && target.type !== "checkbox" ||
    target instanceof HTMLTextAreaElement || target instanceof HTMLSelectElement;
  if ((event.ctrlKey || event.metaKey) && !typing) {
    const key = event.key.toLowerCase();
    if (key === "z" || key === "y") {
      event.preventDefault();
      undo_redo(key === "y" || event.shiftKey ? "redo" : "undo");
    }
  } else if (event.key === " " && !typing && !(target instanceof HTMLButtonElement) && !(target instanceof HTMLInputElement)) {
    event.preventDefault();
    $("play").click();
  }
});

// The skip links move the focus to their control (an in-page link alone only scrolls to it).
for (const link of document.querySelectorAll("a.skip")) {
  link.addEventListener("click", (event) => {
    const target = document.querySelector(link.getAttribute("href"));
    if (!target) return;
    event.preventDefault();
    target.focus();
  });
}

// For the benchmark and the tests: what the page holds and how fast it answered.
window.flextune = {
  latencies_ms: () => [...page.latencies_ms],
  timings: () => [...page.timings],
  accounting: () => page.run?.accounting() ?? [],
  charts: () => charts.charts().map((c) => ({ id: c.id, series: c.plan.map((s) => s.key),
    shown: c.plot.series.slice(1).map((s) => s.show), data: c.data })),
  mode: () => page.mode,
  law_samples: (i, names) => {
    const law = page.run?.law(i);
    return law ? { t: [...law.t], ...Object.fromEntries(names.map((n) => [n, [...(law.columns.get(n) ?? [])]])) } : null;
  },
  draws: () => charts.draws_,
  /** What each arm view draws: its pose's time and the joint positions it drew ({desired, link, estimate}). */
  arms: () => arms.drawn(),
  ends: () => charts.ends(),
  early_replies_used: () => early_replies_used(),
  x_range: () => charts.x_range(),
  shapers: () => shapers.state(),
  analysis: () => {
    const views = page.analysis?.views;
    if (!views) return null;
    return { result: views.analysis.result(), scenario: views.analysis.scenario_shown(), requests: views.analysis.requests(), drawn: views.poles.drawn(),
      pole_positions: views.poles.positions(),
      margins: views.bode.printed(), map: views.map.map(), map_box: views.map.box() };
  },
  scales: () => charts.charts().map((c) => ({ id: c.id, x: [c.plot.scales.x.min, c.plot.scales.x.max],
    y: [c.plot.scales.y.min, c.plot.scales.y.max], cursor_left: c.plot.cursor.left })),
};

// ---- start ----

async function main() {
  performance.mark("flextune-main");
  restore_view();
  build_chart_picker();
  const saved = restore_settings();
  // The law list (it names the law boxes) and the preset list, both sent early by index.html, are not
  // waited for before the first preview: its scenario is the saved one or the default preset's, and
  // the law boxes are built after the first draw, once the law list is in (render_deferred_controls).
  // Waiting for both lists first cost a reload about 30 ms (docs/benchmarks.md, 2026-12-25).
  page.registry_ready = fetch_law_registry(fetch_or_early).then((registry) => {  // never rejects: a fallback
    controls.set_registry(registry);
    page.registry_known = true;
  });
  const listed = presets.refresh(kDefaultPreset);
  if (saved) {
    load_scenario(saved.name, saved.scenario, null, { controls_after_first_draw: true });
    $("preset-status").textContent = `Your settings from the last visit (started from ${saved.name}); "Load preset" resets them.`;
  } else {
    const first = await get_preset(kDefaultPreset).catch(() => null);
    if (first) {
      load_scenario(kDefaultPreset, first.scenario, null, { controls_after_first_draw: true });
      $("preset-status").textContent = `Loaded ${kDefaultPreset}.`;
    }
  }
  let list = [];
  try {
    list = await listed;
  } catch (error) {
    show_errors(`Cannot read the presets: ${error.message}`);
  }
  if (saved && list.some((p) => p.name === saved.name)) $("preset").value = saved.name;
  // The story line tells the listed preset's description where it differs from the scenario's own.
  const listed_preset = list.find((p) => p.name === page.name);
  if (page.state && listed_preset && listed_preset.description !== page.story_description) show_story(listed_preset.description);
  await page.registry_ready;
  if (!page.state) await presets.load(kDefaultPreset);  // the default preset could not be read: presets.load says why
  client.connect();
}

main();
