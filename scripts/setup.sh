#!/usr/bin/env bash
# Installs, from Debian 12's archive only, every package intent needs to build, test and run.
# Idempotent: asks apt for nothing when everything is already present.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build ccache pkg-config git
  # libraries the code builds against
  libeigen3-dev libopencv-dev libboost-dev nlohmann-json3-dev
  cyclonedds-dev cyclonedds-tools
  libprotobuf-dev protobuf-compiler libzstd-dev zstd
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  curl wrk chromium chromium-driver python3 python3-jsonschema
  # the compact stream's CBOR (tests, the Python client) and nginx beside intentd (tests/bench/)
  python3-cbor2 nginx-light
  # the dashboard's second browser; Xvfb gives it WebGL for Rerun's viewer (none when headless)
  firefox-esr xvfb
  # the Python client's stream(), and validating docker/*.yaml (no engine needed)
  python3-websockets docker-compose
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q '^install ok installed'; then
    missing+=("$p")
  fi
done
# Node.js may come from another source on some machines; only ask Debian for what is absent.
command -v node >/dev/null 2>&1 || missing+=(nodejs)
command -v npm >/dev/null 2>&1 || missing+=(npm)

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  if [[ $(id -u) -ne 0 ]]; then sudo=sudo; else sudo=; fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -q
  $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "setup: all packages present"
fi

# npm packages (web/package-lock.json): Foxglove's .proto files for the build, and the Node tests'
# readers and browser driver. Reinstalled when the lock file is newer than the installed tree.
if [[ ! -d web/node_modules || web/package-lock.json -nt web/node_modules/.package-lock.json ]]; then
  echo "setup: npm ci in web/"
  (cd web && npm ci --no-audit --no-fund)
fi
