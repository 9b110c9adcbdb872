// One colour per law, by its place in the run (the Okabe-Ito palette, told
// apart with colour-vision deficiencies). Charts, arm views and the table use
// the same function, so a law has one colour everywhere.
const kPalette = ["#0072b2", "#d55e00", "#009e73", "#cc79a7", "#e69f00", "#56b4e9", "#7f7f00", "#000000"];

export function law_color(index) {
  return kPalette[index % kPalette.length];
}

/**
 * The colour of an overlaid run's law: that of the live law with the same
 * label, so "Rigid (run 3)" is drawn in Rigid's colour whatever its place in
 * the overlaid run; a law the live run does not have takes a colour after the
 * live laws', so it is never mistaken for one of them.
 * @param {string[]} live_labels the live run's law labels, in order
 * @param {string} label the overlaid law's label
 * @param {number} index its place in the overlaid run
 */
export function overlay_law_color(live_labels, label, index) {
  const live = live_labels.indexOf(label);
  return law_color(live >= 0 ? live : live_labels.length + index);
}
