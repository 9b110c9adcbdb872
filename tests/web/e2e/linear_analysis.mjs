// The linear-analysis views (issue 15, point 7): on the first screen's
// settings (paper-claim, sampled at 10 kHz) MBC is stable and Rigid at the
// same t_r5% unstable with a pole outside the unit circle; every pole the
// server sent is drawn; the Bode plot prints the server's margins of a
// stable law and says a law with an unstable closed loop has none; the
// analysis follows a slider, at most one request out, and only starts after
// the first run is drawn; a stability map over t_r5% x damping error has
// cells on both sides of the boundary, and a click on a cell loads its
// settings into the page and re-runs the preview. Screenshots at 1440x900
// and 1024x768.
import { check, run_case } from "./harness.mjs";
import { check_no_sideways_scroll, is_preview, open_dashboard, wait_preview } from "./steps.mjs";

/** Waits until the analysis shown is newer than `generation` (the verdict list's counter). */
async function wait_analysis(page, generation = 0, timeout = 15000) {
  await page.waitForFunction((g) => Number(document.querySelector("#verdicts")?.dataset.generation ?? 0) > g, generation, { timeout });
  return Number(await page.$eval("#verdicts", (v) => v.dataset.generation));
}

/** Scrolls the page so that `selector` is at the top of the window (for a screenshot). */
async function scroll_to(page, selector) {
  await page.$eval(selector, (e) => e.scrollIntoView({ block: "start" }));
  await page.waitForTimeout(100);
}

/** The first number of a text ("-0.253 dB at 570 Hz" -> -0.253). */
function first_number(text) {
  const match = String(text).replace(/−/g, "-").match(/-?\d+(\.\d+)?(e-?\d+)?/);
  return match ? Number(match[0]) : NaN;
}

/** a and b agree to the 3 significant digits shown. */
function same_shown(a, b) {
  return Math.abs(a - b) <= 5e-3 * Math.max(Math.abs(b), 1e-12) + 1e-12;
}

