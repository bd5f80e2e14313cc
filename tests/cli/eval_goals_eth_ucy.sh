#!/bin/sh
# intent-eval goals on the real ETH/UCY scenes: runs end to end, under a minute, and reports
# every method at every observed fraction with sane numbers.
set -eu
eval_bin=$1
data=$2/eth_ucy
if [ ! -d "$data" ]; then
  echo "SKIP: ETH/UCY data not found at $data (set INTENT_DATA_DIR)"
  exit 77
fi
out=$("$eval_bin" goals --data "$data" --json)
echo "$out" | python3 -c '
import json, sys
d = json.load(sys.stdin)
assert d["trajectories"] > 400, d["trajectories"]
assert d["seconds"] < 60, d["seconds"]
assert set(d["scenes"]) == {"eth", "hotel", "zara01", "zara02"}, d["scenes"].keys()
for scope in [d] + list(d["scenes"].values()):
    for m in ("counterfactual", "constant_velocity", "plain_bayes"):
        s = scope["methods"][m]
        for f in ("0.25", "0.5", "0.75", "0.9"):
            assert 0.0 <= s["top1"][f] <= 1.0 and 0.0 < s["p_true"][f] <= 1.0, (m, f, s)
# Late in a walk every method must beat chance (4 to 10 goals) by far.
for m in ("counterfactual", "constant_velocity", "plain_bayes"):
    assert d["methods"][m]["top1"]["0.9"] > 0.6, (m, d["methods"][m])
print("ok:", {m: d["methods"][m]["top1"] for m in d["methods"]})
'
