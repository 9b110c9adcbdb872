// Where a cold load of the dashboard waits on the network (issue 11, point 9):
// opens the page once in Debian's headless chromium with a fresh profile
// against a real `flextune serve` on a free 127.0.0.1 port, and prints one
// line per request from CDP Network events, in ms from the first request:
// when it was asked for, its priority, how long it waited for one of the
// browser's 6 connections to the server (queued), how long the server took
// to the first byte (server), when it was done; and the page's script start.
// Usage: node bench/web_load_network.mjs --flextune build/cli/flextune [--web-dir web]
// Bounded: every wait has a limit and the server stops at the end.
import { mkdirSync, mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";

import { launch_browser, start_server } from "../tests/web/e2e/harness.mjs";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const args = { flextune: path.join(root, "build/cli/flextune"), web_dir: path.join(root, "web") };
const argv = process.argv.slice(2);
for (let i = 0; i < argv.length; i += 2) args[argv[i].replace(/^--/, "").replace(/-/g, "_")] = argv[i + 1];

const work = mkdtempSync(path.join(tmpdir(), "flextune-network-"));
mkdirSync(path.join(work, "data"));
const guard = setTimeout(() => process.exit(2), 60000);
const server = await start_server({ flextune: args.flextune, web_dir: args.web_dir, data_dir: path.join(work, "data") });
const url = server.url;
const context = await launch_browser(work);
try {
  const page = context.pages()[0] ?? await context.newPage();
  await page.setViewportSize({ width: 1440, height: 900 });
  const cdp = await context.newCDPSession(page);
  await cdp.send("Network.enable");
  const requests = new Map();  // request id -> what the events told
  let t0_s = null;             // CDP timestamps are in s
  const ms = (t_s) => (t_s - t0_s) * 1000;
  cdp.on("Network.requestWillBeSent", (e) => {
    t0_s ??= e.timestamp;
    requests.set(e.requestId, { path: e.request.url.replace(url, "/"), priority: e.request.initialPriority, asked_ms: ms(e.timestamp) });
  });
  cdp.on("Network.responseReceived", (e) => {
    const r = requests.get(e.requestId);
    const t = e.response.timing;  // sendStart etc. in ms after t.requestTime (s)
    if (r && t) Object.assign(r, { queued_ms: ms(t.requestTime) - r.asked_ms + t.sendStart, server_ms: t.receiveHeadersEnd - t.sendEnd });
  });
  cdp.on("Network.loadingFinished", (e) => { const r = requests.get(e.requestId); if (r) r.done_ms = ms(e.timestamp); });
  await page.goto(url, { waitUntil: "load", timeout: 15000 });
  await page.waitForFunction(() => performance.getEntriesByName("flextune-first-draw").length > 0, null, { timeout: 15000 });
  const f = (v) => (v === undefined ? "" : v.toFixed(0)).padStart(6);
  console.log(`${"asked".padStart(6)} ${"queued".padStart(6)} ${"server".padStart(6)} ${"done".padStart(6)}  priority  request`);
  for (const r of requests.values()) {
    console.log(`${f(r.asked_ms)} ${f(r.queued_ms)} ${f(r.server_ms)} ${f(r.done_ms)}  ${r.priority.padEnd(8)}  ${r.path.slice(0, 60)}`);
  }
  const marks = await page.evaluate(() => ["flextune-main", "flextune-first-result", "flextune-first-draw"]
    .map((n) => `${n} ${performance.getEntriesByName(n)[0].startTime.toFixed(0)} ms after navigation`));
  console.log(marks.join("\n"));
} finally {
  await context.close();
  await server.stop();
  clearTimeout(guard);
  rmSync(work, { recursive: true, force: true });
}
