"""``gmmgrasp topup-table``: re-sample a built table's grasp-region voxels with stronger options.

A full rebuild of a 0.05 m table takes 30-65 min here; where grasps happen the models need more
samples than the rest of the workspace. A top-up re-runs only the selected voxels (the voxels meeting
the robot's grasp region, ``tables.regions``, grown by ``dilation`` voxels, since a query interpolates
between neighbouring voxel centres) with ``overrides`` of the build options (e.g. more unreachable
orientations for the complement model of mostly reachable voxels), splices them into the table's
arrays in voxel order, then refits the calibration and re-measures every report
(``recalibrate_table``). Each re-run voxel draws from the build's stream of that voxel
(``SeedSequence(seed, (0, v))``), so a top-up is deterministic for (table, overrides, selection), and
chunks are checkpointed and resumed like a build's. The table's metadata keeps the base ``build`` and
adds ``topups`` (which voxels, which overrides, the cost); the manifest repeats it.
"""

from __future__ import annotations

import datetime as dt
import hashlib
import json
import shlex
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from gmmgrasp.errors import InvalidInputError
from gmmgrasp.jobs.build import (
    CHUNK_KEYS,
    BuildError,
    BuildPlan,
    CheckpointStore,
    _assemble,
    _atomic_write_text,
    _resume,
    _run_chunks,
    code_version,
    plan_build,
)
from gmmgrasp.jobs.options import BuildOptions, RunOptions
from gmmgrasp.kinematics import kinematics_for
from gmmgrasp.robots import Robot, load_robot
from gmmgrasp.tables.format import read_table_file, write_table_file
from gmmgrasp.tables.postmodel import POST_ARRAYS
from gmmgrasp.tables.regions import GraspRegion, grasp_region, in_region
from gmmgrasp.tables.table import load_table

IntArray = npt.NDArray[np.int64]

#: Build options a top-up may change: how many samples a voxel collects, never the grid, the seed,
#: the IK labels' solver or the model family (the other voxels must stay comparable).
TOPUP_FIELDS = frozenset(
    {"samples", "max_attempts", "complement_samples", "complement_max_attempts", "complement_threshold"}
)


def region_voxels(
    plan: BuildPlan, region: GraspRegion, dilation: int = 1, n_probe: int = 400_000
) -> IntArray:
    """The candidate voxels (flat indices) that meet ``region``'s volume, grown by ``dilation`` voxels.

    A voxel meets the region when one of ``n_probe`` points of a regular lattice over the region's
    bounding box (spacing a quarter voxel) lies inside both; deterministic. A voxel met only by a sliver
    thinner than the lattice is missed, and picked up by the dilation."""
    z0, z1 = region.z_range
    _, hi = region.radial_range(np.array([z0, z1]))
    rmax = float(hi.max())
    step = plan.grid.resolution / 4.0
    xs = region.center[0] + np.arange(0.0, rmax + step, step)
    ys = region.center[1] + np.arange(-rmax, rmax + step, step)
    zs = np.arange(z0, z1 + step, step)
    if xs.size * ys.size * zs.size > 50 * n_probe:
        raise InvalidInputError("the grasp region is too large for the lattice probe")
    P = np.stack(np.meshgrid(xs, ys, zs, indexing="ij"), axis=-1).reshape(-1, 3)
    P = P[in_region(region, P)]
    v = plan.grid.index_of(P)
    hit = np.zeros(plan.grid.size, dtype=bool)
    hit[v[v >= 0]] = True
    if dilation > 0:
        from scipy.ndimage import binary_dilation

        size = 2 * dilation + 1
        hit = binary_dilation(hit.reshape(plan.grid.shape), np.ones((size, size, size), bool)).reshape(-1)
    return np.flatnonzero(hit & plan.candidate).astype(np.int64)


