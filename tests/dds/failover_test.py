#!/usr/bin/env python3
"""Faults a site must survive, with real processes over loopback DDS: intentd, a hot standby
intentd and intent-youbot-sim, each its own Cyclone participant.

usage: failover_test.py BIN_DIR SOURCE_DIR DATA_DIR SCENARIO
  SCENARIO: floor_edge  robots started on the floor's corner (0, 0), the issue's case, and just
                        outside the opposite corner: steered back onto the floor, never further
                        out, they reach their goals ((1.5, 1.0) for the first), on the demo
                        site without its walking people (quiet_demo_site says why)
            standby     intentd + intentd --standby: the goal posted to the primary, and the goal
                        set put to it, reach the standby; kill -9 the primary mid-plan; the standby drives the robot on
                        to that goal, its commands never older than 1 s; the standby's REST API
                        answers throughout and says its role; a primary started again takes the
                        standby's goal set and plan, then the robots back
            standby_dds the same on the PETS09 DDS site, a camera node feeding both servers

Sets CYCLONEDDS_URI to tests/dds/cyclonedds-loopback.xml in a random domain of its own. Exit 0 pass, 1 fail, 77 skip
(DDS cannot start here, or no PETS data for standby_dds)."""

import json
import os
import select
import signal
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from dds_process import Processes, fail, get, metric, own_domain_config, wait_for  # noqa: E402
import dds_process  # noqa: E402

BIN, SRC, DATA, SCENARIO = sys.argv[1:5]
TOKEN = "failover-token"
ENV = dict(os.environ, CYCLONEDDS_URI="file://" + own_domain_config(SRC, "failover_"), INTENT_TOKEN=TOKEN)
PROCS = Processes(ENV)
start = PROCS.start


def post(url, body):
    return dds_process.post(url, body, TOKEN)


def put(url, body):
    return dds_process.post(url, body, TOKEN, "PUT")


def changed_goal_set(goals):
    """The site's goals changed as a user would: the first renamed with a larger radius, a new one
    between the first two (on the floor, which is a rectangle)."""
    goals = [dict(g) for g in goals]
    goals[0]["name"], goals[0]["radius"] = "moved by the test", goals[0]["radius"] + 0.2
    a, b = goals[0]["position"], goals[1]["position"]
    goals.append({"id": max(g["id"] for g in goals) + 1, "name": "added by the test",
                  "position": [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2], "radius": 0.5})
    return goals


def replicate_goal_set(purl, surl):
    """PUT /v1/goals to the primary reaches the standby; the standby refuses a PUT of its own."""
    goals = changed_goal_set(get(purl + "/v1/goals")["goals"])
    code, body = put(purl + "/v1/goals", {"goals": goals})
    if code != 200:
        fail("PUT /v1/goals refused by the primary: %d %s" % (code, body))
    wait_for("the standby to hold the primary's goal set", lambda: get(surl + "/v1/goals")["goals"] == goals, 5)
    code, body = put(surl + "/v1/goals", {"goals": goals[:1]})
    if code != 409 or "standby" not in body.get("error", ""):
        fail("a goal set put to the standby must be a 409 naming its role: %d %s" % (code, body))
    return goals


def intentd(args):
    p = start([os.path.join(BIN, "intentd"), "--port", "0", "--log-level", "warn", "--web", ""] + args)
    ready, _, _ = select.select([p.stdout], [], [], 10)
    line = p.stdout.readline() if ready else ""
    if "listening on" not in line:
        err = p.stderr.read() if p.poll() is not None else ""
        if "dds_create_participant" in err:
            print("SKIP: DDS cannot start here:", err.strip())
            sys.exit(77)
        fail("intentd did not start: " + line + err)
    return p, line.split("listening on ")[1].strip()


class Sim:
    """intent-youbot-sim and the JSON lines it prints (t, x, y, vx, vy, cmd_age_s, watchdog)."""

    def __init__(self, name, x, y):
        self.p = start([os.path.join(BIN, "intent-youbot-sim"), "--name", name, "--x", str(x), "--y", str(y)])
        self.lines = []

    def read(self):
        while True:
            ready, _, _ = select.select([self.p.stdout], [], [], 0)
            if not ready:
                return self.lines
            line = self.p.stdout.readline()
            if not line:
                return self.lines
            self.lines.append((time.monotonic(), json.loads(line)))

    def last(self):
        self.read()
        return self.lines[-1][1] if self.lines else None

    def at(self, goal, within=0.25):
        s = self.last()
        return s and ((s["x"] - goal[0]) ** 2 + (s["y"] - goal[1]) ** 2) ** 0.5 < within and \
            abs(s["vx"]) + abs(s["vy"]) < 0.05


def quiet_demo_site():
    """The demo site's floor, walls and goals without its walking people and roaming robot: the
    issue's goal (1.5, 1.0) lies inside the door goal's 0.6 m radius, where the demo's people
    gather, and a robot there rightly gives way to them for as long as they keep coming; without
    them its arrival time depends on the floor guard alone."""
    with open(os.path.join(SRC, "server/sites/demo.json")) as f:
        site = json.load(f)
    site["name"] = "demo-quiet"
    site["simulation"]["people"] = 0
    site["robots"] = []
    path = os.path.join(os.path.dirname(ENV["CYCLONEDDS_URI"][len("file://"):]), "demo_quiet.json")
    with open(path, "w") as f:
        json.dump(site, f)
    return path


