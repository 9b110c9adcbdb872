// Exports the comparison: the samples received (CSV, built in the page),
// the server's Table 4 rows (CSV), the bundle (JSON) and the charts (PNG).
import { readFileSync } from "node:fs";
import path from "node:path";
import { check, run_case } from "./harness.mjs";
import { open_dashboard, wait_finished } from "./steps.mjs";

async function download(page, button, work_dir) {
  const [file] = await Promise.all([page.waitForEvent("download", { timeout: 20000 }), page.click(button)]);
  const target = path.join(work_dir, file.suggestedFilename());
  await file.saveAs(target);
  return { name: file.suggestedFilename(), path: target };
}

run_case("export_csv", async ({ server, page, shot, work_dir }) => {
  await open_dashboard(page, server.url);
  await wait_finished(page, 25000);

  const samples = await download(page, "#export-csv", work_dir);
  check(samples.name === "paper-table4-samples.csv", `file name ${samples.name}`);
  const lines = readFileSync(samples.path, "utf8").trimEnd().split("\n");
  const header = lines[0].split(",");
  check(header[0] === "t_s" && header.length === 13, `header ${lines[0]}`);
  check(header.includes("MBC_ex_m") && header.includes("Rigid_ey_m") && header.includes("Feedforward_e1_rad"), `header ${lines[0]}`);
  check(lines.length > 100, `only ${lines.length - 1} rows`);
  let previous = -Infinity;
  for (const line of lines.slice(1)) {
    const fields = line.split(",");
    check(fields.length === 13, `row of ${fields.length} fields: ${line}`);
    const t = Number(fields[0]);
    check(t > previous, `times not increasing at ${line}`);
    previous = t;
    for (const f of fields.slice(1)) check(f === "" || Number.isFinite(Number(f)), `not a number: ${f}`);
  }
  check(previous > 1.9, `the samples end at t = ${previous} s, not at the run's end (2 s)`);
  console.log(`samples CSV: ${lines.length - 1} rows up to t = ${previous} s`);

  const table = await download(page, "#export-table-csv", work_dir);
  const rows = readFileSync(table.path, "utf8").trimEnd().split("\n");
  check(rows[0].startsWith("scenario,label,law,status,max_abs_ex_mm"), `table header ${rows[0]}`);
  check(rows.length === 4, `table of ${rows.length - 1} rows`);

  const bundle = await download(page, "#export-json", work_dir);
  const json = JSON.parse(readFileSync(bundle.path, "utf8"));
  check(json.kind === "flextune-comparison-bundle" && json.results[0].laws.length === 3, "the JSON is not a bundle of 3 laws");

  const png = await download(page, "#export-png", work_dir);
  const bytes = readFileSync(png.path);
  check(bytes.subarray(1, 4).toString() === "PNG" && bytes.length > 5000, `PNG of ${bytes.length} bytes`);
  const shots = path.join(process.argv[process.argv.indexOf("--screenshots") + 1], "export-charts.png");
  (await import("node:fs")).copyFileSync(png.path, shots);
  console.log(`screenshot: ${shots} (the exported PNG)`);
  await shot("export.png", { clip: { x: 0, y: 0, width: 1400, height: 400 } });
});
