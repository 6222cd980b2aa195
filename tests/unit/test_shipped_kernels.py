"""The kernels shipped in ``kernels/`` (``scripts/bake_kernels.sh``): current, loaded, and never used on
another CPU.

Real numba in fresh interpreters, with an empty kernel cache of their own: the shipped files are the
repository's, copied by ``gmmgrasp.kernel_cache``'s locator as a serving start copies them.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any

import numba
import numpy as np
import pytest

import gmmgrasp
import gmmgrasp.kernel_cache as kc

ROOT = Path(__file__).resolve().parents[2]
SHIPPED = ROOT / "kernels"
LOCATORS = "gmmgrasp.kernel_cache.SharedSourceLocator,InTreeCacheLocator"
REBAKE = "run `bash scripts/bake_kernels.sh` and commit kernels/"
LIST = """
import json
from gmmgrasp import kernel_cache
print(json.dumps({"kernels": kernel_cache.package_kernels(), "codegen": kernel_cache.host_codegen_key()}))
"""
# one shipped kernel, called with the argument types of its shipped signature
CALL = """
import json, numpy as np
from gmmgrasp.planning import trajectory as t
W = np.array([[0.0, 0.1, -0.2], [0.4, -0.3, 0.1], [0.5, 0.2, 0.3]])
prof = t._profiles(W, np.array([1.0, 1.5, 2.0]), np.array([2.0, 3.0, 4.0]))
s = t._profiles.stats
print(json.dumps({"hits": sum(s.cache_hits.values()), "misses": sum(s.cache_misses.values()),
                  "out": prof.tolist()}))
"""


def _manifest() -> dict[str, Any]:
    path = SHIPPED / kc.MANIFEST
    assert path.is_file(), f"no {path}: {REBAKE}"
    manifest: dict[str, Any] = json.loads(path.read_text())
    return manifest


def _run(code: str, cache: Path, shipped: Path | None, **extra: str) -> dict[str, Any]:
    env = {**os.environ, kc.ENV: str(cache), "NUMBA_CACHE_LOCATOR_CLASSES": LOCATORS, **extra}
    env[kc.SHIPPED_ENV] = "" if shipped is None else str(shipped)
    env.pop("NUMBA_CACHE_DIR", None)
    proc = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    out: dict[str, Any] = json.loads(proc.stdout.strip().splitlines()[-1])
    return out


def _problems(manifest: dict[str, Any], kernels: list[dict[str, Any]]) -> list[str]:
    """What differs between the shipped kernels and ``kernels`` (``package_kernels()`` of a source)."""
    now = {k["function"]: k for k in kernels}
    problems = []
    for function, shipped in sorted(manifest["kernels"].items()):
        if function not in now:
            problems.append(f"{function}: shipped, no longer a kernel")
        elif now[function]["digest"] != shipped["digest"]:
            problems.append(
                f"{function}: changed (shipped digest {shipped['digest']}, now {now[function]['digest']})"
            )
        problems += [
            f"{function}: {f} missing" for f in shipped["files"] if not (SHIPPED / "numba" / f).is_file()
        ]
    known = set(manifest["kernels"]) | set(manifest["not_shipped"])
    problems += [f"{function}: new kernel, not baked" for function in sorted(set(now) - known)]
    return problems


def test_the_shipped_kernels_are_those_of_the_source(tmp_path: Path) -> None:
    """Every shipped kernel has the digest it has now, its files are there, and no kernel is new."""
    manifest = _manifest()
    versions = (numba.__version__, np.__version__, f"{sys.version_info[0]}.{sys.version_info[1]}")
    shipped_versions = (manifest["numba"], manifest["numpy"], manifest["python"])
    assert versions == shipped_versions, (
        f"kernels/ was baked for numba, numpy, python {shipped_versions}: {REBAKE}"
    )
    problems = _problems(manifest, _run(LIST, tmp_path / "cache", None)["kernels"])
    assert not problems, (
        "the shipped kernels do not match the source:\n  " + "\n  ".join(problems) + f"\n{REBAKE}"
    )
    assert manifest["kernels"], "no kernel shipped"


def test_an_edited_or_added_kernel_is_reported(tmp_path: Path) -> None:
    """The check above on a copy of the package with one kernel's constant edited and a kernel added."""
    checkout = tmp_path / "src"
    skip = shutil.ignore_patterns("__pycache__", "static", "*.npz")
    shutil.copytree(Path(gmmgrasp.__file__).resolve().parent, checkout / "gmmgrasp", ignore=skip)
    path = checkout / "gmmgrasp" / "planning" / "trajectory.py"
    text = path.read_text()
    assert text.count("if dist > 1e-12:") == 1
    added = "\n\n@_jit\ndef _added_kernel(x: float) -> float:\n    return 2.0 * x\n"
    path.write_text(text.replace("if dist > 1e-12:", "if dist > 1e-11:") + added)
    problems = _problems(
        _manifest(), _run(LIST, tmp_path / "cache", None, PYTHONPATH=str(checkout))["kernels"]
    )
    assert any(p.startswith("gmmgrasp.planning.trajectory._profiles: changed") for p in problems), problems
    assert "gmmgrasp.planning.trajectory._added_kernel: new kernel, not baked" in problems
    assert len(problems) == 2, problems  # no other kernel reads _profiles


