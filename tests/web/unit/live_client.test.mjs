// The live protocol client (web/js/live_client.js) against a fake WebSocket.
import { test } from "node:test";
import assert from "node:assert/strict";
import { LiveClient, backoff_delay_ms, live_url } from "../../../web/js/live_client.js";

class FakeSocket {
  static instances = [];
  constructor(url) {
    this.url = url;
    this.readyState = 0;
    this.sent = [];
    FakeSocket.instances.push(this);
  }
  send(text) { this.sent.push(JSON.parse(text)); }
  close() { this.readyState = 3; this.onclose?.(); }
  open() { this.readyState = 1; this.onopen?.(); }
  receive(text) { this.onmessage?.({ data: text }); }
  drop() { this.readyState = 3; this.onclose?.(); }
}

function setup() {
  FakeSocket.instances = [];
  const timers = [];
  const events = [];
  const client = new LiveClient("ws://127.0.0.1:1/api/v1/live", {
    on_open: () => events.push("open"),
    on_close: (info) => events.push(info),
    on_message: (m) => events.push(m),
  }, { WebSocket: FakeSocket, set_timer: (f, ms) => { timers.push({ f, ms }); return timers.length; }, clear_timer: () => {} });
  return { client, timers, events };
}

test("backoff doubles from 0.5 s up to 8 s", () => {
  assert.deepEqual([1, 2, 3, 4, 5, 6, 9].map((a) => backoff_delay_ms(a)), [500, 1000, 2000, 4000, 8000, 8000, 8000]);
});

test("live_url follows the page's scheme and host", () => {
  assert.equal(live_url(new URL("http://127.0.0.1:8080/index.html")), "ws://127.0.0.1:8080/api/v1/live");
  assert.equal(live_url(new URL("https://example.org/")), "wss://example.org/api/v1/live");
});

test("send adds the protocol version and refuses while not connected", () => {
  const { client } = setup();
  client.connect();
  assert.equal(client.send("pause"), false);
  FakeSocket.instances[0].open();
  assert.equal(client.send("update", { patch: { duration_s: 3 }, id: "u1" }), true);
  assert.deepEqual(FakeSocket.instances[0].sent, [{ v: 1, type: "update", patch: { duration_s: 3 }, id: "u1" }]);
});

test("messages of protocol version 1 are dispatched; others and non-JSON are dropped", () => {
  const { client, events } = setup();
  client.connect();
  const socket = FakeSocket.instances[0];
  socket.open();
  socket.receive('{"v": 1, "type": "hello", "session": 7}');
  socket.receive('{"v": 2, "type": "hello"}');
  socket.receive("not json");
  assert.deepEqual(events, ["open", { v: 1, type: "hello", session: 7 }]);
});

test("a lost connection is retried with growing delays, reset after a successful open", () => {
  const { client, timers, events } = setup();
  client.connect();
  FakeSocket.instances[0].drop();
  assert.deepEqual(events.at(-1), { attempt: 1, delay_ms: 500 });
  timers.at(-1).f();
  assert.equal(FakeSocket.instances.length, 2);
  FakeSocket.instances[1].drop();
  assert.deepEqual(events.at(-1), { attempt: 2, delay_ms: 1000 });
  timers.at(-1).f();
  FakeSocket.instances[2].open();
  FakeSocket.instances[2].drop();
  assert.deepEqual(events.at(-1), { attempt: 1, delay_ms: 500 });
});

test("close() stops the reconnection", () => {
  const { client, timers } = setup();
  client.connect();
  FakeSocket.instances[0].open();
  client.close();
  assert.equal(timers.length, 0);
  assert.equal(FakeSocket.instances.length, 1);
});
