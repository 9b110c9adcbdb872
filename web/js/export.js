// Exports of the current comparison: the samples the page received (CSV,
// built here), the server's table (CSV) and bundle (JSON) of the current
// scenario from /api/v1/comparisons, and the charts as one PNG.
import { post_comparison } from "./rest_api.js";
import uPlot from "./uplot.js";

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

/** The Table 4 rows of the scenario, computed by the server, as CSV. */
export async function export_table_csv(scenario, name) {
  const text = await post_comparison([scenario], "csv");
  download(new Blob([text], { type: "text/csv" }), `${name}-table.csv`);
}

/**
 * The server's bundle: the scenario as run, the full results with series and
 * each law's convergence check, the table.
 */
export async function export_bundle_json(scenario, name) {
  const bundle = await post_comparison([scenario], "bundle", 2000, { check_convergence: true });
  download(new Blob([JSON.stringify(bundle, null, 1)], { type: "application/json" }), `${name}-comparison.json`);
}

/**
 * The charts of a ChartBoard, two per row with their titles, on one white
 * canvas with a legend of the laws ({label, color}) below, as PNG at twice
 * the charts' CSS pixel size: each chart is drawn again by uPlot at double
 * size (lines, fonts and all), not scaled up from the screen's pixels.
 */
export async function export_png(board, name, legend = []) {
  const charts = board.charts();
  if (!charts.length) throw new Error("no charts to export yet: start a run");
  const k = 2;
  const holder = document.createElement("div");
  holder.style.cssText = "position:absolute;left:-20000px;top:0;";
  document.body.append(holder);
  const drawn = [];
  try {
    for (const chart of charts) {
      const css_w = chart.plot.width * k;
      const css_h = chart.plot.height * k;
      const copy = new uPlot(board.options_for(chart.kind, chart.plan, css_w, css_h, k), chart.data, holder);
      // The copy's canvas is css size x devicePixelRatio; the export is css size x 2.
      const canvas = document.createElement("canvas");
      canvas.width = css_w;
      canvas.height = css_h;
      canvas.getContext("2d").drawImage(copy.ctx.canvas, 0, 0, css_w, css_h);
      copy.destroy();
      drawn.push({ title: chart.title, canvas });
    }
  } finally {
    holder.remove();
  }
  const title_px = 20 * k;
  const cell_w = Math.max(...drawn.map((c) => c.canvas.width));
  const cell_h = Math.max(...drawn.map((c) => c.canvas.height)) + title_px;
  const columns = Math.min(2, drawn.length);
  const rows = Math.ceil(drawn.length / columns);
  const out = document.createElement("canvas");
  out.width = cell_w * columns;
  const legend_px = legend.length ? 28 * k : 0;
  out.height = cell_h * rows + legend_px;
  const ctx = out.getContext("2d");
  ctx.fillStyle = "#fff";
  ctx.fillRect(0, 0, out.width, out.height);
  ctx.fillStyle = "#000";
  ctx.font = `${13 * k}px sans-serif`;
  drawn.forEach((chart, i) => {
    const x = (i % columns) * cell_w;
    const y = Math.floor(i / columns) * cell_h;
    ctx.fillText(chart.title, x + 8 * k, y + 15 * k);
    ctx.drawImage(chart.canvas, x, y + title_px);
  });
  let x = 8 * k;
  const y = cell_h * rows + 18 * k;
  for (const item of legend) {
    ctx.fillStyle = item.color;
    ctx.fillRect(x, y - 10 * k, 24 * k, 4 * k);
    ctx.fillStyle = "#000";
    ctx.fillText(item.label, x + 30 * k, y);
    x += 38 * k + ctx.measureText(item.label).width;
  }
  const blob = await new Promise((resolve) => out.toBlob(resolve, "image/png"));
  download(blob, `${name}-charts.png`);
  return { width: out.width, height: out.height };
}
