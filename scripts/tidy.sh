#!/usr/bin/env bash
# clang-tidy (.clang-tidy) on the C++ files changed since BASE, using a configured build's
# compile_commands.json; exit 1 on any finding, naming file and line:
#   scripts/tidy.sh [BASE] [--build-dir DIR] [--format]
# BASE: a commit. Default: the merge base with main on a branch; on main itself (CI's clone) the
# previous commit, so CI checks what the last landing changed. A changed header is checked
# through the .cpp beside it of the same name. Files changed by formatting only (whitespace,
# include order: scripts/format_only.py) are not re-checked. Translation units not in the build
# (not configured here) are listed and skipped.
# --format: also clang-format --dry-run on the changed files (test.sh passes it: the tree is formatted).
# DIR: default build.
set -euo pipefail
cd "$(dirname "$0")/.."
base=""
build_dir="build"
format=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build-dir) build_dir="$2"; shift 2 ;;
    --format) format=1; shift ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) base="$1"; shift ;;
  esac
done
command -v clang-tidy >/dev/null || { echo "tidy.sh: clang-tidy not found (scripts/setup.sh installs it)" >&2; exit 2; }
((format)) && { command -v clang-format >/dev/null || { echo "tidy.sh: clang-format not found" >&2; exit 2; }; }
db="$build_dir/compile_commands.json"
[[ -f "$db" ]] || { echo "tidy.sh: no $db: configure a build first" >&2; exit 2; }
if [[ -z "$base" ]]; then
  if git rev-parse -q --verify main^{commit} >/dev/null && [[ $(git merge-base HEAD main) != $(git rev-parse HEAD) ]]; then
    base=$(git merge-base HEAD main)
  else
    base="HEAD~1"
  fi
fi
if ! git rev-parse --verify -q "$base^{commit}" >/dev/null; then
  echo "tidy.sh: no commit $base (a shallow clone?): nothing to compare with"; exit 0
fi
start=$SECONDS
mapfile -t all_changed < <(git diff --name-only --diff-filter=d "$base" -- 'core/*' 'libs/*' 'server/*' 'clients/*' 'tests/*' |
                           grep -E '\.(cpp|h)$' || true)
# A reformat (whitespace, include order) cannot make a finding: scripts/format_only.py.
declare -A formatted=()
while read -r f; do [[ -n "$f" ]] && formatted[$f]=1; done < <(printf '%s\n' "${all_changed[@]}" | python3 scripts/format_only.py "$base")
changed=()
for f in "${all_changed[@]}"; do [[ -z "${formatted[$f]:-}" ]] && changed+=("$f"); done
[[ ${#formatted[@]} -gt 0 ]] && echo "tidy.sh: ${#formatted[@]} files changed by formatting only: not re-checked"
echo "tidy.sh: ${#changed[@]} C++ files changed since $(git rev-parse --short "$base")"
[[ ${#changed[@]} -eq 0 ]] && exit 0
status=0
if ((format)); then
  for f in "${changed[@]}"; do
    clang-format --dry-run -Werror "$f" || status=1
  done
fi
# The translation units: each changed .cpp, and the .cpp beside each changed header.
units=()
declare -A seen=()
for f in "${changed[@]}"; do
  unit="$f"
  [[ "$f" == *.h ]] && unit="${f%.h}.cpp"
  [[ -f "$unit" && -z "${seen[$unit]:-}" ]] || continue
  seen[$unit]=1
  if grep -q "\"file\": \"$PWD/$unit\"" "$db"; then
    units+=("$unit")
  else
    echo "tidy.sh: $unit is not in $db (not built in this configuration): skipped"
  fi
done
if [[ ${#units[@]} -gt 0 ]]; then
  # Its counts of suppressed warnings (system headers) are noise; its findings and errors stay.
  set +e
  printf '%s\n' "${units[@]}" | xargs -P "$(nproc)" -n 1 clang-tidy -p "$build_dir" --quiet 2>&1 |
    grep -vE '^[0-9]+ warnings? (and [0-9]+ errors? )?generated\.$'
  tidy_status=${PIPESTATUS[1]}
  set -e
  [[ $tidy_status -eq 0 ]] || status=1
fi
echo "tidy.sh: ${#units[@]} translation units in $((SECONDS - start)) s"
[[ $status -eq 0 ]] && echo "tidy.sh: clean" || echo "tidy.sh: findings above"
exit $status
