"""The benches' headline figures as PNG, drawn from their JSON under bench/results/ (no measuring here).

    python bench/figures.py [--results bench/results]

Writes ik_times.png (bench/ik.py), plan_times.png (bench/plan.py), paper_table1.png and
paper_first_ik.png (bench/paper.py) next to the JSON they come from; a missing JSON skips its figures.
Prints which files it wrote.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from common import RESULTS_DIR

#: Table 1 columns: the paper's baseline, the paper's sampler, and ours (the shipped table).
TABLE1_METHODS = (
    ("uniform", "uniform TSR"),
    ("paper_mauto", "paper (one GMM, Euler)"),
    ("gmm_shipped", "gmm, shipped table"),
)


def _save(fig: Figure, path: Path) -> Path:
    FigureCanvasAgg(fig)
    fig.savefig(path, dpi=110)
    return path


def _load(results: Path, name: str) -> dict[str, Any] | None:
    path = results / f"{name}.json"
    return json.loads(path.read_text()) if path.is_file() else None


def _machine(data: dict[str, Any]) -> str:
    m = data.get("machine", {})
    load = m.get("loadavg_1_5_15", ["?"])[0]
    return f"{m.get('cpu_count', '?')} cores, load {load} at start, {m.get('time_utc', '')}"


def ik_times(data: dict[str, Any], out: Path) -> Path:
    robots = list(data["robots"])
    p50 = [1e3 * data["robots"][r]["single_p50_ms"] for r in robots]
    p99 = [1e3 * data["robots"][r]["single_p99_ms"] for r in robots]
    fig = Figure(figsize=(7, 4), layout="constrained")
    ax = fig.add_subplot()
    x = np.arange(len(robots))
    ax.bar(x - 0.2, p50, 0.4, label="p50")
    ax.bar(x + 0.2, p99, 0.4, label="p99")
    ax.set_xticks(x, robots)
    ax.set_ylabel("one IK solve, reachable pose [us]")
    ax.set_title(f"IK (bench/ik.py); {_machine(data)}", fontsize=9)
    ax.legend()
    return _save(fig, out)


def plan_times(data: dict[str, Any], out: Path) -> Path:
    rows = [(robot, scene, v) for robot, scenes in data["robots"].items() for scene, v in scenes.items()]
    fig = Figure(figsize=(8, 4.2), layout="constrained")
    ax = fig.add_subplot()
    x = np.arange(len(rows))
    labels = [f"{robot}\n{scene}" for robot, scene, _ in rows]
    for k, (key, name) in enumerate((("gmm", "gmm"), ("uniform", "uniform"))):
        p50 = [(v if key == "gmm" else v.get("uniform", {})).get("plan_ms_p50", np.nan) for _, _, v in rows]
        p95 = [(v if key == "gmm" else v.get("uniform", {})).get("plan_ms_p95", np.nan) for _, _, v in rows]
        ax.bar(x + (k - 0.5) * 0.4, p50, 0.4, label=f"{name} p50")
        ax.scatter(
            x + (k - 0.5) * 0.4, p95, marker="_", s=300, color="black", label="p95" if k == 0 else None
        )
    ax.set_xticks(x, labels)
    ax.set_ylabel("plan time [ms]")
    ax.set_title(f"/plan pipeline per scenario (bench/plan.py); {_machine(data)}", fontsize=9)
    ax.legend()
    return _save(fig, out)


def paper_table1(data: dict[str, Any], out: Path) -> Path:
    robots = list(data["robots"])
    fig = Figure(figsize=(6 * len(robots), 4.4), layout="constrained")
    for i, robot in enumerate(robots):
        details = data["robots"][robot]["details"]
        table = details["table1_ik_successes"]
        positions = list(table)
        ax = fig.add_subplot(1, len(robots), i + 1)
        x = np.arange(len(positions))
        width = 0.8 / len(TABLE1_METHODS)
        for k, (key, name) in enumerate(TABLE1_METHODS):
            ax.bar(x + (k - 1) * width, [table[p].get(key, np.nan) for p in positions], width, label=name)
        ax.set_xticks(x, positions)
        ax.set_ylabel(f"grasps with an IK solution (of {details['grasps_per_method']})")
        ax.set_title(f"{robot}: paper Table 1", fontsize=10)
        ax.legend(fontsize=8)
    fig.suptitle(f"IK success per can position (bench/paper.py); {_machine(data)}", fontsize=9)
    return _save(fig, out)


def paper_first_ik(data: dict[str, Any], out: Path) -> Path:
    robots = list(data["robots"])
    fig = Figure(figsize=(6, 4), layout="constrained")
    ax = fig.add_subplot()
    x = np.arange(len(robots))
    for k, key in enumerate(("uniform", "gmm")):
        ax.bar(
            x + (k - 0.5) * 0.4, [data["robots"][r]["first_ik_ms_p50"][key] for r in robots], 0.4, label=key
        )
    ax.set_xticks(x, robots)
    ax.set_ylabel("time to the first IK solution, p50 [ms]")
    ax.set_title(f"first IK, gmm vs uniform (bench/paper.py)\n{_machine(data)}", fontsize=9)
    ax.legend()
    return _save(fig, out)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--results", type=Path, default=RESULTS_DIR)
    args = ap.parse_args(argv)
    wrote = []
    if (ik := _load(args.results, "ik")) is not None:
        wrote.append(ik_times(ik, args.results / "ik_times.png"))
    if (plan := _load(args.results, "plan")) is not None:
        wrote.append(plan_times(plan, args.results / "plan_times.png"))
    if (paper := _load(args.results, "paper")) is not None:
        wrote.append(paper_table1(paper, args.results / "paper_table1.png"))
        wrote.append(paper_first_ik(paper, args.results / "paper_first_ik.png"))
    for path in wrote:
        print(f"wrote {path}")
    return 0 if wrote else 1


if __name__ == "__main__":
    sys.exit(main())
