#!/bin/sh
# intent-eval tracking --wildtrack on the real WILDTRACK annotations: fusion of a filter per view
# beats all views in one Kalman tracker, stays above the measured floor, and --drop is
# deterministic for a seed.
set -eu
eval_bin=$1
data=$2/wildtrack
if [ ! -d "$data/annotations_positions" ]; then
  echo "SKIP: WILDTRACK data not found at $data (set INTENT_DATA_DIR)"
  exit 77
fi
# Measured 2026-12-12 with the PETS defaults: fusion MOTA 77.9, naive -204.7. The floor leaves
# 5 points for harmless changes elsewhere in the tracker.
one=$("$eval_bin" tracking --wildtrack "$data" --json)
echo "$one" | python3 -c '
import json, sys
r = json.load(sys.stdin)
assert r["dataset"] == "wildtrack" and r["frames"] == 200 and r["drop"] == 0, r
assert r["mota"] > r["naive"]["mota"], (r["mota"], r["naive"]["mota"])
assert r["mota"] > 72.9, r
print("wildtrack p 0: fusion", round(r["mota"], 1), "naive", round(r["naive"]["mota"], 1))
'
a=$("$eval_bin" tracking --wildtrack "$data" --drop 0.3 --seed 7 --json)
b=$("$eval_bin" tracking --wildtrack "$data" --drop 0.3 --seed 7 --json)
echo "$a" | python3 -c '
import json, sys
a, b = (json.loads(line) for line in sys.stdin)
for k in ("mota", "fp", "fn", "idsw", "boxes_dropped"):
    assert a[k] == b[k], (k, a[k], b[k])
assert 0.25 < a["boxes_dropped"] / (a["boxes_dropped"] + a["boxes_kept"]) < 0.35, a
print("wildtrack p 0.3 seed 7: fusion", round(a["mota"], 1), "naive", round(a["naive"]["mota"], 1))
' <<JSON
$a
$b
JSON
# --seeds: each seed's run as --seed gives it (seed 1 is the default run above), and the spread.
# --seed seeds the filters too, so two seeds are two different runs.
"$eval_bin" tracking --wildtrack "$data" --seeds 1,2 --json | python3 -c '
import json, sys
s = json.load(sys.stdin)
one = json.loads(sys.argv[1])
assert [r["seed"] for r in s["runs"]] == [1, 2], s
for k in ("mota", "motp", "idf1", "fp", "fn", "idsw"):
    assert s["runs"][0][k] == one[k], (k, s["runs"][0][k], one[k])
    assert s["min"][k] <= s["mean"][k] <= s["max"][k], (k, s)
    assert abs(s["mean"][k] - (s["runs"][0][k] + s["runs"][1][k]) / 2) < 1e-9, (k, s)
a, b = s["runs"]
assert any(a[k] != b[k] for k in ("motp", "fp", "fn", "idsw")), s
print("wildtrack seeds 1,2: MOTA", round(s["mean"]["mota"], 2), "IDF1", round(s["mean"]["idf1"], 2))
' "$one"
rc=0
"$eval_bin" tracking --wildtrack "$data" --seeds 1,1 2>/dev/null || rc=$?
if [ "$rc" -ne 2 ]; then echo "--seeds 1,1: exit $rc, want 2 (a usage error)"; exit 1; fi
rc=0
"$eval_bin" tracking --wildtrack "$data" --drop 1.5 2>/dev/null || rc=$?
if [ "$rc" -ne 2 ]; then echo "--drop 1.5: exit $rc, want 2 (a usage error)"; exit 1; fi
echo ok
