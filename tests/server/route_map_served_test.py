#!/usr/bin/env python3
"""A site's route map, served: the real intentd on an ephemeral loopback port, a site naming a
parameter file with "routes" (a small hand-made map: the earlier people walking east along a
lane across the middle of the floor, 3 to 5 m, all went to the upper of two exits side by side on
the east wall) and route_weight. One person posted walking east along that lane at
y = 3.5, which points nearer the lower exit: without the map GET /v1/agents serves the lower exit
as the more probable, with it (and nothing else changed) the upper, the lane's. A map over other goals, named
by the site or given with --inference-params, is refused at start naming the file and the JSON
path; PUT /v1/goals that would change the goals under it is refused with 409. A recording of the
walk keeps the map: reprocessed without the file, it serves the walk as live did.

usage: route_map_served_test.py INTENTD
"""
import json
import os
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "clients", "python"))
sys.path.insert(0, os.path.join(HERE, "..", "python"))
from intent_client import IntentClient, IntentError  # noqa: E402
from intentd_process import Intentd  # noqa: E402
from served_checks import Checks, refused_start  # noqa: E402

intentd = sys.argv[1]
TOKEN = "route-map-test"
GOALS = [{"id": 10, "name": "east-low", "position": [11.5, 2.5], "radius": 0.8},
         {"id": 11, "name": "east-high", "position": [11.5, 5.5], "radius": 0.8},
         {"id": 12, "name": "west", "position": [0.5, 4.0], "radius": 0.8}]
LANE_Y, UPPER = 3.5, 11
# Cells of 2 m from (0, 0): row y = 2 is the lane (y 3..5 m). Heading 0 is +x (east); goal
# index 1 is id 11. Twenty earlier tracks there went to the upper exit, none to the lower.
ROUTES = {"goals": [10, 11, 12], "cell_m": 2.0, "prior_tracks": 2.0,
          "origin": [0.0, 0.0], "size": [7, 5],
          "counts": [[x, 2, 0, 1, 20] for x in range(7)],
          "learnt_from": {"rule": "hand-made for this test"}}
# One velocity noise for everyone (as a fitted file has): the per-track fitted noise of a posted,
# perfectly straight walk is so small that its direction alone would decide.
PLAIN = {"params": {"velocity_sigma_mps": 0.5}}
PARAMS = {"params": {"velocity_sigma_mps": 0.5, "route_weight": 1.0}, "routes": ROUTES}
check = Checks()


def site(params_file=None):
    doc = {"name": "route-map", "floor": {"min": [0, 0], "max": [12, 8]}, "goals": GOALS,
           "cameras": [{"id": "door", "source": "external"}]}
    if params_file:
        doc["inference_params"] = params_file
    return doc


def served_walk(d, site_file, args=()):
    """p(goal) GET /v1/agents serves for one person posted walking east at 1.2 m/s along the
    lane for 2 s (a post every 0.1 s of their stamps and of the wall clock), and the server."""
    server = Intentd(intentd, ["--site", site_file, "--data", d, *args], token=TOKEN)
    client = IntentClient(server.url, token=TOKEN)
    try:
        for k in range(21):
            client.post_detections("door", 0.1 * k, [[2.0 + 0.12 * k, LANE_Y]])
            time.sleep(0.1)
        for _ in range(50):
            people = [a for a in client.agents() if a["kind"] == "person" and a["goals"]]
            if people:
                return {g["id"]: g["p"] for g in people[0]["goals"]}, server
            time.sleep(0.05)
        raise RuntimeError("no person served")
    except BaseException:
        server.stop()
        raise


