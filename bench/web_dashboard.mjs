// Browser benchmark of the dashboard (issue 11, point 9), in Debian's
// headless chromium driven by playwright-core, against a real
// `flextune serve` on a free port of 127.0.0.1. Prints one JSON object:
//   cold_load_ms: navigation start to the first drawn charts, fresh profile (targets: <= 700)
//   warm_reload_ms: the same after a reload: the page revalidated by ETag, its scripts and styles from the
//     browser's cache (content-versioned, immutable), the preview from the server's result cache (<= 300)
//   preview_p95_ms: a slider's input event to the redrawn charts, paper-table4 (continuous), p95 (<= 50)
//   playback_redraws_per_s, playback_main_thread_busy: at 1x, redraws per second and the main
//     thread's busy fraction over the run (CDP Performance.getMetrics TaskDuration) (>= 50, < 0.5)
// Usage: node bench/web_dashboard.mjs --flextune build/cli/flextune [--web-dir web] [--drags 200]
//   --loads-only N: instead, N cold loads and reloads, each in a fresh profile, and their medians.
//   --no-settle: navigate at once after the browser's launch instead of once it has settled (see settle()).
// Bounded: every wait has a limit, the drag count is fixed, and the server stops at the end.
import { spawn } from "node:child_process";
import { mkdtempSync, readFileSync, rmSync } from "node:fs";
import { createRequire } from "node:module";
import { tmpdir } from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const require = createRequire(path.join(root, "tests/web/package.json"));
const { chromium } = require("playwright-core");

function parse_args(argv) {
  const args = { flextune: path.join(root, "build/cli/flextune"), web_dir: path.join(root, "web"), drags: 200 };
  const valued = argv.filter((a) => a !== "--no-settle");
  for (let i = 0; i < valued.length; i += 2) args[valued[i].replace(/^--/, "").replace(/-/g, "_")] = valued[i + 1];
  args.drags = Number(args.drags);
  args.loads_only = Number(args.loads_only ?? 0);
  args.settle = !argv.includes("--no-settle");
  return args;
}

function start_server(flextune, web_dir, data_dir) {
  return new Promise((resolve, reject) => {
    const child = spawn(flextune, ["serve", "--host", "127.0.0.1", "--port", "0", "--data-dir", data_dir, "--web-dir", web_dir,
      "--threads", "2", "--quiet"], { stdio: ["ignore", "pipe", "pipe"] });
    const timer = setTimeout(() => { child.kill("SIGKILL"); reject(new Error("no server within 15 s")); }, 15000);
    let out = "";
    child.stdout.on("data", (d) => {
      out += d;
      const m = out.match(/FlexTune serving (http:\/\/127\.0\.0\.1:\d+\/)/);
      if (m) { clearTimeout(timer); resolve({ url: m[1], child }); }
    });
    child.once("exit", (code) => { clearTimeout(timer); reject(new Error(`server exited ${code}`)); });
  });
}

const percentile = (values, p) => {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.min(sorted.length - 1, Math.floor((p / 100) * sorted.length))];
};

async function first_draw_ms(page) {
  await page.waitForFunction(() => performance.getEntriesByName("flextune-first-draw").length > 0, null, { timeout: 15000 });
  return page.evaluate(() => performance.getEntriesByName("flextune-first-draw")[0].startTime);
}

/** When the page's script started, when the first preview's reply was in, when it was drawn (ms from navigation). */
async function marks(page) {
  return page.evaluate(() => Object.fromEntries(["flextune-main", "flextune-first-result", "flextune-first-draw"]
    .map((name) => [name.replace("flextune-", ""), Math.round(performance.getEntriesByName(name)[0]?.startTime ?? NaN)])));
}

const launch = (profile_dir) => chromium.launchPersistentContext(profile_dir, {
  executablePath: "/usr/bin/chromium", headless: true, viewport: { width: 1440, height: 900 },
  args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
    "--disable-component-update", "--disable-sync"],
});

/** The machine's busy and total CPU time so far (jiffies, all cores), from /proc/stat. */
function cpu_times() {
  const [, ...fields] = readFileSync("/proc/stat", "utf8").split("\n")[0].trim().split(/\s+/).map(Number);
  const idle = fields[3] + fields[4];  // idle + iowait
  const total = fields.reduce((a, b) => a + b, 0);
  return { busy: total - idle, total };
}

/**
 * Waits until the machine is idle after the browser's launch, so that a cold load measures the page and not the
 * browser's own start-up. Right after playwright's launch returns, with nothing but about:blank open, chromium's
 * renderers and browser process take about 1.1 s of CPU in the next 0.75 s (a trace shows them loading the
 * omnibox popup's WebUI, chrome://omnibox-popup.top-chrome), on the same two cores the page then needs: a cold
 * load begun at once was 250 ms slower (docs/benchmarks.md, 2026-12-25). Idle: under 10 % of all cores busy over
 * 250 ms; at most 10 s. Returns the wait (ms), whether the machine became idle, and each 250 ms window's busy
 * fraction.
 */
async function settle() {
  const start = Date.now();
  const busy_fractions = [];
  for (;;) {
    const before = cpu_times();
    await new Promise((r) => setTimeout(r, 250));
    const after = cpu_times();
    const busy = (after.busy - before.busy) / Math.max(1, after.total - before.total);
    busy_fractions.push(Number(busy.toFixed(2)));
    const settled = busy < 0.1;
    if (settled || Date.now() - start > 10000) return { settle_ms: Date.now() - start, settled, busy_fractions };
  }
}

