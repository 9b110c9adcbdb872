// Tuning with the whole-run preview and comparing settings (issue 11,
// points 3 and 5): a slider step recomputes every law over the whole run;
// a number box never sends a partial value; per-law model errors; a pinned
// reference named by what differs, with its metrics and the differences;
// undo and redo from the keyboard; a reload keeps the settings.
import { check, run_case } from "./harness.mjs";
import { commit_value, is_preview, load_preset, open_dashboard, strip_statuses, table_text, wait_preview } from "./steps.mjs";

run_case("tuning_preview", async ({ server, page, shot }) => {
  const simulations = [];
  page.on("request", (r) => {
    if (is_preview(r.url())) simulations.push(JSON.parse(r.postData()));
  });
  await page.setViewportSize({ width: 1440, height: 900 });
  await open_dashboard(page, server.url);
  await load_preset(page, "paper-table4");

  // Slider steps (the keyboard moves a slider one step per key: one input event each).
  const before = simulations.length;
  await page.focus("#law-1-tr5-slider");
  for (let i = 0; i < 5; ++i) await page.keyboard.press("ArrowLeft");
  await wait_preview(page);
  const sent = simulations.slice(before);
  // Each key is an input and a change event: at most two previews per step, fewer when they come faster.
  check(sent.length >= 1 && sent.length <= 10, `${sent.length} previews for 5 slider steps`);
  const last = sent[sent.length - 1].laws[1];
  check(last.gains === undefined && last.tr5_s < 0.3846, `the rigid law after the slider: ${JSON.stringify(last)}`);
  check(/Gains from t_r5%/.test(await page.textContent("#law-1-derived")), "the slider did not switch Rigid to gains from t_r5%");
  const value = Number(await page.$eval("#law-1-tr5", (i) => i.value));
  check(Math.abs(value - last.tr5_s) < 1e-12, `the box shows ${value}, the preview ran ${last.tr5_s}`);
  const latencies = await page.evaluate(() => window.flextune.latencies_ms());
  console.log(`slider steps: ${sent.length} previews; change to redrawn charts ${latencies.slice(-5).map((x) => x.toFixed(1)).join(", ")} ms`);

  // A partial value is never sent: "0.0" on the way to "0.02" waits, and says why on Enter.
  const n0 = simulations.length;
  await page.fill("#law-2-tr5", "0.0");
  await page.waitForTimeout(1200);
  check(simulations.length === n0, "a partial value was sent after the typing pause");
  await page.press("#law-2-tr5", "Enter");
  const hint = await page.$eval("#law-2-tr5", (i) => document.getElementById(i.getAttribute("aria-describedby")).textContent);
  check(/= 0\.0: must be in \[0\.0001, 100\]/.test(hint), `the box's message: "${hint}"`);
  check(simulations.length === n0, "an invalid value was sent on Enter");
  await page.fill("#law-2-tr5", "0.08");
  await page.press("#law-2-tr5", "Enter");
  await wait_preview(page);
  check(simulations.length === n0 + 1 && simulations[n0].laws[2].tr5_s === 0.08, "Enter did not send 0.08 once");

  // Per-law model errors: MBC's own damping error.
  await page.check("#law-0-own-errors");
  await commit_value(page, "#law-0-error-damping", -10);
  await wait_preview(page);
  const sent_laws = simulations[simulations.length - 1].laws;
  check(sent_laws[0].model_error_percent?.damping === -10 && !sent_laws[1].model_error_percent, `per-law errors sent: ${JSON.stringify(sent_laws.map((l) => l.model_error_percent))}`);

  // Pin this run, then undo the damping error: the reference is named by what differs.
  await page.click("#pin");
  await page.uncheck("#law-0-own-errors");
  await wait_preview(page);
  const statuses = await strip_statuses(page);
  const ref_label = Object.keys(statuses).find((k) => k.startsWith("MBC,"));
  check(ref_label === "MBC, damping −10 % (reference)", `the reference's MBC is named "${ref_label}" (${Object.keys(statuses)})`);
  const rows = await table_text(page);
  check(rows.some((r) => r[0] === "MBC (reference)") && rows.some((r) => r[0] === "difference"), `the table: ${rows.map((r) => r[0])}`);
  await shot("pinned-reference.png");

  // Undo and redo from the keyboard (focus outside a text box).
  await page.focus("#law-0-tr5-slider");
  await page.keyboard.press("Control+z");
  await wait_preview(page);
  check(await page.isChecked("#law-0-own-errors"), "Ctrl+Z did not bring back MBC's own errors");
  check(await page.$eval("#law-0-error-damping", (i) => i.value) === "-10", "Ctrl+Z: MBC's damping error is not -10");
  await page.focus("#law-0-tr5-slider");
  await page.keyboard.press("Control+Shift+z");
  await wait_preview(page);
  check(!(await page.isChecked("#law-0-own-errors")), "Ctrl+Shift+Z did not redo");

  // A reload keeps the settings.
  const tr5 = await page.$eval("#law-1-tr5", (i) => i.value);
  await page.reload({ waitUntil: "load" });
  await wait_preview(page);
  check(await page.$eval("#law-1-tr5", (i) => i.value) === tr5, "the reload lost Rigid's t_r5%");
  check(await page.$eval("#law-2-tr5", (i) => i.value) === "0.08", "the reload lost Feedforward's t_r5%");
  check(/last visit/.test(await page.textContent("#preset-status")), "the page does not say it restored the settings");
});
