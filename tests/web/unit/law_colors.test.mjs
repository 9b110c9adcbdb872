// Law colours: one per place in the live run; an overlaid law takes the
// colour of the live law of the same label.
import { test } from "node:test";
import assert from "node:assert/strict";
import { law_color, overlay_law_color } from "../../../web/js/law_colors.js";

const kLive = ["MBC", "Rigid", "Feedforward"];

test("an overlaid law is drawn in the colour of the live law with its label", () => {
  assert.equal(overlay_law_color(kLive, "Rigid", 0), law_color(1));
  assert.equal(overlay_law_color(kLive, "Feedforward", 0), law_color(2));
  assert.equal(overlay_law_color(kLive, "MBC", 2), law_color(0));
});

test("a law the live run lacks takes a colour none of the live laws has", () => {
  const color = overlay_law_color(kLive, "MBC, -10 % damping", 1);
  assert.equal(color, law_color(4));
  assert.ok(!kLive.map((_, i) => law_color(i)).includes(color));
});
