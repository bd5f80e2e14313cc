#!/bin/sh
# Prints the Debian packages holding the shared libraries that the given executables link
# directly (ELF NEEDED), one per line, sorted: the runtime stage of docker/Dockerfile installs
# exactly these (runtime packages, never -dev) and apt brings their own dependencies.
# usage: runtime-packages.sh BINARY...
set -eu
[ "$#" -gt 0 ] || { echo "usage: $0 BINARY..." >&2; exit 2; }
for b in "$@"; do
  resolved=$(ldd "$b")
  for name in $(objdump -p "$b" | awk '$1 == "NEEDED" { print $2 }'); do
    lib=$(echo "$resolved" | awk -v n="$name" '$1 == n && $2 == "=>" { print $3 }')
    [ -n "$lib" ] || { echo "runtime-packages: $b needs $name, which ldd cannot find" >&2; exit 1; }
    # dpkg knows a file under the path it installed it to; merged /usr may differ from ldd's.
    real=$(readlink -f "$lib")
    dpkg -S "$lib" 2>/dev/null || dpkg -S "$real" 2>/dev/null || dpkg -S "/usr$lib" 2>/dev/null ||
      dpkg -S "${real#/usr}" 2>/dev/null || { echo "runtime-packages: no package holds $lib" >&2; exit 1; }
  done
done | cut -d: -f1 | tr "," "\n" | tr -d " " | sort -u
