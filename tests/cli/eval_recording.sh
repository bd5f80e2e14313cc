#!/bin/sh
# intent-eval tracking --mcap end to end: intentd records a live PETS09-S2L1 session (the three
# replay cameras of server/sites/pets09_s2l1.json), reprocesses the recording as fast as it can,
# and both recordings' fused tracks are scored against the MOTChallenge 3D ground truth.
# A replay-camera site runs in real time only (--speed goes with --replay), so the live session
# is short and only the frames it covers are scored. Then bad recordings: a clear error naming
# the file, exit 1.
#   eval_recording.sh INTENTD INTENT_EVAL SITE.json [DATA_DIR]
set -eu
intentd=$1
eval_bin=$2
site=$3
data=${4:-${INTENT_DATA_DIR:-/work/shared/data}}
seconds=${EVAL_RECORDING_SECONDS:-20}
# Usage errors (exit 2) need no data: --mcap goes with --gt only, --frames-per-second with --mcap.
for args in "--mcap x.mcap" "--mcap x.mcap --gt g.txt --hyp h.txt" "--gt g.txt --hyp h.txt --frames-per-second 5" \
            "--mcap x.mcap --gt g.txt --frames-per-second 0"; do
  # shellcheck disable=SC2086  # the words of args are the arguments
  if "$eval_bin" tracking $args 2>/dev/null; then echo "accepted: $args"; exit 1; else rc=$?; fi
  [ "$rc" -eq 2 ] || { echo "exit $rc, not 2, for: $args"; exit 1; }
done
gt=$data/pets09_s2l1/motchallenge_3dmot2015/gt/gt.txt
if [ ! -f "$gt" ] || [ ! -d "$data/pets09_s2l1/detections_mot3d_keypointrcnn" ]; then
  echo "PETS09-S2L1 not found under '$data': skipped"
  exit 77
fi
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

"$intentd" --port 0 --site "$site" --data "$data" --duration "$seconds" --record "$dir/live.mcap" \
  --log-level warn > "$dir/live.log" 2>&1 || { cat "$dir/live.log"; exit 1; }
"$intentd" --port 0 --replay "$dir/live.mcap" --reprocess --speed 0 --exit-at-end --data "$data" \
  --record "$dir/again.mcap" > "$dir/again.log" 2>&1 || { cat "$dir/again.log"; exit 1; }
grep -o 'replay finished: .*' "$dir/again.log" || true

"$eval_bin" tracking --mcap "$dir/live.mcap" --gt "$gt" --json > "$dir/live.json"
"$eval_bin" tracking --mcap "$dir/again.mcap" --gt "$gt" --json > "$dir/again.json"
"$eval_bin" tracking --mcap "$dir/live.mcap" --gt "$gt"
python3 - "$dir/live.json" "$dir/again.json" "$seconds" <<'PY'
import json, sys
live, again = (json.load(open(p)) for p in sys.argv[1:3])
seconds = float(sys.argv[3])
# Inference runs at 3.5 Hz: about one snapshot per two camera frames of the recorded span.
assert live["snapshots"] >= 3.5 * seconds * 0.8, live
assert live["first_frame"] <= 3 and live["last_frame"] >= 7 * seconds * 0.8, live
assert live["frames"] == live["snapshots"] - live["duplicate_frames"], live
assert live["mota"] > 50 and live["motp"] > 50, live
# Determinism: the reprocessed outputs score exactly as the live ones.
keys = ["mota", "motp", "fp", "fn", "idsw", "idf1", "mt", "ml", "pt", "frames", "gt", "matches", "first_frame", "last_frame"]
assert all(live[k] == again[k] for k in keys), {k: (live[k], again[k]) for k in keys if live[k] != again[k]}
print(f"live and reprocessed: MOTA {live['mota']:.1f} MOTP {live['motp']:.1f} IDF1 {live['idf1']:.1f} "
      f"IDSW {live['idsw']} on frames {live['first_frame']}..{live['last_frame']} ({live['frames']} scored)")
PY

# Bad input: each names the file, exits 1, never crashes.
expect_error() {  # file, text expected on stderr
  if "$eval_bin" tracking --mcap "$1" --gt "$gt" > /dev/null 2> "$dir/err"; then echo "accepted $1"; exit 1; else rc=$?; fi
  cat "$dir/err"
  [ "$rc" -eq 1 ] || { echo "exit $rc for $1"; exit 1; }
  grep -qF "$1" "$dir/err" && grep -qF "$2" "$dir/err" || { echo "expected '$2' naming $1"; exit 1; }
}
printf 'not an mcap file\n' > "$dir/text.mcap"
expect_error "$dir/text.mcap" "not a readable MCAP file"
expect_error "$dir/missing.mcap" "not a readable MCAP file"
# Valid MCAP files without /intent/snapshot, or whose snapshots are not what intentd writes:
# the smallest files the spec allows (unchunked, no summary), written here record by record.
python3 - "$dir" <<'PY'
import struct, sys
d = sys.argv[1]
MAGIC = b"\x89MCAP0\r\n"
def rec(op, body): return bytes([op]) + struct.pack("<Q", len(body)) + body
def s(x): x = x.encode(); return struct.pack("<I", len(x)) + x
def write(path, topic, payloads):
    out = MAGIC + rec(0x01, s("") + s("test"))
    out += rec(0x04, struct.pack("<HH", 1, 0) + s(topic) + s("json") + struct.pack("<I", 0))  # channel, no metadata
    for i, p in enumerate(payloads):
        out += rec(0x05, struct.pack("<HIQQ", 1, i, i * 10**8, i * 10**8) + p)
    out += rec(0x0F, struct.pack("<I", 0))                                     # data end
    out += rec(0x02, struct.pack("<QQI", 0, 0, 0))                             # footer, no summary
    open(path, "wb").write(out + MAGIC)
write(f"{d}/other.mcap", "/something/else", [b'{"stamp": 0, "tracks": []}'])
write(f"{d}/garbled.mcap", "/intent/snapshot", [b'{"stamp": 0, "tracks": []}', b'{"stamp": 0.2, "tracks": [{"id": 1}]}'])
write(f"{d}/notjson.mcap", "/intent/snapshot", [b'{"stamp": '])
PY
expect_error "$dir/other.mcap" "no /intent/snapshot channel"
expect_error "$dir/garbled.mcap" "snapshot 2 on /intent/snapshot"
expect_error "$dir/notjson.mcap" "snapshot 1 on /intent/snapshot"
head -c 3000 "$dir/live.mcap" > "$dir/cut.mcap"   # a cut recording is readable, just short
"$eval_bin" tracking --mcap "$dir/cut.mcap" --gt "$gt" > /dev/null 2>&1 || [ $? -eq 1 ]
echo ok