def floor_edge_scenario():
    # Two robots on opposite corners of the demo floor (0..8 x 0..6): the (0, 0) on the
    # corner, and (8.05, 6.05), outside it by 5 cm.
    robots = {"r": ((0.0, 0.0), (1.5, 1.0)), "r2": ((8.05, 6.05), (6.5, 4.5))}
    d, url = intentd(["--site", quiet_demo_site(), "--robot", "r", "--robot", "r2"])
    sims = {name: Sim(name, *start_at) for name, (start_at, _) in robots.items()}
    for name in robots:
        robot = wait_for("%s's pose at the corner, seen as outside" % name, lambda: (lambda r: r["connected"] and
                         r["floor"]["place"] == "outside" and r)(get(url + "/v1/robots/" + name)), 8)
        print("%s at %s: %s" % (name, robots[name][0], robot["floor"]))
        if "steering back" not in robot["floor"]["reason"]:
            fail("the reason must say what is done: %s" % robot["floor"])
    for name, (_, goal) in robots.items():
        code, body = post(url + "/v1/robots/%s/goal" % name, {"position": list(goal)})
        if code != 202:
            fail("goal refused: %d %s" % (code, body))
    posted = time.monotonic()
    for name, (_, goal) in robots.items():
        wait_for("%s at its goal %s (the issue: from (0, 0) it ended at (1.54, -0.41))" % (name, goal),
                 lambda: sims[name].at(goal), 25)
        print("%s at its goal %.1f s after the goal was posted" % (name, time.monotonic() - posted))
    xs = [s["x"] for _, s in sims["r"].lines]
    ys = [s["y"] for _, s in sims["r"].lines]
    print("r reached (%.2f, %.2f); lowest x %.4f, lowest y %.4f" % (xs[-1], ys[-1], min(xs), min(ys)))
    if min(xs) < -1e-3 or min(ys) < -1e-3:
        fail("r driven further out of the floor: lowest x %.4f, y %.4f" % (min(xs), min(ys)))
    xs = [s["x"] for _, s in sims["r2"].lines]
    ys = [s["y"] for _, s in sims["r2"].lines]
    print("r2 reached (%.2f, %.2f); highest x %.4f, highest y %.4f" % (xs[-1], ys[-1], max(xs), max(ys)))
    if max(xs) > 8.05 + 1e-3 or max(ys) > 6.05 + 1e-3:
        fail("r2 driven further out of the floor: highest x %.4f, y %.4f" % (max(xs), max(ys)))
    for name in robots:
        wait_for("%s free on the floor" % name, lambda: get(url + "/v1/robots/" + name)["floor"]["place"] == "free", 3)
    if d.poll() is not None:
        fail("intentd exited")


