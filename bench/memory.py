"""Memory of a serving process: RSS of ``gmmgrasp serve`` for the shipped robots, and of its imports.

Three figures, each in its own fresh process (VmRSS, Linux ``/proc``):

* ``import``: ``python -c "import gmmgrasp.serve"`` and which optional heavy packages that pulled in
  (scikit-learn, matplotlib, Ray, tqdm, toppra must not be: serving needs none of them);
* ``ready``: ``gmmgrasp serve`` (every robot with a shipped table, HTTP + peer-mode Zenoh on loopback)
  when ``/readyz`` first answers 200;
* ``warm``: the same process after one request of every operation on panda (reachability, grasps,
  IK, plan, motion, base placement); base placement's orientation lookup is built in the background
  after its first call and ``--wait-lookup`` waits for it (+29 MB panda, +50 MB baxter_left when built).

The serving process's anonymous (heap) and file-backed (shared libraries) parts are from
``/proc/PID/smaps_rollup``. Prints a table and writes ``bench/results/memory.json``::

    python bench/memory.py
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import default_json_path, format_table, machine_info, write_json
from gmmgrasp.testing import free_port, rss_mb, start_service
from load import bodies

ROOT = Path(__file__).resolve().parents[1]
#: Packages a serving process must not import (only the table build, reports or tests use them).
NOT_FOR_SERVING = ("sklearn", "matplotlib", "ray", "tqdm", "toppra", "pandas", "ompl", "fcl")
#: The serving process stays under this, [MB] (issue 16).
TARGET_MB = 400.0

IMPORT_PROBE = """
import json, sys
import gmmgrasp.serve
rss = next(int(l.split()[1]) for l in open("/proc/self/status") if l.startswith("VmRSS")) / 1024.0
top = sorted({m.split(".")[0] for m in sys.modules})
print(json.dumps({"rss_mb": rss, "modules": top}))
"""

BASE_PLACEMENT = {
    "object_pose": {
        "position": {"x": 0.0, "y": 0.0, "z": 0.8085},
        "orientation": {"x": 0, "y": 0, "z": 0, "w": 1},
    },
    "object": {"type": "cylinder", "radius": 0.033, "height": 0.115},
    "region": {"type": "box", "x": {"lower": -1.5, "upper": 1.5}, "y": {"lower": -1.5, "upper": 1.5}},
    "floor_obstacles": [
        {
            "type": "box",
            "name": "table",
            "pose": {
                "position": {"x": 0.2, "y": 0.0, "z": 0.375},
                "orientation": {"x": 0, "y": 0, "z": 0, "w": 1},
            },
            "size": {"x": 0.6, "y": 1.0, "z": 0.75},
        }
    ],
}


def import_figure() -> dict[str, Any]:
    out = subprocess.run(
        [sys.executable, "-c", IMPORT_PROBE], capture_output=True, text=True, check=True, cwd=ROOT
    ).stdout
    probe = json.loads(out.strip().splitlines()[-1])
    return {
        "rss_mb": probe["rss_mb"],
        "optional_imported": [m for m in NOT_FOR_SERVING if m in probe["modules"]],
    }


def smaps(pid: int) -> dict[str, float]:
    """Anonymous and file-backed resident memory of ``pid`` in [MB]."""
    out: dict[str, float] = {}
    for line in Path(f"/proc/{pid}/smaps_rollup").read_text().splitlines():
        key, _, value = line.partition(":")
        if key in ("Anonymous", "Rss") and value.strip().endswith("kB"):
            out[key] = int(value.split()[0]) / 1024.0
    return {"anonymous_mb": out.get("Anonymous", float("nan")), "file_mb": out["Rss"] - out["Anonymous"]}


def post(url: str, body: bytes) -> int:
    req = urllib.request.Request(url, data=body, headers={"content-type": "application/json"}, method="POST")
    with urllib.request.urlopen(req, timeout=120.0) as r:
        r.read()
        return int(r.status)


def wait_lookups(pid: int, seconds: float) -> None:
    """Until the RSS stops growing for 5 s (the background lookup build writes its rows), at most
    ``seconds``."""
    last, still = rss_mb(pid)["rss_mb"], time.monotonic()
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline and time.monotonic() - still < 5.0:
        time.sleep(1.0)
        now = rss_mb(pid)["rss_mb"]
        if now > last + 0.5:
            last, still = now, time.monotonic()


def serving_figures(wait_lookup: float, calls: bool = True) -> dict[str, Any]:
    with tempfile.TemporaryDirectory(prefix="gmmgrasp-memory-") as tmp:
        service = start_service(
            "serve", ROOT / "tables", Path(tmp), zenoh_mode="peer",
            listen=[f"tcp/127.0.0.1:{free_port()}"], shipped_tables=True, timeout=900.0,
        )  # fmt: skip
        try:
            pid = service.proc.popen.pid
            robots = json.loads(urllib.request.urlopen(f"{service.url}/v1/robots", timeout=10).read())
            ready = {**rss_mb(pid), **smaps(pid)}
            statuses: dict[str, int] = {}
            warm = built = None
            if calls:
                statuses = {op: post(service.url + path, body) for op, (path, body) in bodies().items()}
                statuses["base_placement"] = post(
                    f"{service.url}/v1/robots/panda/base-placement", json.dumps(BASE_PLACEMENT).encode()
                )
                warm = {**rss_mb(pid), **smaps(pid)}
            if calls and wait_lookup > 0:
                wait_lookups(pid, wait_lookup)
                built = {**rss_mb(pid), **smaps(pid)}
        finally:
            service.proc.stop()
    names = [r["name"] for r in robots.get("robots", robots if isinstance(robots, list) else [])]
    return {"robots": names, "ready": ready, "warm": warm, "lookup_built": built, "statuses": statuses}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--wait-lookup", type=float, default=0.0, help="wait up to this long for the lookups [s]")
    ap.add_argument("--quick", action="store_true", help="only the import and ready figures")
    ap.add_argument("--json", type=Path, default=default_json_path("memory"))
    args = ap.parse_args(argv)
    result: dict[str, Any] = {"machine": machine_info(), "load_average_start": os.getloadavg()}
    result["import"] = import_figure()
    result["serving"] = serving_figures(args.wait_lookup, calls=not args.quick)
    result["target_mb"] = TARGET_MB
    s = result["serving"]
    rows = [["import gmmgrasp.serve", result["import"]["rss_mb"], "", "", ""]]
    for name in ("ready", "warm", "lookup_built"):
        if s[name] is not None:
            f = s[name]
            rows.append([f"serve: {name}", f["rss_mb"], f["anonymous_mb"], f["file_mb"], f["peak_rss_mb"]])
    print(f"robots served: {', '.join(s['robots'])}; statuses {s['statuses']}")
    print(f"optional packages imported by serving: {result['import']['optional_imported'] or 'none'}")
    print(
        format_table(["process", "RSS MB", "anonymous MB", "file-backed MB", "peak MB"], rows, floatfmt=".0f")
    )
    print(f"target: < {TARGET_MB:.0f} MB")
    write_json(args.json, result)
    print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
