#!/bin/sh
# docker/cyclonedds.xml loads in the real Cyclone DDS (ddsperf creates a participant with it and
# publishes for 2 s) and a corrupted copy is refused, so the check can fail. Run in a private
# network namespace with only loopback, so nothing is multicast onto a real network.
# usage: check_cyclonedds.sh SOURCE_DIR       exits 77 without ddsperf or without unshare -n
set -u
config="$1/docker/cyclonedds.xml"
command -v ddsperf >/dev/null || { echo "SKIP: ddsperf (cyclonedds-tools) is not installed"; exit 77; }
unshare -n true 2>/dev/null || { echo "SKIP: cannot create a network namespace (unshare -n needs root)"; exit 77; }

run() {  # prints ddsperf's output, returns its status
  unshare -n sh -c 'ip link set lo up 2>/dev/null; CYCLONEDDS_URI="file://$0" timeout 2 ddsperf -D 1 pub; s=$?; [ $s -eq 124 ] && s=0; exit $s' "$1" 2>&1
}

out=$(run "$config"); status=$?
echo "$out" | tail -3
if [ $status -ne 0 ] || echo "$out" | grep -q "config:"; then
  echo "FAIL: Cyclone DDS refused docker/cyclonedds.xml (status $status)"; exit 1
fi
echo "ok   docker/cyclonedds.xml loads in Cyclone DDS"

bad=$(mktemp); trap 'rm -f "$bad"' EXIT
sed 's/<AllowMulticast>[^<]*</<AllowMulticast>sometimes</' "$config" > "$bad"
out=$(run "$bad"); status=$?
if [ $status -eq 0 ] || ! echo "$out" | grep -q "config:"; then
  echo "FAIL: a corrupted configuration was accepted, so this check proves nothing"; exit 1
fi
echo "ok   a corrupted copy is refused"
