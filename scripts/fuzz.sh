#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with Debian's clang (ASan + UBSan, every library
# instrumented) in their own build tree and runs each for N seconds on its seed corpus.
#
#   scripts/fuzz.sh [--seconds N] [--runs N] [--only TARGET] [--build-dir DIR] [--build-only | --no-build] [--jobs J]
#
# --no-build runs the binaries already in DIR (a long run while the tree is rebuilt elsewhere).
# --runs N stops each target after N executions (the long runs of docs/fuzzing.md: --runs
# 1000000); with --seconds as well, after whichever comes first. Without either, 10 seconds.
# Each target's corpus grows in DIR/corpus/<target> (the repo's seeds, tests/fuzz/corpus/<target>,
# are read, never written); a crash, leak or sanitizer report leaves its input in DIR/findings/
# and fails the run. One summary line per target: executions, coverage (libFuzzer's "cov", edges
# reached) and features ("ft"), the exec rate, and the corpus size.
# Exit 0 all clean, 1 a finding or a build failure, 2 bad arguments, 77 no clang here.
set -euo pipefail
cd "$(dirname "$0")/.."
src=$PWD

seconds=""
runs=""
only=""
build_dir="$src/build-fuzz"
build_only=0
no_build=0
jobs=2
while (($#)); do
  case "$1" in
    --seconds) seconds="${2:-}"; shift 2 ;;
    --runs) runs="${2:-}"; shift 2 ;;
    --only) only="${2:-}"; shift 2 ;;
    --build-dir) build_dir="${2:-}"; shift 2 ;;
    --build-only) build_only=1; shift ;;
    --no-build) no_build=1; shift ;;
    --jobs) jobs="${2:-}"; shift 2 ;;
    -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
    *) echo "fuzz.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
[[ -z "$seconds" && -z "$runs" ]] && seconds=10
[[ -z "$seconds" || ( "$seconds" =~ ^[0-9]+$ && "$seconds" -ge 1 ) ]] || { echo "fuzz.sh: --seconds needs a positive integer" >&2; exit 2; }
[[ -z "$runs" || ( "$runs" =~ ^[0-9]+$ && "$runs" -ge 1 ) ]] || { echo "fuzz.sh: --runs needs a positive integer" >&2; exit 2; }
limit=()
[[ -n "$seconds" ]] && limit+=(-max_total_time="$seconds")
[[ -n "$runs" ]] && limit+=(-runs="$runs")
if ! command -v clang++ >/dev/null; then
  # Debian's clang and its sanitizer/libFuzzer runtime: only this script needs them.
  if [[ $(id -u) -eq 0 ]]; then
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends clang libclang-rt-14-dev >/dev/null ||
      { echo "fuzz.sh: could not install clang libclang-rt-14-dev" >&2; exit 1; }
  else
    echo "SKIP: clang++ not installed (apt-get install clang libclang-rt-14-dev)"; exit 77
  fi
fi

targets=(api site subscription foxglove_request belief mcap_reader mcap_repair wildtrack_calibration goals_json goals_csv
         trajectories_csv mot_detections keypoint_detections tsai_calibration pinhole_calibration obsmat mot3d)
if [[ -n "$only" ]]; then
  [[ " ${targets[*]} " == *" $only "* ]] || { echo "fuzz.sh: no target '$only' (${targets[*]})" >&2; exit 2; }
  targets=("$only")
fi

if [[ ! -f "$build_dir/build.ninja" ]]; then
  cmake -S "$src" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
    -DCMAKE_CXX_COMPILER=clang++ -DINTENT_FUZZ=ON -DBUILD_TESTING=OFF >"$build_dir.configure.log" 2>&1 ||
    { cat "$build_dir.configure.log" >&2; exit 1; }
fi
build_targets=()
for t in "${targets[@]}"; do build_targets+=("fuzz_$t"); done
if ((!no_build)); then
  cmake --build "$build_dir" -j "$jobs" --target "${build_targets[@]}" >"$build_dir/fuzz-build.log" 2>&1 ||
    { tail -40 "$build_dir/fuzz-build.log" >&2; exit 1; }
fi
((build_only)) && { echo "fuzz.sh: built ${build_targets[*]} in $build_dir"; exit 0; }

# Leaks are findings too; ASan's default already detects them at exit of each input's process.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export TMPDIR="${TMPDIR:-/tmp}"
mkdir -p "$build_dir/findings"
status=0
for t in "${targets[@]}"; do
  corpus="$build_dir/corpus/$t"
  mkdir -p "$corpus"
  log="$build_dir/fuzz-$t.log"
  # -rss_limit_mb: a reader must not need 1 GB for any input; -max_len 64 KiB, the API's body limit.
  started=$(date +%s)
  if "$build_dir/bin/fuzz_$t" "$corpus" "$src/tests/fuzz/corpus/$t" "${limit[@]}" \
      -rss_limit_mb=1024 -max_len=65536 -timeout=10 -print_final_stats=1 \
      -artifact_prefix="$build_dir/findings/$t-" >"$log" 2>&1; then
    result=clean
  else
    result="FINDING (see $log, input in $build_dir/findings/)"
    status=1
  fi
  elapsed=$(($(date +%s) - started))
  executed=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
  files=$(find "$corpus" -type f | wc -l)
  printf '%-22s %s: %s executions in %ss (%s/s), cov %s, ft %s, corpus %s\n' "$t" "$result" "${executed:-?}" \
    "$elapsed" "${rate:-?}" "${cov:-?}" "${ft:-?}" "$files"
done
exit $status
