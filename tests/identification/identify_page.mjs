// The identification page (web/identify.html) in Debian's chromium against a
// real `flextune serve` on a free port of 127.0.0.1 with a fresh data folder.
// At 1440x900 and at 1024x768, each example file of docs/identification is
// uploaded and identified, and the test checks: the estimates, the plots and
// the notes appear; the page does not scroll sideways; no label is centred
// and each sits left-aligned above (or beside) its control; the form and the
// result do not overlap, nor do the plots, and each plot stays inside its
// figure; the circle plot's canvas is inside its container, undistorted
// (equal scales) and holds both whole circles; the fit-quality box warns
// about the paper's Table 1 (residuals up to 11.9 Hz) and not about the
// clean examples, and warns about a geometric file with one point moved by
// 0.5 mm. Then "Save for tuning" stores a preset that the API serves with the
// identified robot inline. Screenshots: identify-{kind}-{W}x{H}.png.
//
// The server, the browser, the time limit and the clean-up are the
// dashboard tests' harness (tests/web/e2e/harness.mjs).
// node identify_page.mjs --flextune BIN --web-dir web --screenshots DIR --docs docs/identification
import { readFileSync, writeFileSync } from "node:fs";
import path from "node:path";
import { check, run_case } from "../web/e2e/harness.mjs";

const kSizes = [{ width: 1440, height: 900 }, { width: 1024, height: 768 }];
const kCases = [
  { kind: "geometric", file: "geometric.csv", first: "L1_m", canvases: 4, warn: false },
  { kind: "dynamic", file: "dynamic.csv", first: "alpha_kg_m2", canvases: 4, warn: false },
  { kind: "modal", file: "paper-table1.csv", first: "k1_N_m_per_rad", canvases: 3, warn: true,
    says: [/residuals up to 11\.9 Hz/, /14\.5 % of the measured frequency/, /q2 = 0 deg/,
      /does not follow the measurements/, /treat k and c with care/, /Threshold: 5 % of the measured frequency/] },
  // Eq. 4 at q2 = 0 and 26 deg (`flextune modal`) with 0.5 Hz of Gaussian noise (Python's random, seed 1):
  // the residuals are small, yet a second stiffness pair fits nearly as well (issue 13, item 4).
  { kind: "modal", name: "modal-two-answers", first: "k1_N_m_per_rad", canvases: 3, warn: true,
    content: "q2_deg,f1_Hz,f2_Hz,zeta1,zeta2\n0,21.30,91.80,0.0951,0.0218\n26,20.91,83.72,,\n",
    says: [/^The fit matches the data, but read this before using it\./, /Warning: the data have two answers: k1 = 122538/,
      /measure at q2 further apart/] },
];