def table_as_chunk(arrays: dict[str, Any], plan: BuildPlan, options: BuildOptions) -> dict[str, Any]:
    """The table's per-voxel results for every candidate voxel, as one chunk result (``CHUNK_KEYS``)."""
    vox = np.flatnonzero(plan.candidate).astype(np.int64)
    n = vox.size
    M = options.gmm.max_components
    slot = np.asarray(arrays["voxel_slot"], dtype=np.int64)[vox]
    has = slot >= 0
    s = slot[has]
    out: dict[str, Any] = {
        "voxels": vox,
        "attempts": np.asarray(arrays["voxel_attempts"], dtype=np.int64)[vox],
        "reachable": np.asarray(arrays["voxel_reachable"], dtype=np.int64)[vox],
        "ref_quat": np.tile(np.array([0.0, 0.0, 0.0, 1.0], np.float32), (n, 1)),
    }
    out["ref_quat"][has] = arrays["slot_ref_quat"][s]
    for p, sp in (("", "slot_"), ("c_", "slot_c_")):
        m_tab = int(np.asarray(arrays[p + "weights"]).shape[1])
        if m_tab > M:
            raise BuildError(f"the table holds {m_tab} components, its options allow {M}")
        D = int(np.asarray(arrays[p + "means"]).shape[2])
        nc = np.full(n, -1, np.int8)
        nc[has] = arrays[sp + "n_components"][s]
        w = np.zeros((n, M), np.float32)
        mu = np.zeros((n, M, D), np.float32)
        ch = np.zeros((n, M, D, D), np.float32)
        lz = np.zeros(n, np.float32)
        w[has, :m_tab] = arrays[p + "weights"][s]
        mu[has, :m_tab] = arrays[p + "means"][s]
        ch[has, :m_tab] = arrays[p + "chol"][s]
        lz[has] = arrays[sp + "log_z"][s]
        out |= {p + "n_components": nc, p + "weights": w, p + "means": mu, p + "chol": ch, p + "log_z": lz}
    return out


def splice(base: dict[str, Any], new: list[dict[str, Any]]) -> dict[str, Any]:
    """``base`` (``table_as_chunk``) with the rows of the voxels in ``new`` replaced by theirs."""
    out = {k: np.array(base[k], copy=True) for k in CHUNK_KEYS}
    row = {int(v): i for i, v in enumerate(out["voxels"])}
    for chunk in new:
        idx = np.array([row[int(v)] for v in chunk["voxels"]], dtype=np.int64)
        for k in CHUNK_KEYS:
            if k != "voxels":
                out[k][idx] = chunk[k]
    return out


