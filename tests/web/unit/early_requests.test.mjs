// index.html's first script sends the first screen's requests before the
// modules load; the page takes a reply only for a byte-identical request.
// These tests run that script (in a node vm, with a recording fetch and a
// stored profile) and the page's own request code (js/preview_columns.js,
// js/preview.js, js/rest_api.js) on the same profile, and check that the
// script sends exactly what the page asks for: no request twice, none
// wasted. And that the page takes the early replies, each once.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import vm from "node:vm";
import { simulate_laws_in_parallel } from "../../../web/js/preview.js";
import { preview_columns, shown_charts } from "../../../web/js/preview_columns.js";
import { joint_count_of, move_joint_count } from "../../../web/js/joint_columns.js";
import { fetch_law_registry } from "../../../web/js/law_registry.js";
import { early_replies_used, fetch_or_early, get_preset, list_presets, post_simulation } from "../../../web/js/rest_api.js";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../..");
const preset = (name) => JSON.parse(readFileSync(path.join(root, "presets", `${name}.json`), "utf8"));
const kSettingsKey = "flextune.settings.v1";  // as app.js
const kViewKey = "flextune.view.v1";
const kDefaultPreset = "paper-claim";

/** The inline script of index.html that sets window.__flextune_early. */
function early_script() {
  const html = readFileSync(path.join(root, "web/index.html"), "utf8");
  const script = [...html.matchAll(/<script>([\s\S]*?)<\/script>/g)].map((m) => m[1]).find((s) => s.includes("__flextune_early"));
  assert.ok(script, "index.html has no early-request script");
  return script;
}

/** A fetch that records "METHOD URL\nbody" and answers like the server (a preset, a list, a result). */
function recording_fetch(log) {
  return async (url, options = {}) => {
    log.push(`${options.method ?? "GET"} ${url}\n${options.body ?? ""}`);
    const name = url.match(/^\/api\/v1\/presets\/([a-z0-9-]+)$/)?.[1];
    const body = name ? preset(name) : url === "/api/v1/presets" ? { presets: [] } : url === "/api/v1/laws" ? { laws: [] }
      : { laws: JSON.parse(options.body).laws.map((l) => ({ label: l.label ?? l.law })) };
    const response = (text) => ({ ok: true, status: 200, statusText: "OK", headers: new Map([["ETag", "\"e\""]]),
      json: async () => JSON.parse(text), arrayBuffer: async () => new TextEncoder().encode(text).buffer, clone: () => response(text) });
    return response(JSON.stringify(body));
  };
}

function storage_of(entries) {
  const items = new Map(Object.entries(entries));
  return { getItem: (key) => items.get(key) ?? null, setItem: (key, value) => items.set(key, String(value)) };
}

/** Runs the early script on a profile; resolves with the requests it sent and the window it set. */
async function run_early_script(stored) {
  const sent = [];
  const window = {};
  const context = vm.createContext({ window, fetch: recording_fetch(sent), localStorage: storage_of(stored), URLSearchParams,
    Response });
  vm.runInContext(early_script(), context);
  await window.__flextune_early.ready;
  return { sent, early: window.__flextune_early };
}

/** The requests app.js's start makes on a profile: the law list, the presets, the default preset when nothing is saved, the first preview. */
async function page_requests(stored) {
  const sent = [];
  const saved_fetch = globalThis.fetch;
  globalThis.fetch = recording_fetch(sent);
  try {
    // As app.js's restore_settings and restore_view: a corrupt or incomplete entry counts as none.
    const parsed = (key) => { try { return JSON.parse(stored[key] ?? "null"); } catch { return null; } };
    let saved = parsed(kSettingsKey);
    if (!(saved && typeof saved.name === "string" && saved.scenario && Array.isArray(saved.scenario.laws))) saved = null;
    const view = parsed(kViewKey);
    await fetch_law_registry(fetch_or_early);
    await list_presets();
    const scenario = saved ? saved.scenario : (await get_preset(kDefaultPreset)).scenario;
    // As app.js's page_joints before the server has named the robot.
    const joints = typeof scenario.robot === "object" ? joint_count_of(scenario.robot) : move_joint_count(scenario.move);
    await simulate_laws_in_parallel(structuredClone(scenario), 2000, preview_columns(shown_charts(view, joints), joints),
      post_simulation);
  } finally {
    globalThis.fetch = saved_fetch;
  }
  return sent;
}

