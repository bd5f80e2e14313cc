#!/usr/bin/env python3
"""DDS Security end to end on loopback, with Cyclone's own plugins and a keystore made by
scripts/site-pki.sh: real intentd, intent-youbot-sim and intent-dds-probe participants.

  - a camera and a robot with their site identities work: the camera goes live, the robot
    reaches the goal intentd plans for it;
  - a participant without an identity cannot get beliefs fused (the camera stays stale) and
    cannot move a robot (its commands never arrive: the robot never moves);
  - a participant whose permissions do not cover the topic is refused its writer by Cyclone;
  - a camera's identity cannot speak for another camera: its writer in the other camera's
    partition is refused by Cyclone, and what it sends in its own partition naming the other
    camera is refused by intentd (counted as camera_mismatch): the other camera stays stale;
  - the same attacks with an identity that is allowed do work (so the negative checks can fail);
  - a tampered permissions file is refused at start, by intentd and the clients, naming the file.

usage: security_test.py BIN_DIR SOURCE_DIR WORK_DIR. Exit 0 pass, 1 fail, 77 skip."""

import json
import os
import select
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from dds_process import Processes, fail, get, metric, own_domain_config, wait_for  # noqa: E402
import dds_process  # noqa: E402

BIN, SRC, WORK = sys.argv[1:4]
TOKEN = "dds-security-token"
ENV = dict(os.environ, CYCLONEDDS_URI="file://" + own_domain_config(SRC, "dds_security_"), INTENT_TOKEN=TOKEN)
PROCS = Processes(ENV)
start = PROCS.start
PKI = os.path.join(WORK, "pki")


def enclave(who):
    return os.path.join(PKI, "enclaves", "intent", who)


def post(url, body):
    return dds_process.post(url, body, TOKEN)[0]


class Sim:
    """An intent-youbot-sim whose pose lines are read as they come."""

    def __init__(self, name, enclave_dir, x=1.0, y=1.0):
        args = [os.path.join(BIN, "intent-youbot-sim"), "--name", name, "--x", str(x), "--y", str(y)]
        if enclave_dir:
            args += ["--dds-enclave", enclave_dir]
        self.p = start(args)
        self.lines = []
        self.partial = b""
        os.set_blocking(self.p.stdout.fileno(), False)

    def read(self):
        """Every line the sim has printed so far (raw reads: a buffered readline would hide lines)."""
        while True:
            try:
                chunk = os.read(self.p.stdout.fileno(), 65536)
            except BlockingIOError:
                chunk = None
            if not chunk:
                time.sleep(0.05)
                return self.lines
            *complete, self.partial = (self.partial + chunk).split(b"\n")
            self.lines.extend(json.loads(line) for line in complete if line.strip())

    def moved(self):
        return [s for s in self.read() if abs(s["vx"]) + abs(s["vy"]) > 0.0]


def probe(*args, timeout=40):
    return subprocess.run([os.path.join(BIN, "intent-dds-probe"), *args], env=ENV, capture_output=True, text=True,
                          timeout=timeout)


def write_site():
    site = {"name": "secure", "floor": {"min": [-10, -10], "max": [10, 10]},
            "goals": [{"id": 1, "name": "a", "position": [-5, 0]}, {"id": 2, "name": "b", "position": [5, 0]}],
            "cameras": [{"id": "cam-a", "source": "dds"}, {"id": "cam-b", "source": "dds"}],
            "robots": [{"id": "yb", "source": "dds"}],
            "dds": {"security": {"enclave": "pki/enclaves/intent/intentd"}}}
    path = os.path.join(WORK, "site.json")
    with open(path, "w") as f:
        json.dump(site, f)
    return path


def start_intentd(site, extra=()):
    p = start([os.path.join(BIN, "intentd"), "--site", site, "--port", "0", "--log-level", "warn", *extra])
    ready, _, _ = select.select([p.stdout], [], [], 30)
    line = p.stdout.readline() if ready else ""
    if "listening on" not in line:
        fail("intentd did not start with security: " + line + (p.stderr.read() if p.poll() is not None else ""))
    return p, line.split("listening on ")[1].strip()


