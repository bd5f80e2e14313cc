#!/usr/bin/env python3
"""intentd on the concourse under load for a while: WebSocket clients of every form, wrk on
GET /v1/agents, the stall probe before and after (docs/benchmarks.md, "Concourse soak").

usage: tests/bench/soak_concourse.py [SECONDS] [CLIENTS] [SITE]   (run from the repository root)
Defaults: 600 s, 50 clients, tests/bench/sites/concourse1000.json. The clients (one separate
process, asyncio) are a tenth JSON, a tenth CBOR, three fifths compact for the whole site and the
rest compact for one camera's region, positions only, at 2 Hz; each counts bytes. Reports, from
/metrics and /proc: tick duration p50/p99 (histogram bucket bounds), late ticks and dropped
periods, CPU (both cores = 200 %), RSS at start and end, bytes sent, and wrk's figures.
"""
import json
import os
import re
import subprocess
import sys
import time
import urllib.request

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "python"))
from intentd_process import Intentd  # noqa: E402

seconds = float(sys.argv[1]) if len(sys.argv) > 1 else 600.0
clients = int(sys.argv[2]) if len(sys.argv) > 2 else 50
site = sys.argv[3] if len(sys.argv) > 3 else "tests/bench/sites/concourse1000.json"
intentd = os.environ.get("INTENTD", "build/bin/intentd")
probe = "build/bin/intent-stall-probe"

CLIENT_PROGRAM = r'''
import asyncio, json, sys, time
import websockets
base, seconds, forms = sys.argv[1], float(sys.argv[2]), json.loads(sys.argv[3])
async def one(query):
    size = n = 0
    end = time.time() + seconds
    async with websockets.connect(base + query, max_size=2 ** 26) as ws:
        while time.time() < end:
            try:
                raw = await asyncio.wait_for(ws.recv(), max(0.1, end - time.time()))
            except asyncio.TimeoutError:
                break
            size += len(raw); n += 1
    return size, n
async def main():
    return await asyncio.gather(*(one(q) for q in forms))
print(json.dumps(asyncio.run(main())))
'''


def metrics(url):
    with urllib.request.urlopen(url + "/metrics", timeout=10) as r:
        text = r.read().decode()
    return text


def histogram_quantile(text, name, q):
    buckets = [(float("inf") if m.group(1) == "+Inf" else float(m.group(1)), float(m.group(2)))
               for m in re.finditer(name + r'_bucket\{le="([^"]+)"\} (\S+)', text)]
    total = buckets[-1][1]
    for bound, count in buckets:
        if count >= q * total:
            return bound, total
    return float("inf"), total


def value(text, name):
    m = re.search("^" + re.escape(name) + r" (\S+)$", text, re.M)
    return float(m.group(1)) if m else float("nan")


def value_labelled(text, name, kind):
    m = re.search("^" + re.escape(name) + r'\{kind="' + kind + r'"\} (\S+)$', text, re.M)
    return float(m.group(1)) if m else float("nan")


def proc_cpu_s(pid):
    fields = open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def rss_mb(pid):
    for line in open(f"/proc/{pid}/status"):
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    return float("nan")


def stall(label):
    if os.path.exists(probe):
        out = subprocess.run([probe, "4"], capture_output=True, text=True).stdout.strip().splitlines()
        print(f"stall probe {label}:", *out[-3:], sep="\n  ")


