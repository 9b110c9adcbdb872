// Converged numbers on the page (issue 14 point 8): once the settings rest,
// the page asks the server to check the shown run at ten times tighter
// integration, and the strip and the metrics table mark what the check does
// not back. The test reads the checks as they cross the wire and requires
// every marked cell to be what converged_number.js makes of them (the
// server's numbers, cell for cell):
// - paper-table4 (continuous, exact model): MBC's max |ex| and |ey| are
//   integration noise and read "< bound"; the rigid law's millimetres are digits;
// - paper-table4-sampled: sampled MBC with dry friction does not converge,
//   its final error ends in "*", and the line above the charts names it;
// - a run played to its end is checked like a preview;
// - no check goes out while a slider is dragged, and a change clears the marks;
// - a diverged law has no values "at the last sample" (its runaway state).
import { check, run_case } from "./harness.mjs";
import { load_preset, open_dashboard, wait_preview } from "./steps.mjs";
import { checked_metric } from "../../../web/js/converged_number.js";

/** The strip's ex, ey and final cells, per law label: {text, verdict class}. */
async function strip_cells(page) {
  return page.$$eval("#law-strip tbody tr", (rows) => Object.fromEntries(rows.map((r) => {
    const cells = [...r.querySelectorAll("td.num")].slice(0, 3);
    return [r.dataset.label, cells.map((c) => ({ text: c.textContent, verdict: [...c.classList].find((k) => k.startsWith("verdict-")) }))];
  })));
}

/** Waits for the check's marks (the line above the charts says it is done). */
async function wait_checked(page) {
  await page.waitForSelector("#convergence-info", { timeout: 20000 });
}

/** Every strip cell is what the page's formatter makes of the server's check. */
function check_strip_agrees(cells, checked, where) {
  check(checked.laws.length === Object.keys(cells).length, `${where}: ${checked.laws.length} laws checked, ${Object.keys(cells).length} in the strip`);
  for (const law of checked.laws) {
    const row = cells[law.label];
    check(row, `${where}: no strip row for ${law.label}`);
    if (law.status === "diverged") continue;
    const expected = [["max_abs_ex_m", 1e3, "mm"], ["max_abs_ey_m", 1e3, "mm"], ["final_tip_error_m", 1e6, "µm"]]
      .map(([name, scale, unit]) => checked_metric(law, name, law.metrics[name], { scale, unit }));
    expected.forEach((e, c) => {
      check(row[c].text === e.text, `${where}, ${law.label} column ${c}: page "${row[c].text}", server's check gives "${e.text}"`);
      check(row[c].verdict === `verdict-${e.verdict}`, `${where}, ${law.label} column ${c}: class ${row[c].verdict}, verdict ${e.verdict}`);
    });
  }
}

