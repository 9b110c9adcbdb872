// One colour per law, by its place in the run (the Okabe-Ito palette, told
// apart with colour-vision deficiencies). Charts, arm views and the table use
// the same function, so a law has one colour everywhere.
const kPalette = ["#0072b2", "#d55e00", "#009e73", "#cc79a7", "#e69f00", "#56b4e9", "#7f7f00", "#000000"];

export function law_color(index) {
  return kPalette[index % kPalette.length];
}
