"""The browser viewer against a live ``gmmgrasp serve`` on the shipped panda table (28,526 voxels).

Headless Chromium (the system's, WebGL through SwiftShader, i.e. on the CPU) driven by playwright-core
(viewer/test/viewer_load.mjs): warm page loads timed to the robot drawn and to the full heat map
drawn, for collision (STL, the page's default) and visual (COLLADA) meshes, and frames drawn per
second while orbiting with every voxel shown. ``--screenshots DIR`` also runs
viewer/test/viewer_check.mjs and keeps its screenshots (the README's picture is its
``viewer-overview.png``). Prints a table, writes bench/results/viewer.json.

    bash scripts/setup_viewer.sh && python bench/viewer.py [--loads 5] [--screenshots docs/images]
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from common import default_json_path, format_table, machine_info, write_json
from service import LocalService

ROOT = Path(__file__).resolve().parents[1]
VIEWER = ROOT / "viewer"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--loads", type=int, default=5, help="timed warm reloads per mesh kind")
    ap.add_argument("--screenshots", type=Path, default=None, help="keep viewer_check.mjs's screenshots here")
    ap.add_argument("--json", type=Path, default=default_json_path("viewer"))
    args = ap.parse_args(argv)
    if shutil.which("node") is None or not (VIEWER / "node_modules" / "playwright-core").is_dir():
        print("needs node and viewer/node_modules: bash scripts/setup_viewer.sh", file=sys.stderr)
        return 2
    env = {**os.environ, "CHROMIUM": os.environ.get("CHROMIUM") or shutil.which("chromium") or "chromium"}
    results: dict[str, object] = {"machine": machine_info(), "loads_per_kind": args.loads}
    with tempfile.TemporaryDirectory() as scratch:
        service = LocalService(ROOT / "tables", Path(scratch) / "service.log")
        try:
            runs = {}
            for meshes in ("collision", "visual"):
                out = subprocess.run(
                    ["node", "test/viewer_load.mjs", service.url, str(args.loads), "panda", meshes],
                    cwd=VIEWER, env=env, capture_output=True, text=True, timeout=900, check=True,
                )  # fmt: skip
                runs[meshes] = json.loads(out.stdout.strip().splitlines()[-1])
            results["runs"] = runs
            if args.screenshots is not None:
                shots = Path(scratch) / "shots"
                subprocess.run(
                    ["node", "test/viewer_check.mjs", service.url, str(shots), "panda"],
                    cwd=VIEWER, env=env, check=True, timeout=900,
                )  # fmt: skip
                args.screenshots.mkdir(parents=True, exist_ok=True)
                for png in sorted(shots.glob("*.png")):
                    shutil.copy(png, args.screenshots / png.name)
                results["screenshots"] = str(args.screenshots)
        finally:
            service.close()
    rows = []
    for meshes, run in results["runs"].items():  # type: ignore[attr-defined]  # the results JSON is untyped
        robot = np.array([x["robotSeconds"] for x in run["loads"]])
        heat = np.array([x["heatSeconds"] for x in run["loads"]])
        run["robot_seconds_median"] = float(np.median(robot))
        run["heat_seconds_median"] = float(np.median(heat))
        rows.append(
            [meshes, len(robot), float(np.median(robot)), float(robot.min()), float(np.median(heat)),
             run["voxelsShown"], run["orbit"]["fps"], len(run["errors"])]
        )  # fmt: skip
    print(f"load average at start: {results['machine']['loadavg_1_5_15']}")  # type: ignore[index]  # the results JSON is untyped
    headers = ["meshes", "loads", "robot p50 [s]", "robot min [s]", "heat map p50 [s]", "voxels"]
    print(format_table([*headers, "orbit [frames/s]", "console errors"], rows))
    write_json(args.json, results)
    print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
