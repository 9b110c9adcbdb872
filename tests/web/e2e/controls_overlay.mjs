// The controls beyond tr5%: a Cartesian move with its reachability check
// (an unreachable goal is flagged in the page and refused by the server,
// the run going on), the linear view, and the overlays: the finished run
// kept behind the live one, and a saved preset's run from /api/v1/comparisons;
// the run's duration, refused beyond the live limit.
import { check, run_case } from "./harness.mjs";
import { open_dashboard, wait_finished } from "./steps.mjs";

run_case("controls_overlay", async ({ server, page, shot }) => {
  await open_dashboard(page, server.url);
  await page.selectOption("#speed", "max");
  await wait_finished(page, 25000);

  // Joint -> Cartesian: the move is the same, shown in mm.
  await page.selectOption("#move-space", "cartesian");
  const start_x = Number(await page.$eval("#move-start-1", (i) => i.value));
  check(Math.abs(start_x - 275.019) < 1e-3, `start x = ${start_x} mm, want 275.019 (L2 at q = [90, -90] deg)`);
  check(/reachable/.test(await page.textContent("#move-reach")), "no reachability message");
  await page.waitForFunction(() => /^Run [2-9]/.test(document.querySelector("#run-info").textContent), null, { timeout: 10000 });
  await wait_finished(page, 25000);

  // An unreachable goal: flagged here, refused there, the run goes on.
  await page.fill("#move-goal-1", "700");
  await page.waitForSelector("#move-reach.error", { timeout: 5000 });
  check(/must be in \[49\.5, 599\.5\] mm/.test(await page.textContent("#move-reach")), await page.textContent("#move-reach"));
  await page.waitForSelector("#errors:not([hidden])", { timeout: 10000 });
  const error = await page.textContent("#errors");
  check(/move\.goal/.test(error), `the server's error does not name move.goal: ${error}`);
  console.log(`refused update: ${error.replace(/\s+/g, " ").slice(0, 200)}`);
  await shot("unreachable-goal.png", { fullPage: true });
  await page.fill("#move-goal-1", "-170.88");
  await page.waitForSelector("#move-reach:not(.error)", { timeout: 5000 });
  await page.waitForSelector("#errors[hidden]", { state: "attached", timeout: 10000 });
  await wait_finished(page, 25000);

  // Keep the finished run, change the damping error, and see both.
  await page.click("#pin-run");
  // Wait for the next run by its number: the table's unfilled state can be
  // too short to see when the run computes and plays fast.
  const run_before = Number((await page.textContent("#run-info")).match(/^Run (\d+)/)[1]);
  await page.fill("#error-damping", "-10");
  await page.waitForFunction((n) => {
    const m = document.querySelector("#run-info").textContent.match(/^Run (\d+)/);
    return m && Number(m[1]) > n;
  }, run_before, { timeout: 10000 });
  await wait_finished(page, 25000);
  const legend = await page.$$eval("#charts figure:nth-child(3) .u-legend .u-series", (s) => s.map((e) => e.textContent.trim()));
  check(legend.length === 6 && legend.some((l) => /MBC \(run \d+\)/.test(l)), `legend: ${legend.join(", ")}`);
  await page.waitForTimeout(200);
  await shot("overlay-kept-run.png", { clip: { x: 300, y: 100, width: 1100, height: 650 } });

  // A saved preset's run as the overlay.
  await page.selectOption("#overlay-preset", "mbc-damping-error");
  await page.click("#overlay-preset-run");
  await page.waitForFunction(() => /Overlay: mbc-damping-error/.test(document.querySelector("#run-info").textContent), null,
    { timeout: 20000 });
  const legend2 = await page.$$eval("#charts figure:nth-child(3) .u-legend .u-series", (s) => s.map((e) => e.textContent.trim()));
  check(legend2.some((l) => /mbc-damping-error/.test(l)), `legend: ${legend2.join(", ")}`);

  // The linear view: signed errors and the band at +-1 um.
  await page.uncheck("#log-scale");
  const caption = await page.textContent("#charts figure:nth-child(3) figcaption");
  check(!/log/.test(caption), `caption in linear view: ${caption}`);
  await page.waitForTimeout(200);
  await shot("linear-view-overlay.png", { clip: { x: 300, y: 100, width: 1100, height: 650 } });

  // The run's duration: beyond what a live run holds it is refused, naming
  // the field; a shorter one plays.
  await page.fill("#duration", "45");
  await page.waitForSelector("#errors:not([hidden])", { timeout: 10000 });
  const long_error = await page.textContent("#errors");
  check(/duration_s/.test(long_error), `the server's error does not name duration_s: ${long_error}`);
  console.log(`refused duration: ${long_error.replace(/\s+/g, " ").slice(0, 200)}`);
  await page.fill("#duration", "1.5");
  await page.waitForSelector("#errors[hidden]", { state: "attached", timeout: 10000 });
  await page.waitForFunction(() => /simulated for 1\.5 s/.test(document.querySelector("#run-info").textContent), null,
    { timeout: 10000 });
  await wait_finished(page, 25000);
});
