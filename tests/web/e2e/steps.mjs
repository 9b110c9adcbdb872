// Steps on the dashboard shared by the browser tests. Every wait is bounded.
import { check } from "./harness.mjs";

export const kLawColors = ["#0072b2", "#d55e00", "#009e73", "#cc79a7"];  // web/js/law_colors.js, laws 0..3

/**
 * A request of the whole-run preview: POST /api/v1/simulations, not the
 * convergence check the page sends once the settings rest (?check_convergence=true).
 */
export function is_preview(url) {
  return url.includes("/api/v1/simulations") && !url.includes("check_convergence");
}

/** Opens the page (fresh settings unless `keep`) and waits for the first whole-run preview to be drawn. */
export async function open_dashboard(page, url, { keep = false } = {}) {
  if (!keep) {
    // Cleared on a page of the same origin that runs no script: the dashboard itself saves its
    // settings once started, which could land after a clear made on it and survive the reload.
    await page.goto(`${url}api/v1/laws`, { waitUntil: "load", timeout: 15000 });
    await page.evaluate(() => localStorage.clear());
  }
  await page.goto(url, { waitUntil: "load", timeout: 15000 });
  await page.waitForSelector("#connection.online", { timeout: 15000 });
  await wait_preview(page);
}

/** Waits until a preview is drawn and nothing is being computed (at most `timeout_ms`). */
export async function wait_preview(page, timeout_ms = 20000) {
  await page.waitForFunction(() => document.querySelector("#metrics")?.dataset.filled === "true" &&
    !document.body.classList.contains("computing"), null, { timeout: timeout_ms });
}

/** Loads a preset with the picker and waits for its preview. */
export async function load_preset(page, name) {
  await page.selectOption("#preset", name);
  await page.click("#preset-start");
  await page.waitForFunction((n) => document.querySelector("#preset-status").textContent === `Loaded ${n}.`, name,
    { timeout: 10000 });
  await wait_preview(page);
}

/** Types `value` in a number box and presses Enter (the box commits then). */
export async function commit_value(page, selector, value) {
  await page.fill(selector, String(value));
  await page.press(selector, "Enter");
}

/** Per law (label): {status, state, text} of its row in the strip above the charts. */
export async function strip_statuses(page) {
  return page.$$eval("#law-strip tbody tr", (rows) => Object.fromEntries(rows.map((r) => [r.dataset.label,
    { status: r.dataset.status, state: r.dataset.state, text: r.querySelector("td.status").textContent.trim() }])));
}

/** Per law, the status of its row in the metrics table. */
export async function law_statuses(page) {
  return page.$$eval("#metrics tbody tr:not(.reference):not(.difference)",
    (rows) => Object.fromEntries(rows.map((r) => [r.dataset.label, r.dataset.status])));
}

/** The metrics table as text rows (header first). */
export async function table_text(page) {
  return page.$$eval("#metrics tr", (rows) => rows.map((r) => [...r.cells].map((c) => c.textContent.trim())));
}

/**
 * How many pixels of each law's colour the chart canvases hold (a drawn
 * series), counted in the page from the canvases' pixels.
 */
export async function series_pixels(page, count = 3) {
  return page.evaluate((colors) => {
    const rgb = colors.map((hex) => [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16)));
    const counts = colors.map(() => 0);
    for (const canvas of document.querySelectorAll("#charts canvas")) {
      const { data } = canvas.getContext("2d").getImageData(0, 0, canvas.width, canvas.height);
      for (let p = 0; p < data.length; p += 4) {
        if (data[p + 3] < 200) continue;
        rgb.forEach((c, k) => {
          if (Math.abs(data[p] - c[0]) < 30 && Math.abs(data[p + 1] - c[1]) < 30 && Math.abs(data[p + 2] - c[2]) < 30) counts[k] += 1;
        });
      }
    }
    return counts;
  }, kLawColors.slice(0, count));
}

/** Every control has a label: <label for>, aria-label(ledby) or its own text. */
export async function unlabelled_controls(page) {
  return page.$$eval("input, select, button, textarea", (nodes) => nodes.filter((n) => {
    if (n.type === "hidden") return false;
    if (n.getAttribute("aria-label") || n.getAttribute("aria-labelledby")) return false;
    if (n.labels && n.labels.length) return false;
    if (n.tagName === "BUTTON" && n.textContent.trim()) return false;
    return true;
  }).map((n) => n.id || n.outerHTML.slice(0, 60)));
}

/** Checks that nothing scrolls sideways and that no element sticks out of the page's width. */
export async function check_no_sideways_scroll(page, where) {
  const { scroll, inner, wide } = await page.evaluate(() => {
    const inner = window.innerWidth;
    const wide = [...document.querySelectorAll("body *")].filter((e) => {
      const r = e.getBoundingClientRect();
      if (r.width === 0 || r.height === 0) return false;
      // Inside a scrolling box (the sidebar, a wide table's wrapper) is that box's business.
      for (let p = e.parentElement; p; p = p.parentElement) {
        const s = getComputedStyle(p);
        if (/(auto|scroll|hidden)/.test(s.overflowX)) return false;
      }
      return r.right > inner + 1;
    }).map((e) => e.id || e.className || e.tagName).slice(0, 5);
    return { scroll: document.documentElement.scrollWidth, inner, wide };
  });
  check(scroll <= inner && wide.length === 0, `${where}: the page is ${scroll} px wide in a ${inner} px window; sticking out: ${wide.join(", ")}`);
}

/** The bounding box of a selector, or null. */
export async function box_of(page, selector) {
  return page.$eval(selector, (e) => {
    const r = e.getBoundingClientRect();
    return { x: r.x, y: r.y, width: r.width, height: r.height, bottom: r.bottom, right: r.right };
  });
}
