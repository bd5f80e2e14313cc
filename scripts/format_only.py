#!/usr/bin/env python3
"""Prints the files (one per line, from stdin) whose change since BASE is formatting only.

    format_only.py BASE < files

Formatting only: the same text once every whitespace character is removed, with the #include
lines compared as a set (clang-format sorts them within a block). scripts/tidy.sh does not
re-check such a file: a reformat cannot make a clang-tidy finding.
"""
import re
import subprocess
import sys

INCLUDE = re.compile(r"^\s*#\s*include\b.*$", re.M)


def normalised(text):
    includes = sorted(re.sub(r"\s+", "", m) for m in INCLUDE.findall(text))
    return re.sub(r"\s+", "", INCLUDE.sub("", text)), includes


def main():
    base = sys.argv[1]
    for path in (line.strip() for line in sys.stdin):
        if not path:
            continue
        old = subprocess.run(["git", "show", "%s:%s" % (base, path)], capture_output=True, text=True)
        if old.returncode != 0:
            continue  # new since BASE
        with open(path, errors="replace") as f:
            if normalised(f.read()) == normalised(old.stdout):
                print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