def standby_scenario(site=("--demo", "--robot", "r"), name="r", start_at=(1.0, 1.0), goal=(7.0, 5.0), camera=None):
    sim = Sim(name, *start_at)
    primary, purl = intentd(list(site))
    standby, surl = intentd(list(site) + ["--standby"])
    robot_url = "/v1/robots/" + name
    for url in (purl, surl):
        wait_for("both servers hear the robot", lambda: get(url + robot_url)["connected"], 8)
    if camera:
        start(camera)
        for url in (purl, surl):
            wait_for("both servers track the camera node's people", lambda: get(url + "/v1/tracks")["tracks"], 10)
    ph = wait_for("the primary drives", lambda: (lambda h: h["failover"]["driving"] and h)(get(purl + "/v1/health")), 5)
    sh = wait_for("the standby names the primary as driver",
                  lambda: (lambda h: h["failover"]["driver"] == ph["failover"]["self"] and h)(get(surl + "/v1/health")), 5)
    print("primary:", ph["failover"], "\nstandby:", sh["failover"])
    if sh["failover"]["role"] != "standby" or sh["failover"]["driving"]:
        fail("the standby must say its role and not drive: %s" % sh["failover"])
    code, body = post(surl + robot_url + "/goal", {"position": list(goal)})
    if code != 409 or "standby" not in body.get("error", ""):
        fail("a goal posted to the standby must be a 409 naming its role: %d %s" % (code, body))
    goal = list(goal)
    code, body = post(purl + robot_url + "/goal", {"position": goal})
    if code != 202:
        fail("goal refused by the primary: %d %s" % (code, body))
    wait_for("the standby to hold the primary's plan",
             lambda: (lambda r: r["plan"] == "single" and r["goal"] == goal)(get(surl + robot_url)), 3)
    site_goals = replicate_goal_set(purl, surl)
    wait_for("the robot moving", lambda: (lambda s: s and abs(s["vx"]) + abs(s["vy"]) > 0.3)(sim.last()), 8)
    time.sleep(1.0)  # mid-plan
    sent = metric(surl, "intent_dds_commands_sent_total")
    if sent != 0:
        fail("the standby sent %s commands while the primary was alive" % sent)
    s = sim.last()
    print("kill -9 the primary with the robot at (%.2f, %.2f) moving at (%.2f, %.2f)" % (s["x"], s["y"], s["vx"], s["vy"]))
    primary.send_signal(signal.SIGKILL)
    killed = time.monotonic()
    primary.wait()
    # The standby's REST API answers all the while, and says when it drives.
    health_failures, took_over_at = 0, None
    while time.monotonic() < killed + 3.0:
        try:
            h = get(surl + "/v1/health", timeout=1)
            if h["failover"]["driving"] and took_over_at is None:
                took_over_at = time.monotonic() - killed
        except Exception as e:  # noqa: BLE001 -- counted and reported
            health_failures += 1
            print("health failed:", e)
        sim.read()
        time.sleep(0.05)
    if health_failures:
        fail("the standby's /v1/health failed %d times during the failover" % health_failures)
    if took_over_at is None:
        fail("the standby did not take over")
    end = time.monotonic() + 30
    while not sim.at(goal):
        if time.monotonic() > end:
            after = [s for t, s in sim.lines if t >= killed]
            fail("the robot is not at the primary's goal %s 30 s after the takeover: last %s; watchdog on %d of %d "
                 "lines since the kill; standby %s" % (goal, after[-1] if after else None,
                                                       sum(s["watchdog"] for s in after), len(after),
                                                       get(surl + "/v1/robots/" + name)))
        time.sleep(0.1)
    after = [s for t, s in sim.lines if t >= killed]
    worst = max(s["cmd_age_s"] for s in after)
    tripped = [s for s in after if s["watchdog"]]
    print("standby drives %.2f s after the kill (its /v1/health); oldest command age the robot saw after the kill "
          "%.3f s; watchdog tripped on %d of %d lines; reached (%.2f, %.2f)" %
          (took_over_at, worst, len(tripped), len(after), after[-1]["x"], after[-1]["y"]))
    if worst >= 1.0:
        fail("the robot's command was %.3f s old after the kill (must stay under 1 s)" % worst)
    h = get(surl + "/v1/health")["failover"]
    if not h["driving"] or h["takeovers"] != 1 or h["driver"] != h["self"]:
        fail("the standby must say it drives now, after one takeover: %s" % h)
    if metric(surl, "intent_dds_commands_sent_total") <= 0:
        fail("the standby sent no commands after the takeover")
    if camera and not get(surl + "/v1/tracks")["tracks"]:
        fail("the standby must go on tracking the camera node's people")
    if get(surl + "/v1/goals")["goals"] != site_goals:
        fail("after the takeover the standby's goal set must be the primary's last: %s" % get(surl + "/v1/goals"))
    code, body = put(surl + "/v1/goals", {"goals": site_goals[:-1]})
    if code != 200:
        fail("the standby, driving now, must take a goal set: %d %s" % (code, body))
    print("goal set: %d goals replicated to the standby, kept after the takeover; a PUT to it refused (409) "
          "before, taken (200) after" % len(site_goals))
    handback(site, robot_url, surl, site_goals[:-1])


def handback(site, robot_url, surl, goals):
    """The primary started again: it takes the standby's goal set and plans before it drives, then
    drives (strength 100); the standby stops, and the two never drive at the same time."""
    plan = get(surl + robot_url)
    _, purl = intentd(list(site))
    both = 0
    end = time.monotonic() + 6
    while time.monotonic() < end:
        p, s = get(purl + "/v1/health")["failover"], get(surl + "/v1/health")["failover"]
        both += p["driving"] and s["driving"]
        if p["driving"] and not s["driving"]:
            break
        time.sleep(0.05)
    else:
        fail("the returning primary did not take the robots back: primary %s, standby %s" % (p, s))
    if both:
        fail("primary and standby both said they drive, %d times" % both)
    if get(purl + "/v1/goals")["goals"] != goals:
        fail("the returning primary must hold the standby's goal set: %s" % get(purl + "/v1/goals"))
    back = get(purl + robot_url)
    if (back["plan"], back["goal"]) != (plan["plan"], plan["goal"]):
        fail("the returning primary must hold the standby's plan %s: %s" % (plan, back))
    print("handback: the returning primary drives with the standby's goal set (%d goals) and plan (%s)" %
          (len(goals), back["plan"]))


def standby_dds_scenario():
    pets = os.path.join(DATA, "pets09_s2l1")
    if not os.path.isdir(pets):
        print("SKIP: no PETS09-S2L1 data in", DATA)
        sys.exit(77)
    site = ("--site", os.path.join(SRC, "server/sites/pets09_s2l1_dds.json"), "--data", DATA)
    standby_scenario(site, "youbot_1", (-8.0, -2.0), (-3.0, 2.0),
                     [os.path.join(BIN, "intent-camera"), "--pets", pets, "--view", "1"])


try:
    {"floor_edge": floor_edge_scenario, "standby": standby_scenario, "standby_dds": standby_dds_scenario}[SCENARIO]()
    print("PASS")
finally:
    PROCS.stop_all()