const profiles = {
  "a fresh profile (paper-claim, sampled, three laws)": {},
  "saved settings, continuous time (one request)": { [kSettingsKey]: JSON.stringify({ name: "paper-table4", scenario: preset("paper-table4") }) },
  "saved settings and charts (torques, no ex)": {
    [kSettingsKey]: JSON.stringify({ name: "paper-claim", scenario: { ...preset("paper-claim"), duration_s: 1.5 } }),
    [kViewKey]: JSON.stringify({ hidden: ["Rigid"], charts: ["tau1", "e1", "tau2", "nonsense"], log: false }),
  },
  "two sampled laws": { [kSettingsKey]: JSON.stringify({ name: "x", scenario: { ...preset("paper-claim"), laws: preset("paper-claim").laws.slice(0, 2) } }) },
  "a corrupt store (the defaults)": { [kSettingsKey]: "{not json", [kViewKey]: "[" },
  "a saved three-joint scenario of a robot file (three charts of errors, three poses)": {
    [kSettingsKey]: JSON.stringify({ name: "three-link-arm", scenario: preset("three-link-arm") }),
    [kViewKey]: JSON.stringify({ charts: ["e3", "tau3", "ex"] }),
  },
  "a saved scenario with an inline robot of four joints": {
    [kSettingsKey]: JSON.stringify({ name: "four", scenario: { ...preset("paper-table4"),
      robot: { id: "four", joints: Array.from({ length: 4 }, () => ({})) }, move: { start: [0, 0], goal: [1, 1] } } }),
  },
  "a saved Cartesian move (two joints)": { [kSettingsKey]: JSON.stringify({ name: "cartesian-pick", scenario: preset("cartesian-pick") }) },
};

for (const [name, stored] of Object.entries(profiles)) {
  test(`the early requests are the page's first requests: ${name}`, async () => {
    const { sent } = await run_early_script(stored);
    const expected = await page_requests(stored);
    assert.deepEqual([...sent].sort(), [...expected].sort());
    assert.equal(new Set(sent).size, sent.length, "a request sent twice");
  });
}

test("a saved scenario of three or four joints asks for every joint's columns at once", async () => {
  const joint_columns_of = (sent) => sent.filter((r) => r.startsWith("POST")).map((r) => decodeURIComponent(r.split("\n")[0]));
  const three = joint_columns_of((await run_early_script(profiles["a saved three-joint scenario of a robot file (three charts of errors, three poses)"])).sent);
  assert.equal(three.length, 1);
  for (const c of ["e3_rad", "torque3_N_m", "qd3_rad", "qe3_rad", "qe_est3_rad"]) assert.ok(three[0].includes(c), `${c} in ${three[0]}`);
  const four = joint_columns_of((await run_early_script(profiles["a saved scenario with an inline robot of four joints"])).sent);
  assert.ok(four.every((r) => r.includes("e4_rad") && r.includes("qe_est4_rad")), four.join("; "));
});

test("the page takes each early reply once, for the same request only, and fetches the others", async () => {
  const { early, sent } = await run_early_script({});
  const saved_fetch = globalThis.fetch;
  const late = [];
  globalThis.fetch = recording_fetch(late);
  globalThis.__flextune_early = early;
  try {
    const before = early_replies_used();
    await fetch_law_registry(fetch_or_early);
    await list_presets();
    await list_presets();  // taken already: fetched
    const { scenario } = await get_preset(kDefaultPreset);
    await simulate_laws_in_parallel(scenario, 2000, preview_columns(shown_charts(null)), post_simulation);
    await post_simulation(scenario, 400, null);  // another request: fetched
    assert.equal(early_replies_used() - before, sent.length);
    assert.deepEqual(late.map((r) => r.split("\n")[0]), ["GET /api/v1/presets", "POST /api/v1/simulations?points=400"]);
    assert.equal(early.replies.size, 0);
  } finally {
    globalThis.fetch = saved_fetch;
    delete globalThis.__flextune_early;
  }
});
