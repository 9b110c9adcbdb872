// The non-DOM parts of the modal and sensitivity views.
import { test } from "node:test";
import assert from "node:assert/strict";
import { angle_grid } from "../../../web/js/modal_view.js";
import { kTable5Defects, minimum_tr5_request } from "../../../web/js/sensitivity_view.js";

test("angle_grid spans from..to by step, bounded in count", () => {
  assert.deepEqual(angle_grid(-180, 180, 90), [-180, -90, 0, 90, 180]);
  assert.deepEqual(angle_grid(0, 1, 0.25), [0, 0.25, 0.5, 0.75, 1]);
  assert.equal(angle_grid(-360, 360, 1).length, 73);
  assert.deepEqual(angle_grid(0, 10, 0), []);
  assert.deepEqual(angle_grid(10, 0, 1), []);
});

test("the Table 5 request searches one value of one parameter for one law", () => {
  const scenario = { robot: "scara-s600" };
  const damping = kTable5Defects.find((d) => d.label === "damping -10 %");
  assert.deepEqual(minimum_tr5_request(scenario, "MBC", damping, [0.005, 1]), {
    scenario, mode: "minimum_tr5", law: "MBC", tr5_min_s: 0.005, tr5_max_s: 1,
    parameter: "model_error_percent.damping", from: -10, to: -10, step: 1,
  });
  const none = minimum_tr5_request(scenario, "MBC", kTable5Defects[0]);
  assert.equal("parameter" in none, false);
});

test("log_splits labels whole decades, at most 7 of them", async () => {
  const { log_splits, chart_values } = await import("../../../web/js/charts.js");
  assert.deepEqual(log_splits(1e-9, 1e-3), [1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3]);
  assert.deepEqual(log_splits(1e-13, 1e-2), [1e-12, 1e-10, 1e-8, 1e-6, 1e-4, 1e-2]);
  assert.deepEqual(log_splits(0, 1), []);
  assert.deepEqual(chart_values([-2e-6, 0, null, 3], true), [2e-6, null, null, 3]);
  assert.deepEqual(chart_values([-2e-6, 0], false), [-2e-6, 0]);
});
