#!/usr/bin/env python3
"""Multi-process DDS tests on loopback: real intentd, intent-camera, intent-youbot-sim and
intent-dds-probe processes, each its own Cyclone participant, talking over 127.0.0.1.

usage: multiprocess_test.py BIN_DIR SOURCE_DIR DATA_DIR SCENARIO
  SCENARIO: camera (camera node -> tracks; killed -> stale, intentd serves on)
            robot  (REST goal -> youbot-sim gets there; intentd killed -> the robot stops)
            hostile (NaN, huge covariance, too many components, another camera named in a
                     camera's partition: refused and counted)
            netns  (a camera node in its own network namespace over veth; the link cut and restored)

Sets CYCLONEDDS_URI to tests/dds/cyclonedds-loopback.xml itself. Exit 0 pass, 1 fail,
77 skip (DDS cannot start here, or the PETS data is missing)."""

import json
import os
import select
import signal
import subprocess
import sys
import time

from dds_process import Processes, fail, get, metric, own_domain_config, post as post_with_token, wait_for

BIN, SRC, DATA, SCENARIO = sys.argv[1:5]
TOKEN = "dds-test-token"
# A domain of its own (dds_process.py says why): the hostile scenario's beliefs must not reach
# other tests' servers, nor theirs this one.
ENV = dict(os.environ, CYCLONEDDS_URI="file://" + own_domain_config(SRC, "intent-multiprocess-"),
           INTENT_TOKEN=TOKEN)
PROCS = Processes(ENV)
start = PROCS.start


def skip(msg):
    print("SKIP:", msg)
    sys.exit(77)


def intentd(args):
    p = start([os.path.join(BIN, "intentd"), "--port", "0", "--log-level", "warn"] + args)
    ready, _, _ = select.select([p.stdout], [], [], 10)
    line = p.stdout.readline() if ready else ""
    if "listening on" not in line:
        err = p.stderr.read() if p.poll() is not None else ""
        if "dds_create_participant" in err:
            skip("DDS cannot start here: " + err.strip())
        fail("intentd did not start: " + line + err)
    return p, line.split("listening on ")[1].strip()


def post(url, body):
    return post_with_token(url, body, TOKEN)


def camera_scenario():
    pets = os.path.join(DATA, "pets09_s2l1")
    if not os.path.isdir(pets):
        skip("no PETS09-S2L1 data in " + DATA)
    d, url = intentd(["--site", os.path.join(SRC, "server/sites/pets09_s2l1_dds.json"), "--data", DATA])
    cams = [start([os.path.join(BIN, "intent-camera"), "--pets", pets, "--view", v, "--speed", "1"]) for v in "13"]

    def cameras():
        return {c["id"]: c["status"] for c in get(url + "/v1/cameras")["cameras"]}

    wait_for("both camera nodes live", lambda: cameras()["view-001"] == "live" and cameras()["view-003"] == "live", 10)
    n = wait_for("tracks from the camera nodes", lambda: len(get(url + "/v1/tracks")["tracks"]), 8)
    print("tracks from remote cameras:", n)
    if cameras()["view-008"] != "stale":
        fail("view-008 has no node and must be stale")
    cams[0].kill()
    killed = time.monotonic()
    wait_for("view-001 stale after its node died", lambda: cameras()["view-001"] == "stale", 4)
    print("view-001 stale %.2f s after its node was killed" % (time.monotonic() - killed))
    time.sleep(1.0)
    if cameras()["view-003"] != "live":
        fail("view-003 must stay live")
    if not get(url + "/v1/tracks")["tracks"]:
        fail("tracking must go on with view-003 alone")
    if get(url + "/v1/health")["status"] != "ok":
        fail("intentd unhealthy")
    if d.poll() is not None:
        fail("intentd exited")
    # The node comes back: so does the camera.
    start([os.path.join(BIN, "intent-camera"), "--pets", pets, "--view", "1", "--speed", "1"])
    wait_for("view-001 live again after its node restarted", lambda: cameras()["view-001"] == "live", 5)


