#!/usr/bin/env python3
"""Function bodies over 80 lines (CONTRIBUTING.md, "Style"), as a ratchet.

    check_function_length.py SOURCE_DIR    fails on a body over 80 lines that is not in KNOWN,
                                           on one in KNOWN that has grown past its length there,
                                           and on one in KNOWN that is no longer over the limit
    check_function_length.py --self-test   the scan finds a planted long function and skips
                                           namespaces, classes and short bodies

The scan matches braces in the .cpp and .h files of core/, libs/, server/ and clients/ (not
tests/, not generated code), with comments, strings and character literals blanked: a body is a
brace block whose enclosing blocks are all namespaces, classes, structs or enums. It is a scan,
not a parser, and it is meant for this tree's style (one function a block, clang-format's
layout). KNOWN lists what was over the limit when the check came in (2026-12-18) and is not
split yet; a split one must leave it (the check says so), and nothing is ever added to it.
"""

import os
import re
import sys
import tempfile

LIMIT = 80
# (file, first line of the body as it reads after strip(), at most 60 characters): lines then.
# Empty since every listed body was split (2026-12-18): any body over the limit fails.
KNOWN = {
}
ROOTS = ("core", "libs", "server", "clients")
SCOPE = re.compile(r"(namespace\b|extern \"C\"|(template\s*<[^>]*>\s*)?(struct|class|enum|union)\b)")


def blank(line):
    line = re.sub(r'"(\\.|[^"\\])*"', '""', line)
    line = re.sub(r"'(\\.|[^'\\])'", "''", line)
    return re.sub(r"//.*", "", line)


def long_bodies(text):
    """(first line of the body, its length in lines) for each function body over LIMIT lines."""
    found, stack, in_comment = [], [], False
    lines = text.split("\n")
    for i, raw in enumerate(lines):
        line = raw
        if in_comment:
            end = line.find("*/")
            if end < 0:
                continue
            line, in_comment = line[end + 2:], False
        line = re.sub(r"/\*.*?\*/", "", blank(line))
        if "/*" in line:
            line, in_comment = line[:line.index("/*")], True
        for ch in line:
            if ch == "{":
                head = raw.strip()
                stack.append(("scope" if SCOPE.match(head) else "block", i, head[:60]))
            elif ch == "}" and stack:
                kind, start, head = stack.pop()
                if kind == "block" and all(k == "scope" for k, _, _ in stack) and i - start + 1 > LIMIT:
                    found.append((head, i - start + 1))
    return found


def scan(source_dir):
    results = []
    for root in ROOTS:
        for folder, _, files in os.walk(os.path.join(source_dir, root)):
            if "/gen" in folder or "node_modules" in folder:
                continue
            for name in sorted(files):
                if name.endswith((".cpp", ".h")):
                    path = os.path.join(folder, name)
                    rel = os.path.relpath(path, source_dir)
                    with open(path, encoding="utf-8") as f:
                        results += [(rel, head, n) for head, n in long_bodies(f.read())]
    return results


def check(source_dir, known_bodies=None):
    known_bodies = KNOWN if known_bodies is None else known_bodies
    problems, found = [], set()
    for rel, head, n in scan(source_dir):
        found.add((rel, head))
        known = known_bodies.get((rel, head))
        if known is None:
            problems.append(f"{rel}: a function of {n} lines (over {LIMIT}): {head}")
        elif n > known:
            problems.append(f"{rel}: {head} grew to {n} lines (it was {known}; split it, do not grow it)")
    for rel, head in sorted(set(known_bodies) - found):
        problems.append(f"{rel}: {head} is no longer over {LIMIT} lines: remove it from KNOWN")
    return problems


def self_test():
    long_body = "int f() {\n" + "  x();\n" * (LIMIT + 5) + "}\n"
    short = "int g() {\n  return 1;\n}\n"
    text = "namespace a {\nstruct S {\n" + long_body + "};\n" + short + "}  // namespace a\n"
    text += "// not code: {\n/* nor { this */\nconst char* s = \"{\";\n"
    found = long_bodies(text)
    assert found == [("int f() {", LIMIT + 7)], found
    with tempfile.TemporaryDirectory() as d:
        os.makedirs(os.path.join(d, "core", "x"))
        with open(os.path.join(d, "core", "x", "planted.cpp"), "w") as f:
            f.write(text)
        problems = check(d, {})
        assert len(problems) == 1 and "planted.cpp" in problems[0], problems
        planted = ("core/x/planted.cpp", "int f() {")
        assert check(d, {planted: LIMIT + 7}) == [], check(d, {planted: LIMIT + 7})
        problems = check(d, {planted: LIMIT + 6})
        assert len(problems) == 1 and "grew" in problems[0], problems
        problems = check(d, {planted: LIMIT + 7, ("core/x/split.cpp", "int g() {"): LIMIT + 9})
        assert len(problems) == 1 and "split.cpp" in problems[0] and "remove it" in problems[0], problems
    print("self-test: a planted long function is found, a listed one that grew or was split is named; "
          "namespaces, classes, comments and strings are not")


def main():
    if sys.argv[1:] == ["--self-test"]:
        self_test()
        return 0
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    problems = check(sys.argv[1])
    for p in problems:
        print(p)
    print(f"{len(problems)} functions over {LIMIT} lines beyond the known list ({len(KNOWN)} known)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
