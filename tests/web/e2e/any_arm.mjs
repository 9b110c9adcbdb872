// The page builds its per-joint charts and controls from the robot the
// server ran (issue 14 point 5): a scenario with a three-joint inline robot
// gets e1..e3 charts (and torque and deflection charts for joint 3 in the
// picker), an e3 column under the cursor, three motor inertias, three start
// and goal angles and three Kp and Kd fields per law, with the Cartesian
// move (two links only) disabled; every e3 sample the server sent is drawn,
// the linear analysis offers a Bode plot per joint, and a playback draws
// joint 3 from the live frames.
// Loading the paper's preset brings the two-joint page back, and the shipped
// three-joint preset the three-joint page.
import { check, run_case } from "./harness.mjs";
import { is_preview, load_preset, open_dashboard, wait_preview } from "./steps.mjs";

const kSettingsKey = "flextune.settings.v1";  // web/app.js: {name, scenario} as last edited

/** The paper's two joints (presets/robots/scara-s600.json) and a light third link with friction of its size. */
function three_joint_scenario() {
  const paper_joint = (length_m, mass_kg, com_distance_m, inertia_kg_m2, dry, viscous, stiffness, damping, limit_deg) => ({
    length_m, mass_kg, com_distance_m, inertia_kg_m2, dry_friction_N_m: dry, viscous_friction_N_m_s_per_rad: viscous,
    stiffness_N_m_per_rad: stiffness, damping_N_m_s_per_rad: damping, max_velocity_deg_per_s: limit_deg,
    max_acceleration_deg_per_s2: limit_deg });
  return {
    name: "three-joint",
    description: "The paper's SCARA with a light third link.",
    robot: { id: "three-joint", name: "SCARA and a third link", joints: [
      paper_joint(0.324489, 12, 0.12, 0.082, 2.73, 23.12, 124743, 57.484, 386),
      paper_joint(0.275019, 6.21, 0.225, 0.212, 3.61, 8.915, 12062, 12.983, 720),
      paper_joint(0.12, 1.5, 0.05, 0.004, 0.5, 2, 2500, 2, 720)] },
    move: { start: [Math.PI / 2, -Math.PI / 2, 0], goal: [3 * Math.PI / 4, -1, 0.6] },
    duration_s: 1.5,
    laws: [{ law: "mbc", label: "MBC", tr5_s: 0.05 },
      { law: "mbc", label: "MBC, k -10 %", tr5_s: 0.05, model_error_percent: { stiffness: -10 } }],
  };
}