run_case("linear_analysis", async ({ server, page, shot }) => {
  const events = [];  // [time, kind, url, body] in order
  let in_flight = 0;
  let most_in_flight = 0;
  page.on("request", (r) => {
    if (r.url().includes("/api/v1/analysis")) {
      in_flight += 1;
      most_in_flight = Math.max(most_in_flight, in_flight);
      events.push(["analysis", JSON.parse(r.postData())]);
    } else if (is_preview(r.url())) {
      events.push(["simulation", JSON.parse(r.postData())]);
    }
  });
  const done = (r) => {
    if (r.url().includes("/api/v1/analysis")) in_flight -= 1;
  };
  // The analysis must never take the slots a preview needs: no preview is refused (429).
  const refused = [];
  page.on("response", (r) => { if (r.status() === 429) refused.push(r.url()); });
  page.on("requestfinished", done);
  page.on("requestfailed", done);
  await page.setViewportSize({ width: 1440, height: 900 });
  await open_dashboard(page, server.url);
  let generation = await wait_analysis(page);

  // Not before the first run: the first analysis request comes after the first simulation's.
  const first_analysis = events.findIndex((e) => e[0] === "analysis");
  check(first_analysis > events.findIndex((e) => e[0] === "simulation"), "the analysis was requested before the first preview");
  const body = events[first_analysis][1];
  check(JSON.stringify(body.frequency_response?.joints) === "[1]" && !body.map, `the first request: ${JSON.stringify({ ...body, scenario: "…" })}`);

  // Verdicts and poles on paper-claim.
  let state = await page.evaluate(() => window.flextune.analysis());
  const laws = state.result.laws;
  const by_label = Object.fromEntries(laws.map((l) => [l.law, l]));
  const verdicts = await page.$$eval("#verdicts li", (items) => Object.fromEntries(items.map((li) => [li.dataset.label,
    { stable: li.dataset.stable, text: li.textContent }])));
  console.log(Object.values(verdicts).map((v) => v.text).join("\n"));
  check(verdicts.MBC?.stable === "true" && /^MBC: stable/.test(verdicts.MBC.text), `MBC's verdict: ${JSON.stringify(verdicts.MBC)}`);
  check(verdicts.Rigid?.stable === "false" && /unstable: pole at z = -26\.97/.test(verdicts.Rigid.text), `Rigid's verdict: ${JSON.stringify(verdicts.Rigid)}`);
  check(by_label.Rigid.timing === "sampled" && by_label.Rigid.poles.some((p) => Math.hypot(...p.z) > 1),
    "the server sent no pole of Rigid outside the unit circle");
  for (const [i, law] of laws.entries()) {
    check(state.drawn[i].poles === law.poles.length, `${law.law}: ${state.drawn[i].poles} poles drawn, ${law.poles.length} sent`);
  }
  check(state.drawn[1].off_scale >= 1, "Rigid's pole at z = -26.97 is not drawn off-scale on the linear z-plane");
  const table_rows = await page.$$eval("#pole-table tbody tr", (rows) => rows.map((r) => r.dataset.law));
  check(table_rows.length === laws.reduce((n, l) => n + l.poles.length, 0), `${table_rows.length} rows in the pole table`);
  // The unstable poles are ringed in red (#c00000) on the canvas.
  const red = await page.$eval("#pole-plot", (c) => {
    const { data } = c.getContext("2d").getImageData(0, 0, c.width, c.height);
    let n = 0;
    for (let p = 0; p < data.length; p += 4) if (data[p] > 170 && data[p + 1] < 40 && data[p + 2] < 40 && data[p + 3] > 200) n += 1;
    return n;
  });
  check(red > 30, `${red} red pixels: the unstable poles are not ringed`);
  // The log scale places every pole, none off-scale.
  await page.selectOption("#pole-scale", "log");
  state = await page.evaluate(() => window.flextune.analysis());
  check(state.drawn.every((d, i) => d.off_scale === 0 && d.poles === laws[i].poles.length), `log scale: ${JSON.stringify(state.drawn)}`);
  // Hovering Rigid's unstable pole tells its z, s, frequency, damping and states.
  await scroll_to(page, "#linear");
  const unstable_at = state.pole_positions.find((p) => p.law === 1 && laws[1].poles[p.pole].z[0] < -20);
  await page.hover("#pole-plot", { position: { x: unstable_at.x, y: unstable_at.y } });
  await page.waitForSelector("#pole-tooltip:not([hidden])", { timeout: 3000 });
  const tip = await page.textContent("#pole-tooltip");
  console.log(`tooltip: ${tip}`);
  check(/Rigid: z = -26\.97.*s = .*Hz.*ζ.*UNSTABLE.*held torques/.test(tip), `the tooltip: ${tip}`);
  await shot("linear-analysis-log-1440x900.png");
  await page.mouse.move(0, 0);
  await page.selectOption("#pole-scale", "linear");

  // The margins printed are the server's (3 significant digits), for the stable slow rigid law.
  const printed = Object.fromEntries(state.margins.map((m) => [m.label, m.cells]));
  const slow = by_label["Rigid, tr5 0.3846 s"].loops.find((l) => l.joint === 1).margins;
  console.log(`slow rigid, joint 1: ${printed["Rigid, tr5 0.3846 s"].join(" | ")}`);
  check(slow.closed_loop_stable && same_shown(first_number(printed["Rigid, tr5 0.3846 s"][1]), slow.gain_margin_dB), `gain margin printed ${printed["Rigid, tr5 0.3846 s"][1]}, sent ${slow.gain_margin_dB}`);
  check(same_shown(first_number(printed["Rigid, tr5 0.3846 s"][2]), slow.phase_margin_deg), `phase margin printed ${printed["Rigid, tr5 0.3846 s"][2]}, sent ${slow.phase_margin_deg}`);
  check(same_shown(first_number(printed["Rigid, tr5 0.3846 s"][3].replace("α", "")), slow.disk_margin), `disk margin printed ${printed["Rigid, tr5 0.3846 s"][3]}, sent ${slow.disk_margin}`);
  check(/closed loop unstable: no margins/.test(printed.Rigid.join(" ")), `Rigid's margins: ${printed.Rigid}`);
  check(await page.$$eval("#bode-magnitude canvas, #bode-phase canvas", (c) => c.length) >= 2, "no Bode charts");
  await scroll_to(page, "#linear");
  await shot("linear-analysis-1440x900.png");

  // Joint 2: one request for that joint's loop only.
  const before_joint = events.length;
  await page.selectOption("#bode-joint", "2");
  generation = await wait_analysis(page, generation);
  const joint_request = events.slice(before_joint).find((e) => e[0] === "analysis");
  check(JSON.stringify(joint_request?.[1].frequency_response?.joints) === "[2]", "joint 2 was not requested alone");
  state = await page.evaluate(() => window.flextune.analysis());
  const slow2 = state.result.laws[2].loops[0];
  check(slow2.joint === 2 && same_shown(first_number(state.margins[2].cells[1]), slow2.margins.gain_margin_dB), `joint 2 margins: ${state.margins[2].cells}`);

  // The analysis follows MBC's t_r5% slider, with at most one request out.
  const mbc_before = JSON.stringify(state.result.laws[0].poles.map((p) => p.z));
  await page.focus("#law-0-tr5-slider");
  for (let i = 0; i < 8; ++i) await page.keyboard.press("ArrowRight");
  await wait_preview(page);
  const tr5 = Number(await page.$eval("#law-0-tr5", (i) => i.value));
  // The analysis shown answers the settings the box shows.
  await page.waitForFunction((v) => window.flextune.analysis()?.scenario?.laws[0].tr5_s === v, tr5, { timeout: 10000 });
  const last = events.filter((e) => e[0] === "analysis").pop()[1];
  check(last.scenario.laws[0].tr5_s === tr5, `the last analysis ran MBC at ${last.scenario.laws[0].tr5_s} s, the box shows ${tr5}`);
  state = await page.evaluate(() => window.flextune.analysis());
  const mbc_after = JSON.stringify(state.result.laws[0].poles.map((p) => p.z));
  check(tr5 > 0.0143 && mbc_after !== mbc_before, "MBC's poles did not change with its t_r5%");
  check(state.drawn[0].poles === state.result.laws[0].poles.length, "MBC's poles drawn after the slider");
  check(most_in_flight <= 1, `${most_in_flight} analysis requests out at once`);
  console.log(`after the slider (MBC t_r5% ${tr5} s): ${await page.textContent('#verdicts li[data-label="MBC"]')}; ` +
    `${state.requests} analysis requests so far`);

  // A stability map of MBC over t_r5% x damping error (the defaults), then a click on a cell.
  await page.selectOption("#map-law", "0");
  check(await page.$eval("#map-x", (s) => s.value) === "tr5_s" && await page.$eval("#map-y", (s) => s.value) === "model_error_percent.damping",
    "the map's default axes");
  await page.click("#map-run");
  await page.waitForFunction(() => /cells stable/.test(document.querySelector("#map-status").textContent) ||
    document.querySelector("#map-status").classList.contains("error"), null, { timeout: 15000 });
  console.log(await page.textContent("#map-status"));
  state = await page.evaluate(() => window.flextune.analysis());
  const map = state.map;
  const cells = map.measure.flat();
  check(map.law === "MBC" && map.x.values.length === 40 && map.y.values.length === 40, `map ${map.law} ${map.x.values.length} x ${map.y.values.length}`);
  check(cells.some((v) => v !== null && v < map.boundary) && cells.some((v) => v !== null && v >= map.boundary),
    "the map has no cells on one side of the boundary");
  await scroll_to(page, "#map-title");
  await shot("stability-map-1440x900.png");
  // An unstable cell: small t_r5% with a large damping error.
  const [i, j] = [3, 36];
  check(map.measure[j][i] !== null && map.measure[j][i] >= map.boundary, `cell (${i}, ${j}) is ${map.measure[j][i]}`);
  const box = state.map_box;
  const canvas = await page.$("#map-canvas");
  const before_click = events.length;
  await canvas.click({ position: { x: box.left + (i + 0.5) * box.width / 40, y: box.top + (39 - j + 0.5) * box.height / 40 } });
  await wait_preview(page);
  const want_tr5 = map.x.values[i];
  const want_damping = map.y.values[j];
  const shown_tr5 = Number(await page.$eval("#law-0-tr5", (e) => e.value));
  const shown_damping = Number(await page.$eval("#law-0-error-damping", (e) => e.value));
  console.log(`clicked cell: t_r5% ${want_tr5} s, damping ${want_damping} %; boxes show ${shown_tr5} s, ${shown_damping} %`);
  check(Math.abs(shown_tr5 - want_tr5) <= 1e-5 * want_tr5 && Math.abs(shown_damping - want_damping) <= 1e-4, "the boxes do not show the cell's values");
  check(await page.isChecked("#law-0-own-errors"), "MBC does not have its own model errors after the click");
  // A sampled preview goes out as two requests of half the laws each: MBC's is the one with it.
  const sim = events.slice(before_click).filter((e) => e[0] === "simulation" && e[1].laws[0].label === "MBC").pop()?.[1];
  check(sim && sim.laws[0].tr5_s === want_tr5 && sim.laws[0].model_error_percent?.damping === want_damping,
    `the preview after the click ran ${JSON.stringify(sim?.laws[0])}`);
  await wait_analysis(page, generation);
  await page.waitForFunction(() => document.querySelector('#verdicts li[data-label="MBC"]')?.dataset.stable === "false", null, { timeout: 10000 });
  console.log(`after the click: ${await page.textContent('#verdicts li[data-label="MBC"]')}`);
  await scroll_to(page, "#map-title");
  await shot("stability-map-clicked-1440x900.png");

  check(refused.length === 0, `requests refused with 429: ${refused.join(", ")}`);

  // 1024x768: nothing sticks out, and the views are readable.
  await page.setViewportSize({ width: 1024, height: 768 });
  await page.waitForTimeout(300);
  await check_no_sideways_scroll(page, "1024x768");
  await scroll_to(page, "#linear");
  await shot("linear-analysis-1024x768.png");
  await scroll_to(page, "#bode-joint");
  await shot("bode-1024x768.png");
  await scroll_to(page, "#map-title");
  await shot("stability-map-1024x768.png");
}, 58);
