#!/usr/bin/env python3
"""Golden data: frozen outputs of the product on frozen inputs, compared record by record.

    golden.py check  NAME... --bin BUILD/bin [--data ../shared/data]   exit 1 on a difference
    golden.py update [NAME...] --bin BUILD/bin [--data ../shared/data] rewrite, show what moved
    golden.py list

Each golden is one command of the product (intent-eval, intent-golden-demo) and the file it
wrote when the golden was made. `check` reruns the command and compares its output with the file
record by record: records are keyed (a track by frame and id, a posterior by scene, id and
fraction, a snapshot by its line), and numbers agree within the golden's tolerance. `update` is
for an intended change: it rewrites the files and prints the records that changed, so the diff
can be read before it is committed. Exit 77 (skip) where the data set a golden reads is absent.
"""

import argparse
import csv
import io
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SKIP = 77


class Golden:
    def __init__(self, name, file, data, command, kind, tolerance, keep=None):
        self.name = name
        self.file = file              # in tests/golden/
        self.data = data              # folder under --data the command reads, or None
        self.command = command        # argv with {bin}, {data}, {out}
        self.kind = kind              # mot | csv | jsonl
        self.tolerance = tolerance    # absolute, on every number
        self.keep = keep              # csv: row filter


GOLDENS = [
    Golden("pets_mono", "pets09_s2l1_mono.txt", "pets09_s2l1",
           ["{bin}/intent-eval", "tracking", "--pets", "{data}/pets09_s2l1", "--setup", "mono", "--out", "{out}"],
           "mot", 1e-3),
    Golden("pets_multi", "pets09_s2l1_multi.txt", "pets09_s2l1",
           ["{bin}/intent-eval", "tracking", "--pets", "{data}/pets09_s2l1", "--setup", "multi", "--out", "{out}"],
           "mot", 1e-3),
    Golden("pets_frames", "pets09_s2l1_frames.txt", "pets09_s2l1",
           ["{bin}/intent-eval", "tracking", "--pets", "{data}/pets09_s2l1", "--setup", "frames", "--out", "{out}"],
           "mot", 1e-3),
    Golden("wildtrack", "wildtrack.txt", "wildtrack",
           ["{bin}/intent-eval", "tracking", "--wildtrack", "{data}/wildtrack", "--out", "{out}"],
           "mot", 1e-3),
    # The product's posteriors with the shipped fitted parameters (as-is: no fitting in the test).
    Golden("eth_ucy_posteriors", "eth_ucy_posteriors.csv", "eth_ucy",
           ["{bin}/intent-eval", "goals", "--data", "{data}/eth_ucy", "--params",
            os.path.join(HERE, "..", "..", "server", "sites", "eth_ucy_inference_params.json"),
            "--json", "--posteriors", "{out}"],
           "csv", 1e-9, keep=lambda row: row["method"] == "counterfactual"),
    Golden("demo_snapshots", "demo_snapshots.jsonl", None,
           ["{bin}/intent-golden-demo", "--ticks", "300", "--every", "30"], "jsonl", 1e-9),
]
BY_NAME = {g.name: g for g in GOLDENS}


def produce(golden, bin_dir, data_dir):
    """Runs the golden's command; returns its output text (the --out file, or stdout)."""
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out")
        argv = [a.format(bin=bin_dir, data=data_dir, out=out) for a in golden.command]
        run = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        if run.returncode != 0:
            raise RuntimeError("%s exited %d: %s" % (" ".join(argv), run.returncode, run.stderr.strip()[-2000:]))
        if "{out}" not in golden.command:
            return run.stdout
        if not os.path.exists(out):
            raise RuntimeError("%s wrote nothing to its --out file" % " ".join(argv))
        with open(out) as f:
            text = f.read()
    if golden.kind == "csv" and golden.keep:
        rows = list(csv.DictReader(io.StringIO(text)))
        buf = io.StringIO()
        writer = csv.DictWriter(buf, fieldnames=list(rows[0].keys()) if rows else [], lineterminator="\n")
        writer.writeheader()
        for row in rows:
            if golden.keep(row):
                # 10 significant digits are kept: the tolerance (1e-9) is what is compared.
                row["posterior"] = ";".join("%.10g" % float(p) for p in row["posterior"].split(";"))
                writer.writerow(row)
        text = buf.getvalue()
    return text


# --- records -------------------------------------------------------------------------------

def mot_records(text):
    """frame,id,-1,-1,-1,-1,conf,x,y,z rows keyed by (frame, id)."""
    records = {}
    for n, line in enumerate(text.splitlines(), 1):
        if not line.strip():
            continue
        f = line.split(",")
        try:
            key = (int(f[0]), int(f[1]))
            value = [float(f[7]), float(f[8])]
        except (ValueError, IndexError):
            raise ValueError("line %d: not a MOTChallenge 3D row: %r" % (n, line))
        if key in records:
            raise ValueError("line %d: frame %d id %d twice" % (n, key[0], key[1]))
        records[key] = value
    return records


def csv_records(text):
    """scene,method,id,fraction,... rows keyed by (scene, method, id, fraction)."""
    records = {}
    for n, row in enumerate(csv.DictReader(io.StringIO(text)), 2):
        try:
            key = (row["scene"], row["method"], int(row["id"]), row["fraction"])
            records[key] = [int(row["true_goal"]), int(row["interacting"])] + [float(p) for p in row["posterior"].split(";")]
        except (ValueError, KeyError, AttributeError):
            raise ValueError("line %d: not a posterior row: %r" % (n, row))
    return records


