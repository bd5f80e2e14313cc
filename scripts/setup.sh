#!/usr/bin/env bash
# Installs, from Debian 12's archive only, every package intent needs to build, test and run.
# Idempotent: asks apt for nothing when everything is already present.
#   --build-only  only what building the programs needs (docker/Dockerfile's build stage): the
#                 toolchain, the libraries and Node.js for web/'s npm packages; no browsers,
#                 Xvfb or test toolchain
#   --dry-run     install nothing: apt-get --simulate and npm ci --dry-run, which still read
#                 every file a real run reads (tests/docker/build_stage_inputs.py runs it so)
# Reads: this script, web/package.json, web/package-lock.json (and web/node_modules if there).
set -euo pipefail

build_only=0
dry_run=${INTENT_SETUP_DRY_RUN:-0}
for arg in "$@"; do
  case $arg in
    --build-only) build_only=1 ;;
    --dry-run) dry_run=1 ;;
    *) echo "usage: $0 [--build-only] [--dry-run]" >&2; exit 2 ;;
  esac
done

packages=(
  # toolchain
  build-essential cmake ninja-build ccache pkg-config git
  # libraries the code builds against
  libeigen3-dev libopencv-dev libboost-dev nlohmann-json3-dev
  libtinyxml2-dev  # WILDTRACK's OpenCV-format XML calibrations (libs/data opencv_xml.h)
  libcli11-dev     # every program's command line (libs/cli)
  cyclonedds-dev cyclonedds-tools
  libprotobuf-dev protobuf-compiler libzstd-dev zstd
  # TLS (intentd --tls-cert) and DDS Security (scripts/site-pki.sh)
  libssl-dev openssl
)
if ((!build_only)); then
  packages+=(
    # tests and benchmarks
    libgtest-dev libgmock-dev libbenchmark-dev
    clang-tidy       # scripts/tidy.sh in test.sh: .clang-tidy's checks on the changed files
    clang-format     # scripts/tidy.sh --format, .clang-format
    curl wrk chromium chromium-driver python3 python3-jsonschema
    # the dashboard's second browser; Xvfb gives it WebGL for Rerun's viewer (none when headless)
    firefox-esr xvfb
    # the Python client's stream(), and validating docker/*.yaml (no engine needed)
    python3-websockets docker-compose
    # the compact stream's CBOR (tests, the Python client) and nginx beside intentd (tests/bench/)
    python3-cbor2 nginx-light
    # ROS 2's own .msg -> IDL converter and parser, to check schemas/ros2/intent_msgs (tests/dds)
    python3-rosidl python3-empy
  )
fi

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
  if ((dry_run)); then
    apt-get install --simulate -q --no-install-recommends "${missing[@]}" >/dev/null
  else
    $sudo apt-get update -q
    $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
  fi
else
  echo "setup: all packages present"
fi

# npm packages (web/package-lock.json): the dashboard's served modules, and the Node tests'
# readers and browser driver. Reinstalled when the lock file is newer than the installed tree.
if [[ ! -d web/node_modules || web/package-lock.json -nt web/node_modules/.package-lock.json ]]; then
  echo "setup: npm ci in web/"
  if ((dry_run)); then
    (cd web && npm ci --no-audit --no-fund --dry-run >/dev/null)
  else
    (cd web && npm ci --no-audit --no-fund)
  fi
fi
