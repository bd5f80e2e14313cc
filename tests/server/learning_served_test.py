#!/usr/bin/env python3
"""A site that learns as it runs, served: two real intentd on ephemeral loopback ports, the same
site (two exits side by side on the east wall, one on the west) and the same posts, one with
"learn_from_tracks" in its parameter file and one without. Three earlier people walk east along
a lane at y = 3.5 (whose straight heading points nearer the lower exit), one behind the other,
each turning at the end to the upper exit, where they vanish: the tracker drops them once they
go unseen (max_coast_s, 1 s with one external camera), the inference forgets them
forget_after_s (2 s) of its stamps later, and only then counts them into its route map and goal
transitions. The inference's stamps are the pipeline's clock ticks (site time, the wall-clock
offset from start, health "stamp"), not the posted stamps, so the test waits on the served
stamp. Then a new person walks the same lane: GET /v1/agents serves the upper exit as much more
probable for them with learning than without (the learnt route share where they walk, and the
learnt transitions from the west exit they start next to). What is learnt applies to later
people only: the first walker, read at the same place and heading as the new person, is served
the same posterior with learning as without, and every earlier walker the lower exit as the more
probable (nothing is forgotten yet); without learning the new person is served what the first
walker was.

usage: learning_served_test.py INTENTD
"""
import json
import math
import os
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "clients", "python"))
sys.path.insert(0, os.path.join(HERE, "..", "python"))
from intent_client import IntentClient  # noqa: E402
from intentd_process import Intentd  # noqa: E402
from served_checks import Checks  # noqa: E402

intentd = sys.argv[1]
TOKEN = "learning-test"
GOALS = [{"id": 10, "name": "east-low", "position": [11.5, 2.5], "radius": 0.8},
         {"id": 11, "name": "east-high", "position": [11.5, 5.5], "radius": 0.8},
         {"id": 12, "name": "west", "position": [0.5, 4.0], "radius": 0.8}]
LOWER, UPPER = 10, 11
# One velocity noise for everyone (as a fitted file has): the per-track fitted noise of a posted,
# perfectly straight walk is so small that its direction alone would decide.
LEARNING = {"params": {"velocity_sigma_mps": 0.5, "route_weight": 1.0, "learn_from_tracks": True}}
PLAIN = {"params": {"velocity_sigma_mps": 0.5, "route_weight": 1.0}}
STEP_S, STEP_M = 0.1, 0.15  # a post every 0.1 s of wall time, people walking at 1.5 m/s
LANE = [(2.0, 3.5), (8.5, 3.5)]
EARLIER = LANE + [(11.5, 5.5)]  # the lane, then a turn to the upper exit's centre
SAMPLE_STEP = 20  # each walker's belief is read 2 s into their walk, at (5, 3.5) heading east
# One behind the other, 3.15 m apart: the next one starts just after the one ahead was read, so
# the first walker is read alone on the floor, as the new person is.
EARLIER_PEOPLE, STAGGER_STEPS = 3, SAMPLE_STEP + 1
FORGET_AFTER_S = 2.0  # InferenceParams.forget_after_s, the default (the file cannot set it)
# Figures differ by the wall clock alone (when a server's ticks fall between the posts, which
# moves the tracker's velocities): for a walker alone on the floor, measured over 13 runs, up to
# 0.02 between the two servers (also with neither learning) and up to 0.04 between two walks on
# one server. What is learnt here moves p(upper) by about 0.5. Walkers with others ahead of them
# differ more between servers (up to 0.06: the neighbours' velocities vary too), so only their
# order of exits is compared.
SAME_TOLERANCE = 0.1
LEARNT_MARGIN = 0.3
check = Checks()


def walk(polyline):
    """Positions one STEP_M apart along the polyline, ending at its last point."""
    out, (x, y) = [], polyline[0]
    for bx, by in polyline[1:]:
        while math.hypot(bx - x, by - y) > STEP_M:
            d = math.hypot(bx - x, by - y)
            x, y = x + STEP_M * (bx - x) / d, y + STEP_M * (by - y) / d
            out.append((x, y))
    return [polyline[0]] + out + [polyline[-1]]


