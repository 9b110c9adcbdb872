// Every sample the server streams is held and drawn (issue 11, point 1):
// at 1x and "as fast as possible", over five playbacks each, the test counts
// per law the samples of the live session's frames as they cross the
// WebSocket (playwright's framereceived), and checks that the page holds
// exactly those (count and time span, per law), that the error charts draw
// that many points of each law, and that the samples CSV has that many rows.
import { readFileSync } from "node:fs";
import { check, run_case } from "./harness.mjs";
import { load_preset, open_dashboard } from "./steps.mjs";

run_case("samples_every", async ({ server, page, shot }) => {
  const seen = { run: null, laws: new Map() };  // what crossed the wire for the current run
  page.on("websocket", (ws) => ws.on("framereceived", ({ payload }) => {
    let m;
    try { m = JSON.parse(payload); } catch { return; }
    if (m.type === "started") {
      seen.run = m.run;
      seen.laws = new Map(m.laws.map((l) => [l.label, { count: 0, first: null, last: null }]));
    } else if (m.type === "frame" && m.run === seen.run) {
      for (const law of m.laws) {
        const t = law.samples?.t_s ?? [];
        const entry = seen.laws.get(law.label);
        if (!entry || t.length === 0) continue;
        entry.count += t.length;
        entry.first ??= t[0];
        entry.last = t[t.length - 1];
      }
    }
  }));
  await open_dashboard(page, server.url);
  await load_preset(page, "paper-table4");  // continuous: the three laws run fast
  // Linear axes: a log axis cannot draw a sample of exactly 0 (MBC's error once settled).
  await page.uncheck("#log-scale");
  for (const speed of ["max", "1"]) {
    await page.selectOption("#speed", speed);
    for (let restart = 0; restart < 5; ++restart) {
      await page.click("#play");
      await page.waitForFunction(() => document.body.dataset.playback === "finished", null, { timeout: speed === "1" ? 15000 : 8000 });
      // The charts redraw at the next animation frame.
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      const held = await page.evaluate(() => window.flextune.accounting());
      const drawn = await page.evaluate(() => {
        const ex = window.flextune.charts().find((c) => c.id === "ex");
        return Object.fromEntries(ex.series.map((key, i) => [key, ex.data[i + 1].filter((v) => v !== null).length]));
      });
      for (const law of held) {
        const sent = seen.laws.get(law.label);
        check(sent && sent.count > 0, `${speed}x run ${restart}: nothing seen for ${law.label}`);
        check(law.received === sent.count && law.held === sent.count,
          `${speed}x run ${restart}, ${law.label}: sent ${sent.count}, received ${law.received}, held ${law.held}`);
        check(law.first_t === sent.first && law.last_t === sent.last,
          `${speed}x run ${restart}, ${law.label}: span sent [${sent.first}, ${sent.last}], held [${law.first_t}, ${law.last_t}]`);
        check(drawn[law.label] === law.held, `${speed}x run ${restart}, ${law.label}: ${drawn[law.label]} drawn of ${law.held}`);
      }
      console.log(`${speed}x run ${restart}: ${held.map((l) => `${l.label} ${l.held} [${l.first_t}, ${l.last_t}]`).join("; ")}`);
    }
  }
  await shot("samples-every-1x.png");

  // The samples CSV has the same rows per law.
  await page.click("details.menu summary >> text=Export");
  const [download] = await Promise.all([page.waitForEvent("download"), page.click("#export-csv")]);
  const csv = readFileSync(await download.path(), "utf8").trim().split("\n");
  const header = csv.find((line) => !line.startsWith("#")).split(",");
  const law_column = header.indexOf("law");
  const rows = csv.filter((line) => !line.startsWith("#")).slice(1);
  const held = await page.evaluate(() => window.flextune.accounting());
  for (const law of held) {
    const count = rows.filter((r) => r.split(",")[law_column] === law.label).length;
    check(count === law.held, `CSV rows of ${law.label}: ${count}, held ${law.held}`);
  }
});
