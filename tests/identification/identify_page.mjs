// The identification page (web/identify.html) in Debian's chromium against a
// real `flextune serve` (the harness of tests/web/e2e): each example file of
// docs/identification is uploaded and identified, the estimates, the fit
// plots and the notes appear, and "Save for tuning" stores a preset that the
// API then serves with the identified robot inline.
// node identify_page.mjs --flextune BIN --web-dir web --screenshots DIR --docs docs/identification
import path from "node:path";
import { check, run_case } from "../web/e2e/harness.mjs";

run_case("identify_page", async ({ server, page, shot, args }) => {
  await page.goto(`${server.url}identify.html`);
  await page.waitForSelector("#base option[value='scara-s600']", { state: "attached" });
  const cases = [
    { kind: "geometric", file: "geometric.csv", first: "L1_m", canvases: 4 },
    { kind: "dynamic", file: "dynamic.csv", first: "alpha_kg_m2", canvases: 4 },
    { kind: "modal", file: "paper-table1.csv", first: "k1_N_m_per_rad", canvases: 3 },
  ];
  for (const c of cases) {
    await page.selectOption("#kind", c.kind);
    await page.setInputFiles("#file", path.join(args.docs, c.file));
    await page.evaluate(() => { document.querySelector("#status").textContent = ""; });
    await page.click("#run");
    await page.waitForFunction(() => document.querySelector("#status").textContent === "Done." ||
      !document.querySelector("#errors").hidden, null, { timeout: 20000 });
    check(await page.$eval("#errors", (e) => e.hidden), `${c.kind}: ${await page.textContent("#errors")}`);
    const rows = await page.$$eval("#estimates tbody tr", (trs) => trs.map((tr) => [...tr.cells].map((td) => td.textContent)));
    console.log(`${c.kind}: ${JSON.stringify(rows)}`);
    check(rows[0][0] === c.first && Number(rows[0][1]) > 0 && Number(rows[0][2]) > 0, `${c.kind}: first row ${rows[0]}`);
    const canvases = await page.$$eval("#plots canvas", (list) => list.length);
    check(canvases >= c.canvases, `${c.kind}: ${canvases} canvases`);
    check(await page.$$eval("#notes li", (l) => l.length) >= 2, `${c.kind}: notes`);
    await shot(`identify-${c.kind}.png`, { fullPage: true });
  }
  // The last result (Table 1) saved for tuning, then read back through the API.
  await page.fill("#preset-name", "table1-identified");
  await page.click("#save");
  await page.waitForFunction(() => /^Saved/.test(document.querySelector("#save-status").textContent) ||
    !document.querySelector("#errors").hidden, null, { timeout: 15000 });
  check(await page.$eval("#errors", (e) => e.hidden), `save: ${await page.textContent("#errors")}`);
  const preset = await (await fetch(`${server.url}api/v1/presets/table1-identified`)).json();
  const k1 = Number(await page.$eval("#estimates tbody tr td:nth-child(2)", (td) => td.textContent));
  check(typeof preset.robot === "object" && preset.robot.id === "scara-s600-identified", `preset robot ${JSON.stringify(preset.robot)}`);
  check(Math.abs(preset.robot.joints[0].stiffness_N_m_per_rad / k1 - 1) < 1e-6, `stiffness ${preset.robot.joints[0].stiffness_N_m_per_rad} vs ${k1}`);
  check(preset.laws.length === 3, "the laws of paper-table4");
}, 58);
