#!/usr/bin/env python3
"""Writes tests/bench/sites/concourse1000.json: a station concourse for the scale benchmarks.

An 80 x 40 m floor, 20 goals (14 exits and stairs on the walls, 6 kiosks and gates inside),
32 simulated overhead cameras on an 8 x 4 grid of 10 x 10 m cells, each seeing its cell and
1.5 m beyond (so neighbouring views overlap by 3 m, corners by four cameras), 1000 people and
4 robots, ticking at 10 Hz with inference on every tick.

usage: tests/bench/sites/make_concourse.py [PEOPLE] [CAMERA_COLUMNS CAMERA_ROWS] > FILE
The defaults write the committed file; smaller arguments give the same layout scaled down
(the determinism test uses one).
"""
import json
import sys

people = int(sys.argv[1]) if len(sys.argv) > 1 else 1000
columns = int(sys.argv[2]) if len(sys.argv) > 2 else 8
rows = int(sys.argv[3]) if len(sys.argv) > 3 else 4
cell_m = 10.0
overlap_m = 1.5
width, depth = columns * cell_m, rows * cell_m


def goal(i, name, x, y, radius=1.2):
    return {"id": i, "name": name, "position": [round(x, 2), round(y, 2)], "radius": radius}


goals = []
# Exits and stairs: four on each long wall, three on each short wall, inset 1.5 m.
for k in range(4):
    x = width * (k + 0.5) / 4
    goals.append(goal(len(goals) + 1, f"south exit {k + 1}", x, 1.5))
    goals.append(goal(len(goals) + 1, f"north stairs {k + 1}", x, depth - 1.5))
for k in range(3):
    y = depth * (k + 0.5) / 3
    goals.append(goal(len(goals) + 1, f"west exit {k + 1}", 1.5, y))
    goals.append(goal(len(goals) + 1, f"east exit {k + 1}", width - 1.5, y))
# Kiosks and ticket gates inside: two rows of three.
for r in range(2):
    for k in range(3):
        goals.append(goal(len(goals) + 1, f"kiosk {r * 3 + k + 1}", width * (k + 1) / 4, depth * (r + 1) / 3, 1.0))

cameras = []
for r in range(rows):
    for c in range(columns):
        x0, y0 = c * cell_m, r * cell_m
        cameras.append({
            "id": f"cam-{r}{c}",
            "source": "simulated",
            "rate_hz": 10,
            "simulated": {
                "foot": [x0 + cell_m / 2, y0 + cell_m / 2],
                "height_m": 8.0,
                "field_of_view": {"min": [max(0.0, x0 - overlap_m), max(0.0, y0 - overlap_m)],
                                  "max": [min(width, x0 + cell_m + overlap_m), min(depth, y0 + cell_m + overlap_m)]},
            },
        })

site = {
    "$schema": "../../../schemas/site.schema.json",
    "name": f"bench-concourse-{people}",
    "floor": {"min": [0, 0], "max": [width, depth]},
    "goals": goals,
    "cameras": cameras,
    "robots": [{"id": f"youbot_{k + 1}", "radius_m": 0.35, "speed_mps": 0.6} for k in range(4)],
    "simulation": {"people": people, "seed": 18},
    "rates": {"tracking_hz": 10, "inference_hz": 10},
}
json.dump(site, sys.stdout, indent=1)
sys.stdout.write("\n")
