// A robot whose tip leaves the x-y plane (issue 17 point 3): the shipped
// articulated arm under gravity (presets/articulated-3r-gravity.json, links
// from its URDF). Each law's arm view has a top (x, y) and a side (x, z)
// projection; in a preview they draw the joint positions the server sent
// for the cursor's pose (POST /robots/{id}/joint_positions), point for
// point, and in a playback those of the live frames' poses. The paper's
// preset keeps its single top view.
import { check, run_case } from "./harness.mjs";
import { is_preview, load_preset, open_dashboard } from "./steps.mjs";

/** The same lists of points to 1e-12 m (JSON numbers are exact; the page converts none). */
function same_points(drawn, sent) {
  if (!Array.isArray(drawn) || !Array.isArray(sent) || drawn.length !== sent.length) return false;
  return drawn.every((p, k) => p.length === 3 && sent[k].length === 3 &&
    p.every((v, c) => Math.abs(v - sent[k][c]) <= 1e-12));
}

run_case("gravity_arm", async ({ server, page, shot }) => {
  const position_replies = [];  // [request body, reply body] of POST /robots/{id}/joint_positions
  const previews = [];  // bodies of the whole-run previews, POST /simulations
  page.on("response", async (r) => {
    if (is_preview(r.url()) && r.status() === 200) {
      try { previews.push(await r.json()); } catch { /* dropped */ }
      return;
    }
    if (!r.url().includes("/joint_positions") || r.status() !== 200) return;
    try { position_replies.push([JSON.parse(r.request().postData()), await r.json()]); } catch { /* dropped */ }
  });
  const frames = [];  // the live session's frames (its socket opens with the page)
  page.on("websocket", (ws) => ws.on("framereceived", (f) => {
    try {
      const m = JSON.parse(f.payload);
      if (m.type === "frame") frames.push(m);
    } catch { /* not JSON */ }
  }));
  await page.setViewportSize({ width: 1440, height: 900 });
  await open_dashboard(page, server.url);
  const paper_views = await page.$$eval("#arms figure.arm", (figs) => figs.map((f) => f.querySelectorAll("canvas").length));
  check(paper_views.length > 0 && paper_views.every((n) => n === 1), `the paper's preset: one top view per law, not ${paper_views}`);
  check(!(await page.$('#charts figure[data-chart="ez"]')), "an ez chart for the paper's planar arm");
  await load_preset(page, "articulated-3r-gravity");
  await page.waitForFunction(() => window.flextune.arms().every((a) => a.side && a.points?.link), null, { timeout: 10000 });
  // The tip error's z gets its chart, with every ez sample the last preview reply sent.
  await page.waitForFunction(() => document.querySelector('#charts figure[data-chart="ez"]'), null, { timeout: 10000 });
  await page.waitForFunction(() => !document.body.classList.contains("computing"), null, { timeout: 10000 });
  await page.uncheck("#log-scale");  // linear axes: a log axis cannot draw 0
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const ez = (await page.evaluate(() => window.flextune.charts())).find((c) => c.id === "ez");
  const last_preview = previews[previews.length - 1];
  check(last_preview && last_preview.laws.every((law) => Array.isArray(law.series.ez_m)), "no ez_m in the preview reply");
  last_preview.laws.forEach((law) => {
    const column = ez.series.indexOf(law.label) + 1;
    const drawn = column > 0 ? ez.data[column].filter((v) => v !== null) : [];
    const sent = law.series.ez_m;
    check(sent.length > 100 && drawn.length === sent.length && drawn.every((v, k) => v === sent[k]),
      `${law.label}: ${drawn.length} ez samples drawn, ${sent.length} sent, or they differ`);
  });
  await page.check("#log-scale");
  const canvases = await page.$$eval("#arms figure.arm", (figs) => figs.map((f) => f.querySelectorAll("canvas").length));
  check(JSON.stringify(canvases) === "[2,2,2]", `canvases per law view: ${canvases}`);

  // What each view drew is what the server's last reply gave for its law: desired, link, estimate.
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  check(position_replies.length > 0, "no joint positions were asked for");
  const [asked, reply] = position_replies[position_replies.length - 1];
  check(reply.spatial === true && reply.robot === "articulated-3r", `the reply: ${JSON.stringify(reply).slice(0, 200)}`);
  check(asked.q_rad.length === 9 && reply.points_m.length === 9, `poses asked ${asked.q_rad.length}`);
  const drawn = await page.evaluate(() => window.flextune.arms());
  drawn.forEach((view, i) => {
    for (const [k, part] of ["desired", "link", "estimate"].entries()) {
      check(same_points(view.points[part], reply.points_m[3 * i + k]),
        `${view.label} ${part}: drawn ${JSON.stringify(view.points[part])}, sent ${JSON.stringify(reply.points_m[3 * i + k])}`);
    }
    // Four points: the waist, the shoulder 0.3 m up, the elbow and the tool.
    check(view.points.link.length === 4 && Math.abs(view.points.link[1][2] - 0.3) < 1e-12, `${view.label}: ${JSON.stringify(view.points.link)}`);
  });
  // The rigid law's arm sags under gravity: its tool is below the desired one at the end of the run.
  const rigid = drawn.find((v) => v.label === "Rigid");
  check(rigid.points.link[3][2] < rigid.points.desired[3][2], "the rigid law's tool is not below its reference");

  await page.locator("#arms").scrollIntoViewIfNeeded();
  await page.waitForFunction(() => [...document.querySelectorAll("#arms figcaption")].every((c) => c.textContent.includes("t = ")),
    null, { timeout: 5000 });  // drawn once on screen
  check(await page.$eval("#details-title", (h) => h.textContent) === "Top and side views", "the views' heading");
  // At the last sample each caption's |p - pd| is the 3-D tip error the metrics table's final |p - pd| gives.
  const captions = await page.$$eval("#arms figcaption", (cs) => cs.map((c) => c.textContent));
  const finals = await page.$$eval("#metrics tbody tr:not(.reference):not(.difference)", (rows) => rows.map((r) => {
    const heads = [...document.querySelectorAll("#metrics thead th")].map((h) => h.textContent);
    const text = r.children[heads.findIndex((h) => h.startsWith("final"))].textContent.trim();
    return { below: text.startsWith("<"), value: Number(text.replace(/^<\s*/, "").replace(/\*$/, "")) };
  }));
  captions.forEach((caption, i) => {
    const shown = Number(/\|p - pd\| = ([0-9.e+-]+) µm/.exec(caption)?.[1]);
    const final = finals[i];
    // A number below the integration's resolution reads "< bound" once the convergence check is in.
    const ok = final.below ? shown <= final.value : Math.abs(shown - final.value) <= 0.01 * final.value + 0.01;
    check(Number.isFinite(final.value) && ok, `caption "${caption}" against final ${JSON.stringify(final)} µm`);
  });
  await shot("gravity-arm-1440.png", { fullPage: false });

  // A playback draws the live frames' poses, which carry the server's points.
  await page.click("#play");
  await page.waitForFunction(() => document.body.dataset.playback === "finished", null, { timeout: 20000 });
  check(frames.length > 0, "no live frames seen");
  // The views drew the last frame's poses, the server's points.
  const played = await page.evaluate(() => window.flextune.arms());
  const last = frames[frames.length - 1];
  for (const law of last.laws) {
    check(law.pose && law.pose.points_m && law.pose.points_m.link.length === 4 && law.pose.tip_m.length === 3,
      `${law.label}'s frame pose: ${JSON.stringify(law.pose).slice(0, 300)}`);
    check("ez_m" in law.samples && "z_m" in law.samples, `${law.label}'s frame samples: ${Object.keys(law.samples)}`);
    const view = played.find((v) => v.label === law.label);
    check(view && view.t_s === law.pose.t_s && same_points(view.points.link, law.pose.points_m.link),
      `${law.label}: drawn ${JSON.stringify(view)}, last frame's pose at ${law.pose.t_s}`);
  }

  await page.setViewportSize({ width: 1024, height: 768 });
  await page.locator("#arms").scrollIntoViewIfNeeded();
  await new Promise((r) => setTimeout(r, 300));
  await shot("gravity-arm-1024.png", { fullPage: false });
});
