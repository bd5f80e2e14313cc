#!/usr/bin/env bash
# Sets up (installs what is missing), builds and runs every test:
#   1. Release build (assertions kept) in build/: unit, integration and command-line tests.
#      clang-tidy (.clang-tidy) on the C++ files changed since main's merge base, or on main since
#      the previous commit (scripts/tidy.sh).
#   2. AddressSanitizer + UndefinedBehaviorSanitizer build of core and its unit tests in
#      build/asan/.
# Benchmarks are built (build/bin/intent-bench) but never run as timed tests.
set -euo pipefail
cd "$(dirname "$0")/.."

./scripts/setup.sh
jobs=$(nproc)
# ccache keys on paths below this checkout relative to it, so a fresh clone elsewhere (CI's)
# reuses what an earlier build compiled instead of starting cold.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
# DDS stays on loopback (Cyclone's default multicasts on the network): the DDS tests set this
# themselves; anything else started from here inherits it.
export CYCLONEDDS_URI="${CYCLONEDDS_URI:-file://$PWD/tests/dds/cyclonedds-loopback.xml}"

echo "== release build"
# Data sets are read in place: ../shared/data beside the checkout, or INTENT_DATA_DIR.
data_args=()
[[ -n "${INTENT_DATA_DIR:-}" ]] && data_args=(-DINTENT_DATA_DIR="$INTENT_DATA_DIR")
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "${data_args[@]}"
cmake --build build -j "$jobs"
echo "== clang-tidy on the C++ files changed (scripts/tidy.sh)"
./scripts/tidy.sh --build-dir build --format
ctest --test-dir build -j "$jobs" --output-on-failure --timeout 600

echo "== sanitizer build (core unit tests)"
cmake -S . -B build/asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DINTENT_SANITIZE=ON -DINTENT_CORE_TESTS_ONLY=ON
cmake --build build/asan -j "$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build/asan -j "$jobs" --output-on-failure --timeout 600

echo "== all tests passed"
