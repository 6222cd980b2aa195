"""Compiling the serving kernels on a second core when a start finds them uncached (``gmmgrasp serve``).

numba compiles one kernel at a time in a process (a global compiler lock), so a start whose kernels
are not in the cache (a fresh clone of a commit that changed kernels, or a machine that never served)
spends about 65 s of one core compiling them before ``/readyz`` answers, while the machine's other
core idles. ``start_helper`` runs the planning warm-ups (``fast_rrt.warm_up`` and
``smoothing.warm_up``: the RRT, sphere-filter and trajectory kernels, about half the compile time) in
a separate Python process, which compiles them into the shared kernel cache (``gmmgrasp.kernel_cache``)
while the service compiles the kinematics and scoring kernels. The service then waits for the helper
and runs the same warm-ups itself, which now load the helper's kernels from the cache; only then does
it answer ``/readyz``, so no request ever waits for a compilation.

Nothing changes in what runs: the helper only fills the cache, from the same source, for the same
argument types (they do not depend on the robot: any served robot's spec will do). Where its kernels
are missing when the service gets to them (the helper failed, was killed, or the cache could not be
written), the service compiles them itself, as without a helper.

The helper runs only where it can pay: kernels cached in the shared cache (``GMMGRASP_KERNEL_CACHE_DIR``;
not numba's in-tree cache of dev venvs), at least two usable cores, and the helper's part not marked as
compiled: after a helper succeeded, a marker named by the digest of every kernel of its modules and
of this CPU's code-generation key (``<dir>/numba/warm-<part>-<digest>``) tells the next start that they
are in the cache, so a start with cached kernels spawns nothing; a marker of that name among the
shipped kernels (``kernel_cache.shipped_root``, made by ``scripts/bake_kernels.sh``) says the same of
them. Nor does a start on a busy machine: with no idle core the helper only
competes with the other jobs (measured here at load 6-8 on 2 cores: fresh clone to ready 202 s with it,
188 s without), so by default (``GMMGRASP_KERNEL_HELPER=auto``) it runs only while the 1-minute load
average leaves a core idle; ``on`` runs it whatever the load, ``off`` never.
"""

from __future__ import annotations

import argparse
import hashlib
import importlib
import logging
import os
import subprocess
import sys
import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from gmmgrasp.registry import LoadedRobot

log = logging.getLogger("gmmgrasp.kernel_helper")

#: The helper's part of the serving warm-ups: ``module:function(robot)``, called in this order.
PLANNING = ("gmmgrasp.planning.fast_rrt:warm_up", "gmmgrasp.planning.smoothing:warm_up")
#: ``GMMGRASP_KERNEL_HELPER``: ``auto`` (default: when a core is idle, the 1-minute load average at most
#: the usable cores less one), ``on`` (whatever the load) or ``off`` (never: one process compiles all).
MODE_ENV = "GMMGRASP_KERNEL_HELPER"
#: A helper still running after this long is stopped (the service then compiles what is missing).
TIMEOUT_S = 900.0


def usable_cores() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        return os.cpu_count() or 1


def _functions(calls: Sequence[str]) -> list[object]:
    out = []
    for call in calls:
        module, _, name = call.partition(":")
        out.append(getattr(importlib.import_module(module), name))
    return out


def part_digest(calls: Sequence[str]) -> str | None:
    """sha256 over this CPU's code-generation key and the kernel digests of every cached kernel of the
    calls' modules (hex, 16 chars), or None when one of them is not in the shared kernel cache (the
    variable unset, a fallback locator)."""
    from numba.core.dispatcher import Dispatcher

    from gmmgrasp.kernel_cache import SharedSourceLocator, host_codegen_key

    h = hashlib.sha256(repr(host_codegen_key()).encode())  # kernels compiled for this CPU
    n = 0
    for call in sorted(calls):
        module = importlib.import_module(call.partition(":")[0])
        for name, obj in sorted(vars(module).items()):
            if not isinstance(obj, Dispatcher) or obj.py_func.__module__ != module.__name__:
                continue
            locator = getattr(getattr(getattr(obj, "_cache", None), "_impl", None), "locator", None)
            if not isinstance(locator, SharedSourceLocator):
                return None
            h.update(f"{module.__name__}.{name}={locator.digest}\n".encode())
            n += 1
    return h.hexdigest()[:16] if n else None


