// The move's profile and the flatness law (issue 16, point 2): choosing the
// septic profile reaches the preview request and the server answers with the
// septic's duration (0.9359 s for the paper's move instead of 0.8204 s); a
// flatness law added from the registry is sent with its default parameter and
// follows the septic move more closely than feedforward + PD, as the table
// shows; a preset saved with the septic move keeps it through a reload.
import { check, run_case } from "./harness.mjs";
import { is_preview, load_preset, open_dashboard, table_text, wait_preview } from "./steps.mjs";

/** Resolves once `condition()` holds, polling every 50 ms for at most `ms`. */
async function until(condition, ms, what) {
  const end = Date.now() + ms;
  while (!condition()) {
    if (Date.now() > end) throw new Error(`waited ${ms} ms for ${what}`);
    await new Promise((r) => setTimeout(r, 50));
  }
}

run_case("move_profile", async ({ server, page, shot }) => {
  const requests = [];  // scenarios of POST /api/v1/simulations
  const replies = [];   // their bodies
  page.on("request", (r) => { if (is_preview(r.url())) requests.push(JSON.parse(r.postData())); });
  page.on("response", async (r) => {
    if (!is_preview(r.url()) || r.status() !== 200) return;
    try { replies.push(await r.json()); } catch { /* a dropped reply */ }
  });
  await page.setViewportSize({ width: 1440, height: 900 });
  await open_dashboard(page, server.url);
  await load_preset(page, "paper-table4");
  check(await page.$eval("#move-profile", (s) => s.value) === "quintic", "the paper's move is not quintic on the page");

  await page.selectOption("#move-profile", "septic");
  await wait_preview(page);
  const sent = requests[requests.length - 1];
  check(sent.move.profile === "septic", `the preview after choosing septic sends move ${JSON.stringify(sent.move)}`);
  // The reply's body is read after the page drew it: wait for it.
  await until(() => replies.some((r) => Math.abs(r.move_duration_s - 0.93589) < 1e-4), 5000,
    `a reply with the septic's 0.9359 s (got ${replies.map((r) => r.move_duration_s)})`);

  await page.selectOption("#law-add-kind", "flatness");
  await page.click("#law-add");
  await wait_preview(page);
  const last = requests[requests.length - 1];
  const flat = last.laws.find((l) => l.law === "flatness");
  check(flat && flat.tr5_s === 0.103 && flat.parameters?.motor_inertia_kg_m2 === 0,
    `the added flatness law: ${JSON.stringify(flat)}`);
  await until(() => replies.some((r) => r.laws.some((l) => l.law === "flatness")), 5000, "a reply with the flatness law");
  const served = replies.filter((r) => r.laws.some((l) => l.law === "flatness")).pop().laws;
  const error_of = (law) => Math.max(law.metrics.max_abs_ex_m, law.metrics.max_abs_ey_m);
  const served_flat = served.find((l) => l.law === "flatness");
  const served_ff = served.find((l) => l.law === "feedforward_pd");
  check(served_flat && served_ff && error_of(served_flat) < error_of(served_ff) / 100,
    `flatness ${served_flat && error_of(served_flat)} m against feedforward + PD ${served_ff && error_of(served_ff)} m`);
  // The table shows the server's numbers for the flatness law.
  const rows = await table_text(page);
  const header = rows[0];
  const row = rows.find((r) => r[0].startsWith(served_flat.label));
  check(row, `no table row for ${served_flat.label}: ${JSON.stringify(rows.map((r) => r[0]))}`);
  const ex_col = header.findIndex((h) => /max \|ex\|/.test(h));
  check(ex_col > 0, `no max |ex| column in ${header}`);
  const shown = Number(row[ex_col]);
  const expected = served_flat.metrics.max_abs_ex_m * 1e3;
  check(Math.abs(shown - expected) <= 0.01 * expected, `the table shows max |ex| ${row[ex_col]}, the server sent ${expected} mm`);

  await page.locator("#scenario-controls fieldset.law").last().scrollIntoViewIfNeeded();
  await shot("move-profile-flatness-1440.png");
  await page.setViewportSize({ width: 1024, height: 768 });
  await page.locator("#move-profile").scrollIntoViewIfNeeded();
  await shot("move-profile-flatness-1024.png");

  // Reload: the edited scenario (kept by the page) still has the septic move.
  await page.reload({ waitUntil: "load" });
  await page.waitForSelector("#connection.online", { timeout: 15000 });
  await wait_preview(page);
  check(await page.$eval("#move-profile", (s) => s.value) === "septic", "the septic profile is lost on reload");
}, 80);
