#!/usr/bin/env bash
# How fast --replay and --replay --reprocess go when asked to go as fast as they can (a benchmark,
# never a timed test; the goal is >= 50x real time).
#   tests/bench/replay_speed.sh [SECONDS] [RUNS]
# Records SECONDS (default 60) of the built-in demo site, then replays it RUNS times (default 3)
# each way and prints intentd's own "replay finished: ... (Nx real time)" lines.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-60}
runs=${2:-3}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), load $(cut -d' ' -f1-3 /proc/loadavg)"
./build/bin/intentd --port 0 --duration "$seconds" --record "$dir/session.mcap" 2>&1 | grep -E 'recording .* closed' || true
for mode in replay reprocess; do
  extra=()
  [[ $mode == reprocess ]] && extra=(--reprocess)
  for _ in $(seq "$runs"); do
    echo -n "$mode: "
    ./build/bin/intentd --port 0 --replay "$dir/session.mcap" "${extra[@]}" --speed 0 --exit-at-end 2>&1 \
      | grep -o 'replay finished: .*' || echo "no 'replay finished' line"
  done
done
