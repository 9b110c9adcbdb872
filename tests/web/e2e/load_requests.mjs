// How the page loads (issue 11, point 9): the first screen's requests go
// out from index.html's first script, before the modules have loaded, and
// the page takes each of those replies instead of asking again; and a
// reload fetches only the page itself and the API, its scripts and styles
// coming from the browser's cache (content-versioned URLs the server marks
// immutable), without a revalidation each.
import { check, run_case } from "./harness.mjs";
import { wait_preview } from "./steps.mjs";

/** The page's resource timing: {path, start_ms, transfer_bytes}; transfer 0 is a reply from the browser's cache. */
const resources = (page) => page.evaluate(() => performance.getEntriesByType("resource").map((e) => ({
  path: new URL(e.name).pathname + new URL(e.name).search, start_ms: e.startTime, transfer_bytes: e.transferSize })));
const mark_ms = (page, name) => page.evaluate((n) => performance.getEntriesByName(n)[0]?.startTime ?? NaN, name);

/** Loads the page (already navigated) to its first drawn charts and checks where its first requests came from. */
async function check_first_screen(page, where, expected_early) {
  await page.waitForSelector("#connection.online", { timeout: 15000 });
  await wait_preview(page);
  const used = await page.evaluate(() => window.flextune.early_replies_used());
  check(used === expected_early, `${where}: ${used} requests answered by the early replies, not ${expected_early}`);
  const main_ms = await mark_ms(page, "flextune-main");
  // The previews only: once the settings rest (about a second, which a loaded machine's first screen
  // can outlast), the convergence check posts the same run again with check_convergence=true.
  const api = (await resources(page)).filter((r) => r.path.startsWith("/api/v1/simulations") &&
    !r.path.includes("check_convergence"));
  console.log(`${where}: script start ${main_ms.toFixed(0)} ms; previews sent at ${api.map((r) => r.start_ms.toFixed(0)).join(", ")} ms`);
  // paper-claim is sampled with three laws: two requests, sent once, before the page's script ran.
  check(api.length === 2, `${where}: ${api.length} preview requests, not 2`);
  check(api.every((r) => r.start_ms < main_ms), `${where}: a preview went out after the page's script started`);
}

run_case("load_requests", async ({ server, page, shot }) => {
  await page.setViewportSize({ width: 1440, height: 900 });
  // A fresh profile: the law list, the presets, paper-claim and its two previews, all early.
  await page.goto(server.url, { waitUntil: "load" });
  await check_first_screen(page, "cold", 5);
  await shot("load-cold-1440x900.png");

  // A reload: the saved settings' two previews, the law list and the presets early, every script and style from the cache.
  await page.reload({ waitUntil: "load" });
  await check_first_screen(page, "reload", 4);
  const files = (await resources(page)).filter((r) => /\.(js|css)(\?|$)/.test(r.path));
  const asked = files.filter((r) => r.transfer_bytes > 0).map((r) => r.path);
  console.log(`reload: ${files.length} scripts and styles, ${asked.length} from the server`);
  check(files.length >= 20, `reload: only ${files.length} scripts and styles in the resource timing`);
  check(files.every((r) => /\?v=[0-9a-f]{16}$/.test(r.path)), `reload: unversioned URLs: ${files.filter((r) => !/\?v=/.test(r.path)).map((r) => r.path)}`);
  check(asked.length === 0, `reload: asked the server again for ${asked.join(", ")}`);
  await page.setViewportSize({ width: 1024, height: 768 });
  await shot("load-reload-1024x768.png");
});
