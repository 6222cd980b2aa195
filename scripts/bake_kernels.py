"""Bake the serving kernels into the repository: ``kernels/numba/`` and ``kernels/MANIFEST.json``.

A fresh clone's first start compiles every numba kernel (about 65-77 s of CPU here) unless they are
cached. This compiles them as ``gmmgrasp serve`` does before ``/readyz`` answers (the shipped robots and
tables, every warm-up; then ``FIRST_CALLS``, what a first request still compiles), into an empty
kernel cache of its own, and copies that cache's index and data files into ``kernels/numba/`` (the
cache's layout: one ``.nbi`` index and ``.<n>.nbc`` data files per kernel, named by its kernel digest;
see ``gmmgrasp.kernel_cache``). ``kernels/MANIFEST.json`` lists every cached kernel of the package with
its digest and shipped files, the versions and the CPU they were compiled for, and the kernel
helper's marker (``gmmgrasp.kernel_helper``: a start that finds it spawns no helper).

A kernel whose files are already shipped for the same digest, CPU and signatures keeps them as they are
(no churn in git); kernels no longer compiled, or with another digest, are removed. Run it after
editing a kernel (``tests/unit/test_shipped_kernels.py`` fails until then) and commit ``kernels/``:

    bash scripts/bake_kernels.sh              # the work tree's service/: ~1.5 min on an idle core
    bash scripts/bake_kernels.sh --rev HEAD   # a commit's service/ (others' uncommitted edits left out)

Whatever the source, the kernels are compiled for this machine's CPU, numba, NumPy and Python: bake
on the kind of machine that serves (and runs CI); elsewhere they compile at start as without them.
"""

from __future__ import annotations

import argparse
import json
import os
import pickle
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request
from pathlib import Path
from typing import Any

from gmmgrasp import kernel_cache as kc
from gmmgrasp.testing import Proc, free_port, wait_ready

ROOT = Path(__file__).resolve().parents[1]
LOCATORS = "gmmgrasp.kernel_cache.SharedSourceLocator,InTreeCacheLocator"
LIST = """
import json
from gmmgrasp import kernel_cache, kernel_helper
marker = kernel_helper.marker_path()
print(json.dumps({"kernels": kernel_cache.package_kernels(), "codegen": kernel_cache.host_codegen_key(),
                  "marker": marker.name if marker else None}))
"""


def cache_env(cache: Path, src: Path) -> dict[str, str]:
    """This process's environment with an empty shared kernel cache at ``cache``, no shipped kernels,
    and the package of the checkout ``src`` first on the path."""
    env = {**os.environ, kc.ENV: str(cache), "NUMBA_CACHE_LOCATOR_CLASSES": LOCATORS, kc.SHIPPED_ENV: ""}
    env["PYTHONPATH"] = os.pathsep.join([str(src / "service"), *filter(None, [env.get("PYTHONPATH")])])
    for name in ("NUMBA_CACHE_DIR", "NUMBA_CPU_NAME", "NUMBA_CPU_FEATURES", "GMMGRASP_ROBOT_SPECS_DIR"):
        env.pop(name, None)
    return env


def export(rev: str, dest: Path) -> Path:
    """``service/`` of commit ``rev`` in ``dest``, beside a link to this checkout's ``tables/``."""
    dest.mkdir(parents=True)
    archive = subprocess.run(["git", "archive", rev, "service"], cwd=ROOT, capture_output=True, check=True)
    subprocess.run(["tar", "-x", "-C", str(dest)], input=archive.stdout, check=True)
    (dest / "tables").symlink_to(ROOT / "tables")
    return dest


#: Requests sent once the service is ready, for the kernels that only their first call compiles
#: (``grasps._kernels.compose_kernel``, by the first base placement: 0.1-0.3 s).
FIRST_CALLS = (
    (
        "/v1/robots/panda/base-placement",
        {
            "object_pose": {
                "position": {"x": 0.0, "y": 0.0, "z": 0.81},
                "orientation": {"x": 0, "y": 0, "z": 0, "w": 1},
            },
            "object": {"type": "cylinder", "radius": 0.033, "height": 0.115},
            "region": {"type": "box", "x": {"lower": -1.5, "upper": 1.5}, "y": {"lower": -1.5, "upper": 1.5}},
            "n": 3,
        },
    ),
)


def first_calls(url: str) -> None:
    for path, body in FIRST_CALLS:
        request = urllib.request.Request(
            url + path, json.dumps(body).encode(), {"content-type": "application/json"}
        )
        try:
            with urllib.request.urlopen(request, timeout=600) as answer:
                answer.read()
        except urllib.error.HTTPError as exc:
            raise SystemExit(f"bake: POST {path} answered {exc.code}: {exc.read()[:500]!r}") from None


