#!/bin/sh
# Prints the Debian packages that hold the shared libraries the given executables load, one per
# line, sorted: the runtime stage of docker/Dockerfile installs exactly these (runtime packages,
# never -dev). usage: runtime-packages.sh BINARY...
set -eu
[ "$#" -gt 0 ] || { echo "usage: $0 BINARY..." >&2; exit 2; }
libs=$(for b in "$@"; do
  ldd "$b" | awk '$2 == "=>" && $3 ~ /^\// { print $3 } $1 ~ /^\// { print $1 }'
done | sort -u)
for lib in $libs; do
  # dpkg knows the file under its real path; merged /usr may show /lib for /usr/lib.
  real=$(readlink -f "$lib")
  dpkg -S "$real" 2>/dev/null || dpkg -S "$lib" 2>/dev/null || dpkg -S "${real#/usr}" 2>/dev/null ||
    { echo "runtime-packages: no package holds $lib" >&2; exit 1; }
done | cut -d: -f1 | sort -u