def robot_scenario():
    d, url = intentd(["--demo", "--robot", "yb"])
    sim = start([os.path.join(BIN, "intent-youbot-sim"), "--name", "yb", "--x", "1.0", "--y", "1.0"])
    lines = []

    def read_lines(timeout=0.05):
        while True:
            ready, _, _ = select.select([sim.stdout], [], [], timeout)
            if not ready:
                return
            line = sim.stdout.readline()
            if not line:
                return
            lines.append((time.monotonic(), json.loads(line)))
            timeout = 0

    def robot():
        return get(url + "/v1/robots/yb")

    wait_for("intentd to hear the robot's pose", lambda: robot()["connected"], 8)
    code, body = post(url + "/v1/robots/yb/goal", {"position": [60, 1]})
    if code != 400:
        fail("a goal off the floor must be a 400, got %d %s" % (code, body))
    code, _ = post(url + "/v1/robots/ghost/goal", {"position": [2, 2]})
    if code != 404:
        fail("an unknown robot must be a 404, got %d" % code)
    goal = (3.0, 1.5)
    code, body = post(url + "/v1/robots/yb/goal", {"position": list(goal)})
    if code != 202:
        fail("goal refused: %d %s" % (code, body))

    def reached():
        read_lines()
        if not lines:
            return False
        s = lines[-1][1]
        return ((s["x"] - goal[0]) ** 2 + (s["y"] - goal[1]) ** 2) ** 0.5 < 0.25 and abs(s["vx"]) + abs(s["vy"]) < 0.05

    # The robot starts at the demo's door goal, where the simulated people gather, and gives way
    # to them (its planner sees their predicted paths): 9-28 s was measured for such a start
    # (docs/dds.md), so 20 s failed now and then.
    wait_for("the robot to reach its goal", reached, 45)
    print("reached (%.2f, %.2f) at t=%.1f s" % (lines[-1][1]["x"], lines[-1][1]["y"], lines[-1][1]["t"]))
    if not any(a["id"] == "yb" and a["kind"] == "robot" for a in get(url + "/v1/agents")["agents"]):
        fail("the robot must be among the agents, kind robot")

    # Moving again, then intentd dies without a word: the watchdog must stop the robot.
    code, _ = post(url + "/v1/robots/yb/goal", {"position": [7.0, 5.0]})
    wait_for("the robot to move again", lambda: (read_lines(), lines and abs(lines[-1][1]["vx"]) + abs(lines[-1][1]["vy"]) > 0.2)[1], 5)
    d.send_signal(signal.SIGKILL)
    killed = time.monotonic()
    d.wait()
    wait_for("the robot to stop", lambda: (read_lines(), lines[-1][1]["vx"] == 0 and lines[-1][1]["vy"] == 0)[1], 3)
    stopped_at, stop = next((t, s) for t, s in lines if t >= killed and s["vx"] == 0 and s["vy"] == 0)
    # Slack for the sim's own loop on a shared 2-core machine: its 20 ms step can be late by a
    # scheduler slice or two when the whole suite runs in parallel.
    slack_s = 0.1
    moving_stale = [s for t, s in lines if t >= killed and (s["vx"] != 0 or s["vy"] != 0) and s["cmd_age_s"] > 0.5 + slack_s]
    # The sim's own clock: the last command arrived before intentd was killed, so the age of
    # that command when the robot stopped bounds the time from the kill to the stop.
    print("stopped with its last command %.3f s old (line read %.3f s after the kill)" %
          (stop["cmd_age_s"], stopped_at - killed))
    if moving_stale:
        fail("the robot moved on a command older than 0.5 s: %s" % moving_stale[0])
    if stop["cmd_age_s"] > 0.5 + slack_s:  # watchdog 0.5 s + a late step or two
        fail("the robot stopped %.3f s after its last command" % stop["cmd_age_s"])
    # When the test reads the sim's line (stopped_at) is not asserted: under a loaded suite that is
    # the reader's lateness, not the robot's; the sim's own clock above bounds the robot's.


def hostile_scenario():
    d, url = intentd(["--site", os.path.join(SRC, "server/sites/pets09_s2l1_dds.json"), "--data", DATA]) \
        if os.path.isdir(os.path.join(DATA, "pets09_s2l1")) else skip("no PETS09-S2L1 data in " + DATA)
    probe = os.path.join(BIN, "intent-dds-probe")
    for kind in ["nan", "huge", "notpd", "version", "many"]:
        r = subprocess.run([probe, "hostile", "--camera", "view-001", "--kind", kind, "--count", "10"], env=ENV,
                           capture_output=True, text=True, timeout=20)
        if r.returncode == 1:
            skip("DDS cannot start: " + r.stderr)
    # Two reliable samples of a million components, 72 MB each in CDR (a component is a uint32,
    # its padding and eight doubles): with three builds on the 2-core machine this step ran past
    # 30 s, alone it takes a few. The timeout guards against a hang; what is asserted is the
    # refusal count and that intentd lives.
    subprocess.run([probe, "hostile", "--camera", "view-001", "--kind", "million", "--count", "2"], env=ENV,
                   capture_output=True, timeout=75)
    subprocess.run([probe, "flood", "--camera", "view-003", "--rate", "50", "--seconds", "1"], env=ENV,
                   capture_output=True, timeout=20)
    # In view-001's partition: beliefs naming another site camera, and one the site does not have.
    subprocess.run([probe, "flood", "--camera", "view-003", "--partition", "intent/camera/view-001", "--rate", "50",
                    "--seconds", "1"], env=ENV, capture_output=True, timeout=20)
    subprocess.run([probe, "hostile", "--camera", "view-099", "--partition", "intent/camera/view-001", "--kind", "nan",
                    "--count", "10"], env=ENV, capture_output=True, timeout=20)
    time.sleep(0.5)

    def rejected(reason):
        return metric(url, 'intent_dds_beliefs_rejected_total{reason="%s"}' % reason)

    got = {r: rejected(r) for r in ["non_finite", "covariance", "version", "components", "camera_mismatch",
                                    "unknown_camera"]}
    print("rejected:", got, "fused:", metric(url, "intent_dds_beliefs_fused_total"))
    # Best effort: a probe's first samples may go out before intentd's reader matched it.
    if not (8 <= got["non_finite"] <= 10 and 16 <= got["covariance"] <= 20 and 8 <= got["version"] <= 10
            and 8 <= got["components"] <= 12 and 30 <= got["camera_mismatch"] <= 50 and 8 <= got["unknown_camera"] <= 10):
        fail("hostile beliefs were not all refused and counted: %s" % got)
    # The pipeline thread fuses them as it gets to them: on a loaded machine that can take a while.
    wait_for("valid beliefs after the hostile ones to be fused",
             lambda: (metric(url, "intent_dds_beliefs_fused_total") or 0) >= 30, 10)
    if get(url + "/v1/health")["status"] != "ok" or d.poll() is not None:
        fail("intentd did not survive")
    # The view the hostile probe claimed to be never fed fusion.
    if get(url + "/v1/cameras")["cameras"][0]["status"] != "stale":
        fail("view-001 only ever sent refused beliefs and must not be live")


