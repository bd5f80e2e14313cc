#!/usr/bin/env bash
# A long run under load (a measurement, never a CTest):  tests/bench/soak.sh MINUTES [OUT_DIR]
#
# The demo site (simulated people, cameras and robot) plus, over DDS on loopback, one camera node
# (intent-camera, PETS09 view 1, looping) and one intent-youbot-sim touring the goals, recorded
# to MCAP; WS_CLIENTS WebSocket clients on /v1/stream for the whole run; wrk on GET /v1/agents
# for WRK_SECONDS every WRK_EVERY_S (bursts, not flat out: the machine is shared). Every
# SAMPLE_EVERY_S: intentd's RSS, open descriptors, threads, health, and from /metrics the heap in use and
# freed-but-held (glibc) and the recorder queue's depth, to tell a leak from a held high-water mark. At the end intentd is
# stopped with SIGTERM and the recording is read back. The report (stdout, and OUT_DIR/report.txt):
# RSS at start (after a minute's warm-up) and end, descriptors, every error seen, and whether the
# recording holds every tick.
#
# Environment: BIN (build/bin), DATA (../shared/data), WS_CLIENTS (4), WRK_EVERY_S (60),
# WRK_SECONDS (10), WRK_CONNECTIONS (8), SAMPLE_EVERY_S (30). The binaries are copied to OUT_DIR
# first, so a rebuild during the run changes nothing.
set -euo pipefail
minutes=${1:?usage: tests/bench/soak.sh MINUTES [OUT_DIR]}
cd "$(dirname "$0")/../.."
src=$PWD
out=${2:-$(mktemp -d /tmp/intent-soak.XXXXXX)}
mkdir -p "$out/bin"
data=${DATA:-../shared/data}
ws_clients=${WS_CLIENTS:-4} wrk_every=${WRK_EVERY_S:-60} wrk_seconds=${WRK_SECONDS:-10}
wrk_connections=${WRK_CONNECTIONS:-8} sample_every=${SAMPLE_EVERY_S:-30}
for b in intentd intent-camera intent-youbot-sim intent-mcap; do cp "${BIN:-build/bin}/$b" "$out/bin/"; done
# A DDS domain of its own (201..230; the tests take 1..200): other tests on this host run cameras
# (hostile ones too) and robots on the default domain, and their samples would reach this site.
if [ -z "${CYCLONEDDS_URI:-}" ]; then
  sed "s/<Domain Id=\"any\">/<Domain Id=\"$((201 + RANDOM % 30))\">/" "$src/tests/dds/cyclonedds-loopback.xml" \
    >"$out/cyclonedds.xml"
  export CYCLONEDDS_URI=file://$out/cyclonedds.xml
fi
export INTENT_TOKEN=soak-token
seconds=$((minutes * 60))

# The demo site with a DDS camera (PETS view 1's calibration, its floor taken in) and a DDS robot.
python3 - "$src/server/sites/demo.json" >"$out/site.json" <<'EOF'
import json, sys
site = json.load(open(sys.argv[1]))
site["name"] = "demo-soak"
site["floor"] = {"min": [-21, -17], "max": [9, 9]}
site["cameras"].append({"id": "view-001", "source": "dds", "rate_hz": 7,
                        "calibration": "pets09_s2l1/calibration_tsai/View_001.xml"})
site["robots"].append({"id": "soak_yb", "source": "dds", "radius_m": 0.3, "speed_mps": 0.5})
json.dump(site, sys.stdout, indent=1)
EOF

pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; }
trap cleanup EXIT
"$out/bin/intentd" --site "$out/site.json" --data "$data" --port 0 --web '' --record "$out/soak.mcap" \
  >"$out/intentd.out" 2>"$out/intentd.err" &
intentd=$!
pids+=("$intentd")
for _ in $(seq 100); do grep -q 'listening on' "$out/intentd.out" && break; sleep 0.1; done
url=$(sed -n 's/^intentd: listening on //p' "$out/intentd.out")
[ -n "$url" ] || { echo "intentd did not start:"; cat "$out/intentd.err"; exit 1; }
"$out/bin/intent-camera" --pets "$data/pets09_s2l1" --view 1 >"$out/camera.out" 2>"$out/camera.err" &
camera=$!
pids+=("$camera")
"$out/bin/intent-youbot-sim" --name soak_yb --x 4 --y 3 >"$out/youbot.out" 2>"$out/youbot.err" &
youbot=$!
pids+=("$youbot")
for _ in $(seq 100); do
  curl -s "$url/v1/robots/soak_yb" | grep -q '"connected":true' && break
  sleep 0.1
done
curl -s -X POST -H "Authorization: Bearer $INTENT_TOKEN" "$url/v1/robots/soak_yb/goal" -d '{"plan":"cycle"}' \
  >"$out/robot_plan.json"