def compile_serving_kernels(cache: Path, src: Path, log: Path) -> float:
    """``gmmgrasp serve`` with the shipped tables until ``/readyz`` answers 200 (every before-ready
    warm-up done), then ``FIRST_CALLS``, then stopped; its wall seconds until ready."""
    port, zport = free_port(), free_port()
    env = {
        **cache_env(cache, src),
        "GMMGRASP_PORT": str(port),
        "GMMGRASP_ZENOH_LISTEN": f"tcp/127.0.0.1:{zport}",
        "GMMGRASP_WARM_UP": "before-ready",
        "GMMGRASP_KERNEL_HELPER": "off",  # one process: nothing depends on the load
    }
    t0 = time.monotonic()
    cmd = [sys.executable, "-c", "import sys; from gmmgrasp.cli import main; sys.exit(main())", "serve"]
    with log.open("wb") as out:
        popen = subprocess.Popen(
            cmd, cwd=src, env=env, stdout=out, stderr=subprocess.STDOUT, start_new_session=True
        )
    try:
        wait_ready(f"http://127.0.0.1:{port}", Proc("serve", popen, log), timeout=1800.0)
        ready = time.monotonic() - t0
        first_calls(f"http://127.0.0.1:{port}")
        return ready
    finally:
        os.killpg(popen.pid, signal.SIGTERM)
        popen.wait(timeout=120)


def _overloads(index: Path) -> dict[Any, str] | None:
    """A numba cache index's entries (key -> data file name), None when it cannot be read."""
    try:
        with index.open("rb") as f:
            pickle.load(f)  # numba's version
            _stamp, overloads = pickle.loads(f.read())
    except Exception:  # any unreadable index is replaced
        return None
    return dict(overloads)


def sync(cache: Path, out: Path, kernels: list[dict[str, Any]]) -> dict[str, dict[str, Any]]:
    """Copy each compiled kernel's files from ``cache`` to ``out`` (kept where ``out`` has the same
    entries), remove the files of ``out`` no kernel has now; the shipped kernels, by function."""
    shipped: dict[str, dict[str, Any]] = {}
    keep: set[Path] = set()
    for k in kernels:
        src = cache / k["folder"]
        index = src / f"{k['base']}.nbi"
        if not index.is_file():
            continue  # not compiled by a serving start (a callee inlined, a build-only kernel)
        dst = out / k["folder"]
        dst.mkdir(parents=True, exist_ok=True)
        new = _overloads(index)
        if new is None or _overloads(dst / index.name) != new:
            for old in dst.glob(f"{k['base']}.*"):
                old.unlink()
            for f in [*sorted(src.glob(f"{k['base']}.*.nbc")), index]:
                shutil.copyfile(f, dst / f.name)
        files = sorted(f.relative_to(out).as_posix() for f in dst.glob(f"{k['base']}.*"))
        keep.update(out / f for f in files)
        shipped[k["function"]] = {"digest": k["digest"], "signatures": len(new or {}), "files": files}
    for f in out.rglob("*"):
        if f.is_file() and f not in keep:
            f.unlink()
    return shipped


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=ROOT / "kernels", help="the shipped kernels' folder")
    ap.add_argument("--rev", default=None, help="bake the kernels of this commit (default: the work tree)")
    args = ap.parse_args()
    import numba
    import numpy as np

    with tempfile.TemporaryDirectory(prefix="gmmgrasp-bake-") as tmp:
        cache = Path(tmp) / "kernels"
        src = export(args.rev, Path(tmp) / "src") if args.rev else ROOT
        print(
            f"== bake: compiling the serving kernels (gmmgrasp serve until ready, cache {cache})", flush=True
        )
        seconds = compile_serving_kernels(cache, src, Path(tmp) / "serve.log")
        print(f"== bake: ready after {seconds:.1f} s", flush=True)
        listing = subprocess.run(
            [sys.executable, "-c", LIST],
            env=cache_env(cache, src),
            capture_output=True,
            text=True,
            check=True,
        )
        facts = json.loads(listing.stdout.strip().splitlines()[-1])
        numba_out = args.out / "numba"
        numba_out.mkdir(parents=True, exist_ok=True)
        shipped = sync(cache / "numba", numba_out, facts["kernels"])
    if facts["marker"]:
        (numba_out / facts["marker"]).touch()
    triple, cpu_name, cpu_features = facts["codegen"]
    manifest = {
        "about": "numba cache files of the serving kernels, made by scripts/bake_kernels.sh; "
        "gmmgrasp.kernel_cache copies them into the kernel cache (see its doc)",
        "numba": numba.__version__,
        "numpy": np.__version__,
        "python": f"{sys.version_info[0]}.{sys.version_info[1]}{getattr(sys, 'abiflags', '')}",
        "codegen": {"triple": triple, "cpu_name": cpu_name, "cpu_features": cpu_features},
        "helper_marker": facts["marker"],
        "kernels": shipped,
        "not_shipped": sorted(k["function"] for k in facts["kernels"] if k["function"] not in shipped),
        "bytes": sum(f.stat().st_size for f in numba_out.rglob("*") if f.is_file()),
    }
    (args.out / kc.MANIFEST).write_text(json.dumps(manifest, indent=1) + "\n")
    sigs = sum(k["signatures"] for k in shipped.values())
    print(
        f"== bake: {len(shipped)} kernels, {sigs} signatures, {manifest['bytes'] / 1e6:.1f} MB in {numba_out}"
    )


if __name__ == "__main__":
    main()
