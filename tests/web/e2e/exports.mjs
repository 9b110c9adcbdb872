// Exports a user can reuse (issue 11, point 8): the samples CSV has every
// column the run has (torques, deflection, tip positions) and the scenario
// in its header, in numbers that read back exactly; the PNG is twice the
// charts' CSS pixel size; the comparison bundle carries every law's
// convergence check, and its Markdown marks MBC's noise as a bound.
import { readFileSync } from "node:fs";
import { check, run_case } from "./harness.mjs";
import { load_preset, open_dashboard } from "./steps.mjs";

/** Width and height of a PNG file (its IHDR chunk). */
function png_size(bytes) {
  check(bytes.subarray(1, 4).toString() === "PNG", "not a PNG file");
  return { width: bytes.readUInt32BE(16), height: bytes.readUInt32BE(20) };
}

run_case("exports", async ({ server, page }) => {
  await page.setViewportSize({ width: 1440, height: 900 });
  await open_dashboard(page, server.url);
  await load_preset(page, "paper-table4");
  await page.click("details.menu summary >> text=Export");
  const [csv_download] = await Promise.all([page.waitForEvent("download"), page.click("#export-csv")]);
  const lines = readFileSync(await csv_download.path(), "utf8").trim().split("\n");
  const comments = lines.filter((l) => l.startsWith("# "));
  const scenario_line = comments.find((l) => l.startsWith("# scenario: "));
  check(scenario_line, `no scenario in the header: ${comments}`);
  const scenario = JSON.parse(scenario_line.slice("# scenario: ".length));
  check(scenario.laws.length === 3 && scenario.timing.mode === "continuous", "the header's scenario is not the one run");
  const header = lines.find((l) => !l.startsWith("#")).split(",");
  for (const column of ["t_s", "law", "e1_rad", "ex_m", "torque1_N_m", "torque2_N_m", "deflection1_rad", "x_m", "y_m", "xd_m", "yd_m"]) {
    check(header.includes(column), `the CSV has no ${column} column: ${header}`);
  }
  // Every number reads back to the value the page holds (the shortest round-trip text).
  // The page holds the columns it draws; the export has the same samples with every column.
  const held = await page.evaluate(() => window.flextune.law_samples(0, ["ex_m", "e1_rad"]));
  const law_col = header.indexOf("law");
  const mbc = lines.filter((l) => !l.startsWith("#")).slice(1).map((l) => l.split(",")).filter((r) => r[law_col] === "MBC");
  check(mbc.length === held.t.length, `CSV rows of MBC ${mbc.length}, held ${held.t.length}`);
  for (const [name, values] of [["t_s", held.t], ["ex_m", held.ex_m], ["e1_rad", held.e1_rad]]) {
    const c = header.indexOf(name);
    const bad = mbc.findIndex((r, k) => (r[c] === "" ? null : Number(r[c])) !== values[k]);
    check(bad < 0, `CSV ${name} row ${bad}: "${mbc[bad]?.[c]}" does not read back to ${values[bad]}`);
  }
  const torque = header.indexOf("torque1_N_m");
  check(mbc.every((r) => Number.isFinite(Number(r[torque])) && r[torque] !== ""), "the CSV's torques are not all numbers");
  console.log(`CSV: ${lines.length - comments.length - 1} rows, columns ${header.join(",")}`);

  const [bundle_download] = await Promise.all([page.waitForEvent("download"), page.click("#export-json")]);
  const bundle = JSON.parse(readFileSync(await bundle_download.path(), "utf8"));
  check(bundle.kind === "flextune-comparison-bundle", `bundle kind ${bundle.kind}`);
  const checked = bundle.results[0].laws.map((law) => [law.label, law.convergence?.converged]);
  check(checked.length === 3 && checked.every(([, c]) => typeof c === "boolean"), `bundle laws without a check: ${JSON.stringify(checked)}`);
  check(/\| MBC \| ok \| < /.test(bundle.markdown), `the bundle's Markdown does not show MBC's noise as a bound:\n${bundle.markdown}`);
  console.log(`bundle: convergence ${JSON.stringify(checked)}`);

  const chart_px = await page.$$eval("#charts .uplot canvas", (canvases) => canvases.map((c) => [c.clientWidth, c.clientHeight]));
  const [png_download] = await Promise.all([page.waitForEvent("download"), page.click("#export-png")]);
  const size = png_size(readFileSync(await png_download.path()));
  const [w, h] = chart_px[0];
  console.log(`charts ${w} x ${h} CSS px each; PNG ${size.width} x ${size.height}`);
  check(size.width === 2 * 2 * w, `PNG width ${size.width}, want 2 columns x 2 x ${w}`);
  check(size.height >= 2 * 2 * h, `PNG height ${size.height} below 2 rows x 2 x ${h}`);
});
