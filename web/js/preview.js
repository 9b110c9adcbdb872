// The whole-run preview: every settings change simulates all laws over the
// whole run (POST /api/v1/simulations) and hands the result to the page.
// At most one request is in flight; changes made meanwhile are folded into
// the next one, which goes out as soon as the reply arrives (latest wins,
// so a dragged slider never queues a backlog on the server). No DOM.
import { ApiError } from "./rest_api.js";

export class PreviewRunner {
  /**
   * @param {(scenario: object, points: number) => Promise<object>} simulate the REST call
   * @param {{on_result(result, info), on_error(error, info), on_busy(busy)}} handlers; info =
   *   {requested_at: [performance.now() of each change the result answers], ms: request time}
   */
  constructor(simulate, handlers, now = () => performance.now()) {
    this.simulate_ = simulate;
    this.handlers_ = handlers;
    this.now_ = now;
    this.in_flight_ = false;
    this.next_ = null;        // the scenario waiting to go
    this.waiting_since_ = []; // change times the next request will answer
    this.generation_ = 0;     // bumped by cancel(): replies of older requests are dropped
  }

  /** Asks for a preview of `scenario` (changed at `changed_at` ms) with `points` samples per law. */
  request(scenario, changed_at = this.now_(), points = 2000) {
    this.next_ = scenario;
    this.next_points_ = points;
    this.waiting_since_.push(changed_at);
    if (!this.in_flight_) this.send_();
  }

  /** Drops what is waiting and ignores the reply in flight. */
  cancel() {
    this.next_ = null;
    this.waiting_since_ = [];
    this.generation_ += 1;
  }

  busy() {
    return this.in_flight_ || this.next_ !== null;
  }

  async send_() {
    const scenario = this.next_;
    const points = this.next_points_;
    const requested_at = this.waiting_since_;
    this.next_ = null;
    this.waiting_since_ = [];
    this.in_flight_ = true;
    this.handlers_.on_busy?.(true);
    const generation = this.generation_;
    const t0 = this.now_();
    try {
      const result = await this.simulate_(scenario, points);
      if (generation === this.generation_) {
        this.handlers_.on_result(result, { requested_at, ms: this.now_() - t0, scenario, points });
      }
    } catch (error) {
      if (generation === this.generation_) {
        this.handlers_.on_error(error instanceof ApiError || error instanceof Error ? error : new Error(String(error)),
          { requested_at, scenario });
      }
    } finally {
      this.in_flight_ = false;
      if (this.next_ !== null) this.send_();
      else this.handlers_.on_busy?.(false);
    }
  }
}
