"""gmmgrasp.kernel_cache: checkouts share a compiled kernel while what it compiles from is the same.

Real numba, real compiles, in fresh interpreters: the package is copied to scratch folders (as clones
of different commits would hold it) and one small cached kernel is called from each. The digest's
sensitivity is checked in-process too, on kernels made from source text.
"""

from __future__ import annotations

import itertools
import json
import os
import shutil
import subprocess
import sys
import types
from pathlib import Path

import numba
import pytest

import gmmgrasp
import gmmgrasp.kernel_cache as kc

PACKAGE = Path(gmmgrasp.__file__).resolve().parent
SHARED = "gmmgrasp.kernel_cache.SharedSourceLocator,InTreeCacheLocator"
CALL = """
import json, numpy as np
from gmmgrasp.reachability import _kernels as k
out = np.zeros(4)
k.coords_one(np.eye(3), k.QUATERNION, np.array([0.0, 0.0, 0.0, 1.0]), np.zeros(4), out)
s = k.coords_one.stats
loc = k.coords_one._cache._impl.locator
print(json.dumps({"hits": sum(s.cache_hits.values()), "misses": sum(s.cache_misses.values()),
                  "file": k.__file__, "digest": getattr(loc, "digest", None),
                  "exact": getattr(loc, "exact", None), "out": out.tolist()}))
"""


def _checkout(root: Path) -> Path:
    skip = shutil.ignore_patterns("__pycache__", "static", "*.npz")
    shutil.copytree(PACKAGE, root / "gmmgrasp", ignore=skip)
    return root


def _edit(checkout: Path, rel: str, old: str, new: str) -> None:
    path = checkout / "gmmgrasp" / rel
    text = path.read_text()
    assert text.count(old) >= 1, (rel, old)
    path.write_text(text.replace(old, new, 1))


def _call(checkout: Path, cache: Path, locators: str = SHARED) -> dict[str, object]:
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
def test_checkouts_share_a_kernel_until_what_it_compiles_from_changes(tmp_path: Path) -> None:
    cache = tmp_path / "kernels"
    a = _call(_checkout(tmp_path / "a"), cache)
    assert (a["hits"], a["misses"], a["exact"]) == (0, 1, True)
    folder = cache / "numba" / "reachability"
    assert [p.name for p in folder.glob("_kernels.coords_one-*.nbi")] == [
        f"_kernels.coords_one-{a['digest']}.py{sys.version_info[0]}{sys.version_info[1]}.nbi"
    ]
    assert not list((tmp_path / "a" / "gmmgrasp" / "reachability").glob("__pycache__/*.nbi"))

    b = _call(_checkout(tmp_path / "b"), cache)  # another clone of the same source
    assert (b["hits"], b["misses"], b["digest"]) == (1, 0, a["digest"])
    assert b["out"] == a["out"] == [0.0, 0.0, 0.0, 1.0]

    c = _checkout(tmp_path / "c")  # a commit that touches no kernel: an edit elsewhere, lines moved
    with (c / "gmmgrasp" / "errors.py").open("a") as f:
        f.write("\n# changed\n")
    _edit(c, "reachability/_kernels.py", '"""Numba kernels:', '# a new first line\n"""Numba kernels:')
    moved = _call(c, cache)
    assert (moved["hits"], moved["misses"], moved["digest"]) == (1, 0, a["digest"])

    d = _checkout(tmp_path / "d")  # a changed callee (inlined into coords_one) recompiles the caller
    _edit(d, "reachability/_kernels.py", "    q[3] = w / n\n", "    q[3] = 2.0 * w / n\n")
    changed = _call(d, cache)
    assert (changed["hits"], changed["misses"]) == (0, 1)
    assert changed["digest"] != a["digest"]
    assert changed["out"] == [0.0, 0.0, 0.0, 2.0]  # the new code ran, not the cached one

    e = _checkout(tmp_path / "e")  # a changed constant that the kernel reads
    _edit(e, "reachability/_kernels.py", "QUATERNION = 1\n", "QUATERNION = 1\nQUATERNION = 5\n")
    assert _call(e, cache)["misses"] == 1

    again = _call(tmp_path / "a", cache)  # the first version is still there, beside the others
    assert (again["hits"], again["misses"], again["out"]) == (1, 0, a["out"])
    assert len(list(folder.glob("_kernels.coords_one-*.nbi"))) == 3