def topup_table(
    src: Path,
    out: Path,
    overrides: dict[str, Any],
    *,
    dilation: int = 1,
    run: RunOptions | None = None,
    checkpoint_dir: Path | None = None,
    command: str | None = None,
    recalibrate: bool = True,
    uniform_poses: int = 10_000,
    region_poses_per_kind: int = 5000,
    post_model_poses: int | None = None,
) -> dict[str, Any]:
    """Re-sample ``src``'s grasp-region voxels with ``overrides``, write the table to ``out`` (refit and
    re-measured unless ``recalibrate`` is False, with ``recalibrate-table``'s pose counts, as the shipped
    tables were); returns the top-up record (metadata ``topups[-1]``)."""
    bad = set(overrides) - TOPUP_FIELDS
    if bad:
        raise InvalidInputError(f"a top-up cannot change {', '.join(sorted(bad))}; it may change "
                                f"{', '.join(sorted(TOPUP_FIELDS))}")  # fmt: skip
    if Path(out).resolve() == Path(src).resolve():
        raise InvalidInputError(f"{out}: a top-up writes a new table; give another --out than its source")
    run = run or RunOptions()
    started = time.perf_counter()
    cmd = command or shlex.join(sys.argv)
    arrays, metadata = read_table_file(src)
    robot: Robot = load_robot(metadata["robot_name"])
    load_table(src, robot)  # every check first
    base, plan = _base_plan(src, arrays, metadata, robot)
    options = base.model_copy(update=overrides)
    BuildOptions.model_validate(options.model_dump())  # the overrides pass the fields' checks
    voxels = region_voxels(plan, grasp_region(robot), dilation)
    chunks = [voxels[i : i + base.chunk_size] for i in range(0, voxels.size, base.chunk_size)]
    sub = BuildPlan(plan.grid, plan.center, plan.radius, plan.sampled, plan.candidate, chunks)
    selection = hashlib.sha256(voxels.tobytes()).hexdigest()
    key = hashlib.sha256(
        (options.content_hash(robot.model_hash) + selection + str(metadata["arrays_sha256"])).encode()
    ).hexdigest()
    store = CheckpointStore(checkpoint_dir or out.with_name(out.name + ".topup"), key, len(chunks), run.fresh)
    results, tasks = _resume(sub, store, options.model_dump_json(), robot.model_hash)
    print(f"topup-table {robot.name}: {voxels.size} grasp-region voxels (dilation {dilation}), "
          f"{len(chunks)} chunks ({len(results)} checkpointed)", file=sys.stderr, flush=True)  # fmt: skip
    t_run = time.perf_counter()

    def on_result(task: Any, result: dict[str, Any]) -> None:
        store.save(task.index, result)
        results[task.index] = result

    _run_chunks(tasks, run, on_result)
    new = [results[i] for i in range(len(chunks))]
    cat = splice(table_as_chunk(arrays, plan, base), new)
    new_arrays, _ = _assemble(plan, [], base, cat)
    kept = ("calib_x", "calib_y", *POST_ARRAYS)  # the source's maps and post-model, until refitted
    new_arrays.update({k: v for k, v in arrays.items() if k in kept})
    record = {
        "selection": f"candidate voxels meeting the grasp region, dilated by {dilation}",
        "voxels": int(voxels.size),
        "voxels_sha256": selection,
        "overrides": dict(overrides),
        **_cost(new, int(np.asarray(arrays["voxel_attempts"], np.int64)[voxels].sum())),
        "wall_seconds": time.perf_counter() - t_run,
        "workers": run.workers,
        "command": cmd,
        "code_version": code_version(),
        "utc": dt.datetime.now(dt.UTC).isoformat(timespec="seconds"),
    }
    meta = dict(metadata)
    meta["topups"] = [*metadata.get("topups", []), record]
    meta["stats"] = {**metadata.get("stats", {}), "voxels_topped_up": int(voxels.size)}
    write_table_file(out, new_arrays, meta)
    load_table(out, robot)
    _copy_manifest(src, out, record)
    if recalibrate:
        from gmmgrasp.jobs.recalibrate import recalibrate_table

        recalibrate_table(out, uniform_poses=uniform_poses, region_poses_per_kind=region_poses_per_kind,
                          post_model_poses=post_model_poses, command=cmd)  # fmt: skip
    record["total_seconds"] = time.perf_counter() - started
    return record


def _base_plan(
    src: Path, arrays: dict[str, Any], metadata: dict[str, Any], robot: Robot
) -> tuple[BuildOptions, BuildPlan]:
    """The table's build options and build plan; refuses a table whose grid the plan does not give."""
    build = dict(metadata["build"])
    build.pop("content_hash", None)
    base = BuildOptions.model_validate(build)
    plan = plan_build(robot, kinematics_for(robot), base)
    if list(plan.grid.shape) != [int(s) for s in arrays["grid_shape"]] or not np.allclose(
        plan.grid.origin, np.asarray(arrays["grid_origin"], np.float64), atol=1e-5
    ):
        raise BuildError(f"{src}: its grid is not the one its build options plan")
    return base, plan


def _cost(chunks: list[dict[str, Any]], attempts_before: int) -> dict[str, Any]:
    """The re-run chunks' IK and fit CPU time and IK attempts (and the table's attempts there before)."""
    return {
        "ik_cpu_seconds": float(sum(float(c.get("ik_seconds", 0.0)) for c in chunks)),
        "fit_cpu_seconds": float(sum(float(c.get("fit_seconds", 0.0)) for c in chunks)),
        "ik_attempts": int(sum(int(np.sum(c["attempts"])) for c in chunks)),
        "ik_attempts_before": attempts_before,
    }


def _copy_manifest(src: Path, out: Path, record: dict[str, Any]) -> None:
    """``out``'s manifest: ``src``'s, with the top-up appended (``recalibrate_table`` then updates it)."""
    src_manifest = src.with_name(src.stem + ".manifest.json")
    manifest: dict[str, Any] = json.loads(src_manifest.read_text()) if src_manifest.is_file() else {}
    manifest["table"] = out.name
    manifest["topups"] = [*manifest.get("topups", []), record]
    _atomic_write_text(
        out.with_name(out.stem + ".manifest.json"), json.dumps(manifest, indent=2, sort_keys=True) + "\n"
    )
