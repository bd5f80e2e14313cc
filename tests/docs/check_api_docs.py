#!/usr/bin/env python3
"""docs/api.md against the real server: every path and method of intentd's /openapi.json has a
'### METHOD PATH' section naming its schema files and every status code it answers; every
documented section is a real endpoint (or marked as coming with an issue); every file in
schemas/ is mentioned.

usage: check_api_docs.py INTENTD SOURCE_DIR
"""
import json
import os
import re
import sys
import urllib.request

intentd, source = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(source, "tests", "python"))
from intentd_process import Intentd  # noqa: E402

with open(os.path.join(source, "docs", "api.md")) as f:
    doc = f.read()
sections = {}
for m in re.finditer(r"^### (GET|PUT|POST|DELETE|PATCH) (\S+)(.*)$", doc, re.M):
    end = doc.find("\n#", m.end())
    sections[(m.group(1), m.group(2))] = (m.group(3), doc[m.end():end if end >= 0 else len(doc)])

server = Intentd(intentd, ["--demo"])
try:
    with urllib.request.urlopen(server.url + "/openapi.json", timeout=5) as r:
        api = json.loads(r.read())
finally:
    server.stop()

failures = []


def expect(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def schema_files(node):
    if isinstance(node, dict):
        for k, v in node.items():
            if k == "$ref" and isinstance(v, str):
                yield v.rsplit("/", 1)[-1].split("#")[0]
            else:
                yield from schema_files(v)
    elif isinstance(node, list):
        for v in node:
            yield from schema_files(v)


# Schemas the "## Conventions" section describes (the error body) hold for every section.
conventions = re.search(r"^## Conventions\n(.*?)^## ", doc, re.M | re.S)
general = conventions.group(1) if conventions else ""

served = set()
for path, ops in api["paths"].items():
    for method, op in ops.items():
        key = (method.upper(), path)
        served.add(key)
        if key not in sections:
            expect(False, f"{method.upper()} {path} has a section in docs/api.md")
            continue
        body = sections[key][1]
        missing_codes = [c for c in op.get("responses", {}) if c not in body]
        missing_schemas = sorted({s for s in schema_files(op) if s not in body and s not in general})
        expect(not missing_codes and not missing_schemas,
               f"{method.upper()} {path}: documented" +
               (f", missing status {missing_codes}" if missing_codes else "") +
               (f", missing schema {missing_schemas}" if missing_schemas else ""))

for key, (marker, _) in sections.items():
    expect(key in served or re.search(r"\*\(issue \d+\)\*", marker) is not None,
           f"{key[0]} {key[1]} in docs/api.md is served (or marked with its issue)")

for name in sorted(os.listdir(os.path.join(source, "schemas"))):
    if name.endswith(".schema.json"):
        expect(name in doc, f"schemas/{name} is mentioned in docs/api.md")

expect(len(served) >= 10, f"the server describes {len(served)} operations")
if failures:
    print(f"{len(failures)} problem(s): docs/api.md and /openapi.json disagree")
    sys.exit(1)
