"""gmmgrasp.kernel_cache: two checkouts of the same source share compiled kernels, a changed one does not.

Real numba, real compiles, in fresh interpreters: the package is copied twice to scratch folders
(as two clones would hold it) and one small cached kernel is called from each.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import gmmgrasp

PACKAGE = Path(gmmgrasp.__file__).resolve().parent
CALL = """
import json, numpy as np
import gmmgrasp.kernel_cache as kc
from gmmgrasp.reachability import _kernels as k
out = np.zeros(3)
k.coords_one(np.eye(3), k.EULER, np.array([0.0, 0.0, 0.0, 1.0]), np.zeros(4), out)
s = k.coords_one.stats
print(json.dumps({"hits": sum(s.cache_hits.values()), "misses": sum(s.cache_misses.values()),
                  "file": k.__file__, "digest": kc.source_digest(), "out": out.tolist()}))
"""


def _checkout(root: Path) -> Path:
    skip = shutil.ignore_patterns("__pycache__", "static", "*.npz")
    shutil.copytree(PACKAGE, root / "gmmgrasp", ignore=skip)
    return root


def _call(checkout: Path, cache: Path, locators: str) -> dict[str, object]:
    env = {
        **os.environ,
        "PYTHONPATH": str(checkout),
        "GMMGRASP_KERNEL_CACHE_DIR": str(cache),
        "NUMBA_CACHE_LOCATOR_CLASSES": locators,
    }
    env.pop("NUMBA_CACHE_DIR", None)
    proc = subprocess.run(
        [sys.executable, "-c", CALL], env=env, capture_output=True, text=True, timeout=300, check=False
    )
    assert proc.returncode == 0, proc.stderr
    answer: dict[str, object] = json.loads(proc.stdout.strip().splitlines()[-1])
    assert Path(str(answer["file"])).is_relative_to(checkout)  # this checkout's source, not the install
    return answer


@pytest.mark.slow
def test_a_second_checkout_loads_the_first_ones_kernels_and_a_changed_one_compiles(tmp_path: Path) -> None:
    cache = tmp_path / "kernels"
    shared = "gmmgrasp.kernel_cache.SharedSourceLocator,InTreeCacheLocator"
    a = _call(_checkout(tmp_path / "a"), cache, shared)
    assert (a["hits"], a["misses"]) == (0, 1)
    assert list(cache.iterdir()) == [cache / str(a["digest"])]
    assert list((cache / str(a["digest"]) / "reachability").glob("_kernels.coords_one-*.nbi"))
    assert not list((tmp_path / "a" / "gmmgrasp" / "reachability").glob("__pycache__/*.nbi"))

    b = _call(_checkout(tmp_path / "b"), cache, shared)
    assert (b["hits"], b["misses"], b["digest"]) == (1, 0, a["digest"])
    assert b["out"] == a["out"] == [0.0, 0.0, 0.0]

    c_root = _checkout(tmp_path / "c")  # a change in a file with no kernel at all
    with (c_root / "gmmgrasp" / "errors.py").open("a") as f:
        f.write("\n# changed\n")
    c = _call(c_root, cache, shared)
    assert c["digest"] != a["digest"]
    assert (c["hits"], c["misses"]) == (0, 1)
    assert sorted(p.name for p in cache.iterdir()) == sorted([str(a["digest"]), str(c["digest"])])


@pytest.mark.slow
def test_without_the_variable_kernels_stay_in_the_checkouts_pycache(tmp_path: Path) -> None:
    checkout = _checkout(tmp_path / "a")
    env = {**os.environ, "PYTHONPATH": str(checkout), "NUMBA_CACHE_LOCATOR_CLASSES":
           "gmmgrasp.kernel_cache.SharedSourceLocator,InTreeCacheLocator"}  # fmt: skip
    env.pop("GMMGRASP_KERNEL_CACHE_DIR", None)
    env.pop("NUMBA_CACHE_DIR", None)
    proc = subprocess.run([sys.executable, "-c", CALL], env=env, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert list((checkout / "gmmgrasp" / "reachability" / "__pycache__").glob("_kernels.coords_one-*.nbi"))
