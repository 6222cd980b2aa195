"""The report's figures, each from a loaded table (and, for the fresh curves, the robot's IK oracle).

Every function draws one figure and saves it as PNG; none keeps global pyplot state (a ``Figure`` is
made directly, with the Agg canvas), so figures can be drawn from any thread.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from gmmgrasp.tables import ReachabilityTable

FloatArray = npt.NDArray[np.float64]
BoolArray = npt.NDArray[np.bool_]

DPI = 110
#: TCP orientation of the "gripper pointing down" maps: quaternion (x, y, z, w) = (1, 0, 0, 0), so the
#: TCP's z axis (its approach) is the base's -z.
R_DOWN = np.diag([1.0, -1.0, -1.0])


def _save(fig: Figure, path: Path) -> Path:
    FigureCanvasAgg(fig)
    fig.savefig(path, dpi=DPI)
    return path


def _voxel_grid_values(
    table: ReachabilityTable, values: FloatArray, voxels: npt.NDArray[np.int64]
) -> FloatArray:
    """A dense ``(nx, ny, nz)`` array: ``values`` at ``voxels`` (flat indices), NaN elsewhere."""
    dense = np.full(table.grid.size, np.nan)
    dense[voxels] = values
    return dense.reshape(table.grid.shape)


def slice_heights(table: ReachabilityTable, n: int = 6) -> list[int]:
    """``n`` z layers (indices) spread over the layers that hold any reachable voxel."""
    occupied = np.flatnonzero(np.any(table.voxel_slot.reshape(table.grid.shape) >= 0, axis=(0, 1)))
    if occupied.size == 0:
        return []
    picks = np.linspace(occupied[0], occupied[-1], num=min(n, occupied.size))
    return sorted({int(np.rint(p)) for p in picks})


def _layer_panels(
    table: ReachabilityTable, dense: FloatArray, title: str, label: str, path: Path, vmax: float = 1.0
) -> Path:
    layers = slice_heights(table)
    cols = 3
    rows = max(1, -(-len(layers) // cols))
    fig = Figure(figsize=(4.0 * cols, 3.6 * rows), layout="constrained")
    g = table.grid
    extent = (
        g.origin[0],
        g.origin[0] + g.resolution * g.shape[0],
        g.origin[1],
        g.origin[1] + g.resolution * g.shape[1],
    )
    image = None
    for k, iz in enumerate(layers):
        ax = fig.add_subplot(rows, cols, k + 1)
        z = g.origin[2] + (iz + 0.5) * g.resolution
        image = ax.imshow(
            dense[:, :, iz].T, origin="lower", extent=extent, vmin=0.0, vmax=vmax, cmap="viridis"
        )
        ax.set_title(f"z = {z:+.3f} m", fontsize=10)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_aspect("equal")
        ax.plot([0], [0], marker="+", color="red", markersize=8)
    if image is not None:
        fig.colorbar(image, ax=fig.axes, label=label, shrink=0.8)
    fig.suptitle(title)
    return _save(fig, path)


def reachability_slices(table: ReachabilityTable, path: Path) -> Path:
    """r_v of every voxel in horizontal slices (white: not sampled or no reachable pose)."""
    voxels = np.flatnonzero(table.voxel_slot >= 0)
    dense = _voxel_grid_values(table, table.slot_r[table.voxel_slot[voxels]], voxels)
    return _layer_panels(
        table, dense, f"{table.robot_name}: reachable fraction r_v per voxel (base frame)", "r_v", path
    )


def probability_slices(table: ReachabilityTable, path: Path) -> Path:
    """Calibrated P at each voxel centre for a TCP pointing straight down, in the same slices."""
    voxels = np.flatnonzero(table.voxel_slot >= 0)
    T = np.tile(np.eye(4), (voxels.size, 1, 1))
    T[:, :3, :3] = R_DOWN
    T[:, :3, 3] = table.grid.center(voxels)
    dense = _voxel_grid_values(table, table.query(T).probability, voxels)
    return _layer_panels(
        table, dense, f"{table.robot_name}: P(reachable), gripper pointing down, at voxel centres", "P", path
    )


def voxel_samples(table: ReachabilityTable, path: Path) -> Path:
    """IK attempts and reachable samples per voxel, with the build's cap and target."""
    meta_build = table.metadata.get("build")
    build: dict[str, Any] = meta_build if isinstance(meta_build, dict) else {}
    cap = build.get("max_attempts")
    target = build.get("samples")
    sampled = table.voxel_attempts > 0
    attempts = table.voxel_attempts[sampled]
    reachable = table.voxel_reachable[sampled]
    fig = Figure(figsize=(13, 3.8), layout="constrained")
    ax = fig.add_subplot(1, 3, 1)
    ax.hist(attempts, bins=60, color="#3b528b")
    if isinstance(cap, int | float):
        ax.axvline(cap, color="crimson", linestyle="--", label=f"cap {int(cap)}")
        ax.legend()
    ax.set_xlabel("IK attempts in the voxel")
    ax.set_ylabel("voxels")
    ax.set_title(f"{int(sampled.sum())} sampled voxels")
    ax = fig.add_subplot(1, 3, 2)
    ax.hist(reachable, bins=60, color="#21918c")
    if isinstance(target, int | float):
        ax.axvline(target, color="crimson", linestyle="--", label=f"target {int(target)}")
        ax.legend()
    ax.set_xlabel("reachable samples (IK solved)")
    ax.set_ylabel("voxels")
    at_target = int(np.count_nonzero(reachable >= target)) if isinstance(target, int | float) else None
    ax.set_title(f"{at_target} voxels at the target" if at_target is not None else "reachable samples")
    ax = fig.add_subplot(1, 3, 3)
    dense = np.where(table.voxel_attempts > 0, table.voxel_attempts, np.nan).astype(np.float64)
    grid = dense.reshape(table.grid.shape)
    layers = slice_heights(table)
    iz = layers[len(layers) // 2] if layers else 0
    g = table.grid
    extent = (
        g.origin[0],
        g.origin[0] + g.resolution * g.shape[0],
        g.origin[1],
        g.origin[1] + g.resolution * g.shape[1],
    )
    image = ax.imshow(grid[:, :, iz].T, origin="lower", extent=extent, cmap="magma")
    fig.colorbar(image, ax=ax, label="IK attempts")
    ax.set_title(f"attempts at z = {g.origin[2] + (iz + 0.5) * g.resolution:+.3f} m")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal")
    fig.suptitle(f"{table.robot_name}: per-voxel sample counts and caps")
    return _save(fig, path)


@dataclass(frozen=True)
class LabelledSet:
    """Poses scored by the table and labelled by the IK oracle: one evaluation set of the report."""

    name: str
    probability: FloatArray
    label: BoolArray


def precision_recall(probability: FloatArray, label: BoolArray) -> tuple[FloatArray, FloatArray]:
    """Precision and recall of ``probability >= t`` at every distinct score ``t``, highest first."""
    order = np.argsort(-probability, kind="stable")
    y = label[order]
    tp = np.cumsum(y)
    k = np.arange(1, y.size + 1)
    # one point per distinct score: the last index of each run of equal scores
    s = probability[order]
    last = np.r_[np.flatnonzero(np.diff(s) != 0), s.size - 1]
    positives = max(int(y.sum()), 1)
    return tp[last] / k[last], tp[last] / positives


def reliability(probability: FloatArray, label: BoolArray, bins: int = 10) -> list[dict[str, float]]:
    """Mean predicted vs observed frequency in equal-width probability bins (empty bins left out)."""
    edges = np.linspace(0.0, 1.0, bins + 1)
    idx = np.clip(np.digitize(probability, edges) - 1, 0, bins - 1)
    out = []
    for b in range(bins):
        sel = idx == b
        if sel.any():
            out.append(
                {
                    "mean_predicted": float(probability[sel].mean()),
                    "observed": float(label[sel].mean()),
                    "count": float(sel.sum()),
                }
            )
    return out


def accuracy_curves(
    table: ReachabilityTable, sets: list[LabelledSet], path: Path
) -> tuple[Path, dict[str, Any]]:
    """Reliability (the build's report, before and after recalibration, and each fresh set) and
    precision/recall curves of each fresh set. Returns the figure and the numbers drawn."""
    acc = table.accuracy or {}
    fig = Figure(figsize=(12, 4.6), layout="constrained")
    ax = fig.add_subplot(1, 2, 1)
    ax.plot([0, 1], [0, 1], color="grey", linestyle=":", label="perfect calibration")
    numbers: dict[str, Any] = {"sets": {}}

    def bins_of(rows: list[dict[str, Any]]) -> tuple[list[float], list[float]]:
        good = [r for r in rows if r.get("mean_predicted") is not None and r.get("observed") is not None]
        return [float(r["mean_predicted"]) for r in good], [float(r["observed"]) for r in good]

    if isinstance(acc.get("calibration"), list):
        x, y = bins_of(acc["calibration"])
        ax.plot(x, y, marker="o", label=f"build report, {acc.get('n_poses', '?')} uniform poses")
    before = acc.get("bayes_before_recalibration")
    if isinstance(before, dict) and isinstance(before.get("calibration"), list):
        x, y = bins_of(before["calibration"])
        ax.plot(x, y, marker=".", linestyle="--", label="build report, before recalibration")
    for s in sets:
        rel = reliability(s.probability, s.label)
        x, y = bins_of(rel)
        ax.plot(x, y, marker="s", label=f"{s.name} ({s.label.size} poses, fresh)")
    ax.set_xlabel("predicted P(reachable)")
    ax.set_ylabel("observed reachable fraction (IK oracle)")
    ax.set_title("reliability")
    ax.legend(fontsize=8)
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax = fig.add_subplot(1, 2, 2)
    for s in sets:
        precision, recall = precision_recall(s.probability, s.label)
        ax.plot(recall, precision, label=f"{s.name} (base rate {s.label.mean():.2f})")
        i90 = int(np.searchsorted(recall, 0.9))
        p90 = float(precision[min(i90, precision.size - 1)]) if precision.size else float("nan")
        numbers["sets"][s.name] = {
            "poses": int(s.label.size),
            "reachable": int(s.label.sum()),
            "precision_at_recall_90": p90,
        }
        ax.plot([0.9], [p90], marker="o", color=ax.lines[-1].get_color())
    if isinstance(acc.get("precision_at_recall_90"), float):
        ax.plot(
            [0.9], [acc["precision_at_recall_90"]], marker="*", markersize=12, color="black", linestyle="",
            label=f"build report at recall 0.9: {acc['precision_at_recall_90']:.3f}",
        )  # fmt: skip
    ax.set_xlabel("recall")
    ax.set_ylabel("precision")
    ax.set_title("precision / recall of P >= t")
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1.02)
    ax.legend(fontsize=8, loc="lower left")
    fig.suptitle(f"{table.robot_name}: accuracy against the IK oracle")
    return _save(fig, path), numbers


