// The REST API of api/openapi.yaml as functions (no DOM). Errors are thrown
// as ApiError with the problem's title, detail and `field = value: limit` lines.
const kApi = "/api/v1";

export class ApiError extends Error {
  constructor(status, problem) {
    const lines = (problem.errors ?? []).map((e) => `${e.field} = ${e.value}: ${e.limit}`);
    super(`${problem.title ?? status}: ${problem.detail ?? ""}${lines.length ? "\n" + lines.join("\n") : ""}`);
    this.status = status;
    this.problem = problem;
  }
}

let early_used = 0;  // requests answered by index.html's early replies

/**
 * fetch, or the reply to the same request that index.html's first script
 * sent before the modules loaded (window.__flextune_early: {replies: Map of
 * "METHOD URL\nbody" -> Promise<Response>, ready: Promise, resolved once
 * every early request is out}). Only a byte-identical request (method, URL,
 * body) takes one, and only once: what the server sent is what the page
 * asked for. An early request that failed is sent again.
 */
export async function fetch_or_early(url, options = {}) {
  const early = globalThis.__flextune_early;
  if (early) {
    await early.ready;
    const key = `${options.method ?? "GET"} ${url}\n${options.body ?? ""}`;
    const reply = early.replies.get(key);
    if (reply) {
      early.replies.delete(key);
      early_used += 1;
      return reply.catch(() => fetch(url, options));
    }
  }
  return fetch(url, options);
}

/** Forgets the early replies not taken (the first screen asked for something else). */
export function drop_early_replies() {
  globalThis.__flextune_early?.replies.clear();
}

/** How many requests the early replies answered (the tests read it). */
export function early_replies_used() {
  return early_used;
}

async function request(path, options = {}) {
  const response = await fetch_or_early(`${kApi}${path}`, options);
  if (!response.ok && response.status !== 304) {
    let problem = {};
    try {
      problem = await response.json();
    } catch {
      problem = { title: `HTTP ${response.status}` };
    }
    throw new ApiError(response.status, problem);
  }
  return response;
}

const kJsonHeaders = { "Content-Type": "application/json" };

export async function list_presets() {
  return (await (await request("/presets")).json()).presets;
}

/** {scenario, etag} of one preset. */
export async function get_preset(name) {
  const response = await request(`/presets/${encodeURIComponent(name)}`);
  return { scenario: await response.json(), etag: response.headers.get("ETag") };
}

/**
 * Stores a user preset. With `etag`, replaces only that version (412
 * otherwise); without, creates or replaces. Returns {name, builtin, etag}.
 */
export async function put_preset(name, scenario, etag = null) {
  const headers = { ...kJsonHeaders };
  if (etag) headers["If-Match"] = etag;
  const response = await request(`/presets/${encodeURIComponent(name)}`, {
    method: "PUT", headers, body: JSON.stringify(scenario),
  });
  return response.json();
}

export async function list_robots() {
  return (await (await request("/robots")).json()).robots;
}

export async function get_robot(id) {
  return (await request(`/robots/${encodeURIComponent(id)}`)).json();
}

/**
 * Natural frequencies (Hz) with the motors locked, one per joint: at joint 2's
 * angle q2 (deg, the others at 0) when `angle` is a number, at the pose
 * (deg, one per joint) when it is an array.
 */
export async function get_modal(angle, robot = "scara-s600") {
  const where = Array.isArray(angle) ? { pose: angle.map(String).join(",") } : { q2: String(angle) };
  const query = new URLSearchParams({ ...where, robot });
  return (await request(`/modal?${query}`)).json();
}

export async function post_sensitivity(body) {
  return (await request("/sensitivity", { method: "POST", headers: kJsonHeaders, body: JSON.stringify(body) })).json();
}

/**
 * Runs scenarios (names or objects) as a comparison. `format`: json (rows),
 * csv, markdown or bundle; returns parsed JSON for json and bundle, text
 * otherwise. `check_convergence`: every law also at ten times tighter
 * integration (the bundle's results carry the verdicts, its Markdown the marks).
 */
export async function post_comparison(scenarios, format = "json", points = null, { check_convergence = false } = {}) {
  const query = new URLSearchParams({ format });
  if (points !== null) query.set("points", String(points));
  if (check_convergence) query.set("check_convergence", "true");
  const response = await request(`/comparisons?${query}`, {
    method: "POST", headers: kJsonHeaders, body: JSON.stringify({ scenarios }),
  });
  return format === "json" || format === "bundle" ? response.json() : response.text();
}

/**
 * One scenario's result with series of `points` samples per law
 * (result.schema.json); `columns` (names) limits the series to those, for a
 * smaller response; null: every column. `check_convergence` runs each law
 * again at ten times tighter integration and adds its verdicts; `signal`
 * aborts the request.
 */
export async function post_simulation(scenario, points = 2000, columns = null, { check_convergence = false, signal } = {}) {
  const query = new URLSearchParams({ points: String(points) });
  if (columns) query.set("columns", columns.join(","));
  if (check_convergence) query.set("check_convergence", "true");
  const response = await request(`/simulations?${query}`, {
    method: "POST", headers: kJsonHeaders, body: JSON.stringify(scenario), signal,
  });
  return response.json();
}

/**
 * Each law's closed loop linearised about a pose at rest (docs/analysis.md):
 * poles, and as asked the loops broken at a joint's motor torque with their
 * margins, a stability map or a root locus. `body` as api/openapi.yaml's
 * AnalysisRequest; `signal` aborts it.
 */
export async function post_analysis(body, signal = undefined) {
  return (await request("/analysis", { method: "POST", headers: kJsonHeaders, body: JSON.stringify(body), signal })).json();
}

/**
 * For each law of `scenario` with an input shaper: the modes it is timed on
 * and the plant's, its impulses, delay and residual vibration against the
 * frequency error (api/openapi.yaml's ShaperReports); `signal` aborts it.
 */
export async function post_shapers(scenario, signal = undefined) {
  return (await request("/shapers", { method: "POST", headers: kJsonHeaders, body: JSON.stringify(scenario), signal })).json();
}
