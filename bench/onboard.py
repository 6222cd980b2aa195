"""A new user's first minutes, timed: a fresh clone to a ready service, then a new robot to a plan.

1. ``git clone`` of this repository's HEAD into a scratch folder, ``scripts/serve.sh`` there (its
   setup installs the serving dependencies from pip's cache), the time until ``/readyz`` answers 200,
   and the size of the new ``.venv``.
2. The README's walk-through in that clone ("A new robot in ten minutes"): ``scripts/setup.sh build``,
   ``gmmgrasp new-robot`` (Unitree Z1), ``check``, the small ``build-table``, ``verify-table``,
   ``serve`` beside the shipped robots until ready, one ``/plan``.

Each step's wall time and CPU time (its processes'; for a service: with setup and the kernel helper,
and the service's own; from its log: setup's wall time, the warm-up's wall and CPU time, the kernel
helper's wall time) are printed and written to
``bench/results/onboard.json`` with the machine's load average. Ports are free loopback ports.

    .venv/bin/python bench/onboard.py            # both parts (several minutes)
    .venv/bin/python bench/onboard.py --quick    # part 2 only, in this checkout's venv
    .venv/bin/python bench/onboard.py --serve-only --caches cold   # part 1 only, nothing cached
    .venv/bin/python bench/onboard.py --serve-only --caches previous-commit --kernels-from 2d4e4c3

``--caches`` says what the fresh clone finds on the machine: ``warm`` (as it is: uv, its wheel cache
and the compiled kernels of this source, as a machine that ran the quick start before has them),
``previous-commit`` (uv's caches warm, and the kernels that a fresh clone of ``--kernels-from`` compiled
when it served, into an empty kernel cache, before: a user pulling a new commit; only kernels that
changed since compile), ``cold-kernels`` (uv's caches warm, an empty kernel cache: every kernel
compiles) or ``cold`` (no uv, no wheel cache, no kernels: everything downloaded and compiled). The
JSON goes to ``bench/results/onboard.json``, or ``onboard_serve_<caches>.json`` with ``--serve-only``.

The clone's own shipped kernels (``kernels/``, ``scripts/bake_kernels.sh``) are copied into an empty
kernel cache as a start needs them; ``--no-shipped`` leaves them out (``GMMGRASP_SHIPPED_KERNELS_DIR=``):
what a machine with another CPU than the bake's, or a commit whose kernels were not baked again, sees.
``--edit FILE OLD NEW`` edits the clone before it serves (a kernel changed and not baked again: that
kernel and its callers compile, the others load).
"""

from __future__ import annotations

import argparse
import json
import os
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path
from typing import Any

from common import default_json_path, machine_info, print_table, write_json
from gmmgrasp.testing import Proc, free_port, wait_ready

ROOT = Path(__file__).resolve().parents[1]
REGION = "0.15,0.45,-0.15,0.15,0.0,0.3"
PLAN = {
    "object_pose": {
        "position": {"x": 0.3, "y": 0.0, "z": 0.1},
        "orientation": {"x": 0, "y": 0, "z": 0, "w": 1},
    },
    "object": {"type": "cylinder", "radius": 0.025, "height": 0.1},
    "options": {"time_budget": 5.0},
}


def _children_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


class Steps:
    def __init__(self) -> None:
        self.rows: list[dict[str, Any]] = []

    def run(self, name: str, cmd: list[str], cwd: Path, env: dict[str, str]) -> None:
        t0, c0 = time.monotonic(), _children_cpu()
        proc = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=1800)
        if proc.returncode != 0:
            raise SystemExit(f"{name} failed ({proc.returncode}):\n{proc.stdout}\n{proc.stderr}")
        self.rows.append({"step": name, "wall_s": time.monotonic() - t0, "cpu_s": _children_cpu() - c0})

    def serve(
        self, name: str, cmd: list[str], cwd: Path, env: dict[str, str], port: int
    ) -> subprocess.Popen[bytes]:
        t0 = time.monotonic()
        log = (cwd / f"{re.sub(r'[^A-Za-z0-9]+', '_', name)}.log").open("wb")
        proc = subprocess.Popen(
            cmd, cwd=cwd, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True
        )
        try:
            wait_ready(f"http://127.0.0.1:{port}", Proc(name, proc, Path(log.name)), timeout=900.0)
        except RuntimeError as exc:
            raise SystemExit(f"{name}: {exc}") from None
        row: dict[str, Any] = {"step": name, "wall_s": time.monotonic() - t0}
        row["cpu_s"], row["service_cpu_s"] = _process_cpu(proc.pid)
        row.update(_log_facts(Path(log.name).read_text(errors="replace")))
        self.rows.append(row)
        return proc


def _process_cpu(pid: int) -> tuple[float | None, float | None]:
    """CPU seconds of a process with the children it waited for (``scripts/serve.sh`` execs the
    service, so: setup, the service's start and the kernel helper), and of the process alone (the
    start), from ``/proc``."""
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except OSError:
        return None, None
    tick = os.sysconf("SC_CLK_TCK")
    utime, stime, cutime, cstime = (int(f) / tick for f in fields[11:15])
    return utime + stime + cutime + cstime, utime + stime