function layoutProblems() {
  const problems = [];
  const visible = (e) => e.getClientRects().length > 0 && getComputedStyle(e).visibility !== "hidden";
  const box = (e) => e.getBoundingClientRect();
  const inside = (a, b, slack = 1) => a.left >= b.left - slack && a.right <= b.right + slack &&
    a.top >= b.top - slack && a.bottom <= b.bottom + slack;
  const overlap = (a, b) => Math.min(a.right, b.right) - Math.max(a.left, b.left) > 1 &&
    Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top) > 1;
  const doc = document.documentElement;
  if (doc.scrollWidth > innerWidth) problems.push(`scrolls sideways: scrollWidth ${doc.scrollWidth} > ${innerWidth}`);
  // Labels, legends, captions: not centred; a label left-aligned above its control, or beside it.
  for (const e of document.querySelectorAll("label, legend, figcaption, caption, h2, h3")) {
    if (!visible(e)) continue;
    const align = getComputedStyle(e).textAlign;
    if (align === "center" || align === "-webkit-center") problems.push(`${e.tagName} "${e.textContent.trim()}" is centred`);
  }
  for (const label of document.querySelectorAll("label[for]")) {
    const control = document.getElementById(label.htmlFor);
    if (!visible(label) || !control || !visible(control)) continue;
    const l = box(label), c = box(control);
    const above = l.bottom <= c.top + 1 && Math.abs(l.left - c.left) <= 2;
    const beside = l.right <= c.left + 1 && Math.abs(l.top - c.top) <= c.height;
    if (!above && !beside) problems.push(`label "${label.textContent}" is neither above nor beside #${control.id}`);
  }
  // A select shows its chosen option whole (the arrow takes about 24 px).
  const ruler = document.createElement("canvas").getContext("2d");
  for (const select of document.querySelectorAll("select")) {
    if (!visible(select) || select.selectedIndex < 0) continue;
    const style = getComputedStyle(select);
    ruler.font = `${style.fontSize} ${style.fontFamily}`;
    const text = select.options[select.selectedIndex].text;
    const need = ruler.measureText(text).width + 24 + parseFloat(style.paddingLeft) + parseFloat(style.paddingRight);
    if (need > select.clientWidth) problems.push(`#${select.id} cuts "${text}": needs ${need.toFixed(0)} px, has ${select.clientWidth}`);
  }
  // Every visible element inside the viewport's width.
  for (const e of document.querySelectorAll("body *")) {
    if (!visible(e) || e.closest(".table-wrap")) continue;
    const r = box(e);
    if (r.width > 0 && (r.right > innerWidth + 1 || r.left < -1)) {
      problems.push(`${e.tagName}#${e.id}.${e.className} sticks out: [${r.left}, ${r.right}] of ${innerWidth}`);
      break;
    }
  }
  const form = document.getElementById("identify-form"), result = document.getElementById("result");
  if (visible(result) && overlap(box(form), box(result))) problems.push("the form and the result overlap");
  // The plots: each inside its figure, the figures apart, all inside the result column.
  const figures = [...document.querySelectorAll("#plots figure")];
  for (const f of figures) {
    if (!inside(box(f), box(result))) problems.push(`figure "${f.firstChild.textContent}" outside the result column`);
    for (const p of f.querySelectorAll("canvas, .uplot")) {
      if (!inside(box(p), box(f))) problems.push(`a plot of "${f.firstChild.textContent}" is clipped by its figure`);
    }
  }
  for (let i = 0; i < figures.length; ++i) {
    for (let j = i + 1; j < figures.length; ++j) {
      if (overlap(box(figures[i]), box(figures[j]))) problems.push(`figures ${i} and ${j} overlap`);
    }
  }
  const quality = document.getElementById("fit-quality");
  if (quality && visible(quality) && box(quality).top > innerHeight) problems.push("the fit-quality box starts below the first screen");
  return problems;
}

/// The circle plot: its canvas inside its figure and the plot grid, not stretched, both circles inside its view.
function circleProblems(circles) {
  const problems = [];
  const canvas = document.querySelector("#plots canvas.fit");
  if (!canvas) return ["no circle plot"];
  const c = canvas.getBoundingClientRect(), f = canvas.closest("figure").getBoundingClientRect();
  const p = document.getElementById("plots").getBoundingClientRect();
  for (const [name, r] of [["figure", f], ["#plots", p]]) {
    if (c.left < r.left - 0.5 || c.right > r.right + 0.5 || c.top < r.top - 0.5 || c.bottom > r.bottom + 0.5) {
      problems.push(`canvas [${c.left}, ${c.right}] x [${c.top}, ${c.bottom}] outside its ${name} [${r.left}, ${r.right}] x [${r.top}, ${r.bottom}]`);
    }
  }
  // Not stretched by CSS: the drawn pixels keep the element's aspect ratio.
  const aspectDrawn = canvas.width / canvas.height, aspectShown = c.width / c.height;
  if (Math.abs(aspectDrawn / aspectShown - 1) > 0.01) problems.push(`canvas stretched: ${aspectDrawn} drawn, ${aspectShown} shown`);
  const view = JSON.parse(canvas.dataset.view ?? "null");
  if (!view) return [...problems, "the canvas has no data-view"];
  if (Math.abs(view.pxPerMmX / view.pxPerMmY - 1) > 1e-9) problems.push(`unequal scales ${view.pxPerMmX}, ${view.pxPerMmY}`);
  for (const k of circles) {
    const [cx, cy] = k.centre_m.map((v) => 1000 * v), r = 1000 * k.radius_m;
    if (cx - r < view.x0 || cx + r > view.x1 || cy - r < view.y0 || cy + r > view.y1) {
      problems.push(`${k.set} (centre ${cx}, ${cy}, R ${r} mm) not inside the view ${JSON.stringify(view)}`);
    }
  }
  return problems;
}

