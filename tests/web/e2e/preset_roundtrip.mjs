// Saves the current settings as a preset (a changed stiffness error), reloads
// the page, starts the saved preset and finds the change again; the server's
// copy is checked over HTTP too.
import { check, run_case } from "./harness.mjs";
import { commit_value, load_preset, open_dashboard, wait_preview } from "./steps.mjs";

run_case("preset_roundtrip", async ({ server, page, shot }) => {
  await open_dashboard(page, server.url);
  await commit_value(page, "#error-stiffness", -10);
  await wait_preview(page);
  await page.click("details.save-preset summary");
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

  await open_dashboard(page, server.url);  // fresh settings: the default preset
  check(await page.$eval("#error-stiffness", (i) => i.value) === "0", "the default preset has a stiffness error");
  await load_preset(page, "e2e-stiffness");
  check(await page.$eval("#error-stiffness", (i) => i.value) === "-10", "the saved preset lost its stiffness error");
  const option = await page.$eval('#preset option[value="e2e-stiffness"]', (o) => o.textContent);
  check(/yours/.test(option), `the saved preset is listed as "${option}"`);
  await shot("preset-roundtrip.png");
});