NETNS_CLEANUP = []


def sh(*args):
    return subprocess.run(list(args), capture_output=True, text=True)


def netns_scenario():
    """A camera node in its own network namespace, joined to intentd by a veth pair: the project's
    test hosts in miniature. Cutting the link makes the camera stale; restoring it, live again."""
    pets = os.path.join(DATA, "pets09_s2l1")
    if not os.path.isdir(pets):
        skip("no PETS09-S2L1 data in " + DATA)
    tag = os.getpid() % 100000
    ns, host_if, ns_if = "intent-dds-%d" % tag, "idh%d" % tag, "idn%d" % tag
    net = "10.77.%d" % (tag % 250)
    if sh("ip", "netns", "add", ns).returncode != 0:
        skip("cannot create a network namespace here (needs root and ip netns)")
    NETNS_CLEANUP.append(lambda: sh("ip", "netns", "del", ns))
    NETNS_CLEANUP.append(lambda: sh("ip", "link", "del", host_if))
    for cmd in (["ip", "link", "add", host_if, "type", "veth", "peer", "name", ns_if],
                ["ip", "link", "set", ns_if, "netns", ns],
                ["ip", "addr", "add", net + ".1/24", "dev", host_if],
                ["ip", "link", "set", host_if, "up"],
                ["ip", "netns", "exec", ns, "ip", "addr", "add", net + ".2/24", "dev", ns_if],
                ["ip", "netns", "exec", ns, "ip", "link", "set", ns_if, "up"],
                ["ip", "netns", "exec", ns, "ip", "link", "set", "lo", "up"]):
        r = sh(*cmd)
        if r.returncode != 0:
            skip("veth setup refused: %s: %s" % (" ".join(cmd), r.stderr.strip()))

    def config(interface, peer):
        path = "/tmp/intent-dds-%d-%s.xml" % (tag, interface)
        with open(path, "w") as f:
            f.write('<CycloneDDS xmlns="https://cdds.io/config"><Domain Id="any"><General><Interfaces>'
                    '<NetworkInterface name="%s"/></Interfaces><AllowMulticast>false</AllowMulticast></General>'
                    '<Discovery><ParticipantIndex>auto</ParticipantIndex><Peers><Peer address="%s"/></Peers>'
                    '</Discovery></Domain></CycloneDDS>' % (interface, peer))
        NETNS_CLEANUP.append(lambda: os.remove(path))
        return "file://" + path

    ENV["CYCLONEDDS_URI"] = config(host_if, net + ".2")
    d, url = intentd(["--site", os.path.join(SRC, "server/sites/pets09_s2l1_dds.json"), "--data", DATA])
    cam_env = dict(ENV, CYCLONEDDS_URI=config(ns_if, net + ".1"))
    cam = subprocess.Popen(["ip", "netns", "exec", ns, os.path.join(BIN, "intent-camera"), "--pets", pets, "--view", "1"],
                           env=cam_env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    PROCS.started.append(cam)

    def status():
        return get(url + "/v1/cameras")["cameras"][0]["status"]

    wait_for("the camera in namespace %s live over the veth" % ns, lambda: status() == "live", 10)
    sh("ip", "link", "set", host_if, "down")
    cut = time.monotonic()
    wait_for("the cut-off camera stale", lambda: status() == "stale", 4)
    print("camera behind the veth stale %.2f s after the link was cut" % (time.monotonic() - cut))
    if get(url + "/v1/health")["status"] != "ok":
        fail("intentd unhealthy after the cut")
    sh("ip", "link", "set", host_if, "up")
    wait_for("the camera live again after the link came back", lambda: status() == "live", 15)


try:
    {"camera": camera_scenario, "robot": robot_scenario, "hostile": hostile_scenario,
     "netns": netns_scenario}[SCENARIO]()
    print("PASS")
finally:
    PROCS.stop_all()
    for undo in reversed(NETNS_CLEANUP):
        try:
            undo()
        except OSError:
            pass
