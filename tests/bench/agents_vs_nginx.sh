#!/usr/bin/env bash
# GET /v1/agents of a running intentd against nginx serving the same bytes as a static file, in
# the same run, on loopback (a benchmark, never a timed test; docs/benchmarks.md).
#   tests/bench/agents_vs_nginx.sh [SITE] [DURATION_S] [CONNECTIONS] [ROUNDS]
# Starts build/bin/intentd on SITE (default tests/bench/sites/concourse1000.json) on an
# ephemeral port, waits until it serves agents, saves one GET /v1/agents body, starts Debian's
# nginx (nginx-light) on another ephemeral loopback port serving that file, then runs wrk
# against each in turn, ROUNDS times (intentd keeps ticking throughout, so both are measured
# under the same load), with the stall probe before and after. Prints requests/s and p99 of
# every run and the ratios of the medians (intentd / nginx).
set -euo pipefail
cd "$(dirname "$0")/../.."
site=${1:-tests/bench/sites/concourse1000.json}
duration=${2:-10}
connections=${3:-16}
rounds=${4:-3}
threads=${WRK_THREADS:-1}
nginx_bin=${NGINX:-/usr/sbin/nginx}
[[ -x $nginx_bin ]] || { echo "nginx not found at $nginx_bin (apt-get install nginx-light)"; exit 1; }
work=$(mktemp -d)
${INTENTD:-./build/bin/intentd} --site "$site" --port 0 --threads "${INTENTD_THREADS:-2}" >"$work/intentd.out" 2>"$work/intentd.err" &
pid=$!
nginx_pid=
cleanup() {
  [[ -n $nginx_pid ]] && kill "$nginx_pid" 2>/dev/null || true
  kill "$pid" 2>/dev/null || true
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
for _ in $(seq 100); do grep -q 'listening on' "$work/intentd.out" && break; sleep 0.1; done
url=$(sed -n 's/^intentd: listening on //p' "$work/intentd.out")
for _ in $(seq 100); do
  n=$(curl -s "$url/v1/agents" | python3 -c 'import json,sys; print(len(json.load(sys.stdin)["agents"]))')
  [[ $n -gt 0 ]] && break
  sleep 0.2
done
sleep 5  # inference under way on everyone
mkdir -p "$work/root/v1"
curl -s "$url/v1/agents" -o "$work/root/v1/agents"
chmod -R a+rX "$work"  # nginx's workers drop root for nobody: they must be able to read the file
port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
cat >"$work/nginx.conf" <<CONF
daemon off;
worker_processes ${NGINX_WORKERS:-2};
pid $work/nginx.pid;
error_log $work/nginx-error.log warn;
events { worker_connections 1024; }
http {
  access_log off;
  keepalive_requests 1000000;
  sendfile on;
  tcp_nopush on;
  open_file_cache max=16;
  client_body_temp_path $work/body;
  proxy_temp_path $work/proxy;
  fastcgi_temp_path $work/fastcgi;
  uwsgi_temp_path $work/uwsgi;
  scgi_temp_path $work/scgi;
  server {
    listen 127.0.0.1:$port;
    root $work/root;
    default_type application/json;
  }
}
CONF
"$nginx_bin" -c "$work/nginx.conf" -p "$work" 2>"$work/nginx.err" &
nginx_pid=$!
for _ in $(seq 50); do curl -sf "http://127.0.0.1:$port/v1/agents" -o /dev/null && break; sleep 0.1; done
cmp -s <(curl -s "http://127.0.0.1:$port/v1/agents") "$work/root/v1/agents" || { echo "nginx does not serve the file"; exit 1; }
bytes=$(wc -c <"$work/root/v1/agents")
agents=$(python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["agents"]))' "$work/root/v1/agents")
echo "site $site: $agents agents, GET /v1/agents is $bytes bytes; nginx serves that file"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "wrk -t$threads -c$connections -d${duration}s --latency, $rounds rounds, alternating"
probe=./build/bin/intent-stall-probe
[[ -x $probe ]] && { echo "stall probe before:"; "$probe" 4 | tail -3; }
run() {  # NAME URL -> "NAME requests/s p99_ms"
  local out
  out=$(wrk -t"$threads" -c"$connections" -d"${duration}s" --latency "$2")
  python3 - "$1" "$out" <<'PY'
import re, sys
name, out = sys.argv[1], sys.argv[2]
rps = float(re.search(r"Requests/sec:\s+([\d.]+)", out).group(1))
m = re.search(r"\s99%\s+([\d.]+)(us|ms|s)", out)
p99 = float(m.group(1)) * {"us": 1e-3, "ms": 1.0, "s": 1e3}[m.group(2)]
errors = re.search(r"Non-2xx or 3xx responses: (\d+)", out)
print(f"{name} {rps:.0f} {p99:.2f}" + (f" non2xx={errors.group(1)}" if errors else ""))
PY
}
results=()
for r in $(seq "$rounds"); do
  results+=("$(run intentd "$url/v1/agents")")
  echo "  round $r: ${results[-1]}"
  results+=("$(run nginx "http://127.0.0.1:$port/v1/agents")")
  echo "  round $r: ${results[-1]}"
done
[[ -x $probe ]] && { echo "stall probe after:"; "$probe" 4 | tail -3; }
printf '%s\n' "${results[@]}" | python3 -c '
import statistics, sys
rows = [l.split() for l in sys.stdin if l.strip()]
def med(name, col): return statistics.median(float(r[col]) for r in rows if r[0] == name)
ri, rn = med("intentd", 1), med("nginx", 1)
pi, pn = med("intentd", 2), med("nginx", 2)
print(f"median requests/s: intentd {ri:.0f}, nginx {rn:.0f}: ratio {ri / rn:.2f} (target >= 0.5)")
print(f"median p99: intentd {pi:.2f} ms, nginx {pn:.2f} ms: ratio {pi / pn:.2f} (target <= 1.5)")
'
curl -s "$url/metrics" | grep -E '^intent_stage_latency_ms\{stage="(local_tracking|fusion|inference|prediction|snapshot)",stat="mean"\}' || true
