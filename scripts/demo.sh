#!/usr/bin/env bash
# Sets up (installs what is missing), builds, and runs the main job. Until the service exists
# that is the built-in demo crowd of intent-sim: the HRVO circle and swap scenarios, reported as
# text. Extra arguments go to intent-sim (e.g. --scenario lattice --agents 400).
set -euo pipefail
cd "$(dirname "$0")/.."

./scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)" --target intent-sim

if (($#)); then
  exec ./build/bin/intent-sim "$@"
fi
echo "== two people swapping places head on"
./build/bin/intent-sim --scenario swap
echo "== 250 people crossing a circle to their antipodes, on every core"
./build/bin/intent-sim --scenario circle --agents 250 --threads 0
