#!/bin/sh
# intent-eval tracking: known scores on hand-made files, clear errors on bad ones, and the
# PETS ground truth scored against itself when the data is there.
set -eu
eval_bin=$1
data=${2:-}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

# Two people for 10 frames; the hypothesis misses person 2 in frames 6-10 and swaps nothing.
python3 - "$dir" <<'PY'
import sys
d = sys.argv[1]
with open(f"{d}/gt.txt", "w") as g, open(f"{d}/hyp.txt", "w") as h:
    for f in range(1, 11):
        g.write(f"{f},1,0,0,10,20,1,{0.1*f:.2f},0,0\n")
        g.write(f"{f},2,0,0,10,20,1,5,{0.1*f:.2f},0\n")
        h.write(f"{f},7,0,0,10,20,1,{0.1*f + 0.5:.2f},0,0\n")
        if f <= 5:
            h.write(f"{f},8,0,0,10,20,1,5,{0.1*f:.2f},0\n")
PY
out=$("$eval_bin" tracking --gt "$dir/gt.txt" --hyp "$dir/hyp.txt" --json)
echo "$out"
echo "$out" | python3 -c '
import json, sys
r = json.load(sys.stdin)
assert r["frames"] == 10 and r["fn"] == 5 and r["fp"] == 0 and r["idsw"] == 0, r
assert abs(r["mota"] - 75.0) < 1e-9, r["mota"]
assert abs(r["motp"] - (1 - (10 * 0.5) / 15) * 100) < 1e-6, r["motp"]
assert r["mt"] == 1 and r["ml"] == 0, r
'
# A malformed line names file and line; a hypothesis outside the truth's frames is refused.
printf '1,1,0,0,10,20,1,0,0\n' > "$dir/short.txt"
"$eval_bin" tracking --gt "$dir/gt.txt" --hyp "$dir/short.txt" 2>&1 | grep -qF "$dir/short.txt:1: expected 10 columns"
printf '1,1,0,0,10,20,1,nan,0,0\n' > "$dir/nan.txt"
"$eval_bin" tracking --gt "$dir/gt.txt" --hyp "$dir/nan.txt" 2>&1 | grep -qF "$dir/nan.txt:1: x is not a finite number"
printf '99,1,0,0,10,20,1,0,0,0\n' > "$dir/late.txt"
"$eval_bin" tracking --gt "$dir/gt.txt" --hyp "$dir/late.txt" 2>&1 | grep -qF "$dir/late.txt:1: frame 99 is not in the ground truth"
if "$eval_bin" tracking --gt "$dir/gt.txt" 2>/dev/null; then echo "missing --hyp accepted"; exit 1; fi

gt=$data/pets09_s2l1/motchallenge_3dmot2015/gt/gt.txt
if [ -n "$data" ] && [ -f "$gt" ]; then
  "$eval_bin" tracking --gt "$gt" --hyp "$gt" --json | python3 -c '
import json, sys
r = json.load(sys.stdin)
assert r["mota"] == 100.0 and r["idf1"] == 100.0 and r["frames"] == 795 and r["gt"] == 4650, r
'
  echo "PETS ground truth against itself: MOTA 100"
  # The Kalman baseline on view 1's public detections; --out writes what was scored.
  pets=$data/pets09_s2l1
  "$eval_bin" tracking --pets "$pets" --setup mono --tracker kalman --out "$dir/kalman.txt" --json | python3 -c '
import json, sys
r = json.load(sys.stdin)
assert r["setup"] == "mono" and r["frames"] == 795, r
assert r["mota"] > 70 and r["motp"] > 60, r
print("kalman mono:", round(r["mota"], 1), round(r["motp"], 1))
'
  "$eval_bin" tracking --gt "$gt" --hyp "$dir/kalman.txt" --json | python3 -c 'import json,sys; assert json.load(sys.stdin)["mota"] > 70'
  # PTracking has to earn its keep: better than the Kalman baseline on the same detections, and
  # than the paper's PTracking mono row (76.0 / 63.0).
  "$eval_bin" tracking --pets "$pets" --setup mono --tracker kalman --json > "$dir/kalman.json"
  "$eval_bin" tracking --pets "$pets" --setup mono --tracker ptracking --json | python3 -c '
import json, sys
r = json.load(sys.stdin)
k = json.load(open(sys.argv[1]))
assert r["tracker"] == "ptracking" and r["mota"] > k["mota"] and r["mota"] > 76.0 and r["motp"] > 63.0, (r, k["mota"])
print("ptracking mono:", round(r["mota"], 1), round(r["motp"], 1), "kalman:", round(k["mota"], 1))
' "$dir/kalman.json"
  # Views 1, 3 and 8 fused: better than the paper's PTracking multi row (87.4 / 72.2) over the
  # issue's rectangle, which counts people that views 3 and 8 see beyond view 1 as false. The
  # issue's own command, without --tracker: PTracking is the default.
  "$eval_bin" tracking --pets "$pets" --setup multi --json | python3 -c '
import json, sys
r = json.load(sys.stdin)
assert r["tracker"] == "ptracking", r["tracker"]
assert r["mota"] > 87.4 and r["motp"] > 72.2 and r["in_view1"]["mota"] > 90 and r["idsw"] < 20, r
b = r["breakdown"]
assert sum(b[k]["total"] for k in b if k.startswith("fp_")) == r["fp"], b
assert sum(b[k]["total"] for k in b if k.startswith("fn_")) == r["fn"], b
assert all(len(c["by_views"]) == 4 and sum(c["by_views"]) == c["total"] for c in b.values()), b
# The annotation numbers people anew when they come back into view 1, which views 3 and 8 see
# them leave and re-enter: read that way (same hypotheses, same MOTA), identity is kept.
a = r["annotated_identities"]
assert a["mota"] == r["mota"] and a["gt"] == r["gt"] and a["idf1"] > 90 and a["idf1"] > r["idf1"] + 15, a
print("ptracking multi:", round(r["mota"], 1), round(r["motp"], 1), "in view 1:", round(r["in_view1"]["mota"], 1),
      "IDF1:", round(r["idf1"], 1), "with the annotation identities:", round(a["idf1"], 1))
'
  if "$eval_bin" tracking --pets "$pets" --setup stereo 2>/dev/null; then echo "unknown setup accepted"; exit 1; fi
else
  echo "PETS data not found under '$data': skipped the real-data check"
fi
echo ok