/** The cold load and the reload of the page into `result`. */
async function measure_loads(page, url, result, settle_first) {
  if (settle_first) result.settle = await settle();
  // Cold: a fresh profile, nothing cached.
  await page.goto(url, { waitUntil: "load" });
  result.cold_load_ms = await first_draw_ms(page);
  result.cold_breakdown_ms = await marks(page);
  result.first_preset = await page.$eval("#preset", (s) => s.value);
  // Warm: the same page again (the page revalidated, its versioned files from the cache, the same first preview).
  await page.reload({ waitUntil: "load" });
  result.warm_reload_ms = await first_draw_ms(page);
  result.warm_breakdown_ms = await marks(page);
}

/** `count` cold loads and reloads, each with a fresh profile: every time and the medians (ms). */
async function loads_only(url, work, count, settle_first) {
  const runs = [];
  for (let i = 0; i < count; ++i) {
    const context = await launch(path.join(work, `profile-${i}`));
    try {
      const run = {};
      await measure_loads(context.pages()[0] ?? await context.newPage(), url, run, settle_first);
      runs.push(run);
    } finally {
      await context.close();
    }
  }
  const times = (key) => runs.map((r) => Math.round(r[key]));
  return { cold_load_ms: times("cold_load_ms"), warm_reload_ms: times("warm_reload_ms"),
    cold_median_ms: percentile(times("cold_load_ms"), 50), warm_median_ms: percentile(times("warm_reload_ms"), 50),
    cold_breakdown_ms: runs.map((r) => r.cold_breakdown_ms), warm_breakdown_ms: runs.map((r) => r.warm_breakdown_ms),
    settle: runs.map((r) => r.settle ?? "none") };
}

async function main() {
  const args = parse_args(process.argv.slice(2));
  const work = mkdtempSync(path.join(tmpdir(), "flextune-bench-web-"));
  const server = await start_server(args.flextune, args.web_dir, path.join(work, "data"));
  const guard = setTimeout(() => { server.child.kill("SIGKILL"); process.exit(2); }, 240000);
  if (args.loads_only > 0) {
    try {
      console.log(JSON.stringify(await loads_only(server.url, work, args.loads_only, args.settle)));
    } finally {
      server.child.kill("SIGTERM");
      clearTimeout(guard);
      rmSync(work, { recursive: true, force: true });
    }
    return;
  }
  const context = await launch(path.join(work, "profile"));
  const result = {};
  try {
    const page = context.pages()[0] ?? await context.newPage();
    await measure_loads(page, server.url, result, args.settle);

    // The preview: slider steps on the continuous paper preset, one input event every 40 ms (a drag).
    await page.selectOption("#preset", "paper-table4");
    await page.click("#preset-start");
    await page.waitForFunction(() => document.querySelector("#preset-status").textContent === "Loaded paper-table4.");
    await page.waitForFunction(() => !document.body.classList.contains("computing"), null, { timeout: 10000 });
    const before = (await page.evaluate(() => window.flextune.latencies_ms())).length;
    await page.evaluate(async (drags) => {
      const slider = document.getElementById("law-0-tr5-slider");
      for (let i = 0; i < drags; ++i) {
        slider.value = String(250 + (i % 100));
        slider.dispatchEvent(new Event("input", { bubbles: true }));
        await new Promise((r) => setTimeout(r, 40));
      }
    }, args.drags);
    await page.waitForFunction(() => !document.body.classList.contains("computing"), null, { timeout: 20000 });
    const latencies = (await page.evaluate(() => window.flextune.latencies_ms())).slice(before);
    const timings = (await page.evaluate(() => window.flextune.timings())).slice(-50);
    result.preview_inputs = args.drags;
    result.preview_results = timings.length;
    result.preview_p50_ms = percentile(latencies, 50);
    result.preview_p95_ms = percentile(latencies, 95);
    result.preview_request_p50_ms = percentile(timings.map((t) => t.request_ms), 50);
    result.preview_draw_p50_ms = percentile(timings.map((t) => t.draw_ms + t.views_ms + t.hold_ms), 50);

    // Playback at 1x: redraws per second and main-thread busy time over the 2 s run.
    const cdp = await context.newCDPSession(page);
    await cdp.send("Performance.enable");
    await page.selectOption("#speed", "1");
    const metric = async () => Object.fromEntries((await cdp.send("Performance.getMetrics")).metrics.map((m) => [m.name, m.value]));
    const draws0 = await page.evaluate(() => window.flextune.draws());
    const m0 = await metric();
    const t0 = Date.now();
    await page.click("#play");
    await page.waitForFunction(() => document.body.dataset.playback === "finished", null, { timeout: 20000 });
    const m1 = await metric();
    const wall_s = (Date.now() - t0) / 1000;
    const draws = (await page.evaluate(() => window.flextune.draws())) - draws0;
    result.playback_wall_s = wall_s;
    result.playback_redraws_per_s = draws / wall_s;
    result.playback_main_thread_busy = (m1.TaskDuration - m0.TaskDuration) / (m1.Timestamp - m0.Timestamp);
  } finally {
    await context.close();
    server.child.kill("SIGTERM");
    clearTimeout(guard);
    rmSync(work, { recursive: true, force: true });
  }
  for (const [k, v] of Object.entries(result)) if (typeof v === "number") result[k] = Number(v.toPrecision(4));
  console.log(JSON.stringify(result, null, 1));
}

main().catch((error) => { console.error(error); process.exit(1); });