run_case("any_arm", async ({ server, page, shot }) => {
  const replies = [];  // bodies of POST /api/v1/simulations
  page.on("response", async (r) => {
    if (!is_preview(r.url()) || r.status() !== 200) return;
    try { replies.push(await r.json()); } catch { /* a dropped reply */ }
  });
  await page.setViewportSize({ width: 1440, height: 900 });
  await page.goto(`${server.url}api/v1/laws`, { waitUntil: "load" });
  await page.evaluate(([key, scenario]) => {
    localStorage.clear();
    localStorage.setItem(key, JSON.stringify({ name: "three-joint", scenario }));
  }, [kSettingsKey, three_joint_scenario()]);
  await open_dashboard(page, server.url, { keep: true });
  await page.waitForFunction(() => document.querySelector('#charts figure[data-chart="e3"]'), null, { timeout: 10000 });

  const shown = await page.$$eval("#charts figure", (figures) => figures.map((f) => f.dataset.chart));
  check(JSON.stringify(shown) === JSON.stringify(["e1", "e2", "e3", "ex", "ey"]), `the charts shown: ${shown}`);
  for (const id of ["e3", "tau3", "d3"]) check(await page.$(`#chart-${id}`), `no chart picker entry for ${id}`);
  const cursor_heads = await page.$$eval("th.cursor-unit", (cells) => cells.map((c) => c.textContent));
  check(cursor_heads.includes("e3 (rad)"), `the strip's cursor columns: ${cursor_heads}`);
  for (const id of ["motor-inertia-3", "move-start-3", "move-goal-3"]) check(await page.$(`#${id}`), `no control #${id}`);
  check(!(await page.$("#motor-inertia-4")), "a fourth motor inertia on a three-joint robot");
  const kp3 = await page.$$eval('[id$="-kp3"]', (inputs) => inputs.length);
  check(kp3 > 0, "no Kp field for joint 3");
  check(await page.$eval("#move-space", (s) => s.disabled), "the Cartesian move is offered on a three-joint arm");
  const goal3 = await page.$eval("#move-goal-3", (input) => Number(input.value));
  check(Math.abs(goal3 - 0.6 * 180 / Math.PI) < 1e-4, `goal q3 shown as ${goal3} deg`);

  // Every e3 sample the server sent is drawn, value for value (linear axes: a log axis cannot draw 0).
  await page.uncheck("#log-scale");
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  // A sampled preview asks for each law in its own request (js/preview.js): the latest reply per law.
  const latest = new Map();
  for (const reply of replies) {
    check(reply.robot?.lengths_m?.length === 3, `a reply's robot: ${JSON.stringify(reply.robot)}`);
    for (const law of reply.laws) latest.set(law.label, law);
  }
  const served = { laws: [...latest.values()] };
  check(served.laws.length === 2, `replies for ${[...latest.keys()]}`);
  const charts = await page.evaluate(() => window.flextune.charts());
  const e3 = charts.find((c) => c.id === "e3");
  check(e3 && e3.series.length === 2, `the e3 chart: ${JSON.stringify(e3?.series)}`);
  served.laws.forEach((law, i) => {
    const sent = law.series.e3_rad;
    const column = e3.series.indexOf(law.label) + 1;
    const drawn = e3.data[column].filter((v) => v !== null);
    check(sent.length > 100 && drawn.length === sent.length, `${law.label}: ${drawn.length} e3 samples drawn, ${sent.length} sent`);
    check(drawn.every((v, k) => v === sent[k]), `${law.label}: the drawn e3 differs from the server's`);
    check(law.status === "ok", `${law.label} ${law.status}`);
  });
  const arms = await page.$$eval("#arms canvas", (canvases) => canvases.length);
  check(arms === 2, `${arms} top views`);
  // The linear analysis linearises the three-joint loop: a Bode joint to choose per joint, 12 states per law.
  await page.waitForFunction(() => document.querySelectorAll("#bode-joint option").length === 3 &&
    /Linearised at rest at q = \([^,]+, [^,]+, [^,]+\)/.test(document.querySelector("#linear-status")?.textContent ?? ""),
  null, { timeout: 20000 });
  // Played over the live protocol at full speed: the frames carry joint 3 too, and the e3 chart fills.
  await page.selectOption("#speed", "max");
  await page.click("#play");
  await page.waitForFunction(() => document.body.dataset.playback === "finished", null, { timeout: 15000 });
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const played = await page.evaluate(() => {
    const chart = window.flextune.charts().find((c) => c.id === "e3");
    return chart ? chart.series.map((key, i) => chart.data[i + 1].filter((v) => v !== null).length) : null;
  });
  check(played && played.length === 2 && played.every((n) => n > 100), `e3 samples drawn after playback: ${played}`);
  await shot("any-arm-1440.png", { fullPage: true });
  await page.setViewportSize({ width: 1024, height: 768 });
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await shot("any-arm-1024.png");

  // The paper's preset: two joints again.
  await page.setViewportSize({ width: 1440, height: 900 });
  await load_preset(page, "paper-table4");
  await wait_preview(page);
  await page.waitForFunction(() => !document.querySelector('#charts figure[data-chart="e3"]'), null, { timeout: 10000 });
  check(!(await page.$("#chart-e3")), "the chart picker still offers e3 on the paper's robot");
  check(!(await page.$("#motor-inertia-3")), "a third motor inertia on the paper's robot");
  check(!(await page.$eval("#move-space", (s) => s.disabled)), "the Cartesian move is disabled on the paper's robot");
  await page.waitForFunction(() => document.querySelectorAll("#bode-joint option").length === 2, null, { timeout: 20000 });

  // And from two joints to three by the shipped preset (presets/three-link-arm.json, robot planar-3r): the strip's
  // rows get their third cursor column at once, so a cursor on a chart meanwhile finds every cell (run_case fails
  // the case on any error in the page).
  await load_preset(page, "three-link-arm");
  await page.waitForFunction(() => document.querySelector('#charts figure[data-chart="e3"]'), null, { timeout: 10000 });
  const e1_box = await page.$eval("#charts figure[data-chart='e1'] .u-over", (o) => {
    const r = o.getBoundingClientRect();
    return { x: r.x + r.width / 2, y: r.y + r.height / 2 };
  });
  await page.mouse.move(e1_box.x, e1_box.y);
  const strip_cells = await page.$$eval("#law-strip tbody tr", (rows) => rows.map((r) => r.querySelectorAll("td.cursor").length));
  check(strip_cells.length === 3 && strip_cells.every((n) => n === 5), `cursor cells (e1..e3, ex, ey) per strip row: ${strip_cells}`);
  await shot("any-arm-preset-1440.png");
  // At 1024 px the strip's eight number columns still show whole values and law labels (style.css, many-joints).
  await page.setViewportSize({ width: 1024, height: 768 });
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const cut = await page.$$eval("#law-strip tbody td.num, #law-strip tbody th", (cells) =>
    cells.filter((c) => c.scrollWidth > c.clientWidth + 1).map((c) => `${c.textContent} (${c.scrollWidth} > ${c.clientWidth} px)`));
  check(cut.length === 0, `strip cells cut at 1024 px: ${cut}`);
  await shot("any-arm-preset-1024.png");
  console.log(`three joints: e3 drawn as sent for ${served.laws.map((l) => `${l.label} (${l.series.e3_rad.length})`).join(", ")}`);
});
