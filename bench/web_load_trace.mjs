// Where a warm reload of the dashboard spends its time (issue 11, point 9):
// loads the page once in Debian's headless chromium against a real
// `flextune serve` on a free 127.0.0.1 port, then records a Chromium trace
// (CDP Tracing, category devtools.timeline) of one reload and prints the
// renderer main thread's events longer than 2 ms, in ms from navigation,
// and the page's own marks (flextune-main, -first-result, -first-draw).
// Tracing slows the page by about 10 %: compare the parts, not the total.
// Usage: node bench/web_load_trace.mjs --flextune build/cli/flextune [--web-dir web]
// Bounded: every wait has a limit and the server stops at the end.
import { spawn } from "node:child_process";
import { mkdtempSync, rmSync } from "node:fs";
import { createRequire } from "node:module";
import { tmpdir } from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const require = createRequire(path.join(root, "tests/web/package.json"));
const { chromium } = require("playwright-core");

const args = { flextune: path.join(root, "build/cli/flextune"), web_dir: path.join(root, "web") };
const argv = process.argv.slice(2);
for (let i = 0; i < argv.length; i += 2) args[argv[i].replace(/^--/, "").replace(/-/g, "_")] = argv[i + 1];

const work = mkdtempSync(path.join(tmpdir(), "flextune-trace-"));
const server = spawn(args.flextune, ["serve", "--host", "127.0.0.1", "--port", "0", "--data-dir", path.join(work, "data"),
  "--web-dir", args.web_dir, "--threads", "2", "--quiet"], { stdio: ["ignore", "pipe", "inherit"] });
const guard = setTimeout(() => { server.kill("SIGKILL"); process.exit(2); }, 120000);
const url = await new Promise((resolve, reject) => {
  let out = "";
  server.stdout.on("data", (d) => { out += d; const m = out.match(/FlexTune serving (http:\/\/127\.0\.0\.1:\d+\/)/); if (m) resolve(m[1]); });
  server.once("exit", (code) => reject(new Error(`server exited ${code}`)));
});
const context = await chromium.launchPersistentContext(path.join(work, "profile"), {
  executablePath: "/usr/bin/chromium", headless: true, viewport: { width: 1440, height: 900 },
  args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
    "--disable-component-update", "--disable-sync"],
});
const drawn = (page) => page.waitForFunction(() => performance.getEntriesByName("flextune-first-draw").length > 0, null, { timeout: 15000 });
try {
  const page = context.pages()[0] ?? await context.newPage();
  await page.goto(url, { waitUntil: "load" });
  await drawn(page);
  const cdp = await context.newCDPSession(page);
  const events = [];
  cdp.on("Tracing.dataCollected", (e) => events.push(...e.value));
  const complete = new Promise((resolve) => cdp.once("Tracing.tracingComplete", resolve));
  await cdp.send("Tracing.start", { categories: "devtools.timeline,v8.execute,blink.user_timing", transferMode: "ReportEvents" });
  await page.reload({ waitUntil: "load" });
  await drawn(page);
  await cdp.send("Tracing.end");
  await complete;
  const start = events.find((e) => e.name === "navigationStart")?.ts ?? Math.min(...events.map((e) => e.ts));
  const main_thread = events.find((e) => e.name === "ParseHTML")?.tid;
  const ms = (us) => (us / 1000).toFixed(1).padStart(8);
  const ignored = new Set(["RunTask", "ThreadControllerImpl::RunTask"]);
  for (const e of events.filter((e) => e.tid === main_thread && e.ph === "X" && e.dur > 2000 && !ignored.has(e.name))
    .sort((a, b) => a.ts - b.ts)) {
    console.log(`${ms(e.ts - start)} ${ms(e.dur)}  ${e.name} ${(e.args?.data?.url ?? "").replace(url, "")}`);
  }
  for (const e of events.filter((e) => e.name.startsWith("flextune-") && e.ph !== "e")) console.log(`${ms(e.ts - start)}           mark ${e.name}`);
} finally {
  await context.close();
  server.kill("SIGTERM");
  clearTimeout(guard);
  rmSync(work, { recursive: true, force: true });
}
