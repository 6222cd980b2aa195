"""Start-up of a serving process: start to ready, the warm-up after it, first requests, memory.

``gmmgrasp serve`` on the shipped tables (the three robots, HTTP + peer-mode Zenoh on loopback), started
``--runs`` times per warm-up mode (setting ``warm_up``, ``gmmgrasp.warmup``):

* ``ready``: wall time from the process's start to the first 200 of ``/readyz``, and the CPU seconds
  the process had used by then (``/proc/PID/stat``: what a loaded machine does not inflate);
* ``warm``: when the ``gmmgrasp_warm_up_done`` gauge turned 1 (``background``: the warm-up runs after
  ready), with the process's CPU seconds and RSS then;
* ``first``: one request of each operation on panda sent the moment ``/readyz`` answered 200, one
  after the other (reachability of 100 poses, IK, grasps, plan, motion), and the same requests again
  once warm (``again``): what deferring the warm-up costs the first callers.

Prints a table per mode and writes ``bench/results/startup.json``::

    python bench/startup.py [--runs 3] [--modes background,before-ready]
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
import urllib.error
import urllib.request
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import default_json_path, format_table, machine_info, write_json
from gmmgrasp.testing import Proc, free_port, rss_mb, serve_command, spawn
from load import bodies

ROOT = Path(__file__).resolve().parents[1]
#: issue 20's start-to-ready target, [s]
TARGET_S = 5.0
OPS = ("reachability", "ik", "grasps", "plan", "motion")
_TICKS = os.sysconf("SC_CLK_TCK")


def cpu_s(pid: int) -> float:
    """User + system CPU seconds of ``pid`` and its reaped children (``/proc/PID/stat``)."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return sum(int(v) for v in fields[11:15]) / _TICKS


def _get(url: str, timeout: float = 2.0) -> tuple[int, str]:
    try:
        with urllib.request.urlopen(url, timeout=timeout) as r:
            return int(r.status), r.read().decode()
    except urllib.error.HTTPError as exc:
        return int(exc.code), exc.read().decode(errors="replace")


def _post_s(url: str, body: bytes) -> tuple[float, int]:
    req = urllib.request.Request(url, data=body, headers={"content-type": "application/json"}, method="POST")
    t0 = time.monotonic()
    try:
        with urllib.request.urlopen(req, timeout=120.0) as r:
            r.read()
            status = int(r.status)
    except urllib.error.HTTPError as exc:
        status = int(exc.code)
    return time.monotonic() - t0, status


def calls(url: str) -> dict[str, tuple[float, int]]:
    ops = bodies()
    return {op: _post_s(url + ops[op][0], ops[op][1]) for op in OPS}


def one_start(mode: str, log_dir: Path) -> dict[str, Any]:
    port = free_port()
    cmd = serve_command(port, ROOT / "tables", "peer", [f"tcp/127.0.0.1:{free_port()}"], shipped_tables=True)
    t0 = time.monotonic()
    proc: Proc = spawn(
        f"serve-{mode}", cmd, log_dir, {"GMMGRASP_LOG_LEVEL": "info", "GMMGRASP_WARM_UP": mode}
    )
    url = f"http://127.0.0.1:{port}"
    pid = proc.popen.pid
    try:
        while True:
            if not proc.alive():
                raise RuntimeError(f"serve exited:\n{proc.log()[-3000:]}")
            if time.monotonic() - t0 > 900:
                raise RuntimeError("not ready after 900 s")
            try:
                if _get(f"{url}/readyz")[0] == 200:
                    break
            except OSError:
                pass
            time.sleep(0.02)
        ready = {"s": time.monotonic() - t0, "cpu_s": cpu_s(pid), **rss_mb(pid)}
        first = calls(url)
        while "gmmgrasp_warm_up_done 1.0" not in _get(f"{url}/metrics")[1]:
            if mode == "off" or time.monotonic() - t0 > 900:
                break
            time.sleep(0.05)
        warm = {"s": time.monotonic() - t0, "cpu_s": cpu_s(pid), **rss_mb(pid)}
        again = calls(url)
        settled = {"cpu_s": cpu_s(pid), **rss_mb(pid)}
    finally:
        proc.stop()
    return {"ready": ready, "warm": warm, "first": first, "again": again, "after_calls": settled}


def summarise(runs: list[dict[str, Any]]) -> dict[str, Any]:
    def med(path: list[str]) -> float:
        vals = []
        for r in runs:
            v: Any = r
            for p in path:
                v = v[p]
            vals.append(float(v[0] if isinstance(v, list | tuple) else v))
        return round(statistics.median(vals), 3)

    out: dict[str, Any] = {
        "ready_s": med(["ready", "s"]),
        "ready_cpu_s": med(["ready", "cpu_s"]),
        "ready_rss_mb": med(["ready", "rss_mb"]),
        "warm_s": med(["warm", "s"]),
        "warm_cpu_s": med(["warm", "cpu_s"]),
        "warm_rss_mb": med(["warm", "rss_mb"]),
        "after_calls_rss_mb": med(["after_calls", "rss_mb"]),
    }
    for op in OPS:
        out[f"first_{op}_s"] = med(["first", op])
        out[f"again_{op}_s"] = med(["again", op])
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--modes", default="background,before-ready")
    ap.add_argument("--json", type=Path, default=default_json_path("startup"))
    args = ap.parse_args(argv)
    modes = [m.strip() for m in args.modes.split(",") if m.strip()]
    result: dict[str, Any] = {"machine": machine_info(), "load_average_start": os.getloadavg(), "modes": {}}
    with tempfile.TemporaryDirectory(prefix="gmmgrasp-startup-") as tmp:
        for mode in modes:
            runs = []
            for i in range(args.runs):
                runs.append(one_start(mode, Path(tmp)))
                r = runs[-1]
                print(
                    f"{mode} run {i + 1}: ready {r['ready']['s']:.2f} s ({r['ready']['cpu_s']:.2f} s CPU), "
                    f"warm {r['warm']['s']:.2f} s; first plan {r['first']['plan'][0]:.2f} s",
                    flush=True,
                )
            result["modes"][mode] = {"runs": runs, "median": summarise(runs)}
    result["load_average_end"] = os.getloadavg()
    result["target_s"] = TARGET_S
    rows = []
    for mode, m in result["modes"].items():
        s = m["median"]
        rows.append(
            [mode, s["ready_s"], s["ready_cpu_s"], s["ready_rss_mb"], s["warm_s"], s["warm_cpu_s"],
             s["warm_rss_mb"], s["after_calls_rss_mb"]]
        )  # fmt: skip
    print(f"medians of {args.runs} starts, three robots; load {result['load_average_start'][0]:.1f}")
    print(
        format_table(
            ["warm_up", "ready s", "CPU s", "RSS MB", "warm s", "CPU s", "RSS MB", "RSS after calls MB"],
            rows,
            floatfmt=".2f",
        )
    )
    op_rows = []
    for mode, m in result["modes"].items():
        s = m["median"]
        op_rows.append([mode] + [f"{s[f'first_{op}_s']:.3f} / {s[f'again_{op}_s']:.3f}" for op in OPS])
    print("first request at ready / again once warm, [s]")
    print(format_table(["warm_up", *OPS], op_rows))
    write_json(args.json, result)
    print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
