#!/bin/sh
# intent-eval paths on the real ETH/UCY scenes (--protocol as-is: the leave-one-scene-out fit
# takes minutes): with --windows partial, constant velocity reproduces Schoeller et al.'s
# published 0.39 m ADE / 0.83 m FDE (RA-L 2020) within 0.03 / 0.05 m; the full windows are
# fewer and the served path is scored on the same windows as constant velocity.
set -eu
eval_bin=$1
data=$2/eth_ucy
if [ ! -d "$data" ]; then
  echo "SKIP: ETH/UCY data not found at $data (set INTENT_DATA_DIR)"
  exit 77
fi
partial=$("$eval_bin" paths --data "$data" --protocol as-is --windows partial --json)
full=$("$eval_bin" paths --data "$data" --protocol as-is --json)
python3 - "$partial" "$full" <<'PY'
import json, sys
partial, full = json.loads(sys.argv[1]), json.loads(sys.argv[2])
assert partial["windows"] == "partial" and full["windows"] == "full", (partial["windows"], full["windows"])
cv = partial["methods"]["constant_velocity_all"]
assert abs(cv["ade"] - 0.39) <= 0.03 and abs(cv["fde"] - 0.83) <= 0.05, cv
for name, scene in partial["scenes"].items():
    assert scene["constant_velocity_all"]["windows"] > full["scenes"][name]["constant_velocity_all"]["windows"], name
    n = scene["constant_velocity"]["windows"]
    assert n > 0 and scene["served"]["windows"] == n == scene["most_likely_goal"]["windows"], scene
    assert scene["posterior_weighted"]["windows"] == n, scene
print("ok: constant velocity, partial windows", cv, "full", full["methods"]["constant_velocity_all"])
PY
