// The modal view (GET /api/v1/modal per q2) and the sensitivity view
// (POST /api/v1/sensitivity, minimum_tr5) on the page.
import { check, run_case } from "./harness.mjs";
import { load_preset, open_dashboard } from "./steps.mjs";

run_case("analysis_views", async ({ server, page, shot }) => {
  await open_dashboard(page, server.url);
  await load_preset(page, "paper-table4");  // continuous: the searches below take seconds, not minutes
  await page.fill("#modal-step", "15");
  await page.click("#modal-run");
  await page.waitForSelector("#modal-table:not([hidden]) tbody tr", { timeout: 15000 });
  const rows = await page.$$eval("#modal-table tbody tr", (trs) => trs.map((tr) => [...tr.cells].map((c) => c.textContent)));
  console.log(`modal rows (q2, f1, f2, measured f1, f2): ${JSON.stringify(rows)}`);
  check(rows.length === 3, `${rows.length} measured modes`);
  for (const row of rows) check(Number(row[1]) > 0 && Number(row[2]) > Number(row[1]), `frequencies ${row}`);
  check(await page.$$eval("#modal-chart canvas", (c) => c.length) > 0, "no modal chart");
  await page.locator("#modal").scrollIntoViewIfNeeded();
  await shot("modal-view.png", { clip: { x: 0, y: 0, width: 1400, height: 1000 } });

  // Sensitivity: the Table 5 defects for MBC on the current settings.
  await page.selectOption("#sens-law", "MBC");
  await page.click("#sens-run");
  await page.waitForFunction(() => /^Done/.test(document.querySelector("#sens-status").textContent) ||
    document.querySelector("#sens-status").classList.contains("error"), null, { timeout: 45000 });
  check(!(await page.$eval("#sens-status", (s) => s.classList.contains("error"))), await page.textContent("#sens-status"));
  const table = await page.$$eval("#sens-table tbody tr", (trs) => trs.map((tr) => [...tr.cells].map((c) => c.textContent)));
  console.log(table.map((r) => r.join(" | ")).join("\n"));
  check(table.length === 7, `${table.length} sensitivity rows`);
  for (const row of table) check(Number.isFinite(Number(row[1])) || /none in the bracket/.test(row[1]), `row ${row}`);
  await page.locator("#sensitivity").scrollIntoViewIfNeeded();
  await shot("sensitivity-view.png", { clip: { x: 0, y: 0, width: 1400, height: 1000 } });
}, 58);
