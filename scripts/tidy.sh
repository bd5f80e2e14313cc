#!/usr/bin/env bash
# clang-tidy (.clang-tidy) and clang-format (.clang-format) on the C++ files changed since BASE:
#   scripts/tidy.sh [BASE] [--build-dir DIR]
# BASE: a commit (default: the previous commit, HEAD~1). DIR: a configured build with
# compile_commands.json (default: build). Exit 1 on any finding, naming file and line.
set -euo pipefail
cd "$(dirname "$0")/.."
base="HEAD~1"
build_dir="build"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build-dir) build_dir="$2"; shift 2 ;;
    -h|--help) sed -n '2,5p' "$0"; exit 0 ;;
    *) base="$1"; shift ;;
  esac
done
for tool in clang-tidy clang-format; do
  command -v "$tool" >/dev/null || { echo "tidy.sh: $tool not found (scripts/setup.sh installs it)" >&2; exit 2; }
done
[[ -f "$build_dir/compile_commands.json" ]] || { echo "tidy.sh: no $build_dir/compile_commands.json: configure a build first" >&2; exit 2; }
if ! git rev-parse --verify -q "$base^{commit}" >/dev/null; then
  echo "tidy.sh: no commit $base: nothing to compare with"; exit 0
fi
mapfile -t changed < <(git diff --name-only --diff-filter=d "$base" -- 'core/*' 'libs/*' 'server/*' 'clients/*' |
                       grep -E '\.(cpp|h)$' || true)
echo "tidy.sh: ${#changed[@]} C++ files changed since $base"
[[ ${#changed[@]} -eq 0 ]] && exit 0
status=0
# Formatting: only the lines the change touched would be fairer, but a file once formatted stays so.
for f in "${changed[@]}"; do
  if ! clang-format --dry-run -Werror "$f" 2>/tmp/tidy_format.$$; then
    head -20 /tmp/tidy_format.$$; status=1
  fi
done
rm -f /tmp/tidy_format.$$
# clang-tidy on the translation units (headers are checked through them).
units=()
for f in "${changed[@]}"; do [[ "$f" == *.cpp ]] && units+=("$f"); done
if [[ ${#units[@]} -gt 0 ]]; then
  printf '%s\n' "${units[@]}" | xargs -P "$(nproc)" -n 1 clang-tidy -p "$build_dir" --quiet || status=1
fi
[[ $status -eq 0 ]] && echo "tidy.sh: clean" || echo "tidy.sh: findings above"
exit $status
