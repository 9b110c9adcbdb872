#!/usr/bin/env python3
"""Open-loop load on POST /api/v1/simulations: a fixed total request rate
spread over N persistent connections, for a bounded time.

wrk (bench/http_benchmark.sh) is closed-loop: each connection sends its next
request when the last one returns, so at 16 connections it measures the
server saturated, and by Little's law its median latency is 16 / throughput.
This client instead sends at a set rate (default 100 requests/s in total over
16 connections) and measures each latency from the request's *scheduled*
send time, so queueing behind a slow request counts (no coordinated
omission). Standard library only.

  bench/http_open_loop.py URL SCENARIO.json [--rate 100] [--connections 16] [--duration 10]
"""
import argparse
import http.client
import json
import statistics
import sys
import threading
import time
import urllib.parse


def worker(url, body, start, period, offset, deadline, latencies, statuses, lock):
    parts = urllib.parse.urlsplit(url)
    connection = http.client.HTTPConnection(parts.hostname, parts.port, timeout=10)
    path = parts.path + ("?" + parts.query if parts.query else "")
    k = 0
    while True:
        scheduled = start + offset + k * period
        if scheduled >= deadline:
            break
        now = time.monotonic()
        if scheduled > now:
            time.sleep(scheduled - now)
        connection.request("POST", path, body=body, headers={"Content-Type": "application/json"})
        response = connection.getresponse()
        response.read()
        done = time.monotonic()
        with lock:
            latencies.append(done - scheduled)
            statuses[response.status] = statuses.get(response.status, 0) + 1
        k += 1
    connection.close()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("url")
    parser.add_argument("scenario")
    parser.add_argument("--rate", type=float, default=100.0, help="total requests per second")
    parser.add_argument("--connections", type=int, default=16)
    parser.add_argument("--duration", type=float, default=10.0, help="seconds (bounded)")
    a = parser.parse_args()
    if not (0 < a.rate <= 10000 and 1 <= a.connections <= 256 and 0 < a.duration <= 120):
        sys.exit("rate must be in (0, 10000], connections in [1, 256], duration in (0, 120] s")
    with open(a.scenario, "rb") as f:
        body = f.read()
    json.loads(body)
    period = a.connections / a.rate  # each connection's interval (s)
    latencies, statuses, lock = [], {}, threading.Lock()
    start = time.monotonic() + 0.2
    deadline = start + a.duration
    threads = [threading.Thread(target=worker, args=(a.url, body, start, period, i * period / a.connections,
                                                      deadline, latencies, statuses, lock))
               for i in range(a.connections)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    elapsed = time.monotonic() - start
    latencies.sort()
    q = lambda p: latencies[min(len(latencies) - 1, int(p * len(latencies)))] * 1e3
    print(f"offered {a.rate:g} requests/s over {a.connections} connections for {a.duration:g} s")
    print(f"completed {len(latencies)} requests in {elapsed:.2f} s: {len(latencies) / elapsed:.1f} requests/s; "
          f"statuses {dict(sorted(statuses.items()))}")
    print(f"latency from the scheduled send: median {statistics.median(latencies) * 1e3:.1f} ms, "
          f"90 % {q(0.90):.1f} ms, 99 % {q(0.99):.1f} ms, max {latencies[-1] * 1e3:.1f} ms")


if __name__ == "__main__":
    main()