@dataclass
class Helper:
    """A running helper process and the marker it earns by finishing."""

    proc: subprocess.Popen[bytes]
    marker: Path
    started: float

    def wait(self, timeout: float = TIMEOUT_S) -> bool:
        """Wait for the helper (stopped after ``timeout`` [s]); whether it compiled its part."""
        try:
            _, err = self.proc.communicate(timeout=max(0.0, timeout - (time.monotonic() - self.started)))
        except subprocess.TimeoutExpired:
            self.stop()
            log.warning("kernel warm-up helper stopped after %.0f s: compiling its kernels here", timeout)
            return False
        if self.proc.returncode != 0:
            tail = err.decode(errors="replace").strip().splitlines()[-3:]
            log.warning("kernel warm-up helper failed (%s): %s", self.proc.returncode, " | ".join(tail))
            return False
        try:
            self.marker.parent.mkdir(parents=True, exist_ok=True)
            self.marker.touch()
        except OSError:
            pass  # the next start spawns a helper again, which then only loads
        log.info("kernel warm-up helper done in %.1f s", time.monotonic() - self.started)
        return True

    def stop(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.communicate()


def marker_path(calls: Sequence[str] = PLANNING) -> Path | None:
    """The marker a helper that compiled ``calls`` leaves in the shared kernel cache (named by
    ``part_digest``), or None without the shared cache."""
    from gmmgrasp.kernel_cache import ENV

    root = os.environ.get(ENV)
    digest = part_digest(calls) if root else None
    if not root or digest is None:
        return None
    part = "-".join(c.partition(":")[0].rsplit(".", 1)[-1] for c in calls)
    return Path(root).expanduser() / "numba" / f"warm-{part}-{digest}"


def start_helper(spec_path: Path | None, calls: Sequence[str] = PLANNING) -> Helper | None:
    """Start compiling the kernels of ``calls`` in a helper process, or None when it would not pay
    (see the module's doc). ``spec_path``: a robot spec file the helper loads its robot from."""
    from gmmgrasp.kernel_cache import ENV, shipped_root

    root = os.environ.get(ENV)
    mode = os.environ.get(MODE_ENV, "auto").lower()
    if spec_path is None or not root or usable_cores() < 2 or mode in ("0", "off"):
        return None
    if mode != "on" and os.getloadavg()[0] > usable_cores() - 1:  # no idle core: it would only compete
        return None
    marker = marker_path(calls)
    if marker is None or marker.exists():
        return None
    if (shipped := shipped_root()) is not None and (shipped / "numba" / marker.name).exists():
        return None  # shipped, compiled for this CPU: the service loads them from there
    cmd = [sys.executable, "-m", "gmmgrasp.kernel_helper", str(spec_path), *calls]
    proc = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    log.info("kernels not cached: compiling %s in a helper process (pid %d)", ", ".join(calls), proc.pid)
    return Helper(proc, marker, time.monotonic())


def start_for(robots: Iterable[LoadedRobot]) -> Helper | None:
    """``start_helper`` with the spec file of the first of ``robots`` that has one (the warm-ups'
    argument types are the same for every robot)."""
    spec = next((r.robot.spec_path for r in robots if r.robot.spec_path is not None), None)
    return start_helper(spec)


def main(argv: Sequence[str] | None = None) -> None:
    """The helper: load the robot of a spec file, run the warm-ups named ``module:function``."""
    ap = argparse.ArgumentParser(description="compile kernels into the shared kernel cache")
    ap.add_argument("spec", type=Path)
    ap.add_argument("calls", nargs="+")
    args = ap.parse_args(argv)
    from gmmgrasp.robots import load_robot

    robot = load_robot(args.spec)
    for fn in _functions(args.calls):
        fn(robot)  # type: ignore[operator]  # module:function names from the command line


if __name__ == "__main__":
    main()
