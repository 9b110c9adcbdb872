// What every browser test needs: a real `flextune serve` on a free port of
// 127.0.0.1 with a fresh data folder, Debian's chromium driven by
// playwright-core with a fresh profile, bounded waits and cleanup.
import { spawn } from "node:child_process";
import { mkdtempSync, mkdirSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import path from "node:path";
import { chromium } from "playwright-core";

export const kChromium = "/usr/bin/chromium";

/** --flextune PATH --web-dir DIR --screenshots DIR --case NAME */
export function parse_args(argv) {
  const args = {};
  for (let i = 0; i < argv.length; i += 2) {
    if (!argv[i].startsWith("--") || argv[i + 1] === undefined) throw new Error(`bad argument ${argv[i]}`);
    args[argv[i].slice(2).replace(/-/g, "_")] = argv[i + 1];
  }
  for (const key of ["flextune", "web_dir", "screenshots"]) {
    if (!args[key]) throw new Error(`--${key.replace(/_/g, "-")} is required`);
  }
  return args;
}

/**
 * Starts `flextune serve` and resolves with {url, port, process, stop()}
 * once it printed "FlexTune serving http://HOST:PORT/" (at most 15 s).
 */
export function start_server({ flextune, web_dir, data_dir, port = 0 }) {
  return new Promise((resolve, reject) => {
    const child = spawn(flextune, ["serve", "--host", "127.0.0.1", "--port", String(port), "--data-dir", data_dir,
      "--web-dir", web_dir, "--threads", "2", "--quiet"], { stdio: ["ignore", "pipe", "pipe"] });
    let out = "";
    let err = "";
    const timer = setTimeout(() => {
      child.kill("SIGKILL");
      reject(new Error(`flextune serve printed no address within 15 s; stderr: ${err}`));
    }, 15000);
    child.stderr.on("data", (d) => { err = (err + d).slice(-4000); });
    child.stdout.on("data", (d) => {
      out += d;
      const match = out.match(/FlexTune serving (http:\/\/127\.0\.0\.1:(\d+)\/)/);
      if (match) {
        clearTimeout(timer);
        const stop = () => new Promise((done) => {
          if (child.exitCode !== null || child.signalCode !== null) return done();
          const kill = setTimeout(() => child.kill("SIGKILL"), 5000);
          child.once("exit", () => { clearTimeout(kill); done(); });
          child.kill("SIGTERM");
        });
        resolve({ url: match[1], port: Number(match[2]), process: child, stop, stderr: () => err });
      }
    });
    child.once("exit", (code, signal) => {
      clearTimeout(timer);
      reject(new Error(`flextune serve exited (${code ?? signal}) before serving; stderr: ${err}`));
    });
  });
}

/**
 * Launches chromium headless with a fresh profile folder and returns its
 * browser context. (playwright-core refuses --user-data-dir in `args`; a
 * persistent context is how it takes a profile folder.)
 */
export async function launch_browser(work_dir) {
  const profile_dir = path.join(work_dir, "profile");
  mkdirSync(profile_dir, { recursive: true });
  return chromium.launchPersistentContext(profile_dir, {
    executablePath: kChromium,
    headless: true,
    timeout: 30000,
    viewport: { width: 1400, height: 1000 },
    acceptDownloads: true,
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
      "--disable-background-networking", "--disable-component-update", "--disable-sync"],
  });
}

/**
 * Runs `body({server, page, context, shot, args, work_dir})` with a server
 * and a page, then cleans up. Exits the process with 0 or 1; the whole case
 * is bounded by `limit_s`.
 */
export async function run_case(name, body, limit_s = 55) {
  const args = parse_args(process.argv.slice(2));
  const work_dir = mkdtempSync(path.join(tmpdir(), `flextune-web-${name}-`));
  const data_dir = path.join(work_dir, "data");
  mkdirSync(data_dir);
  mkdirSync(args.screenshots, { recursive: true });
  const guard = setTimeout(() => {
    console.error(`${name}: over ${limit_s} s, giving up`);
    process.exit(1);
  }, limit_s * 1000);
  let server = null;
  let browser = null;
  let failed = false;
  const page_errors = [];
  try {
    server = await start_server({ flextune: args.flextune, web_dir: args.web_dir, data_dir });
    const context = await launch_browser(work_dir);
    browser = context;
    context.setDefaultTimeout(20000);
    const page = context.pages()[0] ?? await context.newPage();
    page.on("pageerror", (error) => page_errors.push(String(error)));
    page.on("console", (message) => { if (message.type() === "error") page_errors.push(message.text()); });
    const shot = async (file, options = {}) => {
      const target = path.join(args.screenshots, file);
      await page.screenshot({ path: target, ...options });
      console.log(`screenshot: ${target}`);
    };
    await body({ server, page, context, shot, args, work_dir, data_dir, page_errors,
      restart_server: async (port) => {
        server = await start_server({ flextune: args.flextune, web_dir: args.web_dir, data_dir, port });
        return server;
      } });
    const unexpected = page_errors.filter((e) => !/WebSocket|ERR_CONNECTION_REFUSED|Failed to load resource/.test(e));
    if (unexpected.length) throw new Error(`errors in the page: ${unexpected.join("; ")}`);
    console.log(`${name}: ok`);
  } catch (error) {
    failed = true;
    console.error(`${name}: FAILED: ${error.stack ?? error}`);
    if (page_errors.length) console.error(`page errors: ${page_errors.join("; ")}`);
    if (server) console.error(`server stderr (tail): ${server.stderr().slice(-1500)}`);
  } finally {
    if (browser) await browser.close().catch(() => {});
    if (server) await server.stop();
    clearTimeout(guard);
    rmSync(work_dir, { recursive: true, force: true });
  }
  process.exit(failed ? 1 : 0);
}

export function check(condition, message) {
  if (!condition) throw new Error(message);
}
