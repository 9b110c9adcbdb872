// Charts you can measure (issue 11, point 4): values of every law under the
// cursor, a cursor and time zoom linked across all charts, a value zoom of
// one chart, a zoom that survives new data, a reset, the time axis spanning
// the run, a law hidden everywhere and still hidden after a reload, and the
// torque, deflection and tip-path charts.
import { check, run_case } from "./harness.mjs";
import { box_of, commit_value, load_preset, open_dashboard, wait_preview } from "./steps.mjs";

const scales = (page) => page.evaluate(() => window.flextune.scales());

run_case("charts_measure", async ({ server, page, shot }) => {
  await page.setViewportSize({ width: 1440, height: 900 });
  await open_dashboard(page, server.url);
  await load_preset(page, "paper-table4");
  let s = await scales(page);
  check(s.every((c) => c.x[0] === 0 && c.x[1] === 2), `the time axes do not span the run: ${JSON.stringify(s.map((c) => c.x))}`);

  // The cursor: values of every law, on every chart at once.
  const over = await box_of(page, '#charts figure[data-chart="ex"] .u-over');
  await page.mouse.move(over.x + over.width * 0.4, over.y + over.height / 2);
  await page.waitForFunction(() => /t = 0\.\d+ s/.test(document.querySelector("#cursor-head").textContent), null, { timeout: 5000 });
  const values = await page.$$eval("#law-strip tbody tr", (rows) => rows.map((r) => [...r.querySelectorAll("td.cursor")].map((c) => c.textContent)));
  check(values.length === 3 && values.every((row) => row.length === 4 && row.every((v) => v !== "–")), `cursor values: ${JSON.stringify(values)}`);
  s = await scales(page);
  const lefts = s.map((c) => c.cursor_left);
  check(lefts.every((l) => l > 0 && Math.abs(l - lefts[0]) < 2), `the cursor is not linked: ${lefts}`);
  console.log(`under the cursor (${await page.textContent("#cursor-head")}): ${JSON.stringify(values)}`);
  await shot("cursor-values.png", { clip: { x: 0, y: 0, width: 1440, height: 900 } });

  // Time zoom: a horizontal drag on one chart zooms every chart.
  const e1 = await box_of(page, '#charts figure[data-chart="e1"] .u-over');
  await page.mouse.move(e1.x + e1.width * 0.2, e1.y + e1.height / 2);
  await page.mouse.down();
  await page.mouse.move(e1.x + e1.width * 0.5, e1.y + e1.height / 2 + 3, { steps: 5 });
  await page.mouse.up();
  s = await scales(page);
  const zoomed = s[0].x;
  check(zoomed[0] > 0.3 && zoomed[1] < 1.1 && s.every((c) => Math.abs(c.x[0] - zoomed[0]) < 1e-9 && Math.abs(c.x[1] - zoomed[1]) < 1e-9),
    `the time zoom is not on every chart: ${JSON.stringify(s.map((c) => c.x))}`);
  // Value zoom: a vertical drag on the ex chart zooms its value axis only.
  const ey_before = s.find((c) => c.id === "ey").y;
  const ex_before = s.find((c) => c.id === "ex").y;
  await page.mouse.move(over.x + over.width / 2, over.y + over.height * 0.2);
  await page.mouse.down();
  await page.mouse.move(over.x + over.width / 2 + 2, over.y + over.height * 0.6, { steps: 5 });
  await page.mouse.up();
  s = await scales(page);
  const ex_after = s.find((c) => c.id === "ex").y;
  check(ex_after[1] < ex_before[1] && JSON.stringify(s.find((c) => c.id === "ey").y) === JSON.stringify(ey_before),
    `the value zoom: ex ${ex_before} -> ${ex_after}, ey ${ey_before} -> ${s.find((c) => c.id === "ey").y}`);
  check(JSON.stringify(s[0].x) === JSON.stringify(zoomed), "the value zoom moved the time axis");

  // The zoom survives new data (a settings change recomputes the run).
  await commit_value(page, "#error-damping", 5);
  await wait_preview(page);
  s = await scales(page);
  check(Math.abs(s[0].x[0] - zoomed[0]) < 1e-9 && Math.abs(s[0].x[1] - zoomed[1]) < 1e-9, `the zoom was lost: ${s[0].x}`);
  check(JSON.stringify(s.find((c) => c.id === "ex").y) === JSON.stringify(ex_after), "the value zoom was lost");
  await shot("zoomed.png", { clip: { x: 0, y: 0, width: 1440, height: 900 } });
  await page.click("#reset-zoom");
  s = await scales(page);
  check(s.every((c) => c.x[0] === 0 && c.x[1] === 2), "Reset zoom does not show the whole run");

  // Hiding a law hides it on every chart and stays hidden after a reload.
  await page.click('#law-strip tr[data-label="Rigid"] .law-toggle');
  const shown = async () => page.evaluate(() => window.flextune.charts().map((c) => c.shown[c.series.indexOf("Rigid")]));
  check((await shown()).every((v) => v === false), `Rigid still shown: ${await shown()}`);
  await page.reload({ waitUntil: "load" });
  await wait_preview(page);
  check((await shown()).every((v) => v === false), "Rigid is shown again after a reload");
  check(await page.$eval('#law-strip tr[data-label="Rigid"] .law-toggle', (b) => b.getAttribute("aria-pressed")) === "false",
    "the strip does not show Rigid as hidden");
  await page.click('#law-strip tr[data-label="Rigid"] .law-toggle');

  // More charts: motor torques, deflection, the tip path.
  await page.click("details.menu summary >> text=Charts");
  for (const id of ["tau1", "d2", "tip-path"]) await page.check(`#chart-${id}`);
  await page.waitForSelector('#charts figure[data-chart="tau1"] canvas', { timeout: 5000 });
  await page.waitForSelector('#charts figure[data-chart="d2"] canvas', { timeout: 5000 });
  await page.waitForSelector("#tip-path:not([hidden]) canvas", { timeout: 5000 });
  const torque = await page.evaluate(() => {
    const c = window.flextune.charts().find((x) => x.id === "tau1");
    return c.data.slice(1).map((col) => col.filter((v) => v !== null).length);
  });
  check(torque.every((n) => n > 100), `torque samples drawn: ${torque}`);
  await page.click("details.menu summary >> text=Charts");
  await page.locator("#tip-path").scrollIntoViewIfNeeded();
  await shot("more-charts.png");
});
