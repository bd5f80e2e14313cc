#!/bin/sh
# A bad data file gets a message naming the file and the line, and a non-zero status.
set -u
eval_bin=$1
f=$(mktemp)
trap 'rm -f "$f"' EXIT
printf 't,id,x,y\n0,1,0,0\n0.4,1,zero,0\n' > "$f"
msg=$("$eval_bin" goals --trajectories "$f" --discover-goals 2>&1)
status=$?
echo "$msg"
[ "$status" -eq 1 ] || { echo "expected status 1, got $status"; exit 1; }
echo "$msg" | grep -qF "$f:3: x is not a finite number: 'zero'"