async function identify(page, kind, file) {
  await page.selectOption("#kind", kind);
  await page.setInputFiles("#file", file);
  await page.evaluate(() => { document.querySelector("#status").textContent = ""; });
  await page.click("#run");
  await page.waitForFunction(() => document.querySelector("#status").textContent === "Done." ||
    !document.querySelector("#errors").hidden, null, { timeout: 20000 });
  check(await page.$eval("#errors", (e) => e.hidden), `${kind}: ${await page.textContent("#errors")}`);
  return page.$eval("#fit-quality", (e) => ({ warn: e.classList.contains("warn"), text: e.textContent,
    shown: e.getClientRects().length > 0 }));
}

run_case("identify_page", async ({ server, page, shot, args, work_dir }) => {
  // The geometric result as the API gives it, for the circle checks.
  const geometric = await (await fetch(`${server.url}api/v1/identification/geometric`, {
    method: "POST", headers: { "Content-Type": "text/csv" },
    body: readFileSync(path.join(args.docs, "geometric.csv"), "utf8") })).json();

  for (const size of kSizes) {
    const tag = `${size.width}x${size.height}`;
    await page.setViewportSize(size);
    await page.goto(`${server.url}identify.html`);
    await page.waitForSelector("#base option[value='scara-s600']", { state: "attached" });
    const before = await page.evaluate(layoutProblems);
    check(before.length === 0, `${tag}, empty page: ${before.join("; ")}`);
    for (const c of kCases) {
      let file = path.join(args.docs, c.file ?? "");
      if (c.content) writeFileSync(file = path.join(work_dir, `${c.name}.csv`), c.content);
      const quality = await identify(page, c.kind, file);
      const rows = await page.$$eval("#estimates tbody tr", (trs) => trs.map((tr) => [...tr.cells].map((td) => td.textContent)));
      console.log(`${tag} ${c.kind}: ${JSON.stringify(rows)}`);
      console.log(`${tag} ${c.kind}: fit quality: ${quality.text}`);
      check(rows[0][0] === c.first && Number(rows[0][1]) > 0 && Number(rows[0][2]) > 0, `${c.kind}: first row ${rows[0]}`);
      check(await page.$$eval("#plots canvas", (l) => l.length) >= c.canvases, `${c.kind}: too few canvases`);
      check(await page.$$eval("#notes li", (l) => l.length) >= 2, `${c.kind}: notes`);
      check(quality.shown && quality.warn === c.warn, `${tag} ${c.kind}: warning ${quality.warn}, want ${c.warn}: ${quality.text}`);
      for (const pattern of c.says ?? []) check(pattern.test(quality.text), `${tag} ${c.kind}: no ${pattern} in "${quality.text}"`);
      const problems = await page.evaluate(layoutProblems);
      if (c.kind === "geometric") problems.push(...await page.evaluate(circleProblems, geometric.circles));
      check(problems.length === 0, `${tag} ${c.kind}: ${problems.join("; ")}`);
      await shot(`identify-${c.name ?? c.kind}-${tag}.png`, { fullPage: true });
      if (c.warn) await shot(`identify-${c.name ?? c.kind}-${tag}-first-screen.png`);
    }
  }

  // One circle point moved by 0.5 mm off its circle: the geometric fit is warned about.
  const lines = readFileSync(path.join(args.docs, "geometric.csv"), "utf8").split("\n");
  const i = lines.findIndex((l) => l.startsWith("q2_circle,"));
  const f = lines[i].split(",");
  f[3] = String(Number(f[3]) + 5e-4);
  lines[i] = f.join(",");
  const moved = path.join(work_dir, "geometric-moved.csv");
  writeFileSync(moved, lines.join("\n"));
  const bad = await identify(page, "geometric", moved);
  console.log(`geometric, one point moved: ${bad.text}`);
  check(bad.warn && /times the tracker's accuracy/.test(bad.text), `moved point: no warning: ${bad.text}`);
  await shot("identify-geometric-moved-point.png");

  // The Table 1 result saved for tuning, then read back through the API.
  await identify(page, "modal", path.join(args.docs, "paper-table1.csv"));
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
}, 85);  // CTest's TIMEOUT is 90 s
