// The linear-analysis section: per law a verdict line, the pole plot and the
// Bode plot of the loop broken at one joint's motor torque, for the page's
// settings (POST /api/v1/analysis, docs/analysis.md). It follows the
// settings as the error charts do: request(scenario) on every change, at
// most one request out at once and the latest settings winning (the
// PreviewRunner's rule), so a dragged slider never queues a backlog; a reply
// to older settings than the one shown is dropped. A request waits while
// `idle()` is false: the page's is false while a preview is out, since the
// server's analysis slots share its cores with the previews' simulations.
// pump() sends what waits.
import { el } from "./dom.js";
import { format_number } from "./format.js";
import { analysis_body } from "./analysis_request.js";
import { verdict } from "./analysis_format.js";
import { PreviewRunner } from "./preview.js";
import { post_analysis } from "./rest_api.js";

export class LinearAnalysisView {
  /**
   * @param {object} e {verdicts, status, joint (select)}
   * @param {{poles: PolePlot, bode: BodePlot, colors: (i) => string, on_error(error)}} parts
   */
  constructor(e, parts, idle = () => true) {
    this.e_ = e;
    this.idle_ = idle;
    this.waiting_ = null;  // the newest settings not sent yet
    this.retry_ = null;
    this.parts_ = parts;
    this.result_ = null;
    this.scenario_ = null;
    this.requests_ = 0;
    this.runner_ = new PreviewRunner((scenario, joint) => post_analysis(analysis_body(scenario, joint)), {
      on_result: (result, info) => this.show_(result, info),
      on_error: (error) => this.show_error_(error),
      on_busy: (busy) => e.status.classList.toggle("busy", busy),
    }, undefined, 1);
    e.joint.addEventListener("change", () => { if (this.scenario_) this.request(this.scenario_); });
  }

  /** The robot's joint count: one Bode joint to choose per joint (the choice kept while it exists). */
  set_joint_count(n) {
    const select = this.e_.joint;
    if (select.options.length === n) return;
    const chosen = Math.min(Number(select.value) || 1, n);
    select.replaceChildren(...Array.from({ length: n }, (_, j) => {
      const option = document.createElement("option");
      option.value = option.textContent = String(j + 1);
      return option;
    }));
    select.value = String(chosen);
  }

  /** Asks for the analysis of `scenario` (the page's settings as sent to /simulations). */
  request(scenario) {
    this.scenario_ = scenario;
    this.waiting_ = scenario;
    this.pump();
  }

  /** Sends the newest settings if the page's preview is not out. */
  pump() {
    if (this.waiting_ === null || !this.idle_()) return;
    const scenario = this.waiting_;
    this.waiting_ = null;
    this.requests_ += 1;
    this.runner_.request(scenario, undefined, Number(this.e_.joint.value));
  }

  /** The last result shown (for the tests), or null. */
  result() {
    return this.result_;
  }

  requests() {
    return this.requests_;
  }

  /** The settings the result shown answers. */
  scenario_shown() {
    return this.scenario_shown_ ?? null;
  }

  show_(result, info) {
    this.result_ = result;
    this.scenario_shown_ = info.scenario;
    const colors = result.laws.map((law, i) => this.parts_.colors(i));
    this.fill_verdicts_(result.laws, colors);
    this.parts_.poles.set_laws(result.laws, colors);
    // The runner's third argument (its "points") is the joint asked for; the pose has one angle per joint.
    this.parts_.bode?.set_laws(result.laws, colors, info.points, result.laws[0]?.pose_rad?.length ?? 2);
    const law = result.laws[0];
    const where = law ? `at rest at q = (${law.pose_rad.map((q) => format_number(q, 4)).join(", ")}) rad` : "";
    const timing = law?.timing === "sampled" ? `sampled, tick ${format_number(law.tick_s * 1e3, 3)} ms` : "continuous";
    this.e_.status.textContent = `Linearised ${where} (${timing}) in ${format_number(info.ms, 3)} ms. ` +
      `Modelling: ${(law?.modelling ?? []).join("; ")}.`;
    this.e_.status.classList.remove("error");
    this.e_.verdicts.dataset.filled = "true";
    this.e_.verdicts.dataset.generation = String((Number(this.e_.verdicts.dataset.generation) || 0) + 1);
  }

  show_error_(error) {
    if (error.status === 429 && this.scenario_) {
      // The server's slots were full (a playback, another page): ask again shortly, unless newer settings did.
      this.e_.status.textContent = "The server is busy; the analysis will be asked again in a moment.";
      if (this.waiting_ === null) this.waiting_ = this.scenario_;
      clearTimeout(this.retry_);
      this.retry_ = setTimeout(() => this.pump(), 300);
      return;
    }
    this.e_.status.textContent = `The linear analysis failed for these settings: ${error.message.split("\n").join("; ")}`;
    this.e_.status.classList.add("error");
    this.parts_.on_error?.(error);
  }

  fill_verdicts_(laws, colors) {
    const list = this.e_.verdicts;
    list.replaceChildren(...laws.map((law, i) => {
      const v = verdict(law);
      const item = el("li", { "data-label": law.law, "data-stable": String(v.stable),
        class: v.stable ? "verdict stable" : "verdict unstable" }, [
        el("span", { class: "swatch", style: `--swatch:${colors[i]}` }),
        el("strong", { text: `${law.law}: ` }),
        document.createTextNode(v.text),
      ]);
      return item;
    }));
  }
}