python3 "$src/tests/bench/soak_clients.py" "$url" "$ws_clients" "$seconds" >"$out/ws.json" 2>"$out/ws.err" &
ws=$!
pids+=("$ws")

# From /metrics: the heap in use and freed-but-held (kB), the recorder's queue now and at its
# peak (ticks), beliefs rejected so far. "-" when a value is missing.
metric_fields='
import re, sys
m = dict(l.rsplit(" ", 1) for l in sys.stdin.read().splitlines() if l and not l.startswith("#") and " " in l)
def v(k, div=1):
    return str(int(float(m[k]) / div)) if k in m else "-"
rejected = sum(int(float(x)) for k, x in m.items() if k.startswith("intent_dds_beliefs_rejected_total"))
print(v("intent_heap_bytes{kind=\"in_use\"}", 1024), v("intent_heap_bytes{kind=\"free_held\"}", 1024),
      v("intent_recorder_queued_ticks{stat=\"now\"}"), v("intent_recorder_queued_ticks{stat=\"peak\"}"), rejected)'
sample() {  # t_s rss_kb fds threads health_status tick heap_in_use_kb heap_free_held_kb rec_queue rec_peak rejected
  local t=$1 rss fds threads health metrics
  rss=$(awk '/^VmRSS/ {print $2}' "/proc/$intentd/status")
  fds=$(ls "/proc/$intentd/fd" | wc -l)
  threads=$(awk '/^Threads/ {print $2}' "/proc/$intentd/status")
  health=$(curl -s -m 5 "$url/v1/health" | python3 -c 'import json,sys; h=json.load(sys.stdin); print(h["status"], h["tick"])' 2>/dev/null || echo "unreachable -")
  metrics=$(curl -s -m 5 "$url/metrics" | python3 -c "$metric_fields" 2>/dev/null || echo "- - - - -")
  echo "$t $rss $fds $threads $health $metrics" >>"$out/samples.txt"
}
echo "# t_s rss_kb fds threads health tick heap_in_use_kb heap_free_held_kb rec_queue_ticks rec_peak_ticks dds_rejected" \
  >"$out/samples.txt"
: >"$out/wrk.txt"
start=$(date +%s)
next_sample=0 next_wrk=30
while :; do
  now=$(($(date +%s) - start))
  [ "$now" -ge "$seconds" ] && break
  kill -0 "$intentd" 2>/dev/null || { echo "intentd died at $now s" >>"$out/errors.txt"; break; }
  kill -0 "$camera" 2>/dev/null || { echo "the camera node died at $now s" >>"$out/errors.txt"; break; }
  kill -0 "$youbot" 2>/dev/null || { echo "the youbot sim died at $now s" >>"$out/errors.txt"; break; }
  if [ "$now" -ge "$next_sample" ]; then sample "$now"; next_sample=$((next_sample + sample_every)); fi
  if [ "$now" -ge "$next_wrk" ] && [ $((now + wrk_seconds)) -lt "$seconds" ]; then
    echo "== $now s" >>"$out/wrk.txt"
    wrk -t1 -c"$wrk_connections" -d"${wrk_seconds}s" "$url/v1/agents" >>"$out/wrk.txt" 2>&1 || echo "wrk failed at $now s" >>"$out/errors.txt"
    next_wrk=$((next_wrk + wrk_every))
  fi
  sleep 1
done
sample "$(($(date +%s) - start))"
last_tick=$(tail -1 "$out/samples.txt" | awk '{print $6}')
curl -s -m 5 "$url/metrics" >"$out/metrics_end.txt" || echo "no /metrics at the end" >>"$out/errors.txt"
wait "$ws" || echo "websocket clients exited $?" >>"$out/errors.txt"
kill -TERM "$intentd"
wait "$intentd" || echo "intentd exited $? after SIGTERM" >>"$out/errors.txt"
"$out/bin/intent-mcap" info "$out/soak.mcap" >"$out/mcap.txt" 2>&1 || echo "intent-mcap info failed" >>"$out/errors.txt"

python3 - "$out" "$minutes" "$last_tick" <<'EOF' | tee "$out/report.txt"
import json, os, re, sys
out, minutes, last_tick = sys.argv[1], sys.argv[2], sys.argv[3]
rows = [l.split() for l in open(os.path.join(out, "samples.txt")) if not l.startswith("#")]
warm = next((r for r in rows if int(r[0]) >= 60), rows[0])
first, last = rows[0], rows[-1]
print("soak: %s min, %d samples, machine: %d cores, %s" % (minutes, len(rows), os.cpu_count(),
      open("/proc/cpuinfo").read().split("model name")[1].split(":")[1].split("\n")[0].strip()))
