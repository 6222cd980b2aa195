"""Image build step: compile the service's numba kernels into NUMBA_CACHE_DIR, so containers start fast.

Loads every robot with a table the way ``gmmgrasp serve`` does (which runs the warm-ups of
``gmmgrasp.warmup``: IK, planning, placement kernels), then answers one reachability and one grasps
request per robot (the table-query and grasp kernels), and compiles the body scan's kernel
(``jsonscan``, which serve and the body-vetting processes call before any parse).
With the shared kernel cache set up (the image's ``NUMBA_CACHE_LOCATOR_CLASSES``), the kernels shipped in
``kernels/`` are copied into it and loaded, and only the others compile; it prints how many of each.
A cache built on another CPU model is ignored by numba and rebuilt at start-up (slower, still correct).
"""

from __future__ import annotations

import sys
import time

from numba.core.dispatcher import Dispatcher

from gmmgrasp import jsonscan, operations
from gmmgrasp.schemas import GraspsRequest, ReachabilityRequest
from gmmgrasp.serve import load_for_serving
from gmmgrasp.settings import Settings

POSE = {"position": {"x": 0.45, "y": 0.0, "z": 0.3}, "orientation": {"x": 1.0, "y": 0.0, "z": 0.0, "w": 0.0}}
CYLINDER = {"type": "cylinder", "radius": 0.033, "height": 0.115}  # the paper's can, [m]


def main() -> int:
    t0 = time.monotonic()
    settings = Settings()
    registry = load_for_serving(settings)
    for loaded in registry:
        if loaded.table is None:
            continue
        poses = ReachabilityRequest.model_validate({"poses": [POSE]})
        operations.reachability(loaded, poses, settings.limits)
        request = GraspsRequest.model_validate({"object_pose": POSE, "object": CYLINDER, "n": 5, "seed": 0})
        operations.grasps(loaded, request, settings.limits)
    jsonscan.warm_up()
    names = ", ".join(r.name for r in registry)
    loaded, compiled = kernel_counts()
    print(
        f"numba kernels cached for {names} in {time.monotonic() - t0:.1f} s: {loaded} signatures loaded "
        f"from the cache (shipped or earlier), {len(compiled)} compiled"
        + (f" ({', '.join(sorted(compiled))})" if compiled else ""),
        flush=True,
    )
    return 0


def kernel_counts() -> tuple[int, list[str]]:
    """Signatures of the package's kernels loaded from a cache, and the kernels compiled here
    (numba's own per-dispatcher counters)."""
    loaded, compiled = 0, []
    for name, module in list(sys.modules.items()):
        if name.split(".")[0] != "gmmgrasp":
            continue
        for obj in list(vars(module).values()):
            if isinstance(obj, Dispatcher) and obj.py_func.__module__ == name:
                stats = obj.stats
                loaded += sum(stats.cache_hits.values())
                if stats.cache_misses:
                    compiled.append(f"{name}.{obj.py_func.__qualname__}")
    return loaded, compiled


if __name__ == "__main__":
    sys.exit(main())
