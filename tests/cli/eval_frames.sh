#!/bin/sh
# intent-eval tracking --setup frames: people detected in PETS09-S2L1 view 1's raw frames by
# background subtraction, tracked by PTracking's local filter, scored by CLEAR MOT. Skips
# (exit 77) where the frames are not there.
set -eu
eval_bin=$1
data=${2:-}
pets=$data/pets09_s2l1
if [ -z "$data" ] || [ ! -d "$pets/img1" ]; then
  echo "PETS frames not found under '$data': skipped"
  exit 77
fi
"$eval_bin" tracking --pets "$pets" --setup frames --tracker ptracking --json | python3 -c '
import json, sys
r = json.load(sys.stdin)
print("frames ptracking:", {k: r[k] for k in ("mota", "motp", "fp", "fn", "idsw", "detector_fps", "missing_frames")})
assert r["setup"] == "frames" and r["tracker"] == "ptracking" and r["frames"] == 795, r
assert r["missing_frames"] == [689], r["missing_frames"]
assert r["mota"] >= 60 and r["motp"] > 60, r
assert r["detector_fps"] > 14, r  # 795 frames in under a minute, with room
'
echo ok
