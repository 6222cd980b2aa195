"""What the numba kernels cost a service start: compile time per function and signature, by phase.

Loads the shipped robots and tables and runs the serving warm-ups (``gmmgrasp.warmup``'s
``warm_up_robot`` for each robot, all that ``gmmgrasp serve`` compiles before ready in ``before-ready``
mode) in child processes on the package of one commit (``--rev``, from ``git archive``: the edits of
others in a shared work tree do not change it between runs):

0. ``cold, helper process``: an empty kernel cache of its own, with ``gmmgrasp.kernel_helper``
   compiling the planning kernels in a second process while this one compiles the IK and scoring
   kernels (what ``gmmgrasp serve`` does with the helper);
1. ``cold``: one process, every kernel compiles (the runs below share its kernel cache);
2. ``cached``: the same source again (everything should load from the cache);
3. ``unrelated edit``: a line added to a module without kernels (``errors.py``), as most commits do;
4. ``kernel file edit``: a comment line added at the top of ``planning/fast_rrt.py`` (every kernel
   below it moves down a line, none changes).

numba's ``numba:compile`` events give each compilation's thread CPU time, inclusive (a kernel's
callees are typed and compiled inside it) and exclusive (less its callees' compilations); the
dispatchers' ``stats`` say how many signatures each function got and whether they came from the cache.

    .venv/bin/python bench/kernels.py                 # the four runs, tables + bench/results/kernels.json
    .venv/bin/python bench/kernels.py --top 15        # the 15 dearest functions only in the table

Phases: ``import`` (module import: nothing compiles there unless a kernel is called at import),
``registry`` (robots and tables loaded), ``kinematics`` (``ArmKinematics.warmup``), ``rrt``
(``fast_rrt.warm_up``), ``smoothing``, ``placement`` and ``plan`` (the warm-up plan), per robot.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path
from typing import Any

from common import default_json_path, machine_info, print_table, write_json

ROOT = Path(__file__).resolve().parents[1]
LOCATORS = "gmmgrasp.kernel_cache.SharedSourceLocator,InTreeCacheLocator"


def _child() -> None:
    """In the child: instrument numba, load for serving, print one JSON line."""
    from numba.core import event

    phase = ["import"]
    records: list[dict[str, Any]] = []
    stack: list[list[Any]] = []  # [key, cpu0, wall0, child_cpu]

    class Recorder(event.Listener):  # type: ignore[misc]  # numba: no stubs
        def on_start(self, ev: Any) -> None:
            d = ev.data["dispatcher"]
            key = f"{d.py_func.__module__}.{d.py_func.__qualname__}"
            stack.append([key, time.thread_time(), time.perf_counter(), 0.0, repr(ev.data["args"])])

        def on_end(self, ev: Any) -> None:
            key, c0, w0, child, args = stack.pop()
            cpu = time.thread_time() - c0
            if stack:
                stack[-1][3] += cpu
            records.append(
                {"function": key, "args": args, "phase": phase[0], "cpu_s": cpu,
                 "exclusive_cpu_s": cpu - child, "wall_s": time.perf_counter() - w0,
                 "depth": len(stack)}
            )  # fmt: skip

    event.register("numba:compile", Recorder())
    t_start = time.perf_counter()
    c_start = time.process_time()
    phases: dict[str, list[float]] = defaultdict(lambda: [0.0, 0.0])

    def wrap(owner: Any, name: str, label: str) -> None:
        inner = getattr(owner, name)

        def wrapped(*a: Any, **k: Any) -> Any:
            if phase[0] not in ("import", "registry"):  # nested in an outer phase: counted there
                return inner(*a, **k)
            phase[0] = label
            w, c = time.perf_counter(), time.process_time()
            try:
                return inner(*a, **k)
            finally:
                phases[label][0] += time.perf_counter() - w
                phases[label][1] += time.process_time() - c
                phase[0] = "registry"

        setattr(owner, name, wrapped)

    w, c = time.perf_counter(), time.process_time()
    import gmmgrasp.operations as operations
    import gmmgrasp.placement as placement
    from gmmgrasp import kernel_helper, serve
    from gmmgrasp.kinematics.arm import ArmKinematics
    from gmmgrasp.planning import fast_rrt, smoothing
    from gmmgrasp.registry import load_registry
    from gmmgrasp.settings import Settings
    from gmmgrasp.warmup import _warm_up_planning

    phases["import"] = [time.perf_counter() - w, time.process_time() - c]
    wrap(ArmKinematics, "warmup", "kinematics")
    wrap(fast_rrt, "warm_up", "rrt")
    wrap(smoothing, "warm_up", "smoothing")
    wrap(placement, "warm_up", "placement")
    wrap(operations, "plan", "plan")
    phase[0] = "registry"
    settings = Settings()
    registry = load_registry(
        serve.served_tables_dirs(settings), settings.robots, require_tables=settings.require_tables,
        specs_dir=settings.robot_specs_dir,
    )  # fmt: skip
    helper = kernel_helper.start_for(registry) if "--helper" in sys.argv else None
    for loaded in registry:  # gmmgrasp.warmup.warm_up_robot, with the helper as serve runs it
        loaded.kinematics.warmup()
        if helper is not None:  # the scoring kernels meanwhile, then the helper's
            if loaded.table is not None:
                placement.warm_up(loaded.table, build_lookup=False)
            w, c = time.perf_counter(), time.process_time()
            helper.wait()
            phases["helper wait"] = [time.perf_counter() - w, time.process_time() - c]
            helper = None
        _warm_up_planning(loaded)
    total = [time.perf_counter() - t_start, time.process_time() - c_start]
    registry_cpu = total[1] - sum(v[1] for v in phases.values())
    phases["registry"] = [total[0] - sum(v[0] for v in phases.values()), registry_cpu]

    from numba.core.dispatcher import Dispatcher

    dispatchers = []
    for mod_name, mod in list(sys.modules.items()):
        if not mod_name.startswith("gmmgrasp"):
            continue
        for obj in list(vars(mod).values()):
            if isinstance(obj, Dispatcher) and obj.py_func.__module__ == mod_name:
                st = obj.stats
                dispatchers.append(
                    {"function": f"{mod_name}.{obj.py_func.__qualname__}",
                     "signatures": len(obj.signatures),
                     "cache_hits": sum(st.cache_hits.values()),
                     "cache_misses": sum(st.cache_misses.values()),
                     "cache": type(obj._cache).__name__,
                     "inline": obj.targetoptions.get("inline", "never")}
                )  # fmt: skip
    from gmmgrasp.kernel_cache import cached_kernels

    exact = {k["function"]: k["exact"] for k in cached_kernels()}
    for d in dispatchers:
        d["exact_digest"] = exact.get(d["function"])
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    print(json.dumps({"records": records, "phases": phases, "total": total, "dispatchers": dispatchers,
                      "children_cpu_s": ru.ru_utime + ru.ru_stime}))  # fmt: skip


def _snapshot(dst: Path, rev: str) -> Path:
    """The package at ``rev`` (``dst/service/gmmgrasp``, from ``git archive``) beside the shipped tables."""
    dst.mkdir(parents=True)
    archive = subprocess.run(
        ["git", "archive", rev, "service/gmmgrasp"], cwd=ROOT, capture_output=True, check=True
    )
    subprocess.run(["tar", "-x", "-C", str(dst)], input=archive.stdout, check=True)
    (dst / "tables").symlink_to(ROOT / "tables")
    return dst / "service"


def _run(cache: Path, source: Path, *flags: str) -> dict[str, Any]:
    # GMMGRASP_KERNEL_HELPER=on: the helper run spawns its helper whatever the load; no shipped kernels
    # (kernels/): every run starts from what it compiles itself
    env = {**os.environ, "GMMGRASP_KERNEL_CACHE_DIR": str(cache), "NUMBA_CACHE_LOCATOR_CLASSES": LOCATORS,
           "PYTHONPATH": str(source), "GMMGRASP_KERNEL_HELPER": "on",
           "GMMGRASP_SHIPPED_KERNELS_DIR": ""}  # fmt: skip
    t0 = time.perf_counter()
    proc = subprocess.run(
        [sys.executable, __file__, "--child", *flags], env=env, capture_output=True, text=True, cwd=ROOT
    )
    if proc.returncode != 0:
        raise SystemExit(f"child failed ({proc.returncode}):\n{proc.stderr[-4000:]}")
    out: dict[str, Any] = json.loads(proc.stdout.strip().splitlines()[-1])
    out["process_wall_s"] = time.perf_counter() - t0
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("--top", type=int, default=40, help="rows of the per-function table")
    ap.add_argument("--rev", default="HEAD", help="the commit whose package is measured")
    ap.add_argument("--helper", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("--json", type=Path, default=default_json_path("kernels"))
    args = ap.parse_args()
    if args.child:
        return _child()
    load0 = os.getloadavg()
    runs: dict[str, dict[str, Any]] = {}
    with tempfile.TemporaryDirectory(prefix="gmmgrasp-kernels-") as tmp:
        cache, source = Path(tmp) / "kernels", _snapshot(Path(tmp) / "src", args.rev)
        runs["cold, helper process"] = _run(Path(tmp) / "kernels-helper", source, "--helper")
        runs["cold"] = _run(cache, source)
        runs["cached"] = _run(cache, source)
        with (source / "gmmgrasp" / "errors.py").open("a") as f:
            f.write("\n# an unrelated edit\n")
        runs["unrelated edit"] = _run(cache, source)
        rrt = source / "gmmgrasp" / "planning" / "fast_rrt.py"
        rrt.write_text("# a comment line: every kernel below moves down\n" + rrt.read_text())
        runs["kernel file edit"] = _run(cache, source)
    cold, warm = runs["cold"], runs["cached"]
    by_fn: dict[str, dict[str, Any]] = defaultdict(
        lambda: {"compiles": 0, "cpu_s": 0.0, "exclusive_cpu_s": 0.0, "phases": set(), "args": []}
    )
    for r in cold["records"]:
        f = by_fn[r["function"]]
        f["compiles"] += 1
        f["exclusive_cpu_s"] += r["exclusive_cpu_s"]
        if r["depth"] == 0:
            f["cpu_s"] += r["cpu_s"]
        f["phases"].add(r["phase"])
        f["args"].append(r["args"])
    disp = {d["function"]: d for d in cold["dispatchers"]}
    rows = sorted(by_fn.items(), key=lambda kv: -kv[1]["exclusive_cpu_s"])
    table = [
        [name.removeprefix("gmmgrasp."), f["compiles"], f"{f['exclusive_cpu_s']:.2f}",
         f"{f['cpu_s']:.2f}" if f["cpu_s"] else "-", ",".join(sorted(f["phases"])),
         disp.get(name, {}).get("inline", "?")]
        for name, f in rows[: args.top]
    ]  # fmt: skip
    print_table(
        ["function", "signatures compiled", "own CPU [s]", "top-level CPU [s]", "phases", "inline"],
        table, title="cold kernel cache: numba compilations in load_for_serving",
    )  # fmt: skip
    phase_rows = [
        [p, f"{cold['phases'][p][0]:.1f}", f"{cold['phases'][p][1]:.1f}",
         f"{warm['phases'].get(p, [0, 0])[0]:.1f}", f"{warm['phases'].get(p, [0, 0])[1]:.1f}"]
        for p in cold["phases"]
    ]  # fmt: skip
    print_table(["phase", "cold wall [s]", "cold CPU [s]", "cached wall [s]", "cached CPU [s]"], phase_rows,
                title="load_for_serving by phase")  # fmt: skip
    n_sig = sum(d["signatures"] for d in cold["dispatchers"])
    multi = {d["function"]: d["signatures"] for d in cold["dispatchers"] if d["signatures"] > 1}
    warm_misses = sum(d["cache_misses"] for d in warm["dispatchers"])
    warm_hits = sum(d["cache_hits"] for d in warm["dispatchers"])
    summary = {
        "dispatchers": len(cold["dispatchers"]),
        "dispatchers_compiled": sum(1 for d in cold["dispatchers"] if d["signatures"]),
        "signatures": n_sig,
        "functions_with_several_signatures": multi,
        "compile_cpu_s": sum(r["exclusive_cpu_s"] for r in cold["records"]),
        "cold_total_wall_s": cold["total"][0],
        "cold_total_cpu_s": cold["total"][1],
        "cached_total_wall_s": warm["total"][0],
        "cached_total_cpu_s": warm["total"][1],
        "cached_run_cache_hits": warm_hits,
        "cached_run_cache_misses": warm_misses,
        "cached_run_compilations": len(warm["records"]),
    }
    run_rows = []
    for name, r in runs.items():
        hits = sum(d["cache_hits"] for d in r["dispatchers"])
        misses = sum(d["cache_misses"] for d in r["dispatchers"])
        compile_cpu = sum(x["exclusive_cpu_s"] for x in r["records"] if x["function"].startswith("gmmgrasp"))
        summary[f"run {name}"] = {"wall_s": r["total"][0], "cpu_s": r["total"][1], "cache_hits": hits,
                                  "cache_misses": misses, "compile_cpu_s": compile_cpu,
                                  "helper_cpu_s": r["children_cpu_s"]}  # fmt: skip
        total = f"{r['total'][0]:.1f}", f"{r['total'][1]:.1f}", f"{r['children_cpu_s']:.1f}"
        run_rows.append([name, *total, hits, misses, f"{compile_cpu:.1f}"])
    head = [
        "run",
        "wall [s]",
        "CPU [s]",
        "helper CPU [s]",
        "signatures loaded",
        "compiled",
        "compile CPU [s]",
    ]
    print_table(head, run_rows,
                title="load_for_serving, one kernel cache")  # fmt: skip
    for k, v in summary.items():
        print(f"{k}: {v}")
    result = {
        "machine": machine_info(),
        "load_average_start": load0,
        "load_average_end": os.getloadavg(),
        "summary": summary,
        "functions": {k: {**v, "phases": sorted(v["phases"])} for k, v in rows},
        "phases_cold": cold["phases"],
        "phases_cached": warm["phases"],
        "dispatchers": cold["dispatchers"],
        "cached_run_records": warm["records"],
    }
    write_json(args.json, result)


if __name__ == "__main__":
    sys.exit(main())
