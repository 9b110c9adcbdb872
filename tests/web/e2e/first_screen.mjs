// The first screen tells the paper's story and makes an unstable law
// unmistakable (issue 11, points 2, 6, 7 and 10): the page opens on the
// paper-claim preset (sampled at 10 kHz, configuration C6), where MBC
// settles and rigid computed torque at the same t_r5% diverges; every law's
// status is above the charts, inside the first screen at 1440x900 and
// 1024x768; the diverged law is drawn up to its divergence, its metrics say
// so in words, and its top view shows its last computed pose. Then the
// layout (no sideways scroll, nothing cut off), the keyboard path to the
// main controls, and t_r5% editable on a preset with explicit gains.
import { check, run_case } from "./harness.mjs";
import { box_of, check_no_sideways_scroll, load_preset, open_dashboard, strip_statuses, table_text, unlabelled_controls,
  wait_preview } from "./steps.mjs";

run_case("first_screen", async ({ server, page, shot }) => {
  for (const [width, height] of [[1440, 900], [1024, 768]]) {
    await page.setViewportSize({ width, height });
    await open_dashboard(page, server.url);
    const where = `${width}x${height}`;
    check(await page.$eval("#preset", (s) => s.value) === "paper-claim", "the page does not open on paper-claim");
    const story = await page.textContent("#story");
    check(/Modelling: sampled at 10 kHz/.test(story) && /reproduction\.md/.test(story), `the story line: "${story}"`);
    const statuses = await strip_statuses(page);
    console.log(`${where} strip: ${JSON.stringify(statuses)}`);
    check(statuses.MBC?.state === "settled", `MBC: ${JSON.stringify(statuses.MBC)}`);
    check(statuses.Rigid?.state === "diverged" && /diverged at 0\.9\d* ms/.test(statuses.Rigid.text),
      `Rigid: ${JSON.stringify(statuses.Rigid)}`);
    check(!/CV_|mxstep/.test(statuses.Rigid.text) && statuses.Rigid.text.length > 30,
      `the reason is not in plain words: "${statuses.Rigid.text}"`);
    check(statuses["Rigid, tr5 0.3846 s"]?.state === "settled", `slow rigid: ${JSON.stringify(statuses["Rigid, tr5 0.3846 s"])}`);
    // A diverged law's reason takes the metric columns it has no numbers for; a settled law keeps them.
    const spans = await page.$$eval("#law-strip tbody tr", (rows) => Object.fromEntries(rows.map((r) =>
      [r.dataset.label, [r.querySelector("td.status").colSpan, [...r.querySelectorAll("td.num:not(.cursor)")].filter((c) => !c.hidden).length]])));
    check(spans.Rigid?.[0] === 4 && spans.Rigid?.[1] === 0 && spans.MBC?.[0] === 1 && spans.MBC?.[1] === 3,
      `${where}: status spans and visible metric cells per law: ${JSON.stringify(spans)}`);
    // In the first screen: the story, Play, the strip and the error charts (at 1024x768 their first row).
    const in_view = ["#story", "#play", "#law-strip", '#charts figure[data-chart="e1"]', '#charts figure[data-chart="e2"]'];
    if (width >= 1440) in_view.push('#charts figure[data-chart="ex"]', '#charts figure[data-chart="ey"]');
    for (const selector of in_view) {
      const box = await box_of(page, selector);
      check(box.bottom <= height && box.right <= width, `${where}: ${selector} is outside the first screen: ${JSON.stringify(box)}`);
    }
    await check_no_sideways_scroll(page, where);
    const cut = await page.$$eval("select", (selects) => selects.filter((s) => s.offsetParent && s.scrollWidth > s.clientWidth + 1)
      .map((s) => s.id));
    check(cut.length === 0, `${where}: drop-downs cut off: ${cut.join(", ")}`);
    const clipped = await page.$$eval("#law-strip td.num", (cells) => cells.filter((c) => c.scrollWidth > c.clientWidth)
      .map((c) => c.textContent));
    check(clipped.length === 0, `${where}: the strip cuts off the values ${clipped.join(", ")}`);
    await shot(`first-screen-${where}.png`);
  }

  // The diverged law, in the table, on the charts and in the top view.
  const rows = await table_text(page);
  const rigid = rows.find((r) => r[0] === "Rigid");
  console.log(`table row: ${rigid.join(" | ")}`);
  check(/diverged at 0\.9\d* ms/.test(rigid[1]) && rigid.slice(2, 8).every((c) => c === "–"), `the table's Rigid row: ${rigid}`);
  const trace = await page.evaluate(() => {
    const ex = window.flextune.charts().find((c) => c.id === "ex");
    const i = ex.series.indexOf("Rigid") + 1;
    const t = ex.data[0].filter((_, k) => ex.data[i][k] !== null);
    return { count: t.length, last: t[t.length - 1] };
  });
  const end = Number((await page.textContent('#law-strip tr[data-label="Rigid"] td.status strong')).match(/([\d.]+) ms/)[1]) / 1e3;
  console.log(`Rigid drawn: ${trace.count} samples up to ${trace.last} s; diverged at ${end} s`);
  check(trace.count >= 5 && Math.abs(trace.last - end) < 2e-5, "the diverged law is not drawn up to its divergence");
  const caption = await page.$$eval("#arms figcaption", (c) => c.map((x) => x.textContent));
  const rigid_caption = caption.find((c) => c.startsWith("Rigid:"));
  check(/t = 0\.000[89]/.test(rigid_caption), `the top view of Rigid: "${rigid_caption}"`);
  await page.locator("#details").scrollIntoViewIfNeeded();
  await shot("diverged-details.png");
  await check_divergence_while_playing(page, shot);
  const link = await page.$eval("#story a", (a) => a.href);
  const report = await (await fetch(link)).text();
  check(/configuration/i.test(report) && /C6/.test(report), `the link ${link} does not give the reproduction report`);

  // Keyboard: the first Tab reaches the skip link to t_r5%, the second the one to Play.
  await page.setViewportSize({ width: 1440, height: 900 });
  await page.evaluate(() => window.scrollTo(0, 0));
  const from_top = () => page.evaluate(() => {
    document.body.tabIndex = -1;
    document.body.focus();  // the keyboard's starting point: the top of the page
    document.body.removeAttribute("tabindex");
  });
  await from_top();
  await page.keyboard.press("Tab");
  check(await page.evaluate(() => document.activeElement.getAttribute("href")) === "#law-0-tr5", "Tab 1 is not the skip link");
  await page.keyboard.press("Enter");
  check(await page.evaluate(() => document.activeElement.id) === "law-0-tr5", "the skip link does not focus t_r5%");
  check(await page.evaluate(() => getComputedStyle(document.activeElement).outlineStyle) !== "none", "no focus outline");
  await page.keyboard.press("Shift+Tab");  // the slider of the same law, just before its box
  check(await page.evaluate(() => document.activeElement.id) === "law-0-tr5-slider", "the t_r5% slider is not next to its box");
  await from_top();
  await page.keyboard.press("Tab");
  await page.keyboard.press("Tab");
  check(await page.evaluate(() => document.activeElement.getAttribute("href")) === "#play", "Tab 2 is not the skip link to Play");
  await page.keyboard.press("Enter");
  check(await page.evaluate(() => document.activeElement.id) === "play", "the skip link does not focus Play");
  const missing = await unlabelled_controls(page);
  check(missing.length === 0, `controls without a label: ${missing.join(", ")}`);

  // t_r5% is editable on a preset with explicit gains and switches that law to gains from t_r5%.
  await load_preset(page, "paper-table4");
  const before = await page.textContent("#law-0-derived");
  check(/Gains given/.test(before), `paper-table4's MBC gains: "${before}"`);
  await page.fill("#law-0-tr5", "0.02");
  await page.press("#law-0-tr5", "Enter");
  await page.waitForFunction(() => /Gains from t_r5% \(eq\. 9\): Kp = 6/.test(document.querySelector("#law-0-derived").textContent),
    null, { timeout: 10000 });
  await wait_preview(page);
  console.log(`MBC after t_r5% = 0.02 s: ${await page.textContent("#law-0-derived")}`);
  await shot("tr5-on-explicit-gains.png", { clip: { x: 0, y: 0, width: 1440, height: 900 } });
});