def tampered_copy(source_dir, name):
    target = os.path.join(WORK, name)
    shutil.copytree(source_dir, target)
    path = os.path.join(target, "permissions.p7s")
    text = open(path).read()
    # The attack a tampered file would be for: everything not granted becomes allowed.
    if "<default>DENY</default>" not in text:
        fail("no default rule to tamper with in " + path)
    open(path, "w").write(text.replace("<default>DENY</default>", "<default>ALLOW</default>", 1))
    return target


def main():
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    site = write_site()
    r = subprocess.run([os.path.join(SRC, "scripts", "site-pki.sh"), PKI, "--site", site, "--robot", "spare"],
                       capture_output=True, text=True, timeout=300)
    if r.returncode != 0:
        fail("site-pki.sh failed: " + r.stderr)
    for who in ["intentd", "cameras/cam-a", "cameras/cam-b", "robots/yb", "robots/spare"]:
        if not os.path.isfile(os.path.join(enclave(who), "permissions.p7s")):
            fail("site-pki.sh made no enclave for " + who)

    # A tampered permissions file: refused at start, the file named, by every program.
    bad = tampered_copy(enclave("intentd"), "tampered-intentd")
    r = subprocess.run([os.path.join(BIN, "intentd"), "--site", site, "--port", "0", "--dds-enclave", bad],
                       env=ENV, capture_output=True, text=True, timeout=60)
    if r.returncode != 1 or os.path.join(bad, "permissions.p7s") not in r.stderr:
        fail("intentd with a tampered permissions file: exit %d, %s" % (r.returncode, r.stderr))
    print("tampered permissions refused:", [l for l in r.stderr.splitlines() if "permissions.p7s" in l][0])
    bad_robot = tampered_copy(enclave("robots/yb"), "tampered-yb")
    r = subprocess.run([os.path.join(BIN, "intent-youbot-sim"), "--name", "yb", "--dds-enclave", bad_robot,
                        "--duration", "1"], env=ENV, capture_output=True, text=True, timeout=60)
    if r.returncode != 1 or "permissions.p7s" not in r.stderr:
        fail("youbot-sim with a tampered permissions file: exit %d, %s" % (r.returncode, r.stderr))
    r = probe("beliefs", "--seconds", "1", "--dds-enclave", os.path.join(WORK, "nowhere"))
    if r.returncode != 1 or "nowhere" not in r.stderr:
        fail("a missing enclave must be refused naming it: %d %s" % (r.returncode, r.stderr))

    d, url = start_intentd(site)

    def cameras():
        return {c["id"]: c["status"] for c in get(url + "/v1/cameras")["cameras"]}

    # The robot with its identity: intentd hears it and drives it to a goal.
    sim = Sim("yb", enclave("robots/yb"))
    wait_for("intentd to hear the secure robot's pose", lambda: get(url + "/v1/robots/yb")["connected"], 30)
    if post(url + "/v1/robots/yb/goal", {"position": [3.0, 1.5]}) != 202:
        fail("goal refused")
    wait_for("the secure robot to reach its goal", lambda: sim.read() and abs(sim.lines[-1]["x"] - 3.0) < 0.3
             and abs(sim.lines[-1]["y"] - 1.5) < 0.3, 30)
    print("robot with its identity reached (%.2f, %.2f)" % (sim.lines[-1]["x"], sim.lines[-1]["y"]))

    # The camera with its identity goes live.
    cam_a = start([os.path.join(BIN, "intent-dds-probe"), "flood", "--camera", "cam-a", "--rate", "20",
                   "--seconds", "60", "--dds-enclave", enclave("cameras/cam-a")])
    wait_for("cam-a (site identity) live", lambda: cameras()["cam-a"] == "live", 30)
    print("camera with its identity: live")

    # cam-a's identity speaking for cam-b. In cam-b's partition: Cyclone refuses the writer
    # (cam-a's signed permissions grant intent/beliefs in intent/camera/cam-a only).
    r = probe("flood", "--camera", "cam-b", "--rate", "20", "--seconds", "2", "--dds-enclave", enclave("cameras/cam-a"))
    if r.returncode != 3 or "refused" not in r.stdout:
        fail("cam-a's identity must not get a writer in cam-b's partition: %d %s %s" % (r.returncode, r.stdout, r.stderr))
    print("cam-a's identity in cam-b's partition:", json.loads(r.stdout)["refused"])
    # In its own partition, naming cam-b: delivered to intentd's cam-a reader, refused there.
    mismatch = 'intent_dds_beliefs_rejected_total{reason="camera_mismatch"}'
    before = metric(url, mismatch) or 0
    r = probe("flood", "--camera", "cam-b", "--partition", "intent/camera/cam-a", "--rate", "20", "--seconds", "4",
              "--dds-enclave", enclave("cameras/cam-a"))
    if r.returncode != 0:
        fail("cam-a's identity may write in its own partition: %d %s %s" % (r.returncode, r.stdout, r.stderr))
    wait_for("intentd to count cam-a's beliefs naming cam-b", lambda: (metric(url, mismatch) or 0) - before >= 20, 10)
    if cameras()["cam-b"] != "stale":
        fail("cam-b went live from beliefs sent under cam-a's identity")
    print("cam-a's identity naming cam-b in its own partition: sent", json.loads(r.stdout)["sent"], "refused",
          (metric(url, mismatch) or 0) - before, "as camera_mismatch; cam-b stayed", cameras()["cam-b"])

    # No identity: its beliefs never reach fusion (no authenticated participant matches it).
    fused_before = get(url + "/v1/cameras")
    r = probe("flood", "--camera", "cam-b", "--rate", "20", "--seconds", "6")
    if r.returncode != 0:
        fail("the unsecured probe should run (and be ignored): %d %s" % (r.returncode, r.stderr))
    if cameras()["cam-b"] != "stale":
        fail("cam-b went live from a participant without an identity")
    print("camera without identity: sent", json.loads(r.stdout)["sent"], "beliefs, cam-b stayed", cameras()["cam-b"])

    # An identity not allowed to publish beliefs (a robot's): Cyclone refuses the writer.
    r = probe("flood", "--camera", "cam-b", "--rate", "20", "--seconds", "2", "--dds-enclave", enclave("robots/spare"))
    if r.returncode != 3 or "refused" not in r.stdout:
        fail("a robot identity must not get a beliefs writer: %d %s %s" % (r.returncode, r.stdout, r.stderr))
    print("robot identity publishing beliefs:", json.loads(r.stdout)["refused"])
    if cameras()["cam-b"] != "stale":
        fail("cam-b went live from a participant not permitted to publish beliefs")

    # A robot intentd does not command: only an intruder could move it.
    spare = Sim("spare", enclave("robots/spare"), x=-2.0, y=-2.0)
    time.sleep(1.0)
    r = probe("drive", "--robot", "spare", "--seconds", "4")
    if r.returncode != 0:
        fail("the unsecured drive probe should run: %d %s" % (r.returncode, r.stderr))
    time.sleep(0.5)
    if spare.moved():
        fail("a participant without identity moved the robot: %s" % spare.moved()[0])
    print("commands without identity: sent", json.loads(r.stdout)["sent"], "matched", json.loads(r.stdout)["matched_max"],
          "robot lines", len(spare.lines), "moving 0")
    r = probe("drive", "--robot", "spare", "--seconds", "2", "--dds-enclave", enclave("cameras/cam-a"))
    if r.returncode != 3:
        fail("a camera identity must not get a cmd_vel writer: %d %s" % (r.returncode, r.stdout))
    if spare.moved():
        fail("the robot moved on a refused writer's commands")
    print("camera identity commanding a robot:", json.loads(r.stdout)["refused"])

    # Positive controls: with identities that are allowed, the same two attacks get through.
    r = probe("drive", "--robot", "spare", "--seconds", "6", "--dds-enclave", enclave("intentd"))
    if r.returncode != 0 or not wait_for("the spare robot to move on permitted commands", spare.moved, 10):
        fail("commands from a permitted identity did not move the robot: %s %s" % (r.stdout, r.stderr))
    print("commands from a permitted identity moved the robot (control)")
    start([os.path.join(BIN, "intent-dds-probe"), "flood", "--camera", "cam-b", "--rate", "20", "--seconds", "60",
           "--dds-enclave", enclave("cameras/cam-b")])
    wait_for("cam-b live with its own identity (control)", lambda: cameras()["cam-b"] == "live", 30)
    print("cam-b live with its own identity (control)")
    if get(url + "/v1/health")["status"] != "ok" or d.poll() is not None:
        fail("intentd unhealthy")
    del fused_before, cam_a


if __name__ == "__main__":
    try:
        main()
    finally:
        PROCS.stop_all()
    print("PASS")
