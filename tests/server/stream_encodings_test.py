#!/usr/bin/env python3
"""WS /v1/stream's encodings and connect-time subscriptions against the real intentd, with real
WebSocket clients (Debian's python3-websockets) and CBOR decoding (python3-cbor2).

usage: stream_encodings_test.py INTENTD SOURCE_DIR   (exit 77, CTest's skip, without the packages)

Three whole-site clients (json, cbor, compact) read the same ticks: the CBOR documents are the
JSON documents, and the compact deltas add up to the JSON's agents at the stated resolutions,
in fewer bytes. Region, fields and rate in the query narrow the feed from the first message; a
bad parameter is refused with 400 and a JSON body naming it; /metrics counts ticks and bytes.
"""
import asyncio
import http.client
import json
import os
import sys
import time
import urllib.request

try:
    import cbor2
    import websockets
except ImportError as e:
    print(f"SKIP: {e.name} is not installed (apt-get install python3-websockets python3-cbor2)")
    sys.exit(77)

intentd, source = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(source, "tests", "python"))
sys.path.insert(0, os.path.join(source, "clients", "python"))
from intentd_process import Intentd  # noqa: E402
from intent_client.compact import CompactState  # noqa: E402

failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


async def collect(url, seconds):
    """(tick -> message, bytes received) for one client reading for `seconds`."""
    messages, size = {}, 0
    state = CompactState() if "encoding=compact" in url else None
    async with websockets.connect(url, max_size=2 ** 24) as ws:
        deadline = time.time() + seconds
        while time.time() < deadline:
            raw = await asyncio.wait_for(ws.recv(), 5)
            size += len(raw)
            if isinstance(raw, str):
                m = json.loads(raw)
            elif state is not None:
                m = state.apply(cbor2.loads(raw))
            else:
                m = cbor2.loads(raw)
            if m.get("type") == "tick":
                messages[m["tick"]] = m
    return messages, size


def near(a, b, tol):
    return abs(a - b) <= tol + 1e-9


def compare_compact(j, c):
    """The compact client's agents against the JSON client's, same tick."""
    if {a["id"] for a in j["agents"]} != {a["id"] for a in c["agents"]}:
        return "ids differ"
    by_id = {a["id"]: a for a in c["agents"]}
    for a in j["agents"]:
        b = by_id[a["id"]]
        if a["kind"] != b["kind"] or a["most_likely_goal"] != b["most_likely_goal"]:
            return f"{a['id']}: kind or most likely goal"
        for key, tol in (("position", 0.005), ("velocity", 0.005)):
            if not all(near(x, y, tol) for x, y in zip(a[key], b[key])):
                return f"{a['id']}: {key} {a[key]} vs {b[key]}"
        if not all(near(x["p"], y["p"], 0.005) and x["id"] == y["id"] for x, y in zip(a["goals"], b["goals"])):
            return f"{a['id']}: goals"
        if not near(a["expected_time_to_goal_s"], b["expected_time_to_goal_s"], 0.05):
            return f"{a['id']}: time to goal"
        if len(a["predicted_path"]) != len(b["predicted_path"]) or not all(
                near(p[0], q[0], 0.05) and near(p[1], q[1], 0.05) for p, q in zip(a["predicted_path"], b["predicted_path"])):
            return f"{a['id']}: path"
    return None


