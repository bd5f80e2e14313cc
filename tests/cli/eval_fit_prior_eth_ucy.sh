#!/bin/sh
# intent-eval fit-prior on real tracks (ETH/UCY zara02 and its destinations.txt, as a site's
# history and goals): writes a parameter file whose transition prior intentd's reader accepts,
# with rows that are distributions and that learnt something (people leave a goal for one
# other goal far more often than for the rest), and a route map over the same goals that learnt
# lanes (where people walk one way, most of them went to one goal); --no-routes leaves the map
# out; a bad goals file is refused naming it.
set -eu
eval_bin=$1
data=$2/eth_ucy/ucy_zara02
if [ ! -f "$data/obsmat.txt" ]; then
  echo "SKIP: ETH/UCY zara02 not found at $data (set INTENT_DATA_DIR)"
  exit 77
fi
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
# obsmat: frame id x z y ...; 0.04 s a frame. destinations.txt: x y per goal.
python3 - "$data" "$dir" <<'PY'
import sys
src, d = sys.argv[1], sys.argv[2]
with open(f"{d}/tracks.csv", "w") as f:
    f.write("t,id,x,y\n")
    for line in open(f"{src}/obsmat.txt"):
        c = line.split()
        if len(c) >= 8:
            f.write(f"{float(c[0]) * 0.04:.2f},{int(float(c[1]))},{c[2]},{c[4]}\n")
with open(f"{d}/goals.csv", "w") as f:
    f.write("id,x,y,radius\n")
    for i, line in enumerate(l for l in open(f"{src}/destinations.txt") if l.split()):
        x, y = line.split()[:2]
        f.write(f"{i + 1},{x},{y},1.0\n")
PY
"$eval_bin" fit-prior --trajectories "$dir/tracks.csv" --goals "$dir/goals.csv" --out "$dir/prior.json" > "$dir/out"
grep -q "goal transition prior over 4 goals from 204 tracks" "$dir/out" || { cat "$dir/out"; exit 1; }
grep -q "route map of .* cells of 2.0 m from 204 tracks" "$dir/out" || { cat "$dir/out"; exit 1; }
python3 - "$dir/prior.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
p = d["prior_from_goal"]
assert d["params"] == {"route_weight": 1.0}, d["params"]
assert p["goals"] == [1, 2, 3, 4] and p["distance_m"] == 6.0, p
assert len(p["rows"]) == 4 and all(len(r) == 4 and abs(sum(r) - 1) < 1e-9 and min(r) > 0 for r in p["rows"]), p
counted = p["learnt_from"]["tracks_counted"]
assert 100 < counted <= p["learnt_from"]["tracks"] == 204, p["learnt_from"]
assert max(max(r) for r in p["rows"]) > 0.8, p["rows"]  # learnt, not uniform
print("ok:", counted, "tracks counted; rows", [[round(x, 2) for x in r] for r in p["rows"]])
r = d["routes"]
assert r["goals"] == [1, 2, 3, 4] and r["cell_m"] == 2.0 and r["prior_tracks"] == 2.0, r
nx, ny = r["size"]
assert 0 < nx < 100 and 0 < ny < 100 and len(r["origin"]) == 2, (r["size"], r["origin"])
assert 100 < r["learnt_from"]["tracks_counted"] <= r["learnt_from"]["tracks"] == 204, r["learnt_from"]
cells = {}
for x, y, h, g, n in r["counts"]:
    assert 0 <= x < nx and 0 <= y < ny and 0 <= h < 8 and 0 <= g < 4 and n > 0, (x, y, h, g, n)
    cells.setdefault((x, y, h), [0] * 4)[g] += n
# Lanes: among the cells and headings many walked (10 tracks or more), most send nearly all of
# them (90 %) to one goal.
busy = [c for c in cells.values() if sum(c) >= 10]
one_way = [c for c in busy if max(c) >= 0.9 * sum(c)]
assert len(busy) > 20 and len(one_way) > len(busy) / 2, (len(busy), len(one_way))
print("ok: route map", nx, "x", ny, "cells,", len(r["counts"]), "counts;", len(one_way), "of", len(busy),
      "busy cell headings send 90 % to one goal")
PY
# The file is what the readers take: intent-eval goals --params reads it (over the same goals).
"$eval_bin" goals --trajectories "$dir/tracks.csv" --goals "$dir/goals.csv" --params "$dir/prior.json" --json \
  | python3 -c 'import json, sys; assert json.load(sys.stdin)["trajectories"] > 0; print("ok: read back")'
# On top of a fitted file, its values are kept.
echo '{"params": {"outlier_weight": 0.1}, "fit": {"trained_on": ["x"]}}' > "$dir/fitted.json"
"$eval_bin" fit-prior --trajectories "$dir/tracks.csv" --goals "$dir/goals.csv" --params "$dir/fitted.json" \
  --out "$dir/both.json" > /dev/null
python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); assert d["params"] == {"outlier_weight": 0.1, "route_weight": 1.0} and d["fit"] and d["prior_from_goal"] and d["routes"]' "$dir/both.json"
# A fitted route_weight is kept; --no-routes leaves the map (and its weight) out.
echo '{"params": {"route_weight": 0.7}}' > "$dir/weighted.json"
"$eval_bin" fit-prior --trajectories "$dir/tracks.csv" --goals "$dir/goals.csv" --params "$dir/weighted.json" \
  --out "$dir/weighted_out.json" > /dev/null
python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); assert d["params"] == {"route_weight": 0.7} and d["routes"], d["params"]' "$dir/weighted_out.json"
"$eval_bin" fit-prior --trajectories "$dir/tracks.csv" --goals "$dir/goals.csv" --no-routes --out "$dir/no_routes.json" \
  > "$dir/out"
! grep -q "route map" "$dir/out" || { cat "$dir/out"; exit 1; }
python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); assert d["params"] == {} and "routes" not in d and d["prior_from_goal"], d.keys()' "$dir/no_routes.json"
echo "ok: --params and --no-routes"
# A bad goals file: refused naming the file and line, exit 1, nothing written.
printf 'id,x,y,radius\n1,2,oops,1\n' > "$dir/bad.csv"
if "$eval_bin" fit-prior --trajectories "$dir/tracks.csv" --goals "$dir/bad.csv" --out "$dir/none.json" 2> "$dir/err"; then
  echo "accepted a bad goals file"; exit 1
fi
grep -q "bad.csv:2" "$dir/err" || { cat "$dir/err"; exit 1; }
[ ! -e "$dir/none.json" ] || { echo "wrote a file after a refusal"; exit 1; }
echo "ok: refusals"
