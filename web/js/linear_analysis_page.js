// Builds the linear-analysis section of index.html (#linear): the verdicts,
// the pole plot, the Bode plot and the stability map. app.js imports this
// module only once the first run is drawn, so the first screen neither
// loads it nor waits for it (docs/benchmarks.md).
import { BodePlot } from "./bode_plot.js";
export { apply_setting } from "./analysis_request.js";
import { LinearAnalysisView } from "./linear_analysis_view.js";
import { PolePlot } from "./pole_plot.js";
import { StabilityMapView } from "./stability_map_view.js";

const $ = (id) => document.getElementById(id);

/**
 * @param {{scenario: () => object, state: () => ScenarioState, gains: (i) => object | null,
 *   color: (i) => string, on_pick(pick), on_error(error), idle: () => boolean, describe: (law_name) => object}} page
 *   (describe: the law's registry entry, whose own parameters the stability map offers as axes)
 * Returns {request(scenario), set_laws(laws), set_joint_count(n), pump(), views}; pump() when the preview is no longer out.
 */
export function start_linear_analysis(page) {
  const poles = new PolePlot({ canvas: $("pole-plot"), tooltip: $("pole-tooltip"), scale: $("pole-scale"),
    include_all: $("pole-all"), note: $("pole-note"), table: $("pole-table") });
  const bode = new BodePlot({ magnitude: $("bode-magnitude"), phase: $("bode-phase"), table: $("bode-margins"), note: $("bode-note") });
  const analysis = new LinearAnalysisView({ verdicts: $("verdicts"), status: $("linear-status"), joint: $("bode-joint") },
    { poles, bode, colors: page.color, on_error: page.on_error }, page.idle);
  const axis = (k) => ({ parameter: $(`map-${k}`), from: $(`map-${k}-from`), to: $(`map-${k}-to`), points: $(`map-${k}-points`),
    log: $(`map-${k}-log`) });
  const map = new StabilityMapView({ law: $("map-law"), x: axis("x"), y: axis("y"), run: $("map-run"), status: $("map-status"),
    canvas: $("map-canvas"), tooltip: $("map-tooltip"), legend: $("map-legend") },
  { scenario: page.scenario, state: page.state, gains: page.gains, on_pick: page.on_pick, describe: page.describe });
  return {
    request: (scenario) => {
      analysis.request(scenario);
      map.settings_changed();
    },
    set_laws: (laws) => map.set_laws(laws),
    set_joint_count: (n) => analysis.set_joint_count(n),
    pump: () => analysis.pump(),
    views: { analysis, poles, bode, map },
  };
}
