#!/usr/bin/env bash
# intentctl against a real intentd on an ephemeral port: every command, --json, exit codes.
set -euo pipefail
intentd=$1 intentctl=$2
out=$(mktemp) err=$(mktemp)
"$intentd" --port 0 --duration 20 >"$out" 2>"$err" &
pid=$!
trap 'kill "$pid" 2>/dev/null || true; wait "$pid" 2>/dev/null || true; rm -f "$out" "$err"' EXIT
for _ in $(seq 50); do grep -q 'listening on' "$out" && break; sleep 0.1; done
url=$(sed -n 's/^intentd: listening on //p' "$out")
[[ -n $url ]] || { echo "intentd did not start"; cat "$err"; exit 1; }
sleep 1  # a few inference ticks

"$intentctl" --url "$url" agents | grep -q 'youbot-1 *robot'
"$intentctl" --url "$url" agents | grep -q 'agents at t='
"$intentctl" --url "$url" agents --json | python3 -c 'import json,sys; d=json.load(sys.stdin); assert d["agents"]'
"$intentctl" --url "$url" agent youbot-1 | grep -q 'most likely goal'
"$intentctl" --url "$url" goals | grep -q 'coffee'
"$intentctl" --url "$url" cameras | grep -q 'cam-west *simulated *live'
# Captured first: grep -q closing the pipe early would fail the writer under pipefail.
lines=$("$intentctl" --url "$url" watch --duration 1.5)
grep -q 'appeared, heading to coffee (3)\|appeared, heading to door (1)\|appeared, heading to desk (2)' <<<"$lines"
lines=$("$intentctl" --url "$url" watch --json --duration 1)
head -1 <<<"$lines" | python3 -c 'import json,sys; assert json.loads(sys.stdin.readline())["event"] == "appeared"'
set +e
"$intentctl" --url "$url" agent nobody 2>/dev/null; [[ $? -eq 1 ]] || { echo "unknown agent should exit 1"; exit 1; }
"$intentctl" --url "$url" frobnicate 2>/dev/null; [[ $? -eq 2 ]] || { echo "bad command should exit 2"; exit 1; }
"$intentctl" --url "http://127.0.0.1:1" agents 2>/dev/null; [[ $? -eq 1 ]] || { echo "no server should exit 1"; exit 1; }
echo "intentctl ok"
