// A law's input shaper shows its delay and robustness (issue 16, point 2):
// on the input-shaping preset each shaped law's box shows the delay POST
// /api/v1/shapers sent and a chart of V (%) against the frequency error (%)
// for both modes, drawn sample for sample as sent, with the plant's marker;
// a stiffness error moves the marker to the error it implies
// (1 / sqrt(1.1) - 1); a t_r5% change sends no shaper request (nothing the
// shapers depend on changed); None takes the chart off.
import { check, run_case } from "./harness.mjs";
import { commit_value, is_preview, load_preset, open_dashboard, strip_statuses, wait_preview } from "./steps.mjs";

/** Waits until the page shows a report answering `predicate` (of the page's state), at most 15 s. */
async function wait_shown(page, predicate, arg = null) {
  await page.waitForFunction(([source, a]) => {
    const state = window.flextune.shapers();
    return state.result !== null && new Function("state", "a", `return (${source})(state, a);`)(state, a);
  }, [predicate.toString(), arg], { timeout: 15000 });
  return page.evaluate(() => window.flextune.shapers());
}

/** Checks law `law`'s box draws the server's report `sent` (its law and grid) exactly. */
function check_drawn(state, sent, law) {
  const drawn = state.drawn[law.index];
  check(drawn, `law ${law.index} (${law.label}) has no chart`);
  const [xs, ...series] = drawn.data;
  const error = (r) => (r - 1) * 100;
  law.mode_reports.forEach((m, k) => {
    sent.frequency_ratios.forEach((ratio, j) => {
      const at = xs.indexOf(error(ratio));
      check(at >= 0, `${law.label}: the frequency error ${error(ratio)} % is not on the chart's axis`);
      const expected = m.vibration[j] === null ? null : m.vibration[j] * 100;
      check(series[k][at] === expected, `${law.label}, mode ${k + 1} at ${error(ratio)} %: drawn ${series[k][at]}, sent ${expected}`);
    });
    const drawn_curve = series[k].filter((v) => v !== null).length;
    const sent_curve = m.vibration.filter((v) => v !== null).length;
    check(drawn_curve === sent_curve && sent_curve === 101, `${law.label}, mode ${k + 1}: ${drawn_curve} points drawn, ${sent_curve} sent`);
    const markers = series[2 + k].map((v, i) => [xs[i], v]).filter(([, v]) => v !== null);
    check(markers.length === 1 && markers[0][0] === error(m.plant_frequency_ratio) && markers[0][1] === m.plant_vibration * 100,
      `${law.label}, mode ${k + 1}: plant marker ${JSON.stringify(markers)}, sent ratio ${m.plant_frequency_ratio}, V ${m.plant_vibration}`);
  });
}

/** The delay (ms) a law's box prints, and its text. */
async function printed_delay(page, index) {
  const text = await page.textContent(`#law-${index}-shaper-robustness .shaper-delay`);
  return { text, ms: Number(/Delay (-?[\d.e-]+) ms/.exec(text)?.[1]) };
}

