#!/usr/bin/env python3
"""Bytes a second per WS /v1/stream client, for each form of the feed, on one running intentd.

usage: tests/bench/stream_bytes.py [INTENTD] [SITE] [SECONDS]   (run from the repository root)
Defaults: build/bin/intentd, tests/bench/sites/concourse1000.json, 20 s. One client of each form
reads at once for SECONDS (after a warm-up), counting payload bytes and messages; the table
gives bytes/s and the share of the full JSON client's.
"""
import asyncio
import os
import sys
import time

import websockets

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from intentd_process import Intentd  # noqa: E402

intentd = sys.argv[1] if len(sys.argv) > 1 else "build/bin/intentd"
site = sys.argv[2] if len(sys.argv) > 2 else "tests/bench/sites/concourse1000.json"
seconds = float(sys.argv[3]) if len(sys.argv) > 3 else 20.0

# One camera's cell of the concourse (10 x 10 m plus its overlap), for the regional clients.
cell = "region=18.5,8.5,31.5,21.5"
forms = [
    ("json, whole site (default)", ""),
    ("cbor, whole site", "encoding=cbor"),
    ("compact, whole site", "encoding=compact"),
    ("json, positions only", "fields=position"),
    ("compact, positions only", "encoding=compact&fields=position"),
    ("compact, posteriors only", "encoding=compact&fields=goals,most_likely_goal"),
    ("compact, paths only", "encoding=compact&fields=predicted_path"),
    ("json, one camera's region", cell),
    ("compact, one camera's region", "encoding=compact&" + cell),
    ("compact, whole site at 2 Hz", "encoding=compact&rate_hz=2"),
]


async def client(url, start, end):
    size = messages = 0
    async with websockets.connect(url, max_size=2 ** 26) as ws:
        while time.time() < end:
            try:
                raw = await asyncio.wait_for(ws.recv(), max(0.1, end - time.time()))
            except asyncio.TimeoutError:
                break
            if time.time() >= start:
                size += len(raw)
                messages += 1
    return size, messages


server = Intentd(intentd, ["--site", site])
try:
    server.wait_for_agents(30)
    time.sleep(3)
    base = "ws" + server.url[len("http"):] + "/v1/stream"
    start = time.time() + 2
    end = start + seconds

    async def main():
        return await asyncio.gather(*(client(base + ("?" + q if q else ""), start, end) for _, q in forms))

    results = asyncio.run(main())
    import json
    import urllib.request
    with urllib.request.urlopen(server.url + "/v1/agents", timeout=10) as r:
        agents = len(json.loads(r.read())["agents"])
    full = results[0][0] / seconds
    print(f"site {site}: {agents} agents; {seconds:.0f} s, all clients at once; load {os.getloadavg()[0]:.1f}")
    print(f"{'form':34} {'bytes/s':>12} {'msgs/s':>7} {'bytes/msg':>10} {'% of json':>9}")
    for (name, q), (size, n) in zip(forms, results):
        print(f"{name:34} {size / seconds:12.0f} {n / seconds:7.1f} {size / max(n, 1):10.0f} "
              f"{100.0 * size / seconds / full:8.1f}%")
finally:
    server.stop()
