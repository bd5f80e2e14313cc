#!/usr/bin/env bash
# The DDS figures of docs/dds.md, measured on this machine over loopback:
#   1. belief latency camera node -> subscriber (p50/p99) and bytes per camera per second
#   2. command latency intentd -> robot (p50/p99), command rate
#   3. beliefs per second intentd's fusion node takes (a flood of valid beliefs)
# usage: scripts/measure_dds.sh [DATA_DIR]   (default ../shared/data; build/ must be built)
set -euo pipefail
cd "$(dirname "$0")/.."
data=${1:-../shared/data}
bin=build/bin
export CYCLONEDDS_URI="${CYCLONEDDS_URI:-file://$PWD/tests/dds/cyclonedds-loopback.xml}"
export INTENT_TOKEN=measure
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; }
trap cleanup EXIT
metric() { curl -s "$1/metrics" | awk -v n="$2" '$1 == n { print $2 }'; }
start_intentd() {  # args...; sets url
  local out; out=$(mktemp)
  "$bin/intentd" --port 0 --log-level warn "$@" >"$out" 2>/dev/null & pids+=($!)
  for _ in $(seq 50); do grep -q listening "$out" && break; sleep 0.1; done
  url=$(sed -n 's/.*listening on //p' "$out")
}

echo "== 1. beliefs: three PETS camera nodes at real time (7 fps), 20 s"
start_intentd --site server/sites/pets09_s2l1_dds.json --data "$data"
for v in 1 3 8; do "$bin/intent-camera" --pets "$data/pets09_s2l1" --view $v >/dev/null & pids+=($!); done
sleep 2
"$bin/intent-dds-probe" beliefs --seconds 20
curl -s "$url/metrics" | grep '^intent_dds_belief_latency_ms_bucket' | tr '\n' ' '; echo
echo "fused: $(metric "$url" intent_dds_beliefs_fused_total)  tracks now: $(curl -s "$url/v1/health" | sed 's/.*"tracks":\([0-9]*\).*/\1/')"
cleanup; pids=()

echo "== 2. commands: intentd --demo --robot yb, youbot-sim cycling the demo's goals, 20 s"
start_intentd --demo --robot yb
"$bin/intent-youbot-sim" --name yb --x 1 --y 1 >/dev/null & pids+=($!)
sleep 2
curl -s -X POST -H "Authorization: Bearer measure" "$url/v1/robots/yb/goal" -d '{"plan":"cycle"}'; echo
"$bin/intent-dds-probe" commands --robot yb --seconds 20
cleanup; pids=()

echo "== 3. fusion node intake: valid 5-component beliefs from 32 cameras (cam-000..031), 5 s per rate"
site=$(mktemp --suffix=.json)
python3 - "$site" <<'PY'
import json, sys
cams = [{"id": "cam-%03d" % i, "source": "dds"} for i in range(32)]
json.dump({"name": "flood", "floor": {"min": [-20, -20], "max": [20, 20]},
           "goals": [{"id": 1, "name": "a", "position": [-10, 0]}, {"id": 2, "name": "b", "position": [10, 0]}],
           "cameras": cams, "rates": {"tracking_hz": 30, "inference_hz": 10}}, open(sys.argv[1], "w"))
PY
start_intentd --site "$site" --data "$data"
for rate in 1000 5000 20000; do
  before=$(metric "$url" intent_dds_beliefs_fused_total); recv0=$(metric "$url" intent_dds_beliefs_received_total)
  sent=$("$bin/intent-dds-probe" flood --cameras 32 --rate $rate --seconds 5)
  after=$(metric "$url" intent_dds_beliefs_fused_total); recv1=$(metric "$url" intent_dds_beliefs_received_total)
  echo "offered $rate/s: $sent  taken $(( (recv1 - recv0) / 5 ))/s  fused $(( (after - before) / 5 ))/s  queue_full $(metric "$url" 'intent_dds_beliefs_rejected_total{reason="queue_full"}')"
done
curl -s "$url/metrics" | grep 'stage="fusion"'
rm -f "$site"
