// Loads the page, which starts the paper preset (paper-table4), and checks
// that three series are drawn and that the metrics table gets filled; then
// that every control is labelled and reachable from the keyboard.
import { check, run_case } from "./harness.mjs";
import { check_three_series, law_statuses, open_dashboard, table_text, unlabelled_controls, wait_finished } from "./steps.mjs";

run_case("paper_preset", async ({ server, page, shot }) => {
  await open_dashboard(page, server.url);
  check(await page.$eval("#preset", (s) => s.value) === "paper-table4", "the default preset is not paper-table4");
  await wait_finished(page, 25000);
  const pixels = await check_three_series(page);
  console.log(`pixels of the laws' colours (MBC, Rigid, Feedforward): ${pixels.join(", ")}`);
  const statuses = await law_statuses(page);
  check(JSON.stringify(statuses) === JSON.stringify({ MBC: "ok", Rigid: "ok", Feedforward: "ok" }),
    `statuses ${JSON.stringify(statuses)}`);
  const rows = await table_text(page);
  console.log(rows.map((r) => r.join(" | ")).join("\n"));
  for (const row of rows.slice(1)) {
    // max |ex|, max |ey|, mean, std, time to 1 um: numbers (not the placeholder).
    for (const c of [2, 3, 4, 5, 6]) check(Number.isFinite(Number(row[c])), `row ${row[0]} column ${rows[0][c]} = "${row[c]}"`);
  }
  await shot("paper-table4.png", { fullPage: true });

  const missing = await unlabelled_controls(page);
  check(missing.length === 0, `controls without a label: ${missing.join(", ")}`);
  // From the keyboard: Tab from the top reaches the skip link, then the controls.
  await page.keyboard.press("Tab");
  check(await page.evaluate(() => document.activeElement.className) === "skip", "the first Tab does not reach the skip link");
  await page.keyboard.press("Enter");
  let reached = false;
  for (let i = 0; i < 12 && !reached; ++i) {
    await page.keyboard.press("Tab");
    reached = await page.evaluate(() => document.activeElement.id === "law-0-mode");
  }
  check(reached, "Tab does not reach the first law's gain mode");
  const outline = await page.evaluate(() => getComputedStyle(document.activeElement).outlineStyle);
  check(outline !== "none", "the focused control shows no outline");
  await shot("keyboard-focus.png", { clip: { x: 0, y: 0, width: 700, height: 600 } });
});
