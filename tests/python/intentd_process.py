"""Starts the real intentd on an ephemeral port and learns its URL from the "listening on" line."""
from __future__ import annotations

import os
import subprocess
import time
import urllib.request
from typing import List, Optional


class Intentd:
    def __init__(self, binary: str, args: List[str], token: Optional[str] = None) -> None:
        env = dict(os.environ)
        env.pop("INTENT_TOKEN", None)
        if token is not None:
            env["INTENT_TOKEN"] = token
        self.proc = subprocess.Popen([binary, *args, "--port", "0"], stdout=subprocess.PIPE,
                                     stderr=subprocess.DEVNULL, env=env, text=True)
        line = self.proc.stdout.readline() if self.proc.stdout else ""
        if "listening on " not in line:
            self.stop()
            raise RuntimeError(f"intentd did not start: first line {line!r}, status {self.proc.returncode}")
        self.url = line.strip().split("listening on ")[1]

    def wait_for_agents(self, timeout_s: float = 10.0) -> None:
        import json
        deadline = time.time() + timeout_s
        while time.time() < deadline:
            with urllib.request.urlopen(self.url + "/v1/agents", timeout=5) as r:
                if json.loads(r.read())["agents"]:
                    return
            time.sleep(0.1)
        raise RuntimeError(f"no agents after {timeout_s} s")

    def stop(self) -> None:
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(timeout=5)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