cell = "region=18.5,8.5,31.5,21.5&fields=position&rate_hz=2"
n_json = max(1, clients // 10)
n_cbor = max(1, clients // 10)
n_compact = clients * 3 // 5
forms = (["" ] * n_json + ["?encoding=cbor"] * n_cbor + ["?encoding=compact"] * n_compact +
         ["?encoding=compact&" + cell] * (clients - n_json - n_cbor - n_compact))
labels = ["json, whole site", "cbor, whole site", "compact, whole site", "compact, one region, positions, 2 Hz"]
print(f"machine: {os.cpu_count()} cores, load {os.getloadavg()}; site {site}; {seconds:.0f} s, {clients} clients")
stall("before")
server = Intentd(intentd, ["--site", site])
try:
    server.wait_for_agents(30)
    time.sleep(3)
    pid = server.proc.pid
    before = metrics(server.url)
    ticks0, late0 = value(before, "intent_tick_duration_ms_count"), value(before, "intent_ticks_late_total")
    cpu0, t0, rss0 = proc_cpu_s(pid), time.time(), rss_mb(pid)
    base = "ws" + server.url[len("http"):] + "/v1/stream"
    readers = subprocess.Popen([sys.executable, "-c", CLIENT_PROGRAM, base, str(seconds), json.dumps(forms)],
                               stdout=subprocess.PIPE, text=True)
    wrk = subprocess.Popen(["wrk", "-t1", "-c8", f"-d{int(seconds)}s", "--latency", server.url + "/v1/agents"],
                           stdout=subprocess.PIPE, text=True)
    rss_max = rss0
    # Memory over time, once a minute: whether RSS levels off (bounded queues, allocator arenas
    # warming up) or keeps climbing (a leak) is only visible as a series, not from two ends.
    print("minute  RSS MB  heap in use MB  heap free held MB  arenas MB  replaced for slow readers")
    next_sample = t0
    while readers.poll() is None or wrk.poll() is None:
        time.sleep(5)
        rss_max = max(rss_max, rss_mb(pid))
        if time.time() >= next_sample:
            next_sample += 60
            try:
                now = metrics(server.url)
            except OSError:
                continue  # the sample is skipped, not the run: a busy server may miss one scrape
            heap = {k: value_labelled(now, "intent_heap_bytes", k) / 1e6 for k in ("in_use", "free_held")}
            print(f"{(time.time() - t0) / 60:6.1f}  {rss_mb(pid):6.0f}  {heap['in_use']:14.1f}  "
                  f"{heap['free_held']:17.1f}  {value(now, 'intent_heap_arena_bytes') / 1e6:9.1f}  "
                  f"{value(now, 'intent_stream_messages_replaced_total'):.0f}", flush=True)
    per_client = json.loads(readers.stdout.read())
    wrk_out = wrk.stdout.read()
    cpu1, t1, rss1 = proc_cpu_s(pid), time.time(), rss_mb(pid)
    after = metrics(server.url)
    p50, count = histogram_quantile(after, "intent_tick_duration_ms", 0.50)
    p99, _ = histogram_quantile(after, "intent_tick_duration_ms", 0.99)
    ticks = count - ticks0
    expected = (t1 - t0) * json.load(open(site))["rates"]["tracking_hz"]
    print(f"ticks in the window: {ticks:.0f} of {expected:.0f} due at the site's rate; "
          f"late (over a period after due): {value(after, 'intent_ticks_late_total') - late0:.0f}; "
          f"periods dropped (clock over 1 s behind): {value(after, 'intent_tick_periods_dropped_total'):.0f}")
    print(f"tick duration since start (histogram bounds): p50 <= {p50} ms, p99 <= {p99} ms over {count:.0f} ticks")
    for stage in ("local_tracking", "fusion", "inference", "prediction", "snapshot"):
        m = re.search(r'intent_stage_latency_ms\{stage="' + stage + r'",stat="mean"\} (\S+)', after)
        print(f"  stage {stage}: mean {float(m.group(1)):.1f} ms (last 100)" if m else f"  stage {stage}: n/a")
    print(f"intentd CPU: {100 * (cpu1 - cpu0) / (t1 - t0):.0f} % (200 % = both cores); "
          f"RSS {rss0:.0f} MB at start, {rss1:.0f} MB at end, {rss_max:.0f} MB max")
    sent = value(after, "intent_stream_bytes_sent_total") - value(before, "intent_stream_bytes_sent_total")
    print(f"stream bytes sent: {sent / 1e6:.1f} MB ({sent / (t1 - t0) / 1e6:.2f} MB/s, all clients); "
          f"messages replaced for slow readers: {value(after, 'intent_stream_messages_replaced_total'):.0f}")
    start = 0
    for label, n in zip(labels, (n_json, n_cbor, n_compact, clients - n_json - n_cbor - n_compact)):
        group = per_client[start:start + n]
        start += n
        if not group:
            continue
        rates = sorted(size / seconds for size, _ in group)
        msgs = sorted(m / seconds for _, m in group)
        print(f"  {n:3d} x {label:40}: {rates[len(rates) // 2] / 1e3:9.1f} kB/s, {msgs[len(msgs) // 2]:.1f} msgs/s "
              f"per client (median)")
    rps = re.search(r"Requests/sec:\s+(\S+)", wrk_out)
    lat = {p: re.search(rf"\s{p}%\s+(\S+)", wrk_out) for p in ("50", "99")}
    print(f"wrk -t1 -c8 GET /v1/agents: {rps.group(1) if rps else '?'} requests/s, "
          f"p50 {lat['50'].group(1) if lat['50'] else '?'}, p99 {lat['99'].group(1) if lat['99'] else '?'}")
finally:
    server.stop()
stall("after")
