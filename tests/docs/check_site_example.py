#!/usr/bin/env python3
"""The example site of docs/site-config.md is a site intentd runs (people tracked, goals as
written), and the refusal the page quotes is what intentd says for a bad goal radius.

usage: check_site_example.py INTENTD SOURCE_DIR
"""
import json
import os
import re
import subprocess
import sys
import tempfile
import urllib.request

intentd, source = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(source, "tests", "python"))
from intentd_process import Intentd  # noqa: E402

with open(os.path.join(source, "docs", "site-config.md")) as f:
    page = f.read()
blocks = re.findall(r"```json\n(.*?)```", page, re.S)
if not blocks:
    sys.exit("docs/site-config.md has no ```json example")
site = json.loads(blocks[0])

with tempfile.TemporaryDirectory() as tmp:
    path = os.path.join(tmp, "site.json")
    with open(path, "w") as f:
        json.dump(site, f)
    server = Intentd(intentd, ["--site", path])
    try:
        server.wait_for_agents()
        with urllib.request.urlopen(server.url + "/v1/health", timeout=5) as r:
            health = json.loads(r.read())
        with urllib.request.urlopen(server.url + "/v1/goals", timeout=5) as r:
            goals = json.loads(r.read())["goals"]
    finally:
        server.stop()
    assert health["site"] == site["name"], health
    assert health["cameras"] == len(site["cameras"]), health
    assert [g["name"] for g in goals] == [g["name"] for g in site["goals"]], goals
    print(f"ok   the example runs: site {health['site']}, {health['agents']} agents, {len(goals)} goals")

    site["goals"][1]["radius"] = -1
    with open(path, "w") as f:
        json.dump(site, f)
    r = subprocess.run([intentd, "--site", path, "--port", "0", "--duration", "1"], capture_output=True, text=True)
    quoted = "refused at /goals/1/radius: must be in [0.05, 10], got -1"
    assert r.returncode == 1, (r.returncode, r.stderr)
    assert quoted in r.stderr, r.stderr
    assert quoted in page, "the page no longer quotes intentd's refusal"
    print("ok   a bad radius is refused as the page says")
