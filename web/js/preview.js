// The whole-run preview: every settings change simulates all laws over the
// whole run (POST /api/v1/simulations) and hands the result to the page.
// At most `max_in_flight` requests are out at once (the server's two cores
// each take one); changes made meanwhile are folded into the next request,
// which goes out as soon as one returns (latest wins, so a dragged slider
// never queues a backlog on the server), and a reply older than the one
// shown is dropped. No DOM.
import { ApiError } from "./rest_api.js";

export class PreviewRunner {
  /**
   * @param {(scenario: object, points: number, columns: string[] | null) => Promise<object>} simulate the REST call
   * @param {{on_result(result, info), on_error(error, info), on_busy(busy)}} handlers; info =
   *   {requested_at: [performance.now() of each change this result is the first to answer], ms: request time}
   * @param {() => number} now the clock (ms)
   * @param {number} max_in_flight requests out at once
   */
  constructor(simulate, handlers, now = () => performance.now(), max_in_flight = 2) {
    this.simulate_ = simulate;
    this.handlers_ = handlers;
    this.now_ = now;
    this.max_in_flight_ = max_in_flight;
    this.in_flight_ = 0;
    this.next_ = null;        // {scenario, points, columns} waiting to go
    this.waiting_ = [];       // times of the changes not sent yet
    this.unanswered_ = new Map();  // request number -> times of the changes it is the first to carry
    this.sent_ = 0;           // requests sent
    this.shown_ = 0;          // the newest request whose reply was handed over
    this.generation_ = 0;     // bumped by cancel(): replies of older requests are dropped
  }

  /**
   * Asks for a preview of `scenario` (changed at `changed_at` ms) with
   * `points` samples per law of `columns` (null: all).
   */
  request(scenario, changed_at = this.now_(), points = 2000, columns = null) {
    this.waiting_.push(changed_at);
    this.next_ = { scenario, points, columns };
    this.pump_();
  }

  /** Drops what is waiting and ignores the replies in flight. */
  cancel() {
    this.next_ = null;
    this.waiting_ = [];
    this.unanswered_.clear();
    this.generation_ += 1;
  }

  busy() {
    return this.in_flight_ > 0 || this.next_ !== null;
  }

  pump_() {
    while (this.next_ && this.in_flight_ < this.max_in_flight_) this.send_();
  }

  async send_() {
    const { scenario, points, columns } = this.next_;
    this.next_ = null;
    const seq = ++this.sent_;
    this.unanswered_.set(seq, this.waiting_);
    this.waiting_ = [];
    const generation = this.generation_;
    const sent_at = this.now_();
    this.in_flight_ += 1;
    this.handlers_.on_busy?.(true);
    // Hands a reply over unless a newer one was: it answers every change made before it was sent.
    const hand_over = () => {
      if (generation !== this.generation_ || seq < this.shown_) return null;
      this.shown_ = seq;
      const requested_at = [];
      for (const [k, times] of this.unanswered_) {
        if (k > seq) continue;
        requested_at.push(...times);
        this.unanswered_.delete(k);
      }
      return { requested_at, ms: this.now_() - sent_at, scenario, points, columns };
    };
    try {
      const result = await this.simulate_(scenario, points, columns);
      const info = hand_over();
      if (info) this.handlers_.on_result(result, info);
    } catch (error) {
      const info = hand_over();
      if (info) this.handlers_.on_error(error instanceof Error ? error : new Error(String(error)), info);
    } finally {
      this.in_flight_ -= 1;
      this.pump_();
      if (!this.busy()) this.handlers_.on_busy?.(false);
    }
  }
}

/**
 * How many requests (each a server simulation slot) simulate_laws_in_parallel
 * sends for `scenario`: one, or `concurrency` for sampled timing with several laws.
 */
export function requests_per_preview(scenario, concurrency = 2) {
  const laws = scenario.laws ?? [];
  const sampled = (scenario.timing?.mode ?? "sampled") === "sampled";
  return laws.length < 2 || concurrency < 2 || !sampled ? 1 : Math.min(concurrency, laws.length);
}

/**
 * Simulates a scenario's laws in `concurrency` requests of contiguous laws
 * sent together, and puts the results back together in law order: the
 * server runs one request on one worker, so a scenario whose laws are slow
 * (sampled control: about 0.2 s per law and 2 s of run at 10 kHz) finishes
 * up to `concurrency` times sooner. Each request takes one of the server's
 * simulation slots, so the load stays within its admission limits.
 * Continuous-time laws take milliseconds, where one request is quicker.
 * `post(scenario, points, columns)` is the REST call.
 */
export async function simulate_laws_in_parallel(scenario, points, columns, post, concurrency = 2) {
  const laws = scenario.laws ?? [];
  if (requests_per_preview(scenario, concurrency) === 1) return post(scenario, points, columns);
  const groups = Math.min(concurrency, laws.length);
  const size = Math.ceil(laws.length / groups);
  const starts = Array.from({ length: groups }, (_, g) => g * size).filter((start) => start < laws.length);
  const results = await Promise.all(starts.map(async (start) => {
    try {
      return await post({ ...scenario, laws: laws.slice(start, start + size) }, points, columns);
    } catch (error) {
      // A problem names a law by its place in its request: name it by its place in the scenario.
      if (!(error instanceof ApiError) || !Array.isArray(error.problem?.errors)) throw error;
      const errors = error.problem.errors.map((e) => ({ ...e,
        field: String(e.field).replace(/^laws\[(\d+)\]/, (_, k) => `laws[${Number(k) + start}]`) }));
      throw new ApiError(error.status, { ...error.problem, errors });
    }
  }));
  return { ...results[0], laws: results.flatMap((r) => r.laws) };
}