def test_a_shipped_kernel_loads_on_the_cpu_it_was_baked_for_and_compiles_on_another(tmp_path: Path) -> None:
    manifest = _manifest()
    assert "gmmgrasp.planning.trajectory._profiles" in manifest["kernels"]
    here = _run(LIST, tmp_path / "probe", None)["codegen"]
    baked = manifest["codegen"]
    same_cpu = here == [baked["triple"], baked["cpu_name"], baked["cpu_features"]]

    shipped = _run(CALL, tmp_path / "a", SHIPPED)
    if same_cpu:
        assert (shipped["hits"], shipped["misses"]) == (1, 0)  # loaded, nothing compiled
        assert any((tmp_path / "a" / "numba" / "planning").glob("trajectory._profiles-*.nbi"))
    else:  # a machine of another CPU: numba's index has no entry for it, the kernel compiles
        assert (shipped["hits"], shipped["misses"]) == (0, 1)

    # another CPU (numba's own setting for the target CPU): the copied index has no entry for it
    other = _run(CALL, tmp_path / "b", SHIPPED, NUMBA_CPU_NAME="x86-64", NUMBA_CPU_FEATURES="")
    assert (other["hits"], other["misses"]) == (0, 1)
    compiled = _run(CALL, tmp_path / "c", None)
    assert compiled["misses"] == 1
    np.testing.assert_allclose(shipped["out"], compiled["out"], rtol=1e-12, atol=0)
    np.testing.assert_allclose(other["out"], compiled["out"], rtol=1e-12, atol=0)


def test_a_cached_index_is_kept_and_a_missing_shipped_kernel_copies_nothing(tmp_path: Path) -> None:
    src, dest = tmp_path / "shipped", tmp_path / "cache"
    src.mkdir()
    dest.mkdir()
    (src / "m.f-abc.py311.nbi").write_bytes(b"shipped index")
    (src / "m.f-abc.py311.1.nbc").write_bytes(b"shipped data")
    (src / "m.g-def.py311.1.nbc").write_bytes(b"another kernel's data")
    assert kc.install_shipped(src, dest, "m.f-abc.py311")
    assert sorted(p.name for p in dest.iterdir()) == ["m.f-abc.py311.1.nbc", "m.f-abc.py311.nbi"]
    (dest / "m.f-abc.py311.nbi").write_bytes(b"compiled here")
    assert not kc.install_shipped(src, dest, "m.f-abc.py311")  # the cache's own index wins
    assert (dest / "m.f-abc.py311.nbi").read_bytes() == b"compiled here"
    assert not kc.install_shipped(src, dest, "m.g-def.py311")  # no shipped index: nothing copied
    assert not (dest / "m.g-def.py311.1.nbc").exists()


@pytest.mark.parametrize("value", ["", None])
def test_the_shipped_folder_is_the_checkouts_unless_set(
    value: str | None, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    if value is None:
        monkeypatch.delenv(kc.SHIPPED_ENV, raising=False)
        assert kc.shipped_root() == (SHIPPED if (SHIPPED / kc.MANIFEST).is_file() else None)
    else:
        monkeypatch.setenv(kc.SHIPPED_ENV, value)
        assert kc.shipped_root() is None
    monkeypatch.setenv(kc.SHIPPED_ENV, str(tmp_path))
    assert kc.shipped_root() == tmp_path


MARKER = """
import json
from gmmgrasp import kernel_helper
print(json.dumps({"marker": kernel_helper.marker_path().name}))
"""


def test_the_shipped_helper_marker_is_this_cpus_and_another_cpu_looks_for_another(tmp_path: Path) -> None:
    manifest = _manifest()
    here = _run(LIST, tmp_path / "probe", None)["codegen"]
    baked = manifest["codegen"]
    marker = _run(MARKER, tmp_path / "a", None)["marker"]
    other = _run(MARKER, tmp_path / "b", None, NUMBA_CPU_NAME="x86-64", NUMBA_CPU_FEATURES="")["marker"]
    assert other != marker  # a start on another CPU spawns the helper: the shipped kernels do not load
    assert (SHIPPED / "numba" / manifest["helper_marker"]).is_file()
    if here == [baked["triple"], baked["cpu_name"], baked["cpu_features"]]:
        assert marker == manifest["helper_marker"]
    else:
        assert marker != manifest["helper_marker"]