server = Intentd(intentd, ["--site", os.path.join(source, "tests/server/sites/crowd.json")])
try:
    server.wait_for_agents()
    ws_url = "ws" + server.url[len("http"):] + "/v1/stream"
    region = (0.0, 0.0, 6.0, 8.0)

    async def main():
        return await asyncio.gather(
            collect(ws_url, 3.0), collect(ws_url + "?encoding=cbor", 3.0), collect(ws_url + "?encoding=compact", 3.0),
            collect(ws_url + "?encoding=compact&fields=position&region=" + ",".join(map(str, region)), 3.0),
            collect(ws_url + "?region=" + ",".join(map(str, region)), 3.0),
            collect(ws_url + "?encoding=compact&rate_hz=2", 3.0))

    (js, jb), (cb, cbb), (cp, cpb), (rg, _), (rj, _), (slow, _) = asyncio.run(main())
    common = sorted(set(js) & set(cb) & set(cp))
    check(len(common) >= 10, f"the three whole-site clients share {len(common)} ticks (at least 10)")
    check(all(js[t] == cb[t] for t in common), "every CBOR document equals the JSON document of its tick")
    problems = [(t, compare_compact(js[t], cp[t])) for t in common]
    problems = [p for p in problems if p[1]]
    check(not problems, "compact deltas add up to the JSON agents at the stated resolutions"
          + (f" (first: tick {problems[0][0]}: {problems[0][1]})" if problems else ""))
    check(any(len(js[t]["agents"]) >= 5 for t in common), "the ticks compared carry agents")
    print(f"     bytes over 3 s: json {jb}, cbor {cbb}, compact {cpb} ({100.0 * cpb / max(jb, 1):.1f} % of json)")
    check(cpb < 0.35 * jb, "the compact client received under 35 % of the JSON client's bytes")

    def inside(a):
        x, y = a["position"]
        return region[0] <= x <= region[2] and region[1] <= y <= region[3]

    def off_edge(a):  # JSON positions are rounded to 0.1 mm: leave the edge itself out
        x, y = a["position"]
        return min(abs(x - region[0]), abs(x - region[2]), abs(y - region[1]), abs(y - region[3])) > 1e-3

    shared = sorted(set(js) & set(rg))
    check(bool(shared) and all({a["id"] for a in rg[t]["agents"] if off_edge(a)} ==
                               {a["id"] for a in js[t]["agents"] if inside(a) and off_edge(a)} for t in shared),
          "a compact region client holds exactly the agents inside its region")
    check(all(set(a) <= {"id", "kind", "position"} for m in rg.values() for a in m["agents"]),
          "fields=position leaves only ids, kinds and positions")
    check(bool(rj) and all(inside(a) for m in rj.values() for a in m["agents"]) and
          all("tracks" not in m for m in rj.values()),
          "a JSON region client gets only agents inside the region, no tracks")
    check(0 < len(slow) <= len(cp) / 2, f"rate_hz=2 in the query: {len(slow)} messages against {len(cp)} at full rate")

    host, port = server.url[len("http://"):].split(":")
    for query, path in (("encoding=xml", "?encoding"), ("region=1,2,3", "?region"), ("fields=position,shoe", "/fields/1"),
                        ("colour=red", "?colour")):
        conn = http.client.HTTPConnection(host, int(port), timeout=5)
        conn.request("GET", "/v1/stream?" + query, headers={
            "Upgrade": "websocket", "Connection": "Upgrade", "Sec-WebSocket-Version": "13",
            "Sec-WebSocket-Key": "dGhlIHNhbXBsZSBub25jZQ=="})
        r = conn.getresponse()
        body = r.read()
        try:
            doc = json.loads(body)
        except ValueError:
            doc = {}
        check(r.status == 400 and doc.get("path") == path and doc.get("error"),
              f"?{query} is refused with 400 naming {path} (got {r.status} {body[:120]!r})")
        conn.close()

    with urllib.request.urlopen(server.url + "/metrics", timeout=5) as r:
        metrics = r.read().decode()
    values = {line.split(" ")[0]: float(line.split(" ")[1]) for line in metrics.splitlines()
              if line and not line.startswith("#")}
    check(values.get("intent_tick_duration_ms_count", 0) > 50, "/metrics counts the ticks' durations")
    check(values.get("intent_stream_bytes_sent_total", 0) >= jb + cbb + cpb,
          "/metrics counts at least the bytes these clients received")
    check("intent_ticks_late_total" in values and "intent_tick_periods_dropped_total" in values,
          "/metrics has late ticks and dropped periods")
finally:
    server.stop()

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
