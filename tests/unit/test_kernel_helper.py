"""gmmgrasp.kernel_helper: a helper process compiles kernels into the shared cache, the service loads them.

Real processes, real numba compiles (the trajectory kernels of ``smoothing.warm_up``, ~10 s of CPU),
in fresh interpreters with an empty kernel cache.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from gmmgrasp import kernel_helper
from gmmgrasp.kernel_cache import ENV, SHIPPED_ENV
from gmmgrasp.robots import available_robots

SHARED = "gmmgrasp.kernel_cache.SharedSourceLocator,InTreeCacheLocator"
CALLS = ("gmmgrasp.planning.smoothing:warm_up",)
START = """
import json, sys
from pathlib import Path
from numba.core.dispatcher import Dispatcher
from gmmgrasp import kernel_helper
from gmmgrasp.planning import smoothing
from gmmgrasp.robots import load_robot

helper = kernel_helper.start_helper(Path(sys.argv[1]), tuple(sys.argv[2:]))
done = helper.wait() if helper is not None else None
smoothing.warm_up(load_robot(sys.argv[1]))  # as the service does after the helper
kernels = [d for d in vars(smoothing).values() if isinstance(d, Dispatcher)]
print(json.dumps({"helper": helper is not None, "done": done,
                  "hits": sum(sum(d.stats.cache_hits.values()) for d in kernels),
                  "misses": sum(sum(d.stats.cache_misses.values()) for d in kernels)}))
"""


def _start(cache: Path) -> dict[str, object]:
    env = {**os.environ, ENV: str(cache), "NUMBA_CACHE_LOCATOR_CLASSES": SHARED, kernel_helper.MODE_ENV: "on"}
    env[SHIPPED_ENV] = ""  # the kernels shipped in kernels/ would be loaded: nothing left to compile
    env.pop("NUMBA_CACHE_DIR", None)
    spec = str(available_robots()["panda"])
    proc = subprocess.run(
        [sys.executable, "-c", START, spec, *CALLS], env=env, capture_output=True, text=True, timeout=600
    )
    assert proc.returncode == 0, proc.stderr
    out: dict[str, object] = json.loads(proc.stdout.strip().splitlines()[-1])
    return out


@pytest.mark.slow
@pytest.mark.skipif(kernel_helper.usable_cores() < 2, reason="the helper runs only with two cores or more")
def test_the_helper_compiles_and_the_service_loads_then_a_cached_start_spawns_nothing(tmp_path: Path) -> None:
    cache = tmp_path / "kernels"
    first = _start(cache)
    assert (first["helper"], first["done"], first["misses"]) == (True, True, 0)  # nothing compiled here
    assert isinstance(first["hits"], int) and first["hits"] > 0  # the helper's kernels, from the cache
    assert len(list((cache / "numba").glob("warm-smoothing-*"))) == 1

    second = _start(cache)
    assert (second["helper"], second["misses"]) == (False, 0)
    assert second["hits"] == first["hits"]


def test_no_helper_without_the_shared_cache_an_idle_second_core_or_when_off(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    spec = available_robots()["panda"]
    monkeypatch.delenv(ENV, raising=False)
    assert kernel_helper.start_helper(spec, CALLS) is None
    monkeypatch.setenv(ENV, str(tmp_path))
    monkeypatch.setattr(kernel_helper, "usable_cores", lambda: 1)
    assert kernel_helper.start_helper(spec, CALLS) is None
    assert kernel_helper.start_helper(None, CALLS) is None
    monkeypatch.setattr(kernel_helper, "usable_cores", lambda: 2)
    monkeypatch.setattr(kernel_helper, "part_digest", lambda calls: "0123456789abcdef")  # as if shared
    monkeypatch.setenv(kernel_helper.MODE_ENV, "off")
    assert kernel_helper.start_helper(spec, CALLS) is None
    monkeypatch.setenv(kernel_helper.MODE_ENV, "auto")
    monkeypatch.setattr(os, "getloadavg", lambda: (1.5, 1.0, 1.0))  # no idle core of two
    assert kernel_helper.start_helper(spec, CALLS) is None
    monkeypatch.setattr(os, "getloadavg", lambda: (0.5, 1.0, 1.0))  # one idle: it runs (and fails at once)
    helper = kernel_helper.start_helper(tmp_path / "no-such-robot.toml", CALLS)
    assert helper is not None
    assert helper.wait() is False


def test_a_failing_helper_earns_no_marker(tmp_path: Path) -> None:
    proc = subprocess.Popen(
        [sys.executable, "-c", "import sys; sys.exit('no robot here')"], stderr=subprocess.PIPE
    )
    helper = kernel_helper.Helper(proc, tmp_path / "warm-x-0", started=time.monotonic())
    assert helper.wait() is False
    assert not (tmp_path / "warm-x-0").exists()


def test_no_helper_where_the_shipped_kernels_have_its_marker(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    spec = available_robots()["panda"]
    shipped = tmp_path / "shipped"
    monkeypatch.setenv(ENV, str(tmp_path / "cache"))
    monkeypatch.setattr(kernel_helper, "usable_cores", lambda: 2)
    monkeypatch.setattr(kernel_helper, "part_digest", lambda calls: "0123456789abcdef")
    monkeypatch.setenv(kernel_helper.MODE_ENV, "on")
    monkeypatch.setenv(SHIPPED_ENV, str(shipped))
    (shipped / "numba").mkdir(parents=True)
    marker = kernel_helper.marker_path(CALLS)
    assert marker is not None and marker.name == "warm-smoothing-0123456789abcdef"
    (shipped / "numba" / marker.name).touch()  # baked on this CPU, for these kernels' digests
    assert kernel_helper.start_helper(spec, CALLS) is None
    (shipped / "numba" / marker.name).unlink()  # not baked (another CPU's key names another marker)
    helper = kernel_helper.start_helper(tmp_path / "no-such-robot.toml", CALLS)
    assert helper is not None
    assert helper.wait() is False
