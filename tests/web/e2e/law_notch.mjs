// A law's notch filter on the page (issue 16, point 2): turned on, it starts
// at the robot's two modes at the start pose as GET /api/v1/modal gives
// them, reaches the preview request and changes the law's chart; a depth
// reaches the request; a value outside the format's limits is refused by the
// field itself, and one only the server refuses (a centre above half the
// control rate) shows the server's error naming the field; a saved preset
// keeps the notch and a reload brings it back; turning it off takes it out
// of the request.
import { check, run_case } from "./harness.mjs";
import { commit_value, is_preview, load_preset, open_dashboard, wait_preview } from "./steps.mjs";

/** Waits (at most 15 s) until the last preview request satisfies `test`; returns that request. */
async function request_where(page, requests, test) {
  const deadline = Date.now() + 15000;
  while (Date.now() < deadline) {
    const last = requests.at(-1);
    if (last && test(last)) return last;
    await page.waitForTimeout(50);
  }
  return null;
}

/** A notch as text with its keys in one order (the server writes them sorted). */
function notch_text(notch) {
  return notch ? JSON.stringify([notch.frequency_Hz, notch.depth_dB, notch.width]) : "none";
}

/** Law 2's (Feedforward) x error as drawn (m). */
async function feedforward_error(page) {
  return (await page.evaluate(() => window.flextune.law_samples(2, ["ex_m"]))).ex_m;
}