def _log_facts(log: str) -> dict[str, Any]:
    """What a service's log says of its start: setup's wall time (its ``== setup [ Ns]`` lines), the
    warm-up's wall and CPU time, whether a kernel helper ran and how long."""
    facts: dict[str, Any] = {}
    if setup := re.findall(r"== setup \[\s*(\d+)s\]", log):
        facts["setup_wall_s"] = max(int(x) for x in setup)
        facts["setup_steps"] = re.findall(r"== setup \[\s*\d+s\] .*", log)  # when each step began
    if warm := re.search(r"warm-up done in ([\d.]+) s \(([\d.]+) s CPU\)", log):
        facts["warm_up_wall_s"], facts["warm_up_cpu_s"] = float(warm[1]), float(warm[2])
    if phases := re.search(r"start phases, [^\n]*", log):
        facts["start_phases"] = phases[0]  # gmmgrasp serve's own account of its start
    facts["kernel_helper"] = "compiling" in log and "in a helper process" in log
    if helper := re.search(r"kernel warm-up helper done in ([\d.]+) s", log):
        facts["kernel_helper_wall_s"] = float(helper[1])
    return facts


def _edit(path: Path, old: str, new: str) -> None:
    text = path.read_text()
    if text.count(old) != 1:
        raise SystemExit(f"--edit: {old!r} is not in {path} exactly once")
    path.write_text(text.replace(old, new))


def _stop(proc: subprocess.Popen[bytes]) -> None:
    os.killpg(proc.pid, 15)
    proc.wait(timeout=60)


