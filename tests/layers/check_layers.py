#!/usr/bin/env python3
"""Fails on an include of a higher layer (docs/architecture.md, "Layers").

    check_layers.py SOURCE_DIR          every #include "..." of core/, libs/, server/, clients/
    check_layers.py --self-test         the check finds planted upward includes and folder cycles

Every folder has a layer; a file may include its own folder and lower layers only, so there is
no folder cycle either. The libraries under libs/ are also separated by the build (each has its
own include root); this check covers what one CMake target cannot: the folders inside core/ and
server/, and core/ never reaching up into libs/ or server/.
"""

import os
import re
import sys
import tempfile

# Lower first. Within a tier, a folder may include the folders listed before it.
CORE = ["common", "geometry", "metrics", "motion", "inference", "tracking", "vision", "eval", "planning", "sim"]
# libs: each may use core, observability and json; none another library.
LIBS = ["observability", "json", "runtime", "data", "mcap", "dds", "client", "cli"]
SERVER = ["site", "cameras", "robots", "snapshot", "pipeline", "runner", "recording", "dds", "http", "app", "intentd"]
LEAF_LIBS = ("observability", "json")
# Headers idlc generates from schemas/idl (libs/dds), and protoc from Foxglove's schemas.
GENERATED = {"belief.h": "libs/dds", "ros2_geometry.h": "libs/dds", "standby.h": "libs/dds",
             "intent_msgs.h": "libs/dds"}

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def rank(unit):
    """A sortable layer for a unit ('core/tracking', 'libs/data', 'server/http', 'clients/eval')."""
    tier, _, folder = unit.partition("/")
    if tier == "core":
        return (0, CORE.index(folder))
    if tier == "libs":
        return (1, 0 if folder in LEAF_LIBS else 1)
    if tier == "server":
        return (2, SERVER.index(folder))
    return (3, 0)


def unit_of_file(rel):
    parts = rel.split("/")
    if parts[0] in ("core", "libs", "server", "clients") and len(parts) > 2:
        return parts[0] + "/" + parts[1]
    return None


def unit_of_include(spelling, including_file, root):
    """The unit a spelling resolves to, or None when it is the file's own folder or not ours."""
    if spelling in GENERATED:
        return GENERATED[spelling]
    parts = spelling.split("/")
    if parts[0] == "intent" and len(parts) > 2 and parts[1] in LIBS:
        return "libs/" + parts[1]
    if os.path.exists(os.path.join(os.path.dirname(including_file), spelling)):
        return None  # beside the file: its own folder
    tier = unit_of_file(os.path.relpath(including_file, root)).split("/")[0]
    if len(parts) > 1:
        # core's root is core/, server's is server/; libs and clients see core's folders.
        if parts[0] in CORE and os.path.isdir(os.path.join(root, "core", parts[0])):
            if tier != "server" or parts[0] not in SERVER:
                return "core/" + parts[0]
        if parts[0] in SERVER and os.path.isdir(os.path.join(root, "server", parts[0])):
            return "server/" + parts[0]
    return None


def allowed(src, dst):
    if src == dst:
        return True
    s_tier, d_tier = src.split("/")[0], dst.split("/")[0]
    if s_tier == "libs" and d_tier == "libs":
        return dst.split("/")[1] in LEAF_LIBS  # libraries stand side by side, on the leaves
    if s_tier == "clients" and d_tier == "server":
        return False  # programs use core and libs; the service is intentd's
    return rank(dst) < rank(src)


def check(root):
    problems = []
    for tier in ("core", "libs", "server", "clients"):
        for dirpath, dirs, files in os.walk(os.path.join(root, tier)):
            dirs[:] = [d for d in dirs if d != "node_modules"]
            for name in files:
                if not re.search(r"\.(h|cpp|c|cc|in)$", name):
                    continue
                path = os.path.join(dirpath, name)
                rel = os.path.relpath(path, root)
                src = unit_of_file(rel)
                if src is None:
                    continue
                text = open(path, errors="replace").read()
                for m in INCLUDE.finditer(text):
                    dst = unit_of_include(m.group(1), path, root)
                    if dst is None or allowed(src, dst):
                        continue
                    line = text.count("\n", 0, m.start()) + 1
                    problems.append('%s:%d: %s (%s) includes "%s" (%s): a higher layer or a side branch'
                                    % (rel, line, src, "layer %d.%d" % rank(src), m.group(1), dst))
    return problems


def self_test():
    """Plants an upward include and a side include in a small tree; both must be found."""
    with tempfile.TemporaryDirectory() as root:
        def write(rel, text):
            os.makedirs(os.path.dirname(os.path.join(root, rel)), exist_ok=True)
            with open(os.path.join(root, rel), "w") as f:
                f.write(text)
        write("core/geometry/vec2.h", "#pragma once\n")
        write("core/tracking/a.h", '#include "geometry/vec2.h"\n#include "eval/e.h"\n')  # up: eval above tracking
        write("core/eval/e.h", '#include "tracking/a.h"\n')
        write("libs/data/include/intent/data/d.h", '#include "intent/dds/x.h"\n#include "tracking/a.h"\n')
        write("libs/dds/include/intent/dds/x.h", "#pragma once\n")
        write("server/http/h.h", '#include "app/s.h"\n#include "pipeline/p.h"\n')  # up: app above http
        write("server/app/s.h", '#include "http/h.h"\n#include "intent/data/d.h"\n')
        write("server/pipeline/p.h", "#pragma once\n")
        write("clients/eval/m.cpp", '#include "intent/data/d.h"\n')
        found = check(root)
        expected = ["core/tracking/a.h:2", "libs/data/include/intent/data/d.h:1", "server/http/h.h:1"]
        ok = len(found) == len(expected) and all(any(f.startswith(e + ":") for f in found) for e in expected)
        for f in found:
            print("  found: " + f)
        print("self-test: %s (%d planted upward includes, %d found)" % ("ok" if ok else "FAILED", len(expected), len(found)))
        return 0 if ok else 1


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    problems = check(sys.argv[1])
    for p in problems:
        print(p)
    print("%d upward includes" % len(problems))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
