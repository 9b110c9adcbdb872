// Plots of an identification result: the fitted circles over the measured
// points (a canvas: uPlot wants sorted x, and the circles need equal axis
// scales), and uPlot charts for residuals, torques and frequencies. Every
// plot is drawn at the width of its figure, which the page's grid sets
// (identify.css), so nothing is wider than its column. Only this module and
// identify.js touch the DOM.
import uPlot from "../node_modules/uplot/dist/uPlot.esm.js";

const kColours = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"];
const kValidationColour = "#2ca02c";

/// A figure with its caption, appended to `container`; `wide` spans the plot grid's row.
function figure(container, caption, wide = false) {
  const fig = document.createElement("figure");
  if (wide) fig.className = "wide";
  const cap = document.createElement("figcaption");
  cap.textContent = caption;
  fig.append(cap);
  container.append(fig);
  return fig;
}

/// The width (CSS px) a plot in `fig` may take: the figure's own, which the grid gives.
function width(fig) {
  return Math.max(240, Math.floor(fig.clientWidth || fig.parentElement?.clientWidth || 480));
}

/// The range [min, max] widened by 5 % on each side (by 1 when min = max), so that
/// markers at the ends are drawn whole, not cut in half by the plot's edge.
function padded(min, max) {
  const pad = max > min ? 0.05 * (max - min) : 1;
  return [min - pad, max + pad];
}

/**
 * A uPlot chart: x values and series [{label, values, points?}] (points only:
 * no line). `integerX`: ticks on whole numbers only (point indices).
 */
