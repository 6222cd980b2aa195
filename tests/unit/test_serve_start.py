"""``serve.StartPhases``: the start-up log line's seconds are counted from the process's start."""

from __future__ import annotations

import re
import subprocess
import sys

from gmmgrasp.serve import StartPhases

PROBE = """
import time
time.sleep(0.6)
from gmmgrasp.serve import StartPhases
phases = StartPhases()
phases.mark("slept")
print(phases.marks[0][1], phases.marks[0][2])
"""


def test_a_phase_is_timed_from_the_process_start() -> None:
    out = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True, check=True).stdout
    wall, cpu = (float(v) for v in out.split())
    assert 0.6 <= wall < 60.0  # the sleep before the import counts: the clock is the process's
    assert cpu < wall - 0.5  # and the sleep used no CPU


def test_the_line_lists_each_step_in_order() -> None:
    phases = StartPhases()
    phases.mark("tables")
    phases.mark("bus")
    line = phases.line()
    assert re.findall(r"([\w-]+) \d+\.\d\d / \d+\.\d\d", line) == ["tables", "bus"]
    assert phases.marks[0][1] <= phases.marks[1][1]
