// Stops the server under the page: the page says so clearly and retries
// with backoff; a server on the same port comes back, the page reconnects,
// keeps its settings and plays them again.
import { check, run_case } from "./harness.mjs";
import { commit_value, open_dashboard, wait_preview } from "./steps.mjs";

run_case("reconnect", async ({ server, page, shot, restart_server }) => {
  await open_dashboard(page, server.url);
  await commit_value(page, "#error-damping", 5);  // an edit the reconnected page must keep
  await wait_preview(page);
  const port = server.port;
  await server.stop();
  await page.waitForSelector("#connection.offline", { timeout: 10000 });
  const text = await page.textContent("#connection");
  check(/server went away/.test(text) && /Reconnecting in/.test(text), `the banner says "${text}"`);
  await shot("server-gone.png", { clip: { x: 0, y: 0, width: 1400, height: 400 } });
  // A second attempt must come later than the first (backoff).
  await page.waitForFunction(() => /attempt [2-9]/.test(document.querySelector("#connection").textContent), null,
    { timeout: 10000 });
  await restart_server(port);
  await page.waitForSelector("#connection.online", { timeout: 20000 });
  check(/Reconnected/.test(await page.textContent("#connection")), "the banner does not say reconnected");
  check(await page.$eval("#error-damping", (i) => i.value) === "5", "the edit was lost");
  await page.selectOption("#speed", "max");
  await page.click("#play");
  await page.waitForFunction(() => document.body.dataset.playback === "finished", null, { timeout: 25000 });
  await shot("reconnected.png", { clip: { x: 0, y: 0, width: 1400, height: 400 } });
});
