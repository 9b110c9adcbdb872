// A law's own parameter as a stability-map axis (issue 16, point 3: every law
// works with the sweeps): on composite-damping-error the map of "Composite,
// lambda 1" offers its deflection_damping_ratio beside the shared settings;
// the map over it and the damping error has cells on both sides of the
// boundary; a click loads the cell's ratio into the law's box and the next
// preview carries it; a law without parameters (MBC) offers none.
import { check, run_case } from "./harness.mjs";
import { is_preview, load_preset, open_dashboard, wait_preview } from "./steps.mjs";

const kOwn = "parameters.deflection_damping_ratio";

async function scroll_to(page, selector) {
  await page.$eval(selector, (e) => e.scrollIntoView({ block: "start" }));
  await page.waitForTimeout(100);
}

const options_of = (page, selector) => page.$$eval(`${selector} option`, (o) => o.map((x) => x.value));

run_case("map_law_parameter", async ({ server, page, shot }) => {
  const previews = [];
  page.on("request", (r) => {
    if (r.method() === "POST" && is_preview(r.url())) previews.push(JSON.parse(r.postData()));
  });
  await page.setViewportSize({ width: 1440, height: 900 });
  await open_dashboard(page, server.url);
  await load_preset(page, "composite-damping-error");
  await page.waitForFunction(() => document.querySelectorAll("#verdicts li").length === 4, null, { timeout: 20000 });

  await page.selectOption("#map-law", "0");
  check(!(await options_of(page, "#map-x")).some((v) => v.startsWith("parameters.")), "MBC's map offers a law parameter");
  await page.selectOption("#map-law", "2");
  const offered = await options_of(page, "#map-x");
  check(offered.includes(kOwn) && offered.includes("tr5_s"), `the composite's map offers ${offered.join(", ")}`);
  await page.selectOption("#map-x", kOwn);
  const span = [await page.inputValue("#map-x-from"), await page.inputValue("#map-x-to")];
  check(span[0] === "0" && span[1] === "10", `the ratio's axis spans ${span} (its slider's span)`);
  for (const k of ["x", "y"]) await page.fill(`#map-${k}-points`, "16");
  await page.click("#map-run");
  await page.waitForFunction(() => /cells stable/.test(document.querySelector("#map-status").textContent) ||
    document.querySelector("#map-status").classList.contains("error"), null, { timeout: 20000 });
  const status = await page.textContent("#map-status");
  console.log(status);
  const state = await page.evaluate(() => window.flextune.analysis());
  const map = state.map;
  check(map && map.x.parameter === kOwn && map.x.values.length === 16 && map.x.values[0] === 0 && map.x.values[15] === 10,
    `the map's x axis: ${JSON.stringify(map?.x).slice(0, 200)}`);
  const cells = map.measure.flat();
  check(cells.some((v) => v !== null && v < map.boundary) && cells.some((v) => v !== null && v >= map.boundary),
    `the map over the ratio has cells on one side of the boundary only: ${status}`);
  // The ratio moves the least stable pole: along x, at the middle damping error, the measure changes.
  const row = map.measure[8];
  check(new Set(row.map((v) => (v === null ? "null" : v.toPrecision(6)))).size > 4, `the row at damping ${map.y.values[8]}: ${row}`);
  await scroll_to(page, "#map-title");
  await shot("map-law-parameter-1440x900.png");

  // A click on a cell: its ratio goes into the law's box and the next preview carries it.
  const [i, j] = [12, 8];
  const box = state.map_box;
  const before = previews.length;
  await (await page.$("#map-canvas")).click({ position: { x: box.left + (i + 0.5) * box.width / 16, y: box.top + (15 - j + 0.5) * box.height / 16 } });
  await wait_preview(page);
  const want = map.x.values[i];
  const shown = Number(await page.inputValue("#law-2-param-deflection_damping_ratio"));
  check(Math.abs(shown - want) <= 1e-5 * want, `the box shows ratio ${shown}, the cell ${want}`);
  const sent = previews.slice(before).pop();
  check(sent && Math.abs(sent.laws[2].parameters.deflection_damping_ratio - want) <= 1e-12 * want,
    `the preview after the click carries ${JSON.stringify(sent?.laws[2].parameters)}`);

  // Back to MBC: its axes are the shared ones again, and the x axis falls back to t_r5%.
  await page.selectOption("#map-law", "0");
  check(await page.$eval("#map-x", (s) => s.value) === "tr5_s", "the x axis kept a parameter MBC lacks");
  await page.selectOption("#map-law", "2");
  await page.setViewportSize({ width: 1024, height: 768 });
  await scroll_to(page, "#map-title");
  await shot("map-law-parameter-1024x768.png");
});
