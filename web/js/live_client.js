// The live protocol's client (api/live-protocol.md): one WebSocket to
// /api/v1/live, messages as {"v": 1, "type": ...}, reconnection with
// exponential backoff. No DOM: the page gives it callbacks.

export const kProtocolVersion = 1;

/**
 * Delay (ms) before reconnection attempt `attempt` (1, 2, ...): doubles from
 * `initial_ms` up to `max_ms`.
 */
export function backoff_delay_ms(attempt, initial_ms = 500, max_ms = 8000) {
  return Math.min(max_ms, initial_ms * 2 ** Math.max(0, attempt - 1));
}

/** ws:// or wss:// URL of the live endpoint for a page at `location` (an URL or Location). */
export function live_url(location) {
  const scheme = location.protocol === "https:" ? "wss:" : "ws:";
  return `${scheme}//${location.host}/api/v1/live`;
}

export class LiveClient {
  /**
   * @param {string} url ws://HOST:PORT/api/v1/live
   * @param {object} handlers
   *   on_message(message): every server message (parsed JSON)
   *   on_open(): connected (also after a reconnection): the page starts its session
   *   on_close({attempt, delay_ms}): connection lost; a new attempt comes after delay_ms
   * @param {object} options {WebSocket, set_timer, clear_timer, initial_backoff_ms, max_backoff_ms}
   */
  constructor(url, handlers, options = {}) {
    this.url_ = url;
    this.handlers_ = handlers;
    this.WebSocket_ = options.WebSocket ?? globalThis.WebSocket;
    this.set_timer_ = options.set_timer ?? ((f, ms) => setTimeout(f, ms));
    this.clear_timer_ = options.clear_timer ?? ((t) => clearTimeout(t));
    this.initial_backoff_ms_ = options.initial_backoff_ms ?? 500;
    this.max_backoff_ms_ = options.max_backoff_ms ?? 8000;
    this.socket_ = null;
    this.attempt_ = 0;  // failed attempts since the last successful open
    this.timer_ = null;
    this.closed_by_user_ = false;
  }

  connect() {
    this.closed_by_user_ = false;
    this.open_();
  }

  /** Closes for good (no reconnection). */
  close() {
    this.closed_by_user_ = true;
    if (this.timer_ !== null) this.clear_timer_(this.timer_);
    this.timer_ = null;
    if (this.socket_) this.socket_.close();
  }

  is_open() {
    return this.socket_ !== null && this.socket_.readyState === 1;
  }

  /** Sends {"v": 1, "type": type, ...fields}; returns false when not connected (nothing is queued). */
  send(type, fields = {}) {
    if (!this.is_open()) return false;
    this.socket_.send(JSON.stringify({ v: kProtocolVersion, type, ...fields }));
    return true;
  }

  open_() {
    const socket = new this.WebSocket_(this.url_);
    this.socket_ = socket;
    socket.onopen = () => {
      this.attempt_ = 0;
      this.handlers_.on_open?.();
    };
    socket.onmessage = (event) => {
      let message;
      try {
        message = JSON.parse(event.data);
      } catch {
        return;  // not ours to judge further: the protocol sends JSON only
      }
      if (message && message.v === kProtocolVersion) this.handlers_.on_message?.(message);
    };
    socket.onclose = () => {
      if (this.socket_ !== socket) return;
      this.socket_ = null;
      if (this.closed_by_user_) return;
      this.attempt_ += 1;
      const delay_ms = backoff_delay_ms(this.attempt_, this.initial_backoff_ms_, this.max_backoff_ms_);
      this.handlers_.on_close?.({ attempt: this.attempt_, delay_ms });
      this.timer_ = this.set_timer_(() => {
        this.timer_ = null;
        if (!this.closed_by_user_) this.open_();
      }, delay_ms);
    };
    // An error is followed by close, which does the reconnecting.
    socket.onerror = () => {};
  }
}