print("RSS kB: first %s, after warm-up (t=%s s) %s, end %s: growth since warm-up %.1f %%" %
      (first[1], warm[0], warm[1], last[1], 100.0 * (int(last[1]) - int(warm[1])) / int(warm[1])))
print("RSS kB min/max over the run: %d / %d" % (min(int(r[1]) for r in rows), max(int(r[1]) for r in rows)))
print("open fds: first %s, end %s, max %d; threads first %s, end %s" %
      (first[2], last[2], max(int(r[2]) for r in rows), first[3], last[3]))
unhealthy = [r for r in rows if r[4] != "ok"]
heap = [r for r in rows if len(r) > 7 and r[6] != "-"]
if heap:
    wh = next((r for r in heap if int(r[0]) >= 60), heap[0])
    print("heap kB (in use / freed but held): after warm-up %s / %s, end %s / %s, max in use %d, max held %d" %
          (wh[6], wh[7], heap[-1][6], heap[-1][7], max(int(r[6]) for r in heap), max(int(r[7]) for r in heap)))
    print("recorder queue ticks: end %s, peak over the run %s" % (heap[-1][8], heap[-1][9]))
print("health: %d of %d samples not ok%s" % (len(unhealthy), len(rows), (": " + str(unhealthy[:3])) if unhealthy else ""))
wrk = open(os.path.join(out, "wrk.txt")).read()
reqs = sum(int(m) for m in re.findall(r"(\d+) requests in", wrk))
non2xx = sum(int(m) for m in re.findall(r"Non-2xx or 3xx responses: (\d+)", wrk))
sock = re.findall(r"Socket errors: (.*)", wrk)
print("wrk: %d bursts, %d requests, non-2xx %d, socket errors: %s" % (wrk.count("== "), reqs, non2xx, sock or "none"))
rates = [float(m) for m in re.findall(r"Requests/sec:\s+([\d.]+)", wrk)]
if rates:
    print("wrk requests/s per burst: first %.0f, last %.0f, min %.0f" % (rates[0], rates[-1], min(rates)))
try:
    ws = json.load(open(os.path.join(out, "ws.json")))
    print("websocket: %d clients, %d messages, %d ticks, %d gaps, %d errors %s" %
          (ws["clients"], ws["messages"], ws["ticks"], ws["gaps"], len(ws["errors"]), ws["errors"][:5]))
except Exception as e:
    print("websocket: no summary (%s)" % e)
err = open(os.path.join(out, "intentd.err")).read().splitlines()
bad = [l for l in err if re.search(r"\b(error|warn)\b", l, re.I)]
print("intentd log: %d lines, %d warn/error%s" % (len(err), len(bad), (": " + " | ".join(bad[:5])) if bad else ""))
closed = [l for l in err if "closed:" in l]
print("recorder: " + (closed[-1].split("recording ", 1)[-1] if closed else "no close line"))
mcap = open(os.path.join(out, "mcap.txt")).read()
print("mcap: " + " ".join(l for l in mcap.splitlines() if l.split()[0] in ("messages", "chunks", "summary", "truncated")))
inputs = [l.split("\t") for l in mcap.splitlines() if l.startswith("/intent/inputs")]
if inputs:
    print("recorded ticks (/intent/inputs): %s; intentd's tick at the last sample: %s" % (inputs[0][-1], last_tick))
metrics = dict(l.rsplit(" ", 1) for l in open(os.path.join(out, "metrics_end.txt")).read().splitlines()
               if l and not l.startswith("#") and " " in l)
print("dds: beliefs received %s, fused %s, commands sent %s; rejected: %s" % (
    metrics.get("intent_dds_beliefs_received_total"), metrics.get("intent_dds_beliefs_fused_total"),
    metrics.get("intent_dds_commands_sent_total"),
    {k.split('"')[1]: v for k, v in metrics.items() if k.startswith("intent_dds_beliefs_rejected_total") and v != "0"}))
youbot = [json.loads(l) for l in open(os.path.join(out, "youbot.out")) if l.startswith("{")]
trips = sum(1 for a, b in zip(youbot, youbot[1:]) if b["watchdog"] and not a["watchdog"])
print("robot: %d lines, watchdog tripped %d times, oldest command it ran on %.3f s" %
      (len(youbot), trips, max((y["cmd_age_s"] for y in youbot if not y["watchdog"]), default=-1)))
print("mcap channels: " + "; ".join("%s %s" % (l.split("\t")[0], l.split("\t")[-1]) for l in mcap.splitlines() if "\t" in l))
errs = os.path.join(out, "errors.txt")
print("errors: " + (open(errs).read().strip().replace("\n", " | ") if os.path.exists(errs) else "none"))
print("files: " + out)
EOF
