"""What the served end-to-end tests (tests/server/*_served_test.py) share: checks that are all
run and reported before the exit status says whether any failed, and starting intentd in a way
it must refuse."""
from __future__ import annotations

import subprocess
import sys
from typing import List, Tuple


class Checks:
    def __init__(self) -> None:
        self.failures: List[str] = []

    def __call__(self, ok: bool, what: str) -> None:
        print(("ok   " if ok else "FAIL ") + what)
        if not ok:
            self.failures.append(what)

    def finish(self) -> None:
        """Prints the verdict and exits 1 if any check failed, else 0."""
        print("FAILED: " + "; ".join(self.failures) if self.failures else "all passed")
        sys.exit(1 if self.failures else 0)


def refused_start(intentd: str, args: List[str]) -> Tuple[int, str]:
    """Runs intentd with args on an ephemeral port, expecting it to refuse: its status and stderr."""
    run = subprocess.run([intentd, *args, "--port", "0"], capture_output=True, text=True, timeout=20)
    return run.returncode, run.stderr