def grasps_figure(
    name: str,
    positions: dict[str, FloatArray],
    grasps: dict[str, tuple[FloatArray, FloatArray]],
    path: Path,
    approach: float = 0.04,
) -> Path:
    """Grasps of the can at each position: TCP points coloured by P, a stroke back along each TCP's
    approach axis; top view (x, y) and side view (x, z)."""
    fig = Figure(figsize=(12, 5.2), layout="constrained")
    views = ((0, 1, "top view", "y [m]"), (0, 2, "side view", "z [m]"))
    scatter = None
    for k, (a, b, title, ylabel) in enumerate(views):
        ax = fig.add_subplot(1, 2, k + 1)
        for label, p in positions.items():
            T, prob = grasps[label]
            tip = T[:, :3, 3]
            back = tip - approach * T[:, :3, 2]
            for t, bk, pr in zip(tip, back, prob, strict=True):
                ax.plot([bk[a], t[a]], [bk[b], t[b]], color=_viridis(pr), linewidth=0.8)
            scatter = ax.scatter(tip[:, a], tip[:, b], c=prob, cmap="viridis", vmin=0, vmax=1, s=10)
            ax.annotate(label, (p[a], p[b]), textcoords="offset points", xytext=(6, 6), fontsize=9)
            ax.plot([p[a]], [p[b]], marker="o", color="#e07b39", markersize=7)
        ax.plot([0], [0], marker="+", color="red", markersize=10)
        ax.set_title(title)
        ax.set_xlabel("x [m]")
        ax.set_ylabel(ylabel)
        ax.set_aspect("equal", adjustable="datalim")
    if scatter is not None:
        fig.colorbar(scatter, ax=fig.axes, label="P(reachable) of the grasp", shrink=0.85)
    fig.suptitle(f"{name}: gmm grasps of the paper's can (r 0.033 m, h 0.115 m); base at +")
    return _save(fig, path)


def _viridis(p: float) -> tuple[float, float, float, float]:
    from matplotlib import colormaps

    rgba = colormaps["viridis"](float(np.clip(p, 0.0, 1.0)))
    return (float(rgba[0]), float(rgba[1]), float(rgba[2]), float(rgba[3]))
