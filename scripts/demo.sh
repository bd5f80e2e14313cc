#!/usr/bin/env bash
# Sets up (installs what is missing), builds, and starts intentd on the built-in demo site:
# the 8 x 6 m lab, two simulated overhead cameras, six people and a robot, all through the real
# tracking -> fusion -> goal inference pipeline. Prints the URL; Ctrl-C stops it cleanly.
# Extra arguments go to intentd (e.g. --port 0, --duration 60, --site server/sites/demo.json).
# INTENT_TOKEN, if set, authorises PUT /v1/goals and POST /v1/detections.
set -euo pipefail
cd "$(dirname "$0")/.."

./scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)" --target intentd intentctl

cat <<'HINT'
== intentd on the demo site. Try, in another shell (with the URL printed below):
     curl -s URL/v1/agents
     build/bin/intentctl --url URL watch
HINT
exec ./build/bin/intentd --demo "$@"
