#!/usr/bin/env bash
# wrk against GET /v1/agents of a running intentd (a benchmark, never a timed test).
#   tests/bench/http_agents.sh [SITE] [DURATION_S] [CONNECTIONS]
# Starts build/bin/intentd on SITE (default: the 100-person hall, tests/bench/sites/hall100.json)
# on an ephemeral port, waits for agents, runs wrk with latency percentiles, stops intentd.
set -euo pipefail
cd "$(dirname "$0")/../.."
site=${1:-tests/bench/sites/hall100.json}
duration=${2:-10}
connections=${3:-32}
out=$(mktemp) err=$(mktemp)
${INTENTD:-./build/bin/intentd} --site "$site" --port 0 --threads "${INTENTD_THREADS:-2}" >"$out" 2>"$err" &
pid=$!
trap 'kill "$pid" 2>/dev/null || true; wait "$pid" 2>/dev/null || true; rm -f "$out" "$err"' EXIT
for _ in $(seq 50); do grep -q 'listening on' "$out" && break; sleep 0.1; done
url=$(sed -n 's/^intentd: listening on //p' "$out")
sleep 3  # tracks confirmed, inference running
agents=$(curl -s "$url/v1/agents" | python3 -c 'import json,sys; print(len(json.load(sys.stdin)["agents"]))')
bytes=$(curl -s "$url/v1/agents" | wc -c)
echo "site $site: $agents agents, GET /v1/agents is $bytes bytes"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
echo "wrk -t${WRK_THREADS:-2} -c$connections -d${duration}s --latency $url/v1/agents"
wrk -t"${WRK_THREADS:-2}" -c"$connections" -d"${duration}s" --latency "$url/v1/agents"
curl -s "$url/metrics" | grep -E '^intent_stage_latency_ms\{stage="(fusion|inference|snapshot)",stat="mean"\}'