@pytest.mark.slow
def test_without_the_variable_kernels_stay_in_the_checkouts_pycache(tmp_path: Path) -> None:
    checkout = _checkout(tmp_path / "a")
    env = {**os.environ, "PYTHONPATH": str(checkout), "NUMBA_CACHE_LOCATOR_CLASSES": SHARED}
    env.pop("GMMGRASP_KERNEL_CACHE_DIR", None)
    env.pop("NUMBA_CACHE_DIR", None)
    proc = subprocess.run([sys.executable, "-c", CALL], env=env, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert list((checkout / "gmmgrasp" / "reachability" / "__pycache__").glob("_kernels.coords_one-*.nbi"))


# -- the digest, in-process (nothing compiles: numba dispatchers are made lazily) --------------------

BASE = """
import numba
SCALE = 2.0
TABLE = (1, 2, 3)

@numba.njit
def callee(x):
    return x * SCALE

@numba.njit{options}
def kernel(x):
    return callee(x) + TABLE[0]
"""


def _kernel(source: str, **subs: str) -> types.FunctionType:
    text = source.format(**{"options": "", **subs})
    g: dict[str, object] = {"__name__": "scratch_kernels"}
    exec(compile(text, "<scratch>", "exec"), g)  # the test's own source text
    disp = g["kernel"]
    assert isinstance(disp, numba.core.dispatcher.Dispatcher)
    func: types.FunctionType = disp.py_func
    return func


def _digest(source: str, **subs: str) -> str:
    f = _kernel(source, **subs)
    disp = f.__globals__["kernel"]
    return kc.kernel_digest(f, disp.targetoptions)


def test_the_digest_follows_the_code_callees_constants_and_options_but_not_lines() -> None:
    base = _digest(BASE)
    assert _digest(BASE) == base  # deterministic
    assert _digest("\n\n# moved down\n" + BASE) == base  # line numbers and comments do not count
    assert _digest(BASE.replace("x * SCALE", "x * SCALE + 1")) != base  # a callee's code
    assert _digest(BASE.replace("SCALE = 2.0", "SCALE = 3.0")) != base  # a constant a callee reads
    assert _digest(BASE.replace("(1, 2, 3)", "(4, 2, 3)")) != base  # a tuple the kernel reads
    assert _digest(BASE, options="(fastmath=True)") != base  # the decorator's options
    assert _digest(BASE.replace("+ TABLE[0]", "- TABLE[0]")) != base  # its own code


def test_a_global_not_bound_at_decoration_cannot_be_digested() -> None:
    f = _kernel(BASE.replace("return callee(x)", "return later(x)"))
    with pytest.raises(kc.UnresolvedGlobalError, match="later"):
        kc.kernel_digest(f, {})


def test_data_folders_are_keyed_by_their_module(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv(kc.ENV, str(tmp_path))
    spheres = PACKAGE / "collision" / "spheres.py"
    where = kc.cache_dir(spheres)
    assert where == tmp_path / "data" / "collision" / kc.file_digest(str(spheres))
    assert kc.cache_dir(tmp_path / "elsewhere.py") is None
    monkeypatch.delenv(kc.ENV)
    assert kc.cache_dir(spheres) is None


FORWARD = """
import numba

@numba.njit
def kernel(x):
    return later(x) + 1.0

# ---- cut: the lines below are not run before the digest is taken
@numba.njit(fastmath=False)
def later(x):
    return x * 2.0  # a comment
"""


_MTIMES = itertools.count(1)


def _forward_digest(tmp_path: Path, source: str) -> str:
    path = tmp_path / "forward_kernels.py"
    path.write_text(source)
    stamp = 10**9 * next(_MTIMES)  # a new mtime for each text, as an edit gives
    os.utime(path, ns=(stamp, stamp))
    g: dict[str, object] = {"__name__": "forward_kernels", "__file__": str(path)}
    exec(compile(source.split("# ---- cut")[0], str(path), "exec"), g)  # as far as the decoration
    disp = g["kernel"]
    assert isinstance(disp, numba.core.dispatcher.Dispatcher) and "later" not in g
    return kc.kernel_digest(disp.py_func, disp.targetoptions)


def test_a_function_further_down_the_module_is_digested_from_its_source(tmp_path: Path) -> None:
    base = _forward_digest(tmp_path, FORWARD)
    assert _forward_digest(tmp_path, FORWARD.replace("# a comment", "# another")) == base
    assert _forward_digest(tmp_path, FORWARD.replace("x * 2.0", "x * 3.0")) != base
    assert _forward_digest(tmp_path, FORWARD.replace("fastmath=False", "fastmath=True")) != base


def test_every_kernel_of_the_service_has_its_own_digest(tmp_path: Path) -> None:
    """No kernel falls back to the package digest (which any edit anywhere changes): a global that a
    kernel reads must be bound at its decoration or be a function further down its module."""
    code = (
        "import json, gmmgrasp.serve, gmmgrasp.warmup, gmmgrasp.operations, gmmgrasp.placement\n"
        "import gmmgrasp.planning.fast_rrt, gmmgrasp.planning.smoothing\n"
        "from gmmgrasp.kernel_cache import cached_kernels\n"
        "print(json.dumps(cached_kernels()))\n"
    )
    env = {**os.environ, "GMMGRASP_KERNEL_CACHE_DIR": str(tmp_path), "NUMBA_CACHE_LOCATOR_CLASSES": SHARED}
    proc = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    kernels = json.loads(proc.stdout.strip().splitlines()[-1])
    assert len(kernels) > 40
    assert [k["function"] for k in kernels if not k["exact"]] == []
