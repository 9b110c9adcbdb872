// The convergence check of the run the page shows: once the settings have
// rested `rest_ms` and `idle()` holds (no preview out), they run again with
// ?check_convergence=true&points=0 and each law's verdicts are handed over,
// so the strip and the metrics table can mark the numbers the integration
// does not back. It costs the server about two runs per law (five for RK4),
// hence it waits for the controls to rest. One check at a time; newer
// settings abort the one out (the server cancels a run whose client left),
// and a reply to settings other than the newest asked is dropped. No DOM.

// Called as functions: the browser's setTimeout refuses to be called as a method of another object.
const kWindowTimers = Object.freeze({ set: (fn, ms) => setTimeout(fn, ms), clear: (id) => clearTimeout(id) });

export class ConvergenceCheck {
  /**
   * @param {(scenario: object, signal: AbortSignal) => Promise<object>} post the checked REST call (a result)
   * @param {{on_checked(laws, scenario), on_error(error)}} handlers
   * @param {{rest_ms?: number, idle?: () => boolean, timers?: {set: Function, clear: Function}}} options
   */
  constructor(post, handlers, { rest_ms = 500, idle = () => true, timers = kWindowTimers } = {}) {
    this.post_ = post;
    this.handlers_ = handlers;
    this.rest_ms_ = rest_ms;
    this.idle_ = idle;
    this.timers_ = timers;
    this.timer_ = null;
    this.wanted_ = null;      // the newest settings to check
    this.out_ = null;         // {scenario, abort} of the check out
    this.sent_ = 0;
  }

  /** The page now shows a run of `scenario`: check it once things rest. */
  request(scenario) {
    this.wanted_ = scenario;
    this.out_?.abort.abort();
    this.out_ = null;
    this.arm_();
  }

  /** Forgets the settings (playback took over): nothing is checked until request() again. */
  cancel() {
    this.wanted_ = null;
    this.out_?.abort.abort();
    this.out_ = null;
    this.timers_.clear(this.timer_);
  }

  /** Checks sent so far (for the tests). */
  sent() {
    return this.sent_;
  }

  arm_() {
    this.timers_.clear(this.timer_);
    this.timer_ = this.timers_.set(() => this.fire_(), this.rest_ms_);
  }

  fire_() {
    if (this.wanted_ === null || this.out_) return;
    if (!this.idle_()) {
      this.arm_();
      return;
    }
    const scenario = this.wanted_;
    const abort = new AbortController();
    this.out_ = { scenario, abort };
    this.sent_ += 1;
    this.post_(scenario, abort.signal).then((result) => {
      if (this.out_?.abort !== abort || this.wanted_ !== scenario) return;
      this.out_ = null;
      this.wanted_ = null;
      this.handlers_.on_checked(result.laws, scenario);
    }, (error) => {
      if (this.out_?.abort !== abort) return;  // aborted by newer settings
      this.out_ = null;
      if (error?.status === 429) {
        this.arm_();  // the server's slots were full: try again once things rest
        return;
      }
      this.wanted_ = null;
      this.handlers_.on_error?.(error);
    });
  }
}
