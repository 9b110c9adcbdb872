// Steps on the dashboard shared by the browser tests. Every wait is bounded.
import { check } from "./harness.mjs";

export const kLawColors = ["#0072b2", "#d55e00", "#009e73"];  // web/js/law_colors.js, laws 0..2

/** Opens the page and waits until the live session is connected and a run started. */
export async function open_dashboard(page, url) {
  await page.goto(url, { waitUntil: "load", timeout: 15000 });
  await page.waitForSelector("#connection.online", { timeout: 15000 });
  await page.waitForSelector("#metrics tbody tr", { timeout: 15000 });
}

/** Waits until the metrics table is filled (the run's `finished`), at most `timeout_ms`. */
export async function wait_finished(page, timeout_ms = 20000) {
  await page.waitForSelector('#metrics[data-filled="true"]', { timeout: timeout_ms });
}

/** Per law, the status of its row in the metrics table. */
export async function law_statuses(page) {
  return page.$$eval("#metrics tbody tr", (rows) => Object.fromEntries(rows.map((r) => [r.dataset.label, r.dataset.status])));
}

/** The metrics table as text rows (header first). */
export async function table_text(page) {
  return page.$$eval("#metrics tr", (rows) => rows.map((r) => [...r.cells].map((c) => c.textContent.trim())));
}

/**
 * How many pixels of each law's colour the chart canvases hold (a drawn
 * series), counted in the page from the canvases' pixels.
 */
export async function series_pixels(page) {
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
  }, kLawColors);
}

/** Checks that three series are drawn: every law's colour on the charts. */
export async function check_three_series(page) {
  const drawn = await page.getAttribute("#charts", "data-drawn-series");
  check(drawn === "3", `the charts have samples of ${drawn} laws, not 3`);
  // The charts redraw at the next animation frame.
  await page.waitForTimeout(200);
  const pixels = await series_pixels(page);
  check(pixels.every((n) => n > 50), `pixels of the laws' colours on the charts: ${pixels.join(", ")} (want > 50 each)`);
  return pixels;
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