run_case("shaper_robustness", async ({ page, server, shot }) => {
  const sent = [];  // replies of POST /api/v1/shapers, in order
  let shaper_requests = 0;
  let simulation_requests = 0;
  page.on("request", (r) => {
    if (r.url().includes("/api/v1/shapers")) shaper_requests += 1;
    if (is_preview(r.url())) simulation_requests += 1;
  });
  page.on("response", async (r) => {
    if (!r.url().includes("/api/v1/shapers") || r.status() !== 200) return;
    try {
      sent.push(await r.json());
    } catch {
      // A reply the page dropped may be gone already.
    }
  });
  await page.setViewportSize({ width: 1440, height: 900 });
  await open_dashboard(page, server.url);
  check(shaper_requests === 0, `the first screen (no shaper) sent ${shaper_requests} shaper requests`);
  await load_preset(page, "input-shaping");  // law 0 unshaped, 1 ZV, 2 ZVD, 3 EI

  let state = await wait_shown(page, (s) => s.result.laws.length === 3 && Object.keys(s.drawn).length === 3);
  let reply = sent.at(-1);
  check(JSON.stringify(reply) === JSON.stringify(state.result), "the page shows another report than the server's last");
  check(await page.isHidden("#law-0-shaper-robustness"), "the unshaped law shows a shaper report");
  for (const law of reply.laws) {
    check(await page.isVisible(`#law-${law.index}-shaper-robustness canvas`), `${law.label}: no chart drawn`);
    const delay = await printed_delay(page, law.index);
    check(Math.abs(delay.ms - law.delay_s * 1e3) <= 5e-4 * law.delay_s * 1e3,
      `${law.label}: prints "${delay.text}", the server sent ${law.delay_s} s`);
    check_drawn(state, reply, law);
  }
  const zv = reply.laws.find((l) => l.type === "zv");
  console.log(`exact model: ${reply.laws.map((l) => `${l.label} ${(l.delay_s * 1e3).toFixed(2)} ms`).join(", ")}; ` +
    `plant ratio ${zv.mode_reports.map((m) => m.plant_frequency_ratio).join(" / ")}`);
  check(zv.mode_reports.every((m) => m.plant_frequency_ratio === 1 && m.plant_vibration < 1e-12),
    `exact model: the ZV plant marker is at ${zv.mode_reports.map((m) => m.plant_frequency_ratio)}`);
  await page.$eval("#law-1-shaper-robustness", (e) => e.scrollIntoView({ block: "center" }));
  await shot("shaper-robustness-1440.png");

  // The shared stiffness error (+10 %): the model's frequencies are sqrt(1.1) times the plant's.
  await commit_value(page, "#error-stiffness", 10);
  await wait_preview(page);
  state = await wait_shown(page, (s) => s.result.laws[0].mode_reports[0].plant_frequency_ratio !== 1 && Object.keys(s.drawn).length === 3);
  reply = sent.at(-1);
  check(JSON.stringify(reply) === JSON.stringify(state.result), "after the stiffness error the page shows another report");
  for (const law of reply.laws) {
    check_drawn(state, reply, law);
    for (const m of law.mode_reports) {
      check(Math.abs(m.plant_frequency_ratio - 1 / Math.sqrt(1.1)) < 1e-9, `${law.label}: plant ratio ${m.plant_frequency_ratio}`);
    }
  }
  const zv_error = reply.laws.find((l) => l.type === "zv").mode_reports[0];
  console.log(`stiffness +10 %: ZV mode 1 plant at ${((zv_error.plant_frequency_ratio - 1) * 100).toFixed(3)} %, V ${(zv_error.plant_vibration * 100).toFixed(2)} %`);
  const modes_text = await page.textContent("#law-1-shaper-robustness .shaper-modes");
  check(/frequency error -4\.65 %/.test(modes_text), `the ZV box says "${modes_text}"`);

  // A t_r5% change: the simulations follow, the shapers are not asked again.
  const before = { shapers: shaper_requests, simulations: simulation_requests };
  await commit_value(page, "#law-2-tr5", 0.2);
  await wait_preview(page);
  check(simulation_requests > before.simulations && shaper_requests === before.shapers,
    `after a t_r5% change: ${simulation_requests - before.simulations} simulation and ${shaper_requests - before.shapers} shaper requests`);
  check(await page.isVisible("#law-2-shaper-robustness canvas"), "the ZVD chart is gone after a t_r5% change");

  await page.setViewportSize({ width: 1024, height: 768 });
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await page.$eval("#law-1-shaper-robustness", (e) => e.scrollIntoView({ block: "center" }));
  await shot("shaper-robustness-1024.png");

  // "Tuned at" shows only with a shaper: on the unshaped law 0, not; on ZV's, yes.
  check(await page.isHidden("#law-0-shaper-pose") && await page.isVisible("#law-1-shaper-pose"),
    "the shaper's Tuned at shows on a law without a shaper, or hides on one with");
  // Scheduled along the move on the ZVD law: the report says so, at the goal pose whose impulses end the move.
  await page.selectOption("#law-2-shaper-pose", "scheduled");
  await wait_preview(page);
  state = await wait_shown(page, (s) => s.result.laws.some((l) => l.index === 2 && l.pose === "scheduled"));
  const scheduled = state.result.laws.find((l) => l.index === 2);
  check(JSON.stringify(scheduled.tuning_pose_rad) === JSON.stringify([3 * Math.PI / 4, -1]),
    `the scheduled ZVD is reported at ${JSON.stringify(scheduled.tuning_pose_rad)}, not at input-shaping's goal`);
  check(await page.$eval("#law-2-shaper-pose", (s) => s.value) === "scheduled", "Tuned at does not show 'along the move'");

  // None on the ZV law, with this run pinned: its chart goes, the others stay, and the reference is named by its shaper.
  await page.click("#pin");
  await page.selectOption("#law-1-shaper", "none");
  await wait_preview(page);
  const labels = Object.keys(await strip_statuses(page));
  check(labels.some((l) => / ZV shaper \(reference\)$/.test(l)), `the pinned ZV law is not named by its shaper: ${labels.join(" | ")}`);
  await page.setViewportSize({ width: 1440, height: 900 });
  await page.$eval("#law-strip", (e) => e.scrollIntoView({ block: "start" }));
  await shot("shaper-pinned-reference-1440.png");
  state = await wait_shown(page, (s) => s.result.laws.length === 2 && Object.keys(s.drawn).length === 2);
  check(await page.isHidden("#law-1-shaper-robustness"), "ZV set to None still shows a report");
  check(await page.isHidden("#law-1-shaper-pose"), "ZV set to None still shows Tuned at");
  check(await page.isVisible("#law-2-shaper-robustness canvas") && await page.isVisible("#law-3-shaper-robustness canvas"),
    "ZVD's or EI's chart went with ZV's");
  check(JSON.stringify(state.result.laws.map((l) => l.index)) === "[2,3]", `reported laws ${state.result.laws.map((l) => l.index)}`);
});