export function chart(container, caption, xLabel, yLabel, x, series, { wide = false, integerX = false } = {}) {
  const fig = figure(container, caption, wide);
  const markers = series.some((s) => s.points);
  const opts = {
    width: width(fig),
    height: 240,
    scales: {
      x: { time: false, ...(markers ? { range: (u, min, max) => padded(min, max) } : {}) },
      y: { range: (u, min, max) => padded(min, max) },
    },
    axes: [{ label: xLabel, ...(integerX ? { incrs: [1, 2, 5, 10, 20, 50, 100, 200, 500, 1000] } : {}) }, { label: yLabel }],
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

/// A "nice" tick step (1, 2 or 5 times a power of ten) for about `target` ticks over `span`.
function tickStep(span, target) {
  const raw = span / Math.max(1, target);
  const power = 10 ** Math.floor(Math.log10(raw));
  for (const m of [1, 2, 5, 10]) if (m * power >= raw) return m * power;
  return 10 * power;
}

/// An HTML legend under a canvas plot: [{colour, text, shape}] (shape "line", "dot" or "square").
function legend(fig, items) {
  const ul = document.createElement("ul");
  ul.className = "legend";
  for (const item of items) {
    const li = document.createElement("li");
    const swatch = document.createElement("span");
    swatch.className = "swatch";
    swatch.style.background = item.shape === "square" ? "transparent" : item.colour;
    swatch.style.border = `2px solid ${item.colour}`;
    if (item.shape === "dot") swatch.style.borderRadius = "50%";
    if (item.shape === "line") { swatch.style.height = "0.2rem"; swatch.style.verticalAlign = "0.2rem"; }
    li.append(swatch, item.text);
    ul.append(li);
  }
  fig.append(ul);
}

/**
 * The circles of a geometric fit over the points projected into the fitted
 * plane (mm), on a canvas with equal scales on both axes: the bounds take in
 * both whole circles, every point and every validation point, so nothing is
 * clipped; the height follows the data's aspect ratio (at most 560 px) and
 * the narrower direction gets the spare room.
 */
export function circlesFigure(container, result) {
  const fig = figure(container, "Points projected into the fitted plane, with the fitted circles (mm, equal scales)", true);
  const canvas = document.createElement("canvas");
  canvas.className = "fit";
  canvas.setAttribute("role", "img");
  canvas.setAttribute("aria-label", "Measured points and fitted circles; the validation points with their model positions");
  fig.append(canvas);

  const mm = (p) => [1000 * p[0], 1000 * p[1]];
  const xs = [], ys = [];
  const take = (p) => { xs.push(p[0]); ys.push(p[1]); };
  for (const c of result.circles) {
    const [cx, cy] = mm(c.centre_m), r = 1000 * c.radius_m;
    take([cx - r, cy - r]);
    take([cx + r, cy + r]);
    c.points_m.forEach((p) => take(mm(p)));
  }
  for (const v of result.validation.points) { take(mm(v.measured_m)); take(mm(v.model_m)); }
  let [x0, x1, y0, y1] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
  const pad = 0.05 * Math.max(x1 - x0, y1 - y0, 1);
  [x0, x1, y0, y1] = [x0 - pad, x1 + pad, y0 - pad, y1 + pad];

  const margin = { left: 58, right: 14, top: 12, bottom: 40 };
  // As wide as the figure allows, but no wider than the data's aspect ratio
  // needs at the height limit (560 px): no empty bands beside the data.
  const maxW = width(fig) - 2 - margin.left - margin.right;  // the canvas's 1 px border on each side
  const plotH = Math.max(220, Math.min(560, maxW * (y1 - y0) / (x1 - x0)));
  const plotW = Math.min(maxW, Math.max(plotH * (x1 - x0) / (y1 - y0), 220));
  const cssWidth = Math.round(plotW + margin.left + margin.right);
  const cssHeight = Math.round(plotH + margin.top + margin.bottom);
  const scale = Math.min(plotW / (x1 - x0), plotH / (y1 - y0));  // px per mm, the same on both axes
  // Centre the data; the spare room widens the range of the other axis.
  const xMid = (x0 + x1) / 2, yMid = (y0 + y1) / 2;
  [x0, x1] = [xMid - plotW / scale / 2, xMid + plotW / scale / 2];
  [y0, y1] = [yMid - plotH / scale / 2, yMid + plotH / scale / 2];
  // The view, for the page's test: the mm range shown and the px per mm of each axis.
  canvas.dataset.view = JSON.stringify({ x0, x1, y0, y1, pxPerMmX: scale, pxPerMmY: scale });
  const px = (p) => [margin.left + (p[0] - x0) * scale, margin.top + (y1 - p[1]) * scale];

  const dpr = window.devicePixelRatio || 1;
  canvas.style.width = `${cssWidth}px`;
  canvas.style.height = `${cssHeight}px`;
  canvas.width = Math.round(cssWidth * dpr);
  canvas.height = Math.round(cssHeight * dpr);
  const g = canvas.getContext("2d");
  g.scale(dpr, dpr);
  g.fillStyle = "#fff";
  g.fillRect(0, 0, cssWidth, cssHeight);

  // Grid and ticks (mm), the same step on both axes.
  const step = tickStep(Math.max(x1 - x0, y1 - y0), 8);
  g.font = "12px system-ui, sans-serif";
  g.strokeStyle = "#e4e4e4";
  g.fillStyle = "#444";
  g.lineWidth = 1;
  g.textAlign = "center";
  g.textBaseline = "top";
  for (let x = Math.ceil(x0 / step) * step; x <= x1; x += step) {
    const [cx] = px([x, 0]);
    g.beginPath(); g.moveTo(cx, margin.top); g.lineTo(cx, margin.top + plotH); g.stroke();
    g.fillText(String(Math.round(x)), cx, margin.top + plotH + 4);
  }
  g.textAlign = "right";
  g.textBaseline = "middle";
  for (let y = Math.ceil(y0 / step) * step; y <= y1; y += step) {
    const [, cy] = px([0, y]);
    g.beginPath(); g.moveTo(margin.left, cy); g.lineTo(margin.left + plotW, cy); g.stroke();
    g.fillText(String(Math.round(y)), margin.left - 5, cy);
  }
  g.strokeStyle = "#999";
  g.strokeRect(margin.left, margin.top, plotW, plotH);
  g.textAlign = "center";
  g.textBaseline = "bottom";
  g.fillText("u (mm), in the fitted plane", margin.left + plotW / 2, cssHeight - 2);
  g.save();
  g.translate(14, margin.top + plotH / 2);
  g.rotate(-Math.PI / 2);
  g.textBaseline = "middle";
  g.fillText("v (mm)", 0, 0);
  g.restore();

  // Clip the data to the plot area (the bounds hold it all; this only guards the frame).
  g.save();
  g.beginPath();
  g.rect(margin.left, margin.top, plotW, plotH);
  g.clip();
  const centres = result.circles.map((c) => px(mm(c.centre_m)));
  if (centres.length === 2) {  // L1: the distance between the centres
    g.strokeStyle = "#555";
    g.setLineDash([6, 4]);
    g.beginPath(); g.moveTo(...centres[0]); g.lineTo(...centres[1]); g.stroke();
    g.setLineDash([]);
  }
  result.circles.forEach((c, i) => {
    const colour = kColours[i];
    const [cx, cy] = centres[i];
    g.strokeStyle = colour;
    g.fillStyle = colour;
    g.lineWidth = 1.5;
    g.beginPath(); g.arc(cx, cy, 1000 * c.radius_m * scale, 0, 2 * Math.PI); g.stroke();
    g.fillRect(cx - 3, cy - 3, 6, 6);
    g.font = "bold 12px system-ui, sans-serif";
    g.textAlign = "left";
    g.textBaseline = "bottom";
    g.fillText(`centre ${c.set === "q1_circle" ? "O1" : "O2"}`, cx + 6, cy - 4);
    for (const p of c.points_m) {
      const [x, y] = px(mm(p));
      g.beginPath(); g.arc(x, y, 3, 0, 2 * Math.PI); g.fill();
    }
  });
  g.strokeStyle = kValidationColour;
  g.lineWidth = 1.5;
  for (const v of result.validation.points) {
    const [x, y] = px(mm(v.measured_m));
    const [mx, my] = px(mm(v.model_m));
    g.strokeRect(x - 4, y - 4, 8, 8);
    g.beginPath(); g.moveTo(x, y); g.lineTo(mx, my); g.stroke();
  }
  g.restore();

  const items = result.circles.map((c, i) => ({
    colour: kColours[i], shape: "dot",
    text: `${c.set} points and fitted circle, R = ${(1000 * c.radius_m).toFixed(3)} mm` +
      (c.set === "q2_circle" ? " (L2)" : ""),
  }));
  if (centres.length === 2) {
    const l1 = result.estimates.find((e) => e.name === "L1_m");
    items.push({ colour: "#555", shape: "line",
      text: `O1 to O2: L1${l1 ? ` = ${(1000 * l1.value).toFixed(3)} mm` : ""}` });
  }
  if (result.validation.points.length) {
    items.push({ colour: kValidationColour, shape: "square",
      text: "validation points (squares), each joined by a line to its position by eq. 1" });
  }
  legend(fig, items);
  return canvas;
}
