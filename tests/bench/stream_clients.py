#!/usr/bin/env python3
"""N WebSocket clients on WS /v1/stream at once, each reading as fast as it can for D seconds:
how many of the inference ticks each one received (a client that keeps up should miss none).

usage: stream_clients.py [INTENTD] [CLIENTS] [SECONDS] [SITE]   (run from the repository root)
"""
import os
import subprocess
import sys
import threading
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "server"))
from mini_ws import MiniWs  # noqa: E402

intentd = sys.argv[1] if len(sys.argv) > 1 else "build/bin/intentd"
clients = int(sys.argv[2]) if len(sys.argv) > 2 else 100
seconds = float(sys.argv[3]) if len(sys.argv) > 3 else 10.0
site = sys.argv[4] if len(sys.argv) > 4 else "server/sites/demo.json"
proc = subprocess.Popen([intentd, "--site", site, "--port", "0"], stdout=subprocess.PIPE,
                        stderr=subprocess.DEVNULL, text=True)
try:
    url = proc.stdout.readline().strip().split("listening on ")[1]
    host, port = url[len("http://"):].split(":")
    sockets = [MiniWs(host, port, timeout=10) for _ in range(clients)]
    ticks = [[] for _ in range(clients)]
    start = time.time() + 0.5  # everyone connected; count from here

    def run(i):
        while time.time() < start + seconds:
            m = sockets[i].read()
            if m.get("type") == "tick" and time.time() >= start:
                ticks[i].append(m["tick"])

    threads = [threading.Thread(target=run, args=(i,)) for i in range(clients)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    first = min(t[0] for t in ticks if t)
    last = max(t[-1] for t in ticks if t)
    produced = last - first + 1
    got = sorted(len(t) for t in ticks)
    missed = [sum(1 for a, b in zip(t, t[1:]) if b != a + 1) for t in ticks]
    print(f"{clients} clients for {seconds:.0f} s on {site}: {produced} ticks produced; "
          f"per client received min {got[0]}, median {got[len(got) // 2]}, max {got[-1]}; "
          f"clients with a gap: {sum(1 for m in missed if m)}")
finally:
    proc.terminate()
    proc.wait(timeout=5)
