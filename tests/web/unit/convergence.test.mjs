// The page's convergence marks (converged_number.js) and the check's runner
// (convergence_check.js): noise reads "< bound", an unconverged number ends
// in "*", an unchecked one reads as before; the runner waits for the
// settings to rest and for idle, sends one check at a time, aborts a check
// that newer settings overtake, drops stale replies and retries a 429.
import { test } from "node:test";
import assert from "node:assert/strict";
import { check_of, checked_metric, convergence_summary } from "../../../web/js/converged_number.js";
import { ConvergenceCheck } from "../../../web/js/convergence_check.js";
import { kMetricColumns, metric_cell, metric_text } from "../../../web/js/metrics_table.js";

const metric = (name, verdict, value, tightened, bound = 0) =>
  ({ name, verdict, value, tightened, change: Math.abs(value - tightened), bound });

/** As the server writes it for MBC on paper-table4-sampled (values from flextune simulate --json). */
function checked_law() {
  return {
    label: "MBC", status: "ok",
    metrics: { max_abs_ex_m: 7.343e-10, max_abs_ey_m: 2.05e-4, final_tip_error_m: 7.082e-6, time_to_goal_precision_s: null,
      mean_tip_error_m: 1e-6, std_tip_error_m: 1e-6 },
    convergence: { converged: false, status_agrees: true, metrics: [
      metric("max_abs_ex_m", "below_resolution", 7.343e-10, 1.306e-10, 2e-9),
      metric("max_abs_ey_m", "converged", 2.05e-4, 2.051e-4),
      metric("final_tip_error_m", "not_converged", 7.082e-6, 3.077e-6),
      { name: "time_to_goal_precision_s", verdict: "not_converged", value: null, tightened: 0.9, change: null, bound: 0 },
    ] },
  };
}

test("noise reads as its bound, an unconverged number keeps its digits with a star", () => {
  const law = checked_law();
  const ex = checked_metric(law, "max_abs_ex_m", law.metrics.max_abs_ex_m, { scale: 1e3, unit: "mm" });
  assert.equal(ex.text, "< 2e-6");
  assert.equal(ex.verdict, "below_resolution");
  assert.match(ex.title, /Integration noise no larger than 2e-6 mm/);
  const final = checked_metric(law, "final_tip_error_m", law.metrics.final_tip_error_m, { scale: 1e6, unit: "µm" });
  assert.equal(final.text, "7.08*");
  assert.match(final.title, /7\.08 µm as run, 3\.08 µm at ten times tighter/);
  const ey = checked_metric(law, "max_abs_ey_m", law.metrics.max_abs_ey_m, { scale: 1e3, unit: "mm" });
  assert.equal(ey.text, "0.205");
  assert.equal(ey.verdict, "converged");
});

test("an unchecked law reads as before", () => {
  const law = { ...checked_law(), convergence: undefined };
  assert.equal(check_of(law, "max_abs_ex_m"), null);
  const ex = checked_metric(law, "max_abs_ex_m", law.metrics.max_abs_ex_m, { scale: 1e3 });
  assert.deepEqual(ex, { text: "7.34e-7", verdict: "unchecked", title: "" });
  const time = kMetricColumns.find((c) => c.name === "time to 1 µm");
  assert.equal(metric_text(law, time), "never");
});

test("the metrics table marks the same way, and never* for a time only the tighter run reached", () => {
  const law = checked_law();
  const column = (name) => kMetricColumns.find((c) => c.name === name);
  assert.equal(metric_text(law, column("max |ex|")), "< 2e-6");
  assert.equal(metric_text(law, column("final |p − pd|")), "7.082*");
  assert.equal(metric_text(law, column("time to 1 µm")), "never*");
  assert.equal(metric_cell(law, column("max |ey|")).verdict, "converged");
  assert.equal(metric_text({ ...law, status: "diverged" }, column("max |ex|")), "–");
});

test("the summary names the laws that did not converge", () => {
  const ok = { label: "Rigid", convergence: { converged: true, status_agrees: true, metrics: [metric("max_abs_ex_m", "converged", 1, 1)] } };
  assert.equal(convergence_summary([{ label: "MBC" }, { label: "Rigid" }]), null);
  assert.equal(convergence_summary([ok]), "Checked at 10× tighter integration: every number holds.");
  assert.equal(convergence_summary([checked_law(), ok]),
    "Checked at 10× tighter integration: MBC not converged (*); < x is integration noise.");
  // A diverged law's metrics are not shown: they do not count, a status the tighter run does not share does.
  const diverged = { label: "Rigid", status: "diverged",
    convergence: { converged: false, status_agrees: true, metrics: [metric("max_abs_ex_m", "not_converged", 1, 2)] } };
  assert.equal(convergence_summary([diverged]), "Checked at 10× tighter integration: every number holds.");
  assert.equal(convergence_summary([{ ...diverged, convergence: { ...diverged.convergence, status_agrees: false } }]),
    "Checked at 10× tighter integration: Rigid not converged (*).");
});

/** Timers run by hand. */
function manual_timers() {
  let next = 1;
  const pending = new Map();
  return {
    set: (fn, ms) => { pending.set(next, { fn, ms }); return next++; },
    clear: (id) => pending.delete(id),
    run: () => { const all = [...pending.values()]; pending.clear(); for (const { fn } of all) fn(); },
    count: () => pending.size,
  };
}

function deferred() {
  let resolve, reject;
  const promise = new Promise((a, b) => { resolve = a; reject = b; });
  return { promise, resolve, reject };
}

test("the check waits for rest and idle, and newer settings abort the one out", async () => {
  const timers = manual_timers();
  const calls = [];
  let idle = false;
  const checked = [];
  const runner = new ConvergenceCheck((scenario, signal) => {
    const d = deferred();
    calls.push({ scenario, signal, d });
    return d.promise;
  }, { on_checked: (laws, scenario) => checked.push({ laws, scenario }) }, { rest_ms: 500, idle: () => idle, timers });
  const a = { name: "a" }, b = { name: "b" };
  runner.request(a);
  timers.run();  // rested, but a preview is out
  assert.equal(calls.length, 0);
  assert.equal(timers.count(), 1, "armed again");
  idle = true;
  timers.run();
  assert.equal(calls.length, 1);
  assert.equal(calls[0].scenario, a);
  runner.request(b);  // the page shows newer settings
  assert.equal(calls[0].signal.aborted, true);
  calls[0].d.resolve({ laws: [{ label: "x" }] });
  await Promise.resolve();
  assert.equal(checked.length, 0, "a reply to older settings is dropped");
  timers.run();
  assert.equal(calls.length, 2);
  calls[1].d.resolve({ laws: [{ label: "MBC" }] });
  await new Promise((r) => setTimeout(r, 0));
  assert.deepEqual(checked, [{ laws: [{ label: "MBC" }], scenario: b }]);
  timers.run();
  assert.equal(calls.length, 2, "checked once");
  assert.equal(runner.sent(), 2);
});

test("a busy server (429) is asked again once things rest; cancel() stops it", async () => {
  const timers = manual_timers();
  const calls = [];
  const runner = new ConvergenceCheck(() => {
    const d = deferred();
    calls.push(d);
    return d.promise;
  }, { on_checked: () => {}, on_error: () => assert.fail("no error expected") }, { timers });
  runner.request({});
  timers.run();
  calls[0].reject(Object.assign(new Error("busy"), { status: 429 }));
  await new Promise((r) => setTimeout(r, 0));
  assert.equal(timers.count(), 1);
  timers.run();
  assert.equal(calls.length, 2);
  runner.cancel();
  timers.run();
  assert.equal(calls.length, 2);
});