def jsonl_records(text):
    records = {}
    for n, line in enumerate(text.splitlines(), 1):
        if line.strip():
            try:
                records[n] = json.loads(line)
            except ValueError as e:
                raise ValueError("line %d: not JSON: %s" % (n, e))
    return records


READERS = {"mot": mot_records, "csv": csv_records, "jsonl": jsonl_records}


def differences(a, b, tolerance, path=""):
    """Paths where two values differ beyond the tolerance (numbers) or at all (the rest)."""
    if isinstance(a, bool) or isinstance(b, bool) or isinstance(a, str) or isinstance(b, str) or a is None or b is None:
        return [] if a == b else ["%s: %r -> %r" % (path or "value", a, b)]
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return [] if abs(a - b) <= tolerance else ["%s: %r -> %r" % (path or "value", a, b)]
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return ["%s: %d items -> %d" % (path or "list", len(a), len(b))]
        out = []
        for i, (x, y) in enumerate(zip(a, b)):
            out += differences(x, y, tolerance, "%s[%d]" % (path, i))
        return out
    if isinstance(a, dict) and isinstance(b, dict):
        out = []
        for k in sorted(set(a) | set(b)):
            sub = "%s.%s" % (path, k) if path else k
            if k not in a:
                out.append("%s: added" % sub)
            elif k not in b:
                out.append("%s: removed" % sub)
            else:
                out += differences(a[k], b[k], tolerance, sub)
        return out
    return [] if a == b else ["%s: %r -> %r" % (path or "value", a, b)]


def compare(golden, old_text, new_text):
    """(lines describing every record that moved, number of records compared)."""
    read = READERS[golden.kind]
    old, new = read(old_text), read(new_text)
    report = []
    for key in sorted(set(old) | set(new), key=repr):
        if key not in new:
            report.append("record %s: removed" % (key,))
        elif key not in old:
            report.append("record %s: added %s" % (key, json.dumps(new[key])[:200]))
        else:
            diff = differences(old[key], new[key], golden.tolerance)
            if diff:
                shown = "; ".join(diff[:4]) + ("; ... %d more" % (len(diff) - 4) if len(diff) > 4 else "")
                report.append("record %s: %s" % (key, shown))
    return report, len(set(old) | set(new))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("action", choices=["check", "update", "list"])
    parser.add_argument("names", nargs="*")
    parser.add_argument("--bin", help="the build's bin folder (intent-eval, intent-golden-demo)")
    parser.add_argument("--data", default=os.environ.get("INTENT_DATA_DIR", os.path.join(HERE, "..", "..", "..", "shared", "data")))
    parser.add_argument("--show", type=int, default=20, help="changed records printed per golden (default 20)")
    args = parser.parse_args()
    if args.action == "list":
        for g in GOLDENS:
            print("%-20s %-26s %s (tolerance %g)" % (g.name, g.file, " ".join(g.command), g.tolerance))
        return 0
    if not args.bin:
        parser.error("--bin is needed to %s" % args.action)
    unknown = [n for n in args.names if n not in BY_NAME]
    if unknown:
        parser.error("no golden named %s (golden.py list)" % ", ".join(unknown))
    if args.action == "check" and not args.names:
        parser.error("check needs the goldens' names (or update to rewrite them all)")
    chosen = [BY_NAME[n] for n in args.names] if args.names else GOLDENS

    failed = skipped = 0
    for g in chosen:
        if g.data and not os.path.isdir(os.path.join(args.data, g.data)):
            print("%s: SKIP, %s not found under %s (set --data or INTENT_DATA_DIR)" % (g.name, g.data, args.data))
            skipped += 1
            continue
        path = os.path.join(HERE, g.file)
        try:
            new_text = produce(g, args.bin, args.data)
        except RuntimeError as e:
            print("%s: %s" % (g.name, e))
            failed += 1
            continue
        old_text = open(path).read() if os.path.exists(path) else ""
        try:
            report, compared = compare(g, old_text, new_text)
        except ValueError as e:
            # Either side: the golden file (hand-edited, merged) or the product's output.
            print("%s: tests/golden/%s or the output of %s: %s" % (g.name, g.file, g.command[0].format(bin=args.bin), e))
            failed += 1
            continue
        if args.action == "check":
            if report:
                failed += 1
                print("%s: %d of %d records differ from tests/golden/%s (tolerance %g):" % (g.name, len(report), compared, g.file, g.tolerance))
                for line in report[:args.show]:
                    print("  " + line)
                print("  (an intended change? tests/golden/golden.py update %s --bin %s)" % (g.name, args.bin))
            else:
                print("%s: %d records match tests/golden/%s" % (g.name, compared, g.file))
        else:
            with open(path, "w") as f:
                f.write(new_text)
            print("%s: %d of %d records changed -> tests/golden/%s" % (g.name, len(report), compared, g.file))
            for line in report[:args.show]:
                print("  " + line)
    if args.action == "update":
        subprocess.run(["git", "-C", HERE, "diff", "--stat", "--", "."])
    if failed:
        return 1
    return SKIP if skipped == len(chosen) else 0


if __name__ == "__main__":
    sys.exit(main())
