// Moves the rigid law's tr5% down to 0.0143 s (MBC's value) and sees it
// reported unstable (diverged), where at the paper's 0.3846 s it settles.
//
// The paper preset is continuous-time control, where this model's rigid law
// is stable even at 0.0143 s (docs/reproduction.md, configuration C2: F3
// fails); sampled at 10 kHz (configuration C6) the rigid law settles at
// 0.3846 s and diverges at 0.0143 s, as in the paper. So the test first
// switches the timing to sampled with the page's control, then changes tr5%.
import { check, run_case } from "./harness.mjs";
import { law_statuses, open_dashboard, wait_finished } from "./steps.mjs";

async function run_number(page) {
  return Number((await page.textContent("#run-info")).match(/^Run (\d+)/)?.[1]);
}

async function wait_new_run(page, after) {
  await page.waitForFunction((n) => Number(document.querySelector("#run-info").textContent.match(/^Run (\d+)/)?.[1]) > n,
    after, { timeout: 10000 });
}

run_case("rigid_unstable", async ({ server, page, shot }) => {
  await open_dashboard(page, server.url);
  await page.selectOption("#speed", "max");
  let run = await run_number(page);
  await page.selectOption("#timing-mode", "sampled");
  check(await page.$eval("#timing-rate", (i) => i.value) === "10000", "the sampled rate is not the default 10 kHz");
  await wait_new_run(page, run);
  await wait_finished(page, 25000);
  let statuses = await law_statuses(page);
  check(statuses.Rigid === "ok", `sampled, tr5% 0.3846 s: Rigid is ${statuses.Rigid}, not ok`);

  run = await run_number(page);
  await page.selectOption("#law-1-mode", "tr5");
  await wait_new_run(page, run);
  run = await run_number(page);
  await page.fill("#law-1-tr5", "0.0143");
  await wait_new_run(page, run);
  await page.waitForSelector('#metrics tr[data-label="Rigid"][data-status="diverged"]', { timeout: 20000 });
  const derived = await page.textContent("#law-1-derived");
  check(/from tr5%/.test(derived) && /Kp = 122255/.test(derived), `the rigid law's gains: "${derived}"`);
  console.log(`rigid law at tr5 = 0.0143 s: ${derived}`);
  await wait_finished(page, 25000);
  statuses = await law_statuses(page);
  check(statuses.Rigid === "diverged", `Rigid is ${statuses.Rigid}`);
  check(statuses.MBC === "ok", `MBC is ${statuses.MBC}`);
  const cell = await page.textContent('#metrics tr[data-label="Rigid"] td.status');
  check(/unstable/.test(cell), `the status cell says "${cell}"`);
  console.log(`Rigid: ${cell}`);
  const latency = await page.getAttribute("#run-info", "data-latency-ms");
  console.log(`tr5% change to the new run's first frame: ${latency} ms (page clock, debounce included)`);
  await shot("rigid-unstable.png", { fullPage: true });
});