run_case("convergence_marks", async ({ server, page, shot }) => {
  const checks = [];  // the checked results as the server sent them
  page.on("response", async (response) => {
    if (!response.url().includes("check_convergence=true")) return;
    try {
      checks.push({ at: Date.now(), body: await response.json() });
    } catch {
      // an aborted check has no body
    }
  });
  const requests = [];
  page.on("request", (request) => { if (request.url().includes("check_convergence=true")) requests.push(Date.now()); });

  await page.setViewportSize({ width: 1440, height: 900 });
  await open_dashboard(page, server.url);
  await load_preset(page, "paper-table4");
  await wait_checked(page);
  // A check of scenario `name` may come in law groups (one request per group): the newest answer per label.
  const latest = (name) => ({ laws: [...new Map(checks.filter((c) => c.body.scenario === name)
    .flatMap((c) => c.body.laws).map((law) => [law.label, law])).values()] });
  let cells = await strip_cells(page);
  check_strip_agrees(cells, latest("paper-table4"), "paper-table4");
  check(cells.MBC[0].text.startsWith("< ") && cells.MBC[1].text.startsWith("< "),
    `MBC's errors with an exact model are noise: ${JSON.stringify(cells.MBC)}`);
  check(/^\d/.test(cells.Rigid[0].text) && cells.Rigid[0].verdict === "verdict-converged",
    `the rigid law's max |ex| is converged digits: ${JSON.stringify(cells.Rigid)}`);
  const info = await page.textContent("#convergence-info");
  check(/every number holds; < x is integration noise/.test(info), `the line says what the check found: ${info}`);
  // The metrics table shows the same marks.
  const table_ex = await page.$eval("#metrics tbody tr[data-label='MBC'] td.num", (td) => ({ text: td.textContent, title: td.title }));
  check(table_ex.text === cells.MBC[0].text && /Below the integration's resolution/.test(table_ex.title),
    `the table's MBC max |ex| ${JSON.stringify(table_ex)} against the strip's ${cells.MBC[0].text}`);
  // A run played to its end is checked too: the same marks on the finished run's metrics.
  await page.selectOption("#speed", "max");
  await page.click("#play");
  await page.waitForFunction(() => document.body.dataset.playback === "finished", null, { timeout: 15000 });
  check(!(await page.$("#convergence-info")), "the playback's line starts without a check");
  await wait_checked(page);
  const played = await strip_cells(page);
  check_strip_agrees(played, latest("paper-table4"), "paper-table4 played");
  check(played.MBC[0].text.startsWith("< "), `the played MBC's max |ex| is noise: ${JSON.stringify(played.MBC)}`);
  await shot("convergence-table4-1440.png");
  await page.setViewportSize({ width: 1024, height: 768 });
  await shot("convergence-table4-1024.png");

  // A dragged slider sends no check; when it rests, one check follows.
  await page.setViewportSize({ width: 1440, height: 900 });
  const slider = await page.$("#scenario-controls input[type='range']");
  check(slider, "a slider to drag");
  const box = await slider.boundingBox();
  const sent_before = requests.length;
  await page.mouse.move(box.x + box.width * 0.3, box.y + box.height / 2);
  await page.mouse.down();
  const drag_started = Date.now();
  for (let k = 0; k < 20; ++k) {
    await page.mouse.move(box.x + box.width * (0.3 + 0.01 * k), box.y + box.height / 2);
    await page.waitForTimeout(50);
  }
  const drag_ended = Date.now();
  check(requests.filter((t) => t >= drag_started && t <= drag_ended).length === 0,
    `no check while dragging (${requests.length - sent_before} sent)`);
  await page.mouse.up();
  await wait_preview(page);
  await page.waitForFunction(() => document.getElementById("convergence-info"), null, { timeout: 20000 });
  check(requests.length > sent_before, "a check after the drag");

  // Sampled MBC with dry friction does not converge.
  await load_preset(page, "paper-table4-sampled");
  await page.waitForFunction(() => /not converged/.test(document.getElementById("convergence-info")?.textContent ?? ""), null,
    { timeout: 30000 });
  cells = await strip_cells(page);
  check_strip_agrees(cells, latest("paper-table4-sampled"), "paper-table4-sampled");
  check(cells.MBC[2].text.endsWith("*") && cells.MBC[2].verdict === "verdict-not_converged",
    `sampled MBC's final error is marked: ${JSON.stringify(cells.MBC)}`);
  // Feedforward + PD diverges here: its last sample is the runaway state, which the strip does not print.
  const diverged_last = await page.$$eval('#law-strip tr[data-label="Feedforward"] td.cursor', (tds) => tds.map((td) => td.textContent));
  check(diverged_last.length === 4 && diverged_last.every((text) => text === "–"),
    `the diverged law's values at the last sample: ${JSON.stringify(diverged_last)}`);
  const sampled_info = await page.textContent("#convergence-info");
  check(/MBC not converged \(\*\)/.test(sampled_info), `the line names MBC: ${sampled_info}`);
  await shot("convergence-sampled-1440.png");
  await page.setViewportSize({ width: 1024, height: 768 });
  await shot("convergence-sampled-1024.png");
  console.log(`checks: ${requests.length} requests; paper-table4 MBC ${cells.MBC.map((c) => c.text).join(", ")}; line: ${sampled_info}`);
});
