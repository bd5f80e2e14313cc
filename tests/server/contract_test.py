#!/usr/bin/env python3
"""Contract test: real intentd responses validated against schemas/*.schema.json, and the
recording's own channels (/intent/inputs, /intent/commands, read with intent-mcap cat) too.

usage: contract_test.py INTENTD SOURCE_DIR
Exits 77 (CTest's skip) when python3-jsonschema is not installed.
"""
import json
import os
import shutil
import subprocess
import tempfile
import sys
import time
import urllib.error
import urllib.request
import warnings

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mini_ws import MiniWs  # noqa: E402

try:
    import jsonschema
except ImportError:
    print("SKIP: python3-jsonschema is not installed (scripts/setup.sh installs it)")
    sys.exit(77)

# RefResolver is deprecated in newer jsonschema releases but is what Debian 12's 4.10 offers.
warnings.filterwarnings("ignore", category=DeprecationWarning)
intentd, source = sys.argv[1], sys.argv[2]
schema_dir = os.path.join(source, "schemas")
store = {}
for name in os.listdir(schema_dir):
    if name.endswith(".schema.json"):
        with open(os.path.join(schema_dir, name)) as f:
            doc = json.load(f)
        store[doc["$id"]] = doc
BASE = "https://intent.invalid/schemas/"
failures = []


def check(instance, schema_name, what):
    schema = store[BASE + schema_name]
    resolver = jsonschema.RefResolver(base_uri=schema["$id"], referrer=schema, store=store)
    validator = jsonschema.Draft7Validator(schema, resolver=resolver)
    errors = sorted(validator.iter_errors(instance), key=lambda e: list(e.path))
    for e in errors[:3]:
        failures.append(f"{what}: {'/'.join(map(str, e.path))}: {e.message[:200]}")
    print(("ok   " if not errors else "FAIL ") + what)


for schema in store.values():
    jsonschema.Draft7Validator.check_schema(schema)

for site in ("server/sites/demo.json", "server/sites/pets09_s2l1.json", "server/sites/pets09_s2l1_dds.json",
             "server/sites/pets09_s2l1_frames.json", "tests/server/sites/crowd.json",
             "tests/bench/sites/hall100.json", "tests/bench/sites/concourse1000.json"):
    with open(os.path.join(source, site)) as f:
        check(json.load(f), "site.schema.json", site)

TOKEN = "contract-token"
env = dict(os.environ, INTENT_TOKEN=TOKEN)
recordings = tempfile.mkdtemp(prefix="intent_contract_")
proc = subprocess.Popen([intentd, "--site", os.path.join(source, "tests/server/sites/crowd.json"), "--port", "0",
                         "--recordings-dir", recordings],
                        stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, env=env, text=True)