run_case("law_notch", async ({ server, page, shot }) => {
  const requests = [];
  page.on("request", (r) => { if (is_preview(r.url())) requests.push(JSON.parse(r.postData())); });
  await page.setViewportSize({ width: 1440, height: 900 });
  await open_dashboard(page, server.url);
  await load_preset(page, "paper-table4");  // continuous timing, the paper's move from q2 = -90 deg
  check(!(await page.isChecked("#law-2-notch")) && await page.isHidden("#law-2-notch-f1"), "paper-table4's Feedforward has a notch");
  const tooltip = await page.$eval('label[for="law-2-notch"]', (l) => l.title);
  check(/biquad/.test(tooltip) && /10\^\(D\/20\)/.test(tooltip), `the notch's tooltip: ${tooltip}`);
  const plain = await feedforward_error(page);

  // On: the centres are the modes at the start pose, the server's own answer.
  const modal = await (await fetch(`${server.url}api/v1/modal?q2=-90&robot=scara-s600`)).json();
  const expected = modal.frequencies_Hz.map((f) => Number(f.toPrecision(4)));
  await page.check("#law-2-notch");
  let sent = await request_where(page, requests, (r) => r.laws[2].notch);
  check(sent && notch_text(sent.laws[2].notch) === notch_text({ frequency_Hz: expected, depth_dB: -20, width: 0.5 }),
    `the notch sent: ${JSON.stringify(sent?.laws[2].notch)}, the modes at q2 = -90 deg: ${modal.frequencies_Hz}`);
  check(!requests.at(-1).laws[0].notch && !requests.at(-1).laws[1].notch, "the other laws got a notch");
  await wait_preview(page);
  const hint = await page.$eval("#law-2-notch-f2", (i) => document.getElementById(i.getAttribute("aria-describedby")).textContent);
  check(/q2 = -90°/.test(hint) && hint.includes(String(expected[0])), `the centres' hint: ${hint}`);
  const notched = await feedforward_error(page);
  const changed = notched.length === plain.length && notched.some((v, k) => Math.abs(v - plain[k]) > 1e-6);
  check(changed, `the Feedforward error did not change with the notch (${plain.length} and ${notched.length} samples)`);
  const peak = (xs) => Math.max(...xs.map(Math.abs));
  console.log(`Feedforward max |ex|: ${(peak(plain) * 1e3).toFixed(4)} mm without the notch, ${(peak(notched) * 1e3).toFixed(4)} mm with it`);

  // A depth reaches the request; the field refuses the open end 0 dB itself and sends nothing.
  await commit_value(page, "#law-2-notch-depth", -40);
  sent = await request_where(page, requests, (r) => r.laws[2].notch?.depth_dB === -40);
  check(sent !== null, `depth -40 dB: sent ${JSON.stringify(requests.at(-1).laws[2].notch)}`);
  await wait_preview(page);
  const count = requests.length;
  await commit_value(page, "#law-2-notch-depth", 0);
  const refused = await page.$eval("#law-2-notch-depth", (i) => document.getElementById(i.getAttribute("aria-describedby")).textContent);
  check(/must be in \[-60, 0\)/.test(refused) && await page.$eval("#law-2-notch-depth", (i) => i.getAttribute("aria-invalid")) === "true",
    `0 dB in the depth box: "${refused}"`);
  await page.waitForTimeout(300);
  check(requests.length === count, "a refused depth was sent");
  await page.press("#law-2-notch-depth", "Escape");
  check(await page.$eval("#law-2-notch-depth", (i) => i.value === "-40" && i.getAttribute("aria-invalid") === "false" &&
    !i.closest(".slider-field").classList.contains("invalid")), "Escape did not bring back -40 dB as a valid value");
  await shot("law-notch-1440.png");

  // Only the server knows the half-rate rule: sampled at 10 kHz, a centre of 6000 Hz is its error, naming the field.
  await page.selectOption("#timing-mode", "sampled");
  await wait_preview(page);
  await commit_value(page, "#law-2-notch-f1", 6000);
  await page.waitForSelector("#errors:not([hidden])", { timeout: 15000 });
  const error = await page.textContent("#errors");
  check(/laws\[2\]\.notch\.frequency_Hz\[0\] = 6000/.test(error) && /5000 Hz/.test(error), `the server's error: ${error}`);
  await shot("law-notch-error.png");
  await commit_value(page, "#law-2-notch-f1", expected[0]);
  await page.waitForSelector("#errors", { state: "hidden", timeout: 15000 });
  await page.selectOption("#timing-mode", "continuous");
  await wait_preview(page);

  // A saved preset keeps the notch; after a reload it comes back on, with its values.
  await page.click("details.save-preset summary");
  await page.fill("#preset-name", "e2e-notch");
  await page.click("#preset-save");
  await page.waitForFunction(() => document.querySelector("#preset-status").textContent === "Saved e2e-notch.", null, { timeout: 10000 });
  const stored = await (await fetch(`${server.url}api/v1/presets/e2e-notch`)).json();
  check(notch_text(stored.laws[2].notch) === notch_text({ frequency_Hz: expected, depth_dB: -40, width: 0.5 }),
    `the stored preset's notch: ${JSON.stringify(stored.laws[2].notch)}`);
  await open_dashboard(page, server.url);
  await load_preset(page, "e2e-notch");
  check(await page.isChecked("#law-2-notch") && await page.isVisible("#law-2-notch-f1"), "the saved preset's notch is off");
  const shown = await page.$$eval(["#law-2-notch-f1", "#law-2-notch-f2", "#law-2-notch-depth", "#law-2-notch-width"].join(","),
    (inputs) => inputs.map((i) => Number(i.value)));
  check(JSON.stringify(shown) === JSON.stringify([...expected, -40, 0.5]), `the saved preset's notch shows ${shown}`);
  check(notch_text(requests.at(-1).laws[2].notch) === notch_text(stored.laws[2].notch),
    `the loaded preset's request carries the notch ${notch_text(requests.at(-1).laws[2].notch)}`);
  await page.setViewportSize({ width: 1024, height: 768 });
  await page.$eval("#law-2-notch", (e) => e.scrollIntoView({ block: "center" }));
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await shot("law-notch-1024.png");

  // Off: the request has no notch, and the chart is the plain law's again.
  await page.uncheck("#law-2-notch");
  sent = await request_where(page, requests, (r) => r.laws[2].law === "feedforward_pd" && !("notch" in r.laws[2]));
  check(sent !== null, `turned off, sent ${JSON.stringify(requests.at(-1).laws[2])}`);
  await wait_preview(page);
  const again = await feedforward_error(page);
  check(again.length === plain.length && again.every((v, k) => Math.abs(v - plain[k]) < 1e-12), "off is not the plain law again");
}, 60);
