// Number formatting of the dashboard (web/js/format.js).
import { test } from "node:test";
import assert from "node:assert/strict";
import { format_number, format_pair, format_time_s, format_um, input_text } from "../../../web/js/format.js";

test("format_number keeps 4 significant digits and drops trailing zeros", () => {
  assert.equal(format_number(0.8204125417694254), "0.8204");
  assert.equal(format_number(1.5), "1.5");
  assert.equal(format_number(122500), "122500");
  assert.equal(format_number(123456), "123500");
  assert.equal(format_number(1.5e6), "1.5e6");
  assert.equal(format_number(0), "0");
  assert.equal(format_number(-0.0143), "-0.0143");
});

test("format_number uses exponents below 1e-3 and shows a dash for missing or non-finite values", () => {
  assert.equal(format_number(2.6217716608822883e-9), "2.622e-9");
  assert.equal(format_number(1e-6), "1e-6");
  assert.equal(format_number(null), "–");
  assert.equal(format_number(undefined), "–");
  assert.equal(format_number(NaN), "–");
  assert.equal(format_number(Infinity), "–");
});

test("format_um converts metres to micrometres", () => {
  assert.equal(format_um(3.2200475965043025e-10), "3.22e-4");
  assert.equal(format_um(0.000267), "267");
  assert.equal(format_um(null), "–");
});

test("format_time_s says never for a time that did not happen", () => {
  assert.equal(format_time_s(null), "never");
  assert.equal(format_time_s(0.913), "0.913");
});

test("format_pair joins joint 1 and joint 2", () => {
  assert.equal(format_pair([122500, 700]), "122500 / 700");
  assert.equal(format_pair(undefined), "–");
});

test("input_text gives the value an input shows, without float noise", () => {
  assert.equal(input_text(0.1 + 0.2), "0.3");
  assert.equal(input_text(0.0143), "0.0143");
  assert.equal(input_text(null), "");
});
