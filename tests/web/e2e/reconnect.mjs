// Stops the server under the page: the page says so clearly and retries
// with backoff; a server on the same port comes back and the page
// reconnects and restarts its session (a new run is played).
import { check, run_case } from "./harness.mjs";
import { open_dashboard, wait_finished } from "./steps.mjs";

run_case("reconnect", async ({ server, page, shot, restart_server }) => {
  await open_dashboard(page, server.url);
  await page.fill("#error-damping", "5");  // an edit the restarted session must keep
  await page.waitForTimeout(300);
  const port = server.port;
  await server.stop();
  await page.waitForSelector("#connection.offline", { timeout: 10000 });
  const text = await page.textContent("#connection");
  check(/server went away/.test(text) && /Reconnecting in/.test(text), `the banner says "${text}"`);
  await shot("server-gone.png", { clip: { x: 0, y: 0, width: 1400, height: 300 } });
  // A second attempt must come later than the first (backoff).
  await page.waitForFunction(() => /attempt [2-9]/.test(document.querySelector("#connection").textContent), null,
    { timeout: 10000 });
  await restart_server(port);
  await page.waitForSelector("#connection.online", { timeout: 20000 });
  check(/Reconnected/.test(await page.textContent("#connection")), "the banner does not say reconnected");
  await page.waitForSelector("#metrics tbody tr", { timeout: 10000 });
  await wait_finished(page, 25000);
  check(await page.$eval("#error-damping", (i) => i.value) === "5", "the edit was lost");
  await shot("reconnected.png", { clip: { x: 0, y: 0, width: 1400, height: 300 } });
});
