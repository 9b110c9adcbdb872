// Plots of an identification result: the fitted circles over the measured
// points (a canvas: uPlot wants sorted x), and uPlot charts for residuals,
// torques and frequencies. Only this module and identify.js touch the DOM.
import uPlot from "../node_modules/uplot/dist/uPlot.esm.js";

const kColours = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"];

function figure(container, caption) {
  const fig = document.createElement("figure");
  const cap = document.createElement("figcaption");
  cap.textContent = caption;
  fig.append(cap);
  container.append(fig);
  return fig;
}

function width(container) {
  return Math.max(320, Math.min(900, container.clientWidth || 700));
}

/// A uPlot chart: x values and series [{label, values, points?}] (points only: no line).
export function chart(container, caption, xLabel, yLabel, x, series) {
  const fig = figure(container, caption);
  const opts = {
    width: width(container),
    height: 260,
    scales: { x: { time: false } },
    axes: [{ label: xLabel }, { label: yLabel }],
    series: [{ label: xLabel }, ...series.map((s, i) => ({
      label: s.label,
      stroke: kColours[i % kColours.length],
      width: s.points ? 0 : 1.5,
      paths: s.points ? () => null : undefined,
      points: s.points ? { show: true, size: 6, fill: kColours[i % kColours.length] } : { show: false },
    }))],
  };
  return new uPlot(opts, [x, ...series.map((s) => s.values)], fig);
}

/// The circles of a geometric fit over the projected points, in mm, on a canvas.
export function circlesFigure(container, result) {
  const fig = figure(container, "Points projected into the fitted plane, with the fitted circles (mm)");
  const canvas = document.createElement("canvas");
  canvas.className = "fit";
  canvas.width = width(container);
  canvas.height = Math.round(canvas.width * 0.6);
  canvas.setAttribute("role", "img");
  canvas.setAttribute("aria-label", "Measured points and fitted circles; the validation points with their model positions");
  fig.append(canvas);
  const all = [];
  for (const c of result.circles) for (const p of c.points_m) all.push(p);
  for (const p of result.validation.points) all.push(p.measured_m);
  for (const c of result.circles) all.push(c.centre_m);
  const xs = all.map((p) => p[0]), ys = all.map((p) => p[1]);
  const [x0, x1, y0, y1] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
  const pad = 0.08 * Math.max(x1 - x0, y1 - y0, 1e-3);
  const scale = Math.min((canvas.width - 20) / (x1 - x0 + 2 * pad), (canvas.height - 20) / (y1 - y0 + 2 * pad));
  const px = (p) => [10 + (p[0] - x0 + pad) * scale, canvas.height - 10 - (p[1] - y0 + pad) * scale];
  const g = canvas.getContext("2d");
  g.font = "12px sans-serif";
  result.circles.forEach((c, i) => {
    g.strokeStyle = kColours[i];
    g.fillStyle = kColours[i];
    const [cx, cy] = px(c.centre_m);
    g.beginPath();
    g.arc(cx, cy, c.radius_m * scale, 0, 2 * Math.PI);
    g.stroke();
    g.fillRect(cx - 3, cy - 3, 6, 6);
    g.fillText(`${c.set}: R = ${(1000 * c.radius_m).toFixed(3)} mm`, 14, 18 + 16 * i);
    for (const p of c.points_m) {
      const [x, y] = px(p);
      g.beginPath();
      g.arc(x, y, 3, 0, 2 * Math.PI);
      g.fill();
    }
  });
  g.strokeStyle = kColours[2];
  g.fillStyle = kColours[2];
  for (const v of result.validation.points) {
    const [x, y] = px(v.measured_m);
    const [mx, my] = px(v.model_m);
    g.strokeRect(x - 4, y - 4, 8, 8);
    g.beginPath();
    g.moveTo(x, y);
    g.lineTo(mx, my);
    g.stroke();
  }
  if (result.validation.points.length) g.fillText("validation points (squares)", 14, 18 + 16 * result.circles.length);
}
