// Exports of the current comparison: the samples the page received (CSV,
// built here), the server's table (CSV) and bundle (JSON) of the current
// scenario from /api/v1/comparisons, and the charts as one PNG.
import { post_comparison } from "./rest_api.js";

/** Offers `blob` as a download named `filename`. */
export function download(blob, filename) {
  const url = URL.createObjectURL(blob);
  const a = document.createElement("a");
  a.href = url;
  a.download = filename;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10000);
}

export function export_samples_csv(run, name) {
  download(new Blob([run.to_csv()], { type: "text/csv" }), `${name}-samples.csv`);
}

/** The Table 4 rows of the scenario, computed by the server, as CSV. */
export async function export_table_csv(scenario, name) {
  const text = await post_comparison([scenario], "csv");
  download(new Blob([text], { type: "text/csv" }), `${name}-table.csv`);
}

/** The server's bundle: the scenario as run, the full results with series, the table. */
export async function export_bundle_json(scenario, name) {
  const bundle = await post_comparison([scenario], "bundle", 2000);
  download(new Blob([JSON.stringify(bundle, null, 1)], { type: "application/json" }), `${name}-comparison.json`);
}

/**
 * The charts ({title, canvas}), two per row with their titles, on one white
 * canvas with a legend of the laws ({label, color}) below, as PNG.
 */
export async function export_png(charts, name, legend = []) {
  if (!charts.length) throw new Error("no charts to export yet: start a run");
  const ratio = window.devicePixelRatio || 1;
  const title_px = Math.round(20 * ratio);
  const cell_w = Math.max(...charts.map((c) => c.canvas.width));
  const cell_h = Math.max(...charts.map((c) => c.canvas.height)) + title_px;
  const columns = Math.min(2, charts.length);
  const rows = Math.ceil(charts.length / columns);
  const out = document.createElement("canvas");
  out.width = cell_w * columns;
  const legend_px = legend.length ? Math.round(28 * ratio) : 0;
  out.height = cell_h * rows + legend_px;
  const ctx = out.getContext("2d");
  ctx.fillStyle = "#fff";
  ctx.fillRect(0, 0, out.width, out.height);
  ctx.fillStyle = "#000";
  ctx.font = `${Math.round(13 * ratio)}px sans-serif`;
  charts.forEach((chart, i) => {
    const x = (i % columns) * cell_w;
    const y = Math.floor(i / columns) * cell_h;
    ctx.fillText(chart.title, x + 8 * ratio, y + 15 * ratio);
    ctx.drawImage(chart.canvas, x, y + title_px);
  });
  let x = 8 * ratio;
  const y = cell_h * rows + 18 * ratio;
  for (const item of legend) {
    ctx.fillStyle = item.color;
    ctx.fillRect(x, y - 10 * ratio, 24 * ratio, 4 * ratio);
    ctx.fillStyle = "#000";
    ctx.fillText(item.label, x + 30 * ratio, y);
    x += (40 + 8 * item.label.length) * ratio;
  }
  const blob = await new Promise((resolve) => out.toBlob(resolve, "image/png"));
  download(blob, `${name}-charts.png`);
}