def _du_mb(path: Path) -> float:
    out = subprocess.run(["du", "-sm", str(path)], capture_output=True, text=True, check=True).stdout
    return float(out.split()[0])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="only the walk-through, in this checkout")
    ap.add_argument("--serve-only", action="store_true", help="only the fresh clone's scripts/serve.sh")
    ap.add_argument("--caches", choices=["warm", "previous-commit", "cold-kernels", "cold"], default="warm")
    ap.add_argument("--kernels-from", default="HEAD~1", help="previous-commit: the commit served first")
    ap.add_argument("--rev", default="HEAD", help="the commit to clone (several runs of one source)")
    ap.add_argument("--no-shipped", action="store_true", help="without the clone's shipped kernels")
    ap.add_argument(
        "--edit", nargs=3, metavar=("FILE", "OLD", "NEW"), default=None,
        help="replace OLD by NEW in FILE of the clone before it serves (a kernel edited, not baked again)",
    )  # fmt: skip
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args()
    if args.json is None:
        name = f"onboard_serve_{args.caches}" if args.serve_only else "onboard"
        args.json = default_json_path(name + ("_no-shipped" if args.no_shipped else ""))
    steps = Steps()
    result: dict[str, Any] = {
        "machine": machine_info(),
        "load_average_start": os.getloadavg(),
        "caches": args.caches,
        "shipped_kernels": not args.no_shipped,
    }
    scratch = Path(tempfile.mkdtemp(prefix="gmmgrasp-onboard-"))
    try:
        port, zport = free_port(), free_port()
        env = {**os.environ, "GMMGRASP_PORT": str(port), "GMMGRASP_ZENOH_LISTEN": f"tcp/127.0.0.1:{zport}"}
        env.pop("GMMGRASP_ROBOT_SPECS_DIR", None)
        env.pop("VIRTUAL_ENV", None)
        env.pop("GMMGRASP_SHIPPED_KERNELS_DIR", None)
        if args.no_shipped:
            env["GMMGRASP_SHIPPED_KERNELS_DIR"] = ""
        if args.caches != "warm":  # scripts/setup.sh's kernel cache: GMMGRASP_KERNEL_CACHE_DIR first
            env["GMMGRASP_KERNEL_CACHE_DIR"] = str(scratch / "kernels")
        if args.caches == "cold":  # no uv (setup.sh installs it there), no wheel cache
            env["XDG_CACHE_HOME"] = str(scratch / "cache")
            env["UV_CACHE_DIR"] = str(scratch / "cache" / "uv")
            env["PATH"] = os.pathsep.join(
                d for d in env["PATH"].split(os.pathsep) if not (Path(d) / "uv").exists()
            )
        if args.caches == "previous-commit":  # its fresh clone serves once, filling the kernel cache
            prev = scratch / "previous"
            clone = ["git", "clone", "-q", str(ROOT), str(prev)]
            steps.run("git clone (previous commit)", clone, scratch, env)
            subprocess.run(["git", "checkout", "-q", args.kernels_from], cwd=prev, check=True)
            result["kernels_from"] = subprocess.run(
                ["git", "rev-parse", "--short", "HEAD"], cwd=prev, capture_output=True, text=True, check=True
            ).stdout.strip()
            name = "previous commit: scripts/serve.sh until /readyz 200"
            _stop(steps.serve(name, ["bash", "scripts/serve.sh"], prev, env, port))
            shutil.rmtree(prev, ignore_errors=True)
        if args.quick:
            repo = ROOT
            work = scratch
        else:
            repo = scratch / "gmmgrasp"
            steps.run("git clone", ["git", "clone", "-q", str(ROOT), str(repo)], scratch, env)
            subprocess.run(["git", "checkout", "-q", args.rev], cwd=repo, check=True)
            if args.edit:
                _edit(repo / args.edit[0], args.edit[1], args.edit[2])
                result["edit"] = args.edit
            result["rev"] = subprocess.run(
                ["git", "rev-parse", "--short", "HEAD"], cwd=repo, capture_output=True, text=True, check=True
            ).stdout.strip()
            name = "fresh clone: scripts/serve.sh until /readyz 200"
            proc = steps.serve(name, ["bash", "scripts/serve.sh"], repo, env, port)
            _stop(proc)
            result["venv_mb_serve"] = _du_mb(repo / ".venv")
            if args.serve_only:
                return _report(steps, result, args.json)  # (the finally below cleans up)
            steps.run("scripts/setup.sh build", ["bash", "scripts/setup.sh", "build"], repo, env)
            result["venv_mb_build"] = _du_mb(repo / ".venv")
            work = repo
        gm = str(repo / ".venv" / "bin" / "gmmgrasp")
        erd = subprocess.run(
            [str(repo / ".venv/bin/python"), "-c",
             "from gmmgrasp.robots import example_robot_data_dir; print(example_robot_data_dir())"],
            capture_output=True, text=True, check=True, env=env,
        ).stdout.strip()  # fmt: skip
        urdf = f"{erd}/z1_description/urdf/z1.urdf"
        steps.run("gmmgrasp new-robot (z1)", [gm, "new-robot", urdf, "--out", "my_robots/z1.toml"], work, env)
        steps.run("gmmgrasp check", [gm, "check", "my_robots/z1.toml"], work, env)
        steps.run("gmmgrasp build-table (27 voxels)",
                  [gm, "build-table", "--robot", "my_robots/z1.toml", "--out", "my_tables/z1.npz",
                   "--resolution", "0.1", "--samples", "60", "--region", REGION, "--max-attempts", "600",
                   "--accuracy-poses", "300", "--selection", "bic", "--max-components", "2", "--no-progress"],
                  work, env)  # fmt: skip
        verify = [gm, "verify-table", "my_tables/z1.npz", "--robot", "my_robots/z1.toml"]
        steps.run("gmmgrasp verify-table", verify, work, env)
        serve_env = {**env, "GMMGRASP_ROBOT_SPECS_DIR": "my_robots"}
        proc = steps.serve("gmmgrasp serve (4 robots) until /readyz 200",
                           [gm, "serve", "--tables-dir", "my_tables"], work, serve_env, port)  # fmt: skip
        try:
            t0 = time.monotonic()
            url = f"http://127.0.0.1:{port}/v1/robots/z1/plan"
            req = urllib.request.Request(url, json.dumps(PLAN).encode(), {"content-type": "application/json"})
            with urllib.request.urlopen(req, timeout=60) as r:
                plan = json.loads(r.read())
            steps.rows.append(
                {"step": "POST /v1/robots/z1/plan", "wall_s": time.monotonic() - t0, "cpu_s": None}
            )
            result["plan_success"] = bool(plan["success"])
        finally:
            _stop(proc)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    _report(steps, result, args.json)


def _report(steps: Steps, result: dict[str, Any], json_path: Path) -> None:
    result["steps"] = steps.rows
    setup = ("git clone", "fresh clone", "previous commit")
    walk = [r for r in steps.rows if not r["step"].startswith(setup)]
    result["walkthrough_wall_s"] = sum(r["wall_s"] for r in walk)
    result["load_average_end"] = os.getloadavg()

    def num(r: dict[str, Any], key: str) -> str:
        return "-" if r.get(key) is None else f"{r[key]:.1f}"

    rows = [
        [r["step"], num(r, "wall_s"), num(r, "cpu_s"), num(r, "setup_wall_s"), num(r, "warm_up_wall_s"),
         num(r, "warm_up_cpu_s"), num(r, "service_cpu_s"), num(r, "kernel_helper_wall_s")]
        for r in steps.rows
    ]  # fmt: skip
    title = f"onboarding, timed (caches: {result['caches']})"
    head = ["step", "wall [s]", "CPU [s]", "setup [s]", "warm-up [s]", "warm-up CPU [s]", "service CPU [s]"]
    print_table([*head, "helper [s]"], rows, title=title)
    keys: tuple[str, ...] = ("kernels_from", "rev", "venv_mb_serve", "venv_mb_build", "plan_success")
    keys += ("edit", "shipped_kernels", "walkthrough_wall_s", "load_average_start")
    for key in keys:
        if key in result:
            print(f"{key}: {result[key]}")
    write_json(json_path, result)


if __name__ == "__main__":
    sys.exit(main())
