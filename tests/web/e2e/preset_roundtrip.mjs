// Saves the current settings as a preset (a changed stiffness error), reloads
// the page, starts the saved preset and finds the change again; the server's
// copy is checked over HTTP too.
import { check, run_case } from "./harness.mjs";
import { open_dashboard, wait_finished } from "./steps.mjs";

run_case("preset_roundtrip", async ({ server, page, shot }) => {
  await open_dashboard(page, server.url);
  await page.fill("#error-stiffness", "-10");
  await page.fill("#preset-name", "Bad Name");
  await page.click("#preset-save");
  await page.waitForSelector("#preset-status.error", { timeout: 5000 });
  check(/must match/.test(await page.textContent("#preset-status")), "a bad name is not explained");
  await page.fill("#preset-name", "e2e-stiffness");
  await page.click("#preset-save");
  await page.waitForFunction(() => document.querySelector("#preset-status").textContent === "Saved e2e-stiffness.", null,
    { timeout: 10000 });
  const stored = await (await fetch(`${server.url}api/v1/presets/e2e-stiffness`)).json();
  check(stored.model_error_percent?.stiffness === -10, `stored preset: ${JSON.stringify(stored.model_error_percent)}`);
  check(stored.name === "e2e-stiffness", `stored name ${stored.name}`);

  await page.reload({ waitUntil: "load" });
  await page.waitForSelector("#connection.online", { timeout: 15000 });
  check(await page.$eval("#error-stiffness", (i) => i.value) === "0", "the default preset has a stiffness error");
  await page.selectOption("#preset", "e2e-stiffness");
  await page.click("#preset-start");
  await page.waitForFunction(() => document.querySelector("#error-stiffness").value === "-10", null, { timeout: 10000 });
  await page.waitForSelector("#metrics tbody tr", { timeout: 10000 });
  await wait_finished(page, 25000);
  const option = await page.$eval('#preset option[value="e2e-stiffness"]', (o) => o.textContent);
  check(/yours/.test(option), `the saved preset is listed as "${option}"`);
  await shot("preset-roundtrip.png", { clip: { x: 0, y: 0, width: 1400, height: 1000 } });
});
