// The law list follows the registry and can be edited (issue 16, point 1):
// the law boxes are named by GET /api/v1/laws; a composite and a
// torque-feedback law are added, reach the preview request with the paper's
// t_r5% and their default parameters, and are drawn sample for sample as the
// server sent them; a law's own parameter reaches the request (and undo
// takes it back); the torque noise needs sampled timing; a law is duplicated
// and removed; the page stops at 8 laws and plays them;
// with the registry unreachable the page still runs and says so.
import { readFileSync } from "node:fs";
import { check, run_case } from "./harness.mjs";
import { commit_value, is_preview, load_preset, open_dashboard, wait_preview } from "./steps.mjs";

/** The laws' labels of the law boxes, in order. */
async function box_labels(page) {
  return page.$$eval("#scenario-controls fieldset.law > legend .law-name", (names) => names.map((n) => n.textContent));
}

/**
 * Law `label` as the last preview request sent it (a sampled preview is split
 * into one request per group of laws, web/js/preview.js).
 */
function last_sent(requests, label) {
  for (let k = requests.length - 1; k >= 0; --k) {
    const law = requests[k].laws.find((l) => l.label === label);
    if (law) return { law, timing: requests[k].timing };
  }
  return null;
}

run_case("law_list", async ({ server, page, shot }) => {
  const requests = [];   // the scenarios of POST /api/v1/simulations, in order
  const responses = [];  // {laws: [labels], counts: {label: samples}} of each reply
  page.on("request", (r) => { if (is_preview(r.url())) requests.push(JSON.parse(r.postData())); });
  page.on("response", async (r) => {
    if (!is_preview(r.url()) || r.status() !== 200) return;
    try {
      const body = await r.json();
      responses.push(Object.fromEntries(body.laws.map((l) => [l.label, l.series?.t_s?.length ?? 0])));
    } catch {
      // A reply the page dropped (a newer one won) may be gone already.
    }
  });
  await page.setViewportSize({ width: 1440, height: 900 });
  await open_dashboard(page, server.url);
  await load_preset(page, "paper-table4");  // three laws, continuous timing: fast previews

  // The boxes are named and explained by the registry.
  check(JSON.stringify(await box_labels(page)) === JSON.stringify(["MBC", "Rigid", "Feedforward (Feedforward + PD)"]),
    `the law boxes: ${await box_labels(page)}`);
  const summary = await page.$eval("#scenario-controls fieldset.law .law-summary", (p) => ({ text: p.textContent, title: p.title }));
  check(/link angles estimated/.test(summary.text) && /Farah et al/.test(summary.title), `MBC's summary: ${JSON.stringify(summary)}`);
  check(/eq\. 10/.test(await page.textContent("#law-2-derived")), "Feedforward's gains are not said to come from eq. 10");
  const offered = await page.$$eval("#law-add-kind option", (o) => o.map((x) => x.value));
  const registry = await (await fetch(`${server.url}api/v1/laws`)).json();
  const registered = registry.laws.map((l) => l.name);
  check(registered.length >= 6 && JSON.stringify(offered) === JSON.stringify(registered),
    `the Add picker offers ${offered}, the registry has ${registered}`);
  check(/up to 8 laws/.test(await page.textContent("#law-add-note")), "the Add control does not state the cap");

  // Add a composite and a torque-feedback law.
  for (const kind of ["composite", "torque_feedback"]) {
    await page.selectOption("#law-add-kind", kind);
    await page.click("#law-add");
    await wait_preview(page);
  }
  const focused = await page.evaluate(() => document.activeElement?.id);
  check(focused === "law-4-tr5-slider", `after Add the focus is on ${focused}, not the new law's t_r5%`);
  let sent = requests[requests.length - 1].laws;
  check(sent.length === 5, `the preview after two adds carries ${sent.length} laws`);
  check(sent[3].law === "composite" && sent[3].tr5_s === 0.0143 && sent[3].parameters?.deflection_damping_ratio === 1,
    `the added composite law: ${JSON.stringify(sent[3])}`);
  check(sent[4].law === "torque_feedback" && sent[4].tr5_s === 0.103 && sent[4].parameters?.torque_gain === 2,
    `the added torque-feedback law: ${JSON.stringify(sent[4])}`);
  check(JSON.stringify(await box_labels(page)) === JSON.stringify(["MBC", "Rigid", "Feedforward (Feedforward + PD)",
    "Composite", "Torque feedback"]), `the law boxes after two adds: ${await box_labels(page)}`);

  // What the server sent and what the page draws agree, sample for sample, in every chart (on linear
  // axes: a log axis cannot draw a sample of exactly 0, MBC's error once settled).
  await page.uncheck("#log-scale");
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const served = responses[responses.length - 1];
  check(Object.keys(served).length === 5, `the last reply has laws ${Object.keys(served)}`);
  const charts = await page.evaluate(() => window.flextune.charts().map((c) => ({ id: c.id, series: c.series,
    drawn: c.series.map((key, i) => c.data[i + 1].filter((v) => v !== null).length) })));
  for (const chart of charts) {
    check(chart.series.length === 5, `chart ${chart.id} draws ${chart.series.length} series: ${chart.series}`);
    chart.series.forEach((label, i) => check(chart.drawn[i] === served[label] && served[label] > 0,
      `chart ${chart.id}, ${label}: ${chart.drawn[i]} drawn, the server sent ${served[label]}`));
  }
  console.log(`drawn as sent: ${Object.entries(served).map(([l, n]) => `${l} ${n}`).join("; ")} in ${charts.length} charts`);
  // The samples CSV has the same rows per law.
  await page.click("details.menu summary >> text=Export");
  const [download] = await Promise.all([page.waitForEvent("download"), page.click("#export-csv")]);
  const csv = readFileSync(await download.path(), "utf8").trim().split("\n").filter((line) => !line.startsWith("#"));
  const law_column = csv[0].split(",").indexOf("law");
  for (const [label, count] of Object.entries(served)) {
    const rows = csv.slice(1).filter((r) => r.split(",")[law_column] === label).length;
    check(rows === count, `CSV rows of ${label}: ${rows}, the server sent ${count}`);
  }
  await page.click("details.menu summary >> text=Export");
  const rows = await page.$$eval("#law-strip tbody tr", (r) => r.length);
  const table_rows = await page.$$eval("#metrics tbody tr", (r) => r.length);
  const arms = await page.$$eval("#arms canvas", (c) => c.length);
  check(rows === 5 && table_rows === 5 && arms === 5, `strip ${rows}, table ${table_rows}, top views ${arms} for 5 laws`);
  // One colour per law everywhere: its box, the strip, the table, the top view (web/js/law_colors.js, by place).
  const swatches = await page.evaluate(() => ["#scenario-controls fieldset.law > legend", "#law-strip tbody th", "#metrics tbody th",
    "#arms figcaption"].map((where) => [...document.querySelectorAll(`${where} .swatch`)].map((s) => s.style.getPropertyValue("--swatch"))));
  check(swatches.every((list) => JSON.stringify(list) === JSON.stringify(swatches[0])) && new Set(swatches[0]).size === 5,
    `the laws' colours: ${JSON.stringify(swatches)}`);
  const pickers = await page.evaluate(() => ["#sens-law", "#map-law"].map((s) => document.querySelectorAll(`${s} option`).length));
  check(pickers.every((n) => n === 5), `the sensitivity and map pickers list ${pickers} laws`);
  // The linear analysis follows the list too (its request goes out beside the preview's).
  await page.waitForFunction(() => document.querySelectorAll("#verdicts li").length === 5, null, { timeout: 20000 });

  // Continuous timing: the torque noise is disabled and says why.
  check(await page.isDisabled("#law-4-param-torque_noise_N_m"), "the torque noise is editable with continuous timing");
  const noise_hint = await page.$eval("#law-4-param-torque_noise_N_m", (i) => document.getElementById(i.getAttribute("aria-describedby")).textContent);
  check(/continuous/.test(noise_hint), `the noise field's hint: "${noise_hint}"`);

  // The composite's deflection_damping_ratio: slider steps, then a typed value; undo takes it back.
  const before_steps = requests.length;
  await page.focus("#law-3-param-deflection_damping_ratio-slider");
  for (let i = 0; i < 3; ++i) await page.keyboard.press("ArrowRight");
  await wait_preview(page);
  const stepped = Number(await page.$eval("#law-3-param-deflection_damping_ratio", (i) => i.value));
  sent = requests[requests.length - 1].laws;
  check(requests.length > before_steps && stepped !== 1 && sent[3].parameters.deflection_damping_ratio === stepped,
    `after slider steps the box shows ${stepped}, the request carries ${JSON.stringify(sent[3].parameters)}`);
  await commit_value(page, "#law-3-param-deflection_damping_ratio", 2.5);
  await wait_preview(page);
  sent = requests[requests.length - 1].laws;
  check(sent[3].parameters.deflection_damping_ratio === 2.5, `typed 2.5, sent ${JSON.stringify(sent[3].parameters)}`);
  await page.focus("#law-3-param-deflection_damping_ratio-slider");
  await page.keyboard.press("Control+z");
  await wait_preview(page);
  check(Number(await page.$eval("#law-3-param-deflection_damping_ratio", (i) => i.value)) === stepped, "Ctrl+Z did not take 2.5 back");
  // An input shaper on the composite law reaches the request; None takes it off.
  // (The request follows the change after a moment: wait for it rather than for the page to look idle.)
  const shaper_sent = async (expected) => {
    const deadline = Date.now() + 15000;
    while (Date.now() < deadline) {
      if (requests.at(-1).laws[3]?.input_shaper?.type === expected) return true;
      await page.waitForTimeout(50);
    }
    return false;
  };
  await page.selectOption("#law-3-shaper", "zvd");
  check(await shaper_sent("zvd"), `ZVD chosen, sent ${JSON.stringify(requests.at(-1).laws[3].input_shaper)}`);
  await wait_preview(page);
  await page.selectOption("#law-3-shaper", "none");
  check(await shaper_sent(undefined), `None chosen, sent ${JSON.stringify(requests.at(-1).laws[3].input_shaper)}`);
  await wait_preview(page);
  await shot("law-list-1440.png");
  await page.setViewportSize({ width: 1024, height: 768 });
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await shot("law-list-1024.png");
  await page.$eval("#law-3-tr5", (e) => e.scrollIntoView({ block: "start" }));
  await shot("law-list-1024-boxes.png");

  // Duplicate the composite law: a copy of its settings after it; then remove the copy.
  await page.click("#law-3-duplicate");
  await wait_preview(page);
  sent = requests[requests.length - 1].laws;
  check(sent.length === 6 && sent[4].label === "Composite (copy)" &&
    JSON.stringify({ ...sent[4], label: "" }) === JSON.stringify({ ...sent[3], label: "" }), `after Duplicate: ${JSON.stringify(sent.slice(3, 5))}`);
  check(await page.$eval("#law-4-remove", (b) => b.getAttribute("aria-label")) === "Remove Composite (copy)", "the Remove button's name");
  await page.click("#law-4-remove");
  await wait_preview(page);
  sent = requests[requests.length - 1].laws;
  check(JSON.stringify(sent.map((l) => l.label)) === JSON.stringify(["MBC", "Rigid", "Feedforward", "Composite", "Torque feedback"]),
    `after Remove: ${sent.map((l) => l.label)}`);

  // Sampled timing: the torque noise can be set; switching back to continuous sets it to 0 (the server refuses noise there).
  await page.selectOption("#timing-mode", "sampled");
  await wait_preview(page);
  check(!(await page.isDisabled("#law-4-param-torque_noise_N_m")), "the torque noise is disabled with sampled timing");
  await commit_value(page, "#law-4-param-torque_noise_N_m", 0.01);
  await wait_preview(page);
  check(last_sent(requests, "Torque feedback").law.parameters.torque_noise_N_m === 0.01, "the torque noise did not reach the request");
  await page.selectOption("#timing-mode", "continuous");
  await wait_preview(page);
  const back = last_sent(requests, "Torque feedback");
  check(back.timing.mode === "continuous" && back.law.parameters.torque_noise_N_m === 0 && await page.isHidden("#errors"),
    `back to continuous: ${JSON.stringify(back.timing)}, noise ${back.law.parameters.torque_noise_N_m}`);
  check(await page.isDisabled("#law-4-param-torque_noise_N_m"), "the torque noise is editable again with continuous timing");

  // Up to 8 laws: Add and Duplicate are disabled there, and the labels stay unique.
  for (let n = 5; n < 8; ++n) {
    await page.selectOption("#law-add-kind", "composite");
    await page.click("#law-add");
    await wait_preview(page);
  }
  sent = requests[requests.length - 1].laws;
  const labels = sent.map((l) => l.label);
  check(sent.length === 8 && new Set(labels).size === 8, `at the cap: ${labels}`);
  check(await page.isDisabled("#law-add") && await page.isDisabled("#law-0-duplicate"), "Add or Duplicate is enabled at 8 laws");
  check(/8 of up to 8 laws/.test(await page.textContent("#law-add-note")), `the note at the cap: ${await page.textContent("#law-add-note")}`);
  const series = await page.evaluate(() => window.flextune.charts()[0].series.length);
  check(series === 8, `${series} series at 8 laws`);
  await page.$eval("#law-add", (e) => e.scrollIntoView({ block: "end" }));
  await shot("law-list-1024-cap.png");

  // Play follows the law list: the live session runs the 8 laws.
  await page.selectOption("#speed", "max");
  await page.click("#play");
  await page.waitForFunction(() => document.body.dataset.playback === "finished", null, { timeout: 15000 });
  const played = await page.evaluate(() => window.flextune.accounting().map((l) => l.label));
  check(JSON.stringify(played) === JSON.stringify(labels), `played ${played}, edited ${labels}`);

  // Without the registry the page runs the same laws, named by their JSON names, and says why.
  await page.route("**/api/v1/laws", (route) => route.abort());
  await page.reload({ waitUntil: "load" });
  await wait_preview(page);
  await page.waitForSelector("#law-registry-status");
  const status = await page.textContent("#law-registry-status");
  check(/could not be read/.test(status), `the registry status: ${status}`);
  const fallback = await box_labels(page);
  check(fallback[0] === "MBC (mbc)" && fallback.length === 8, `the boxes without the registry: ${fallback}`);
  await page.$eval("#law-registry-status", (e) => e.scrollIntoView({ block: "start" }));
  await shot("law-list-no-registry.png");
}, 85);
