#!/usr/bin/env python3
"""Latency from a detection entering intentd (POST /v1/detections sent) to the first
WS /v1/stream message whose cameras[] shows that frame's stamp: HTTP parsing, the hop to the
pipeline thread, the wait for the tick that takes it (an arrival tick at once, at least
rates.min_tick_interval_ms after the last tick), tracking, fusion, snapshot, WebSocket write,
client parse.

Also prints the server's own histograms, as bucket bounds:
  intent_arrival_stream_latency_ms   the POST accepted -> the message carrying it written
  intent_stream_latency_ms           the tick taking its camera frames -> its message written
                                     (every message, including the clock's inference ticks)

usage: detection_latency.py [INTENTD] [SAMPLES] [SITE]   (run from the repository root)
SITE defaults to tests/server/sites/crowd.json; it needs an external camera "door".
"""
import json
import os
import random
import subprocess
import sys
import time
import urllib.request

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "server"))
from mini_ws import MiniWs  # noqa: E402

intentd = sys.argv[1] if len(sys.argv) > 1 else "build/bin/intentd"
samples = int(sys.argv[2]) if len(sys.argv) > 2 else 200
site = sys.argv[3] if len(sys.argv) > 3 else "tests/server/sites/crowd.json"
token = "bench"
proc = subprocess.Popen([intentd, "--site", site, "--port", "0"], stdout=subprocess.PIPE,
                        stderr=subprocess.DEVNULL, env=dict(os.environ, INTENT_TOKEN=token), text=True)
try:
    url = proc.stdout.readline().strip().split("listening on ")[1]
    host, port = url[len("http://"):].split(":")
    ws = MiniWs(host, port)
    ws.send({"agents": ["none"], "fields": ["id"]})  # small messages: cameras only
    latencies = []
    for i in range(samples):
        stamp = 1000.0 + i
        body = json.dumps({"camera": "door", "stamp": stamp, "points": [[6.0, 4.0]]}).encode()
        req = urllib.request.Request(url + "/v1/detections", data=body, method="POST",
                                     headers={"Authorization": "Bearer " + token})
        # Post at a random phase of the tick cycle, as a real detector would.
        time.sleep(random.uniform(0.0, 0.1))
        t0 = time.perf_counter()
        with urllib.request.urlopen(req, timeout=5) as r:
            assert r.status == 202
        while True:
            m = ws.read()
            if m.get("type") != "tick":
                continue
            door = [c for c in m["cameras"] if c["id"] == "door"][0]
            if door["last_stamp"] == stamp:
                latencies.append((time.perf_counter() - t0) * 1000.0)
                break
    with urllib.request.urlopen(url + "/metrics", timeout=5) as r:
        metrics = r.read().decode()
    def histogram(name, what):
        buckets = []
        for line in metrics.splitlines():
            if line.startswith(name + "_bucket"):
                le = line.split('le="')[1].split('"')[0]
                buckets.append((float("inf") if le == "+Inf" else float(le), int(line.split()[-1])))
        if not buckets:
            print(f"server: no {name} in /metrics")
            return
        total = buckets[-1][1]
        bound = lambda q: next(le for le, n in buckets if n >= q * total)
        print(f"server: {what}, {total} messages: p50 <= {bound(0.5)} ms, p90 <= {bound(0.9)} ms, "
              f"p99 <= {bound(0.99)} ms")

    histogram("intent_arrival_stream_latency_ms", "POST accepted -> stream message written")
    histogram("intent_stream_latency_ms", "tick input -> stream message written")
    latencies.sort()
    pick = lambda q: latencies[min(len(latencies) - 1, int(q * len(latencies)))]
    print(f"detection -> WebSocket, {samples} samples: p50 {pick(0.5):.1f} ms, p90 {pick(0.9):.1f} ms, "
          f"p99 {pick(0.99):.1f} ms, max {latencies[-1]:.1f} ms")
finally:
    proc.terminate()
    proc.wait(timeout=5)