with tempfile.TemporaryDirectory() as d:
    for name, params in (("routes.json", PARAMS), ("plain.json", PLAIN)):
        with open(os.path.join(d, name), "w") as f:
            json.dump(params, f)
    for name, params in (("with.json", "routes.json"), ("without.json", "plain.json"), ("bare.json", None)):
        with open(os.path.join(d, name), "w") as f:
            json.dump(site(params), f)

    without, server = served_walk(d, os.path.join(d, "without.json"))
    server.stop()
    recording = os.path.join(d, "walk.mcap")
    with_routes, server = served_walk(d, os.path.join(d, "with.json"), ["--record", recording])
    server.stop()
    print("without the route map:", without, "with it:", with_routes)
    check(without[UPPER] < 0.45, "without the map, the exit the walk points nearer (the lower) is the more probable")
    check(with_routes[UPPER] > 0.7, "with it, the lane's exit (the upper) is served as the more probable")

    # The recording keeps the map (inlined into the site document): reprocessed with the file
    # gone, the walk is served as it was live.
    os.rename(os.path.join(d, "routes.json"), os.path.join(d, "routes.json.gone"))
    replay = Intentd(intentd, ["--replay", recording, "--reprocess", "--speed", "0", "--data", d])
    client = IntentClient(replay.url)
    replayed, ticks = {}, []
    for _ in range(100):  # until the replay (as fast as it goes) has ended: its tick stands still
        ticks.append(client.health()["tick"])
        if len(ticks) >= 3 and ticks[-1] == ticks[-3] > 0:
            people = [a for a in client.agents() if a["kind"] == "person" and a["goals"]]
            replayed = {g["id"]: g["p"] for g in people[0]["goals"]} if people else {}
            break
        time.sleep(0.1)
    kept = client.site()["inference_params"]
    replay.stop()
    os.rename(os.path.join(d, "routes.json.gone"), os.path.join(d, "routes.json"))
    print("reprocessed from the recording:", replayed)
    check(kept["routes"] == ROUTES and kept["params"] == PARAMS["params"],
          "the recording's site document holds the map and its weight")
    check(replayed.get(UPPER, 0) > 0.7 and abs(replayed[UPPER] - with_routes[UPPER]) < 0.05,
          "a reprocess of the recording serves the lane's exit as live did")

    # The goals under the map cannot be changed to others; the same goals are fine.
    server = Intentd(intentd, ["--site", os.path.join(d, "with.json"), "--data", d], token=TOKEN)
    client = IntentClient(server.url, token=TOKEN)
    try:
        client.set_goals(GOALS[:2])
        refusal = None
    except IntentError as e:
        refusal = e
    check(refusal is not None and refusal.status == 409 and "routes is over goals [10, 11, 12]" in refusal.error,
          f"PUT /v1/goals with other goals is refused with 409 naming the map's goals: {refusal}")
    accepted = client.set_goals(GOALS)
    check([g["id"] for g in accepted] == [10, 11, 12], f"PUT /v1/goals with the map's own goals is accepted: {accepted}")
    server.stop()

    # A map learnt for other goals: refused at start, naming the file and the JSON path.
    other = dict(PARAMS, routes=dict(ROUTES, goals=[10, 12, 11]))
    with open(os.path.join(d, "other.json"), "w") as f:
        json.dump(other, f)
    with open(os.path.join(d, "other_site.json"), "w") as f:
        json.dump(site("other.json"), f)
    code, err = refused_start(intentd, ["--site", os.path.join(d, "other_site.json"), "--data", d])
    check(code != 0 and "other.json: /routes/goals: " in err and "[10, 12, 11]" in err,
          f"a site naming a route map over other goals is refused naming the file: {code} {err.strip()}")
    code, err = refused_start(intentd, ["--site", os.path.join(d, "bare.json"), "--data", d,
                               "--inference-params", os.path.join(d, "other.json")])
    check(code != 0 and "/inference_params/routes/goals" in err and "other.json" in err,
          f"--inference-params with a route map over other goals is refused naming it: {code} {err.strip()}")
    # A bad map: refused at start naming the file and the count at fault.
    bad = dict(PARAMS, routes=dict(ROUTES, counts=[[7, 2, 0, 1, 20]]))
    with open(os.path.join(d, "bad.json"), "w") as f:
        json.dump(bad, f)
    with open(os.path.join(d, "bad_site.json"), "w") as f:
        json.dump(site("bad.json"), f)
    code, err = refused_start(intentd, ["--site", os.path.join(d, "bad_site.json"), "--data", d])
    check(code != 0 and "bad.json: /routes/counts/0/0: " in err,
          f"a site naming a map with a count outside its grid is refused naming the file and count: {code} "
          f"{err.strip()}")

check.finish()
