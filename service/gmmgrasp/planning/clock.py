"""The deadline of one planning call, shared by ``plan_grasp`` and ``plan_motion``."""

from __future__ import annotations

import threading
import time

#: Time kept back from a call's budget for what follows the search's last step: the step that
#: overruns the deadline (an IK chunk, a planner slice: ~1 ms) and building the answer (~1 ms). A 10 ms
#: budget ran 2.2 ms over at p50 without it (MotionBenchMaker plans, bench/mbm.py --budget-check).
#: At most a tenth of the budget.
RESPONSE_RESERVE = 0.002


class CallClock:
    """The call's deadline: ``budget`` [s] from ``received_at`` (a ``time.perf_counter()`` value, so a
    request's queue wait counts), less ``RESPONSE_RESERVE``; once ``cancel`` is set no time is left (the
    caller has gone)."""

    def __init__(
        self, budget: float, received_at: float | None = None, cancel: threading.Event | None = None
    ) -> None:
        self.t0 = time.perf_counter()
        start = self.t0 if received_at is None else min(received_at, self.t0)
        self.queued = self.t0 - start
        self.budget = budget
        self.deadline = start + budget - min(RESPONSE_RESERVE, 0.1 * budget)
        self.cancel = cancel

    def now(self) -> float:
        """Seconds since the call started (queue wait excluded)."""
        return time.perf_counter() - self.t0

    def left(self) -> float:
        """Seconds until the deadline (0 once cancelled; negative once passed)."""
        if self.cancel is not None and self.cancel.is_set():
            return 0.0
        return self.deadline - time.perf_counter()