class Floor:
    """Both servers, fed the same posts on one schedule of wall time."""

    def __init__(self, servers):
        self.servers = servers
        self.clients = {name: IntentClient(s.url, token=TOKEN) for name, s in servers.items()}
        self.t0 = time.monotonic()
        self.next_due = self.t0

    def post(self, points):
        # On the schedule, not after it: a stall delays one post, the walk keeps its pace.
        time.sleep(max(0.0, self.next_due - time.monotonic()))
        self.last_post = time.monotonic()
        self.next_due += STEP_S
        stamp = time.monotonic() - self.t0
        for c in self.clients.values():
            c.post_detections("door", stamp, [list(p) for p in points])

    def served(self, near, timeout_s=2.0):
        """Per server, the person served nearest `near` (within 1 m): (id, {goal: p})."""
        out = {}
        for name, c in self.clients.items():
            deadline = time.monotonic() + timeout_s
            while name not in out:
                people = [a for a in c.agents() if a["kind"] == "person" and a["goals"]
                          and math.dist(a["position"], near) < 1.0]
                if people:
                    a = min(people, key=lambda a: math.dist(a["position"], near))
                    out[name] = (a["id"], {g["id"]: g["p"] for g in a["goals"]})
                elif time.monotonic() > deadline:
                    raise RuntimeError(f"{name}: nobody served near {near}")
                else:
                    time.sleep(0.01)
        return out

    def wait_until_forgotten(self, timeout_s=10.0):
        """Until no person is served, then until the inference has forgotten them: its stamp
        forget_after_s past the stamp at which they were gone, plus one inference tick (0.1 s)
        and one clock tick. Returns (wall s from the last post until gone, until forgotten)."""
        deadline = time.monotonic() + timeout_s
        gone_at = {}
        for name, c in self.clients.items():
            while any(a["kind"] == "person" for a in c.agents()):
                if time.monotonic() > deadline:
                    raise RuntimeError(f"{name}: the earlier people are still served")
                time.sleep(0.02)
            gone_at[name] = c.health()["stamp"]
        gone_wall = time.monotonic() - self.last_post
        for name, c in self.clients.items():
            while c.health()["stamp"] < gone_at[name] + FORGET_AFTER_S + 0.15:
                if time.monotonic() > deadline:
                    raise RuntimeError(f"{name}: site time does not advance")
                time.sleep(0.05)
        # The next walk starts now, at its own pace, not in a burst to catch up the wait.
        self.next_due = time.monotonic()
        return gone_wall, self.next_due - self.last_post


def run_floor(servers):
    floor = Floor(servers)
    paths = [walk(EARLIER) for _ in range(EARLIER_PEOPLE)]
    starts = [k * STAGGER_STEPS for k in range(EARLIER_PEOPLE)]
    earlier = []  # per earlier walker, per server: (id, posterior) at SAMPLE_STEP
    for step in range(starts[-1] + len(paths[-1])):
        here = [(k, paths[k][step - s]) for k, s in enumerate(starts) if 0 <= step - s < len(paths[k])]
        floor.post([p for _, p in here])
        for k, p in here:
            if step - starts[k] == SAMPLE_STEP:
                earlier.append(floor.served(p))
    gone_s, forgotten_s = floor.wait_until_forgotten()
    print(f"after the last post: no one served {gone_s:.2f} s later, forgotten by {forgotten_s:.2f} s")
    new = walk(LANE)
    for step in range(SAMPLE_STEP + 1):
        floor.post([new[step]])
    return earlier, floor.served(new[SAMPLE_STEP])


with tempfile.TemporaryDirectory() as d:
    servers = {}
    try:
        for name, params in (("learning", LEARNING), ("plain", PLAIN)):
            with open(os.path.join(d, name + "_params.json"), "w") as f:
                json.dump(params, f)
            with open(os.path.join(d, name + ".json"), "w") as f:
                json.dump({"name": "learning", "floor": {"min": [0, 0], "max": [12, 8]}, "goals": GOALS,
                           "cameras": [{"id": "door", "source": "external"}],
                           "inference_params": name + "_params.json"}, f)
            servers[name] = Intentd(intentd, ["--site", os.path.join(d, name + ".json"), "--data", d],
                                    token=TOKEN)
        earlier, new = run_floor(servers)
    finally:
        for s in servers.values():
            s.stop()

for k, e in enumerate(earlier):
    print(f"earlier walker {k + 1}: p(upper) with learning {e['learning'][1][UPPER]:.4f} ({e['learning'][0]}), "
          f"without {e['plain'][1][UPPER]:.4f} ({e['plain'][0]})")
print(f"new person: p(upper) with learning {new['learning'][1][UPPER]:.4f} ({new['learning'][0]}), "
      f"without {new['plain'][1][UPPER]:.4f} ({new['plain'][0]})")
print("new person, with learning:", new["learning"][1], "without:", new["plain"][1])

first = earlier[0]
check(first["plain"][1][UPPER] < first["plain"][1][LOWER],
      "the lane's straight heading points nearer the lower exit: without learning it is the more probable")
check(abs(first["learning"][1][UPPER] - first["plain"][1][UPPER]) < SAME_TOLERANCE,
      f"nothing learnt before anyone was forgotten: the first walker is served the same p(upper) with learning as "
      f"without (within {SAME_TOLERANCE})")
check(all(e["learning"][1][UPPER] < e["learning"][1][LOWER] for e in earlier),
      "nor while the earlier people walk: with learning too, each of them is served the lower exit as the more "
      "probable (the upper one they go to is learnt from them only once they are forgotten)")
check(abs(new["plain"][1][UPPER] - first["plain"][1][UPPER]) < SAME_TOLERANCE,
      "without learning, the new person is served what the first walker was at the same place")
gain = new["learning"][1][UPPER] - new["plain"][1][UPPER]
check(gain > LEARNT_MARGIN,
      f"with learning, the new person is served the upper exit {gain:+.3f} more probable than without "
      f"(needs > {LEARNT_MARGIN})")
check(new["learning"][1][UPPER] > new["learning"][1][LOWER],
      "with learning, the upper exit (where the earlier people went) is the new person's more probable")
ids = {e[name][0] for e in earlier for name in e}
check(new["learning"][0] not in {e["learning"][0] for e in earlier},
      f"the new person is a new track, not an earlier one's id reused: {new['learning'][0]} vs {sorted(ids)}")

check.finish()