/**
 * While the run plays (0.5x, paused at about 0.3 s): the diverged law is marked and off the value
 * axes at once, not at the run's end, and the strip's "last sample" values are the playing run's.
 */
async function check_divergence_while_playing(page, shot) {
  await page.locator("#play").scrollIntoViewIfNeeded();
  await page.selectOption("#speed", "0.5");
  await page.click("#play");
  await page.waitForFunction(() => (window.flextune.law_samples(0, [])?.t.at(-1) ?? 0) > 0.3, null, { timeout: 15000 });
  await page.click("#play");  // pause
  await page.waitForFunction(() => document.querySelector("#play").textContent.includes("Resume"), null, { timeout: 5000 });
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  check(await page.evaluate(() => document.body.dataset.playback) !== "finished", "the run finished before the check");
  const seen = await page.evaluate(() => {
    const labels = window.flextune.charts().find((c) => c.id === "ex").series;
    const rigid = labels.indexOf("Rigid");
    const mbc = window.flextune.law_samples(labels.indexOf("MBC"), ["ex_m"]);
    const cell = document.querySelectorAll('#law-strip tr[data-label="MBC"] td.cursor')[2];
    const ex = window.flextune.scales().find((c) => c.id === "ex");
    // The laws not diverged hold the axis: MBC and, on paper-claim, the slow rigid law (tenths of a mm).
    const ends = window.flextune.ends();
    const stable_max = Math.max(...labels.flatMap((label, i) => ends[i]?.status === "diverged" ? []
      : window.flextune.law_samples(i, ["ex_m"]).ex_m.filter(Number.isFinite).map(Math.abs)));
    return { end: window.flextune.ends()[rigid], mbc_last_ex_um: mbc.ex_m.at(-1) * 1e6, mbc_t: mbc.t.at(-1), stable_max,
      shown_ex_um: Number(cell.textContent.replace("−", "-")), head: document.querySelector("#cursor-head").textContent, y: ex.y };
  });
  console.log(`while playing: ${JSON.stringify(seen)}`);
  check(seen.end?.status === "diverged" && seen.end.end_time_s < 1e-3, `Rigid is not marked diverged while playing: ${JSON.stringify(seen.end)}`);
  check(/last sample/.test(seen.head) && Math.abs(seen.shown_ex_um - seen.mbc_last_ex_um) <= 5e-3 * Math.abs(seen.mbc_last_ex_um) + 1e-9,
    `the strip shows ex = ${seen.shown_ex_um} um for MBC at the last sample, which is ${seen.mbc_last_ex_um} um at ${seen.mbc_t} s`);
  // A log axis ends at the decade above the largest value shown: at most 10 times it, far below the diverged law's metres.
  check(seen.y[1] <= 10 * seen.stable_max, `the ex axis reaches ${seen.y[1]} m while the stable laws' |ex| is at most ${seen.stable_max} m`);
  await shot("diverged-while-playing.png", { clip: { x: 0, y: 0, width: 1440, height: 900 } });
  await page.click("#play");  // resume, then back to the preview
  await page.waitForFunction(() => document.body.dataset.playback === "finished", null, { timeout: 15000 });
}
