"""What the multi-process DDS tests share: a loopback DDS configuration in a domain of their own,
the processes they start (stopped by stop_all), and small HTTP helpers against intentd.

A domain of its own because other tests on this host run cameras, robots and servers on the
default domain at the same time: their beliefs and commands would reach this test's programs."""

import json
import os
import random
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request


def own_domain_config(src, prefix):
    """tests/dds/cyclonedds-loopback.xml with a random domain id (1..200), written to a temporary
    folder; returns its path for CYCLONEDDS_URI."""
    with open(os.path.join(src, "tests/dds/cyclonedds-loopback.xml")) as f:
        config = f.read().replace('<Domain Id="any">', '<Domain Id="%d">' % random.randint(1, 200))
    path = os.path.join(tempfile.mkdtemp(prefix=prefix), "cyclonedds.xml")
    with open(path, "w") as f:
        f.write(config)
    return path


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


class Processes:
    """Programs started with one environment, each with line-buffered stdout/stderr pipes."""

    def __init__(self, env):
        self.env = env
        self.started = []

    def start(self, args):
        p = subprocess.Popen(args, env=self.env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                             bufsize=1)
        self.started.append(p)
        return p

    def stop_all(self):
        for p in self.started:
            if p.poll() is None:
                p.terminate()
        for p in self.started:
            try:
                p.wait(timeout=5)
            except subprocess.TimeoutExpired:
                p.kill()


def get(url, timeout=5):
    with urllib.request.urlopen(url, timeout=timeout) as r:
        return json.loads(r.read())


def post(url, body, token, method="POST"):
    """(status, JSON body) of a POST (or PUT) with the bearer token; HTTP errors are answers, not raised."""
    req = urllib.request.Request(url, data=json.dumps(body).encode(), method=method,
                                 headers={"Authorization": "Bearer " + token})
    try:
        with urllib.request.urlopen(req, timeout=5) as r:
            return r.status, json.loads(r.read())
    except urllib.error.HTTPError as e:
        return e.code, json.loads(e.read())


def metric(url, name):
    """The value of an unlabelled Prometheus sample in intentd's /metrics, or None."""
    with urllib.request.urlopen(url + "/metrics", timeout=5) as r:
        for line in r.read().decode().splitlines():
            if line.startswith(name + " "):
                return float(line.split()[-1])
    return None


def wait_for(what, pred, timeout):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        v = pred()
        if v:
            return v
        time.sleep(0.1)
    fail("timed out waiting for " + what)
