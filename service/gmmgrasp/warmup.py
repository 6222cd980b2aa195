"""Warm-ups of a serving process: kernels loaded (or compiled) and collision models built before a
request needs them.

Nothing here changes an answer: a warm-up only makes the first request of each kind as fast as the
later ones. numba loads a kernel from its on-disk cache (or compiles it) at its first call under a
process-wide lock, and the robots' collision models and sphere covers are cached per process behind
``functools.lru_cache``, so a request that arrives while the warm-up still runs is answered the same
(it waits for, or does itself, the part it needs); concurrent plans on a fresh robot already do so.

``gmmgrasp serve`` therefore reports ready once the tables are loaded and the bus is up, and warms up
in a background thread from then on (setting ``warm_up``: ``background``, the default); with
``before-ready`` it warms up first (as ``load_for_serving`` does), and ``off`` leaves every kernel to
its first call. The warm-up logs ``warm-up done`` with its wall and CPU time and sets the
``gmmgrasp_warm_up_done`` gauge.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field

from gmmgrasp import kernel_helper
from gmmgrasp.errors import GmmGraspError
from gmmgrasp.registry import LoadedRobot

log = logging.getLogger("gmmgrasp.warmup")


def warm_up_robot(loaded: LoadedRobot) -> None:
    """IK kernels, then one small plan, so that kinematics, collision models and the planning kernels
    are ready before the first request."""
    loaded.kinematics.warmup()
    _warm_up_planning(loaded)


def warm_up(robots: Iterable[LoadedRobot]) -> tuple[float, float]:
    """``warm_up_robot`` for each robot, in this thread; then the ``gmmgrasp_warm_up_*`` gauges set and
    a log line. Returns its wall and CPU seconds. Where the planning kernels are not in the shared
    kernel cache and a core is idle, ``kernel_helper`` compiles them in a second process while this one
    compiles the IK and scoring kernels of the first robot."""
    from gmmgrasp.boundary import metrics

    todo = list(robots)
    t0, c0 = time.monotonic(), time.thread_time()
    helper = kernel_helper.start_for(todo)  # uncached planning kernels: compiled in a second process
    try:
        for loaded in todo:
            if helper is None:
                warm_up_robot(loaded)
                continue
            loaded.kinematics.warmup()  # the IK and scoring kernels compile here meanwhile
            if loaded.table is not None:
                from gmmgrasp.placement import warm_up as warm_up_placement

                warm_up_placement(loaded.table, build_lookup=False)
            helper.wait()  # then the planning warm-ups load the helper's kernels
            helper = None
            _warm_up_planning(loaded)
    finally:
        if helper is not None:
            helper.stop()
    seconds, cpu_seconds = time.monotonic() - t0, time.thread_time() - c0
    metrics.WARM_UP_SECONDS.set(seconds)
    metrics.WARM_UP_DONE.set(1)
    log.info("warm-up done in %.2f s (%.2f s CPU): %s", seconds, cpu_seconds, ", ".join(r.name for r in todo))
    return seconds, cpu_seconds


def _warm_up_planning(loaded: LoadedRobot) -> None:
    """One small plan, so collision models and compiled kernels are ready before the first request."""
    from gmmgrasp import operations
    from gmmgrasp.planning import fast_rrt, smoothing
    from gmmgrasp.schemas import CylinderObject, PlanOptionsWire, PlanRequest, make_pose
    from gmmgrasp.settings import Limits

    fast_rrt.warm_up(loaded.robot)  # the warm-up plan below may never need the RRT kernels
    smoothing.warm_up(loaded.robot)  # nor every trajectory kernel
    if loaded.table is not None:
        from gmmgrasp.placement import warm_up as warm_up_placement

        # the scoring kernels (the table's orientation lookup is built on the first base-placement call)
        warm_up_placement(loaded.table, build_lookup=False)
    reach = 0.5 * loaded.robot.reach_radius()
    request = PlanRequest(
        object_pose=make_pose(reach, 0.0, 0.3),
        object=CylinderObject(type="cylinder", radius=0.03, height=0.1),
        sampler="gmm" if loaded.table is not None else "uniform",
        options=PlanOptionsWire(time_budget=0.5),
    )
    try:
        operations.plan(loaded, request, Limits())
    except GmmGraspError as exc:  # warm-up only: a robot whose warm-up plan is refused still serves
        log.warning("planning warm-up for %s skipped: %s", loaded.name, exc)


@dataclass
class BackgroundWarmUp:
    """The warm-up thread of a serving process: ``done`` is set when it ended (also on an error, which
    it logs: a failed warm-up leaves the kernels to their first call, it never stops the service)."""

    done: threading.Event = field(default_factory=threading.Event)
    thread: threading.Thread | None = None
    seconds: float | None = None
    cpu_seconds: float | None = None
    error: BaseException | None = None

    def wait(self, timeout: float | None = None) -> bool:
        return self.done.wait(timeout)


def start_in_background(
    robots: Iterable[LoadedRobot],
    first: Sequence[Callable[[], object]] = (),
    then: Sequence[Callable[[], object]] = (),
) -> BackgroundWarmUp:
    """Start ``warm_up`` over ``robots`` in a daemon thread, after the calls ``first`` (other warm-ups
    of the process) and before the calls ``then``; returns at once."""
    todo = list(robots)
    state = BackgroundWarmUp()

    def run() -> None:
        try:
            for call in first:
                call()
            state.seconds, state.cpu_seconds = warm_up(todo)
            for call in then:
                call()
        except Exception as exc:  # never fatal: each kernel still loads at its first call
            state.error = exc
            log.exception("warm-up failed (kernels load at their first call instead)")
        finally:
            state.done.set()

    state.thread = threading.Thread(target=run, name="gmmgrasp-warm-up", daemon=True)
    state.thread.start()
    return state