try:
    line = proc.stdout.readline()
    url = line.strip().split("listening on ")[1]
    host, port = url[len("http://"):].split(":")

    def call(method, path, body=None, token=None):
        req = urllib.request.Request(url + path, method=method,
                                     data=None if body is None else json.dumps(body).encode())
        if token:
            req.add_header("Authorization", "Bearer " + token)
        try:
            with urllib.request.urlopen(req, timeout=5) as r:
                return r.status, json.loads(r.read())
        except urllib.error.HTTPError as e:
            return e.code, json.loads(e.read())

    deadline = time.time() + 5
    while time.time() < deadline and not call("GET", "/v1/agents")[1]["agents"]:
        time.sleep(0.1)

    check(call("GET", "/v1/health")[1], "health.schema.json", "GET /v1/health")
    check(call("GET", "/v1/site")[1], "site.schema.json", "GET /v1/site")
    check(call("GET", "/v1/cameras")[1], "cameras.schema.json", "GET /v1/cameras")
    check(call("GET", "/v1/robots")[1], "robots.schema.json", "GET /v1/robots")
    status, body = call("POST", "/v1/robots/nobody/goal", {"position": [1, 1]}, TOKEN)
    assert status == 404, status
    check(body, "error.schema.json", "POST /v1/robots/nobody/goal")
    agents = call("GET", "/v1/agents")[1]
    check(agents, "agents.schema.json", "GET /v1/agents")
    for a in agents["agents"][:3]:
        check(call("GET", "/v1/agents/" + a["id"])[1], "agent.schema.json", "GET /v1/agents/" + a["id"])
    check(call("GET", "/v1/tracks")[1], "tracks.schema.json", "GET /v1/tracks")
    goals = call("GET", "/v1/goals")[1]
    check(goals, "goals.schema.json", "GET /v1/goals")
    # Recording from here on: the posted detections and the goal change below are in its inputs.
    start = {"action": "start", "name": "contract"}
    check(start, "recording_control.schema.json", "POST /v1/recordings body")
    status, started = call("POST", "/v1/recordings", start, TOKEN)
    assert status == 200, (status, started)
    check(started, "recording_state.schema.json", "POST /v1/recordings start answer")
    detections = {"camera": "door", "stamp": 1.5, "points": [[6.0, 4.0]]}
    check(detections, "detections.schema.json", "POST /v1/detections body")
    status, accepted = call("POST", "/v1/detections", detections, TOKEN)
    assert status == 202, status
    check(accepted, "detections_accepted.schema.json", "POST /v1/detections answer")
    status, put = call("PUT", "/v1/goals", goals, TOKEN)
    assert status == 200, status
    check(put, "goals.schema.json", "PUT /v1/goals answer")
    check(call("GET", "/v1/recordings")[1], "recordings.schema.json", "GET /v1/recordings")
    time.sleep(0.5)
    status, stopped = call("POST", "/v1/recordings", {"action": "stop"}, TOKEN)
    check(stopped, "recording_state.schema.json", "POST /v1/recordings stop answer")

    def recorded(topic):
        out = subprocess.run([os.path.join(os.path.dirname(intentd), "intent-mcap"), "cat",
                              os.path.join(recordings, "contract.mcap"), topic],
                             capture_output=True, text=True, timeout=30, check=True).stdout
        return [json.loads(line) for line in out.splitlines()]

    inputs = recorded("/intent/inputs")
    changed = [i for i in inputs if "goals" in i]
    posted = [i for i in inputs if any(d["ground"] == [6.0, 4.0] for c in i["cameras"] for d in c["detections"])]
    assert len(changed) == 1 and len(posted) == 1, (len(changed), len(posted))
    for i in [inputs[0], changed[0], posted[0]] + inputs[1::10]:
        check(i, "recording_inputs.schema.json", "/intent/inputs tick %d" % i["tick"])
    commands = recorded("/intent/commands")
    assert {c["robot"] for c in commands} == {"r1", "r2"}, {c["robot"] for c in commands}
    for c in commands[:2] + commands[2::20]:
        check(c, "recording_commands.schema.json", "/intent/commands %s at %.3f" % (c["robot"], c["stamp"]))
    for method, path, body, token, code in [("GET", "/v1/agents/nobody", None, None, 404),
                                            ("PUT", "/v1/goals", goals, None, 401),
                                            ("PUT", "/v1/goals", {"goals": [{"id": "x"}]}, TOKEN, 400),
                                            ("DELETE", "/v1/goals", None, None, 405)]:
        status, err = call(method, path, body, token)
        assert status == code, (path, status)
        check(err, "error.schema.json", f"{method} {path} -> {code}")

    # WS /v1/stream with a minimal client (the standard library has none).
    ws = MiniWs(host, port)
    read_message, send_message = ws.read, ws.send
    check(read_message(), "stream.schema.json", "WS /v1/stream tick")
    subscription = {"agents": [agents["agents"][0]["id"]], "fields": ["position"], "rate_hz": 5}
    check(subscription, "subscription.schema.json", "WS /v1/stream subscription")
    send_message(subscription)
    send_message({"fields": ["nope"]})
    seen = set()
    for _ in range(40):
        m = read_message()
        check(m, "stream.schema.json", "WS /v1/stream " + m["type"])
        seen.add(m["type"])
        if {"subscribed", "error", "tick"} <= seen:
            break
    ws.close()
finally:
    proc.terminate()
    proc.wait(timeout=5)
    shutil.rmtree(recordings, ignore_errors=True)

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("all responses match their schemas")
