#!/usr/bin/env python3
"""The Dockerfile's build stage runs what CI runs: scripts/setup.sh, then the same CMake
configure and build commands as scripts/test.sh (which .ci/run calls). No engine needed.

usage: check_dockerfile.py SOURCE_DIR
"""
import re
import shlex
import sys

source = sys.argv[1]
failures = []


def expect(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def instructions(text):
    """(keyword, argument) per instruction, continuation lines joined, comments dropped."""
    out, current = [], ""
    for line in text.splitlines():
        if not current and (not line.strip() or line.lstrip().startswith("#")):
            continue
        current += line.rstrip("\\").strip() + " "
        if not line.rstrip().endswith("\\"):
            word, _, arg = current.strip().partition(" ")
            out.append((word.upper(), arg.strip()))
            current = ""
    return out


def cmake_commands(text):
    """Every 'cmake ...' command (lines joined, split at && and ;) as a token list."""
    found = []
    for line in text.replace("\\\n", " ").splitlines():
        for part in re.split(r"&&|;", line):
            if part.strip().startswith("cmake "):
                found.append(shlex.split(part, comments=True))
    return found


with open(f"{source}/docker/Dockerfile") as f:
    docker = instructions(f.read())
with open(f"{source}/scripts/test.sh") as f:
    test_sh = f.read()

stages = [i for i, (k, _) in enumerate(docker) if k == "FROM"]
expect(len(stages) >= 2, "multi-stage: a build stage and a runtime stage")
build = docker[stages[0]:stages[1]] if len(stages) >= 2 else docker
runtime = docker[stages[-1]:]
expect(build[0][1].startswith("debian:bookworm") and runtime[0][1].startswith("debian:bookworm"),
       "both stages are Debian 12 (bookworm)")
build_runs = " && ".join(a for k, a in build if k == "RUN")
expect(re.search(r"(^|&& |\s)\./scripts/setup\.sh(\s|$)", build_runs) is not None,
       "build stage runs ./scripts/setup.sh")
expect("./scripts/setup.sh" in test_sh, "scripts/test.sh runs ./scripts/setup.sh too")

# The release section of test.sh: the first configure and the first build.
ci = [c for c in cmake_commands(test_sh.split("== sanitizer")[0])]
ci = [[t for t in c if t != '"${data_args[@]}"' and t != "${data_args[@]}"] for c in ci]
img = cmake_commands(build_runs)
ci_configure = next((c for c in ci if "-S" in c), None)
img_configure = next((c for c in img if "-S" in c), None)
expect(ci_configure is not None and ci_configure == img_configure,
       f"same CMake configure: CI {ci_configure} / image {img_configure}")
ci_build = next((c for c in ci if "--build" in c), [])
img_build = next((c for c in img if "--build" in c), [])
expect(ci_build[:3] == img_build[:3] == ["cmake", "--build", "build"], "same CMake build of build/")

runtime_runs = " ".join(a for k, a in runtime if k == "RUN")
expect("-dev" not in runtime_runs and "setup.sh" not in runtime_runs and "build-essential" not in runtime_runs,
       "runtime stage installs no -dev packages or toolchain")
copies = [a for k, a in runtime if k == "COPY"]
expect(all("--from=" in a or "runtime-packages" in a for a in copies) and
       not any(re.search(r"--from=\S+ /src/? ", a + " ") for a in copies),
       "runtime stage copies only chosen build outputs, never the whole tree")
for wanted in ("/out/bin/", "/src/web/", "/src/server/sites/"):
    expect(any(wanted in a for a in copies), f"runtime stage holds {wanted}")

# Every file the Dockerfile copies exists and is not excluded from the build context.
import fnmatch  # noqa: E402
import os  # noqa: E402
with open(f"{source}/.dockerignore") as f:
    ignored = [l.strip() for l in f if l.strip() and not l.startswith("#")]
for k, a in docker:
    if k != "COPY":
        continue
    parts = [p for p in a.split() if not p.startswith("--")]
    sources = parts[:-1]
    for src in sources:
        if "--from=build" in a:
            if not src.startswith("/src/"):
                continue  # a build output, not a file of the tree
            src = src[len("/src/"):]
        rel = src.rstrip("/")
        if rel in ("", "."):
            continue
        expect(os.path.exists(os.path.join(source, rel)), f"COPY source {rel} exists")
        expect(not any(fnmatch.fnmatch(rel, pat) or rel.startswith(pat.rstrip("/") + "/") for pat in ignored),
               f"COPY source {rel} is in the build context (.dockerignore)")

if failures:
    sys.exit(1)
