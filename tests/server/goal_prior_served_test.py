#!/usr/bin/env python3
"""A learnt goal transition prior, served: the real intentd on an ephemeral loopback port, a
site naming a parameter file with a "prior_from_goal", one person posted standing 2 m from goal
"west". The first posterior GET /v1/agents serves for them is the prior's row for "west" (most
people seen leaving it went "east"); the same site without the prior serves another. A prior over other goals, named by the
site or given with --inference-params, is refused at start naming the file; PUT /v1/goals that
would change the goals under it is refused with 409.

usage: goal_prior_served_test.py INTENTD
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
TOKEN = "goal-prior-test"
GOALS = [{"id": 10, "name": "west", "position": [1.5, 4.0], "radius": 0.8},
         {"id": 11, "name": "east", "position": [10.5, 4.0], "radius": 0.8},
         {"id": 12, "name": "north", "position": [6.0, 7.5], "radius": 0.8}]
PRIOR = {"params": {},
         "prior_from_goal": {"goals": [10, 11, 12],
                             "rows": [[0.02, 0.9, 0.08], [0.9, 0.02, 0.08], [0.45, 0.45, 0.1]]}}
check = Checks()


def site(params_file=None):
    doc = {"name": "goal-prior", "floor": {"min": [0, 0], "max": [12, 8]}, "goals": GOALS,
           "cameras": [{"id": "door", "source": "external"}]}
    if params_file:
        doc["inference_params"] = params_file
    return doc


def served_posterior(d, site_file):
    """p(goal) GET /v1/agents first serves for one person posted standing at (3.5, 4): the belief
    the person starts from (a standing person's later evidence favours the nearest goal, and how
    much of it there is by a given moment depends on the wall clock)."""
    server = Intentd(intentd, ["--site", site_file, "--data", d], token=TOKEN)
    client = IntentClient(server.url, token=TOKEN)
    try:
        for k in range(100):
            client.post_detections("door", 0.05 * k, [[3.5, 4.0]])
            people = [a for a in client.agents() if a["kind"] == "person" and a["goals"]]
            if people:
                return {g["id"]: g["p"] for g in people[0]["goals"]}, server
            time.sleep(0.05)
        raise RuntimeError("no person served")
    except BaseException:
        server.stop()
        raise


with tempfile.TemporaryDirectory() as d:
    with open(os.path.join(d, "prior.json"), "w") as f:
        json.dump(PRIOR, f)
    for name, params in (("with.json", "prior.json"), ("without.json", None)):
        with open(os.path.join(d, name), "w") as f:
            json.dump(site(params), f)

    without, server = served_posterior(d, os.path.join(d, "without.json"))
    server.stop()
    with_prior, server = served_posterior(d, os.path.join(d, "with.json"))
    print("without the prior:", without, "with it:", with_prior)
    check(with_prior[11] > 0.6, "with the prior, the person by \"west\" is served as heading \"east\"")
    check(without[11] < 0.45 and with_prior[11] - without[11] > 0.2, "without it, the served posterior is not that")

    # The goals under the prior cannot be changed to others; the same goals are fine.
    client = IntentClient(server.url, token=TOKEN)
    try:
        client.set_goals(GOALS[:2])
        refusal = None
    except IntentError as e:
        refusal = e
    check(refusal is not None and refusal.status == 409 and "prior_from_goal is over goals [10, 11, 12]" in refusal.error,
          f"PUT /v1/goals with other goals is refused with 409 naming the prior's goals: {refusal}")
    accepted = client.set_goals(GOALS)
    check([g["id"] for g in accepted] == [10, 11, 12], f"PUT /v1/goals with the prior's own goals is accepted: {accepted}")
    server.stop()

    # A prior learnt for other goals: refused at start, naming the file and the JSON path.
    other = dict(PRIOR, prior_from_goal=dict(PRIOR["prior_from_goal"], goals=[10, 12, 11]))
    with open(os.path.join(d, "other.json"), "w") as f:
        json.dump(other, f)
    with open(os.path.join(d, "other_site.json"), "w") as f:
        json.dump(site("other.json"), f)
    code, err = refused_start(intentd, ["--site", os.path.join(d, "other_site.json"), "--data", d])
    check(code != 0 and "other.json: /prior_from_goal/goals: " in err and "[10, 12, 11]" in err,
          f"a site naming a prior over other goals is refused naming the file: {code} {err.strip()}")
    code, err = refused_start(intentd, ["--site", os.path.join(d, "without.json"), "--data", d,
                               "--inference-params", os.path.join(d, "other.json")])
    check(code != 0 and "/inference_params/prior_from_goal/goals" in err and "other.json" in err,
          f"--inference-params with a prior over other goals is refused naming it: {code} {err.strip()}")

check.finish()
