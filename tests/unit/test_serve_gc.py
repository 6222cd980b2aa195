"""``serve.freeze_start_up_objects``: start-up objects leave the cyclic GC; every collection is timed."""

from __future__ import annotations

import subprocess
import sys

PROBE = """
import gc
from prometheus_client import generate_latest
from gmmgrasp.boundary import metrics
from gmmgrasp.serve import freeze_start_up_objects
from gmmgrasp.testing import metric_samples

def full_collections_timed():
    text = generate_latest(metrics.REGISTRY).decode()
    samples = metric_samples(text, "gmmgrasp_gc_pause_seconds_count")
    return sum(v for labels, v in samples if labels["generation"] == "2")

keep = [[i] for i in range(50_000)]  # start-up state: container objects the GC would walk
frozen = freeze_start_up_objects({freeze})
before = full_collections_timed()
gc.collect()
gc.collect()
print(frozen, gc.get_freeze_count(), int(full_collections_timed() - before), len(gc.get_objects()))
"""


def _probe(freeze: bool) -> list[int]:
    """Run the freeze in a fresh interpreter (a frozen generation never thaws by itself)."""
    code = PROBE.replace("{freeze}", str(freeze))
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    return [int(v) for v in out.split()]


def test_freezing_moves_the_start_up_objects_out_of_the_collections_and_times_them() -> None:
    frozen, freeze_count, timed, tracked = _probe(True)
    assert frozen == freeze_count >= 50_000  # the start-up lists and everything else alive
    assert tracked < 10_000  # what a full collection still walks
    assert timed == 2  # both full collections observed in gmmgrasp_gc_pause_seconds{generation="2"}


def test_without_freezing_collections_are_timed_and_walk_everything() -> None:
    frozen, freeze_count, timed, tracked = _probe(False)
    assert (frozen, freeze_count) == (0, 0)
    assert tracked >= 50_000
    assert timed == 2
