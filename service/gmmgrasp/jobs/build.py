"""The table-build job: plan voxels, run chunks on a backend with checkpoints, assemble, report, save.

Flow: grid over the arm's reach ball (∩ region) -> FK pre-pass drops voxels no random configuration
comes near -> chunks of ``chunk_size`` voxels -> each finished chunk is checkpointed atomically
under ``checkpoint_dir`` -> assembly in voxel order -> accuracy report on fresh poses against the
IK oracle -> atomic write -> reload with every check -> the report's figures (``<out stem>.report/``,
when asked; a report that cannot be drawn is a warning, never a failed build). A rerun with the same
options skips every checkpointed chunk, so a build killed at any point resumes and yields the same arrays.
"""

from __future__ import annotations

import datetime as dt
import json
import math
import os
import platform
import shlex
import shutil
import subprocess
import sys
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt
import pinocchio as pin

import gmmgrasp
from gmmgrasp.errors import GmmGraspError, InvalidInputError
from gmmgrasp.jobs.chunk import ACCURACY_STREAM, PREPASS_STREAM, ChunkTask, run_chunk
from gmmgrasp.jobs.options import BuildOptions, ReportOptions, RunOptions
from gmmgrasp.kinematics import ArmKinematics, kinematics_for
from gmmgrasp.reachability.sampling import random_poses_in_boxes
from gmmgrasp.robots import Robot, load_robot
from gmmgrasp.tables.accuracy import accuracy_report, group_report
from gmmgrasp.tables.calibration import calibrate_table_arrays, fit_table_post_model
from gmmgrasp.tables.evaluate import REPORT_SEED_OFFSET, region_report
from gmmgrasp.tables.format import POST_MODEL_FORMAT, SLOT_EMPTY, SLOT_NOT_SAMPLED, write_table_file
from gmmgrasp.tables.grid import VoxelGrid
from gmmgrasp.tables.table import ReachabilityTable, load_table

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]
BoolArray = npt.NDArray[np.bool_]

CHUNK_KEYS = (
    "voxels",
    "attempts",
    "reachable",
    "ref_quat",
    *(p + k for p in ("", "c_") for k in ("n_components", "weights", "means", "chol", "log_z")),
)


class BuildError(GmmGraspError):
    """A table build that cannot proceed (bad checkpoints, a failed backend)."""

    code = "build-error"


def reach_center(robot: Robot) -> FloatArray:
    """Origin of the first arm joint in the base frame, [m]: the centre of ``robot.reach_radius()``."""
    data = robot.model.createData()
    pin.framesForwardKinematics(robot.model, data, pin.neutral(robot.model))
    T_base_joint1 = np.linalg.inv(robot.T_world_base) @ np.array(data.oMi[1].homogeneous)
    return np.asarray(T_base_joint1[:3, 3], dtype=np.float64)


@dataclass(frozen=True)
class BuildPlan:
    """Which voxels a build samples and how they are chunked."""

    grid: VoxelGrid
    center: FloatArray
    radius: float
    sampled: BoolArray  # (V,) voxels meeting the reach ball ∩ region
    candidate: BoolArray  # (V,) sampled voxels that survive the FK pre-pass (these get IK)
    chunks: list[IntArray]


def plan_build(robot: Robot, kin: ArmKinematics, options: BuildOptions) -> BuildPlan:
    """The grid, the voxels to sample and the chunks (deterministic for the options)."""
    center = reach_center(robot)
    radius = float(robot.reach_radius())
    grid = VoxelGrid.around_ball(center, radius, options.resolution, options.region)
    sampled = grid.voxels_meeting_ball(center, radius, options.region)
    candidate = sampled.copy()
    if options.fk_prepass_samples > 0:
        # Voxels no random configuration's TCP comes near (after dilation) are recorded as empty
        # without IK: they lie beyond the arm's real reach, well inside the conservative ball.
        rng = np.random.default_rng(np.random.SeedSequence(options.seed, spawn_key=(PREPASS_STREAM,)))
        hit = np.zeros(grid.shape, dtype=bool)
        left = options.fk_prepass_samples
        while left > 0:
            n = min(left, 100_000)
            left -= n
            p = kin.fk_batch(robot.random_configurations(n, rng))[:, :3, 3]
            v = grid.index_of(p)
            hit.reshape(-1)[v[v >= 0]] = True
        if options.fk_prepass_dilation > 0:
            from scipy.ndimage import binary_dilation

            size = 2 * options.fk_prepass_dilation + 1
            hit = binary_dilation(hit, structure=np.ones((size, size, size), dtype=bool))
        candidate &= hit.reshape(-1)
    voxels = np.flatnonzero(candidate).astype(np.int64)
    chunks = [voxels[i : i + options.chunk_size] for i in range(0, voxels.size, options.chunk_size)]
    return BuildPlan(grid, center, radius, sampled, candidate, chunks)


class CheckpointStore:
    """Finished chunks as ``chunk_<index>.npz`` next to a ``build.json`` naming the options hash."""

    def __init__(self, directory: Path, content_hash: str, n_chunks: int, fresh: bool = False) -> None:
        self.directory = directory
        self.content_hash = content_hash
        directory.mkdir(parents=True, exist_ok=True)
        info_path = directory / "build.json"
        if info_path.exists() and not fresh:
            try:
                info = json.loads(info_path.read_text())
            except json.JSONDecodeError:
                info = {}
            if info.get("content_hash") != content_hash:
                raise BuildError(
                    f"{directory}: checkpoints belong to another build (options or robot model differ); "
                    "pass --fresh to discard them or choose another --checkpoint-dir"
                )
        else:
            for old in directory.glob("chunk_*.npz"):
                old.unlink()
        _atomic_write_text(info_path, json.dumps({"content_hash": content_hash, "n_chunks": n_chunks}))

    def path(self, index: int) -> Path:
        return self.directory / f"chunk_{index:06d}.npz"

    def record_run(self, started_utc: dt.datetime, wall_seconds: float, chunks: int, command: str) -> None:
        """Note this run's progress (rewritten after every chunk, so a killed run is still counted)."""
        path = self.directory / "runs.json"
        try:
            runs = json.loads(path.read_text()) if path.exists() else {}
        except json.JSONDecodeError:
            runs = {}
        runs[started_utc.isoformat(timespec="seconds")] = {
            "wall_seconds": wall_seconds,
            "chunks_computed": chunks,
            "command": command,
            "last_update_utc": dt.datetime.now(dt.UTC).isoformat(timespec="seconds"),
        }
        _atomic_write_text(path, json.dumps(runs, indent=1, sort_keys=True))

    def runs(self) -> dict[str, Any]:
        """Every run of this build so far (see ``record_run``)."""
        path = self.directory / "runs.json"
        try:
            return dict(json.loads(path.read_text())) if path.exists() else {}
        except json.JSONDecodeError:
            return {}

    def load(self, index: int, voxels: IntArray) -> dict[str, Any] | None:
        """The checkpoint of chunk ``index`` if present and valid for ``voxels``, else None."""
        p = self.path(index)
        if not p.exists():
            return None
        try:
            with np.load(p, allow_pickle=False) as npz:
                data = {k: npz[k] for k in npz.files}
        except Exception:  # a damaged checkpoint is recomputed, never trusted
            return None
        if str(data.get("content_hash")) != self.content_hash or any(k not in data for k in CHUNK_KEYS):
            return None
        if not np.array_equal(data["voxels"], voxels):
            return None
        return data

    def save(self, index: int, result: dict[str, Any]) -> None:
        p = self.path(index)
        tmp = p.with_name(f".{p.name}.{os.getpid()}.tmp")
        with open(tmp, "wb") as f:
            payload = {k: np.asarray(v) for k, v in result.items()}
            payload["content_hash"] = np.array(self.content_hash)
            np.savez(f, **payload)  # type: ignore[arg-type]  # numpy's stub types **kwds as allow_pickle
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, p)


def _atomic_write_text(path: Path, text: str) -> None:
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


# ---------------------------------------------------------------------------------- backends
ResultHandler = Callable[[ChunkTask, dict[str, Any]], None]


def _pool_init() -> None:
    from gmmgrasp.jobs.chunk import limit_threads

    limit_threads()


def run_local(tasks: list[ChunkTask], workers: int, on_result: ResultHandler) -> None:
    """Run chunks in-process (``workers == 1``) or on a local process pool."""
    if workers <= 1 or len(tasks) <= 1:
        for task in tasks:
            on_result(task, run_chunk(task))
        return
    import multiprocessing as mp
    from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait

    # spawn: no inherited threads or numba state; each worker imports and caches the robot once
    ctx = mp.get_context("spawn")
    with ProcessPoolExecutor(max_workers=workers, mp_context=ctx, initializer=_pool_init) as pool:
        pending: dict[Future[dict[str, Any]], ChunkTask] = {}
        queue = iter(tasks)
        # bounded in-flight work: results are checkpointed as they arrive, memory stays flat
        for task in _take(queue, 4 * workers):
            pending[pool.submit(run_chunk, task)] = task
        while pending:
            done, _ = wait(pending, return_when=FIRST_COMPLETED)
            for fut in done:
                task = pending.pop(fut)
                on_result(task, fut.result())
                for nxt in _take(queue, 1):
                    pending[pool.submit(run_chunk, nxt)] = nxt


def _take(it: Iterable[ChunkTask], n: int) -> list[ChunkTask]:
    out = []
    for x in it:
        out.append(x)
        if len(out) >= n:
            break
    return out


def run_ray(tasks: list[ChunkTask], address: str, workers: int, on_result: ResultHandler) -> None:
    """Run chunks as Ray tasks (one CPU each) on the cluster at ``address`` ('local' starts one)."""
    try:
        import ray
    except ImportError as exc:
        raise BuildError("the Ray backend needs the 'ray' extra: pip install 'gmmgrasp[ray]'") from exc
    if address == "local":
        ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False)
    else:
        ray.init(address=address, log_to_driver=False)
    try:
        remote_chunk = ray.remote(num_cpus=1, max_retries=3)(run_chunk)
        by_ref = {remote_chunk.remote(task): task for task in tasks}
        while by_ref:
            ready, _ = ray.wait(list(by_ref), num_returns=1)
            for ref in ready:
                task = by_ref.pop(ref)
                on_result(task, ray.get(ref))
    finally:
        ray.shutdown()


# ---------------------------------------------------------------------------------- the job
@dataclass
class BuildSummary:
    """What a build did (also written to the manifest)."""

    out: Path
    chunks_total: int = 0
    chunks_resumed: int = 0
    chunks_computed: int = 0
    wall_seconds: float = 0.0
    metadata: dict[str, Any] = field(default_factory=dict)
    report: Path | None = None  # the report's index.html, when one was drawn


def code_version() -> str:
    """Package version plus the git commit of the source tree, when there is one."""
    here = Path(__file__).resolve().parent
    try:
        commit = subprocess.run(
            ["git", "-C", str(here), "rev-parse", "--short", "HEAD"],
            capture_output=True,
            text=True,
            timeout=5,
        ).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        commit = ""
    return f"{gmmgrasp.__version__}+{commit}" if commit else gmmgrasp.__version__


def machine_info() -> dict[str, Any]:
    """Where the build ran (for the manifest)."""
    cpu = platform.processor()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {
        "hostname": platform.node(),
        "platform": platform.platform(),
        "python": platform.python_version(),
        "cpu": cpu,
        "cpu_count": os.cpu_count(),
        "load_average_at_end": list(os.getloadavg()),
    }


def build_table(
    options: BuildOptions,
    out: Path,
    run: RunOptions | None = None,
    checkpoint_dir: Path | None = None,
    command: str | None = None,
    report: ReportOptions | None = None,
) -> BuildSummary:
    """Build (or resume) the table ``out`` for ``options``; returns the summary.

    Checkpoints default to ``<out>.chunks/``; a manifest ``<out stem>.manifest.json`` is written next
    to ``out``. With ``report``, the table's report (``gmmgrasp report``) is drawn into
    ``<out stem>.report/`` and the manifest links it; a report that fails is a warning on stderr.
    """
    run = run or RunOptions()
    started = time.perf_counter()
    started_utc = dt.datetime.now(dt.UTC)
    robot = load_robot(options.robot)
    kin = kinematics_for(robot)
    plan = plan_build(robot, kin, options)
    content_hash = options.content_hash(robot.model_hash)
    ckpt_dir = checkpoint_dir or out.with_name(out.name + ".chunks")
    store = CheckpointStore(ckpt_dir, content_hash, len(plan.chunks), fresh=run.fresh)
    options_json = options.model_dump_json()
    cmd = command or shlex.join(sys.argv)

    results, tasks = _resume(plan, store, options_json, robot.model_hash)
    summary = BuildSummary(out=out, chunks_total=len(plan.chunks), chunks_resumed=len(results))
    print(
        f"build-table {robot.name}: {plan.grid.size} grid voxels, {int(plan.sampled.sum())} in reach, "
        f"{int(plan.candidate.sum())} after the FK pre-pass, {len(plan.chunks)} chunks "
        f"({summary.chunks_resumed} already checkpointed in {ckpt_dir})",
        file=sys.stderr,
        flush=True,
    )

    def on_result(task: ChunkTask, result: dict[str, Any]) -> None:
        store.save(task.index, result)
        results[task.index] = result
        summary.chunks_computed += 1
        store.record_run(started_utc, time.perf_counter() - started, summary.chunks_computed, cmd)

    _run_chunks(tasks, run, on_result)
    arrays, stats = assemble(plan, [results[i] for i in range(len(plan.chunks))], options)
    metadata = _table_metadata(robot.name, robot.model_hash, plan, options, content_hash, started_utc, stats)
    bayes = ReachabilityTable(arrays, metadata, None)
    table = bayes
    if options.recalibration_poses + options.recalibration_region_poses > 0:
        table = _calibrated(robot, kin, arrays, metadata, options)
    if options.accuracy_poses > 0:
        metadata["accuracy"] = measure_accuracy(table, plan, kin, options, uncalibrated=bayes)
        metadata["accuracy"]["regions"] = region_report(
            robot, table, kin, options.oracle_ik, n_uniform=options.accuracy_poses,
            n_region_per_kind=options.accuracy_poses // 2, n_fk_per_kind=options.accuracy_poses // 5,
            seed=options.seed + REPORT_SEED_OFFSET,
        )  # fmt: skip
    summary.wall_seconds = time.perf_counter() - started
    stats["wall_seconds"] = summary.wall_seconds
    store.record_run(started_utc, summary.wall_seconds, summary.chunks_computed, cmd)
    runs = store.runs()
    stats["wall_seconds_all_runs"] = float(sum(r["wall_seconds"] for r in runs.values()))
    stats["runs"] = len(runs)
    write_table_file(out, arrays, metadata)
    loaded = load_table(out, robot)  # the written file must pass every check
    summary.metadata = loaded.metadata
    if report is not None:
        summary.report = draw_report(robot, loaded, out, report)
    _write_manifest(out, summary, cmd, started_utc, run, runs)
    return summary


def _resume(
    plan: BuildPlan, store: CheckpointStore, options_json: str, model_hash: str
) -> tuple[dict[int, dict[str, Any]], list[ChunkTask]]:
    """The chunks already checkpointed (index -> result) and the tasks of the others."""
    results: dict[int, dict[str, Any]] = {}
    tasks: list[ChunkTask] = []
    for i, voxels in enumerate(plan.chunks):
        done = store.load(i, voxels)
        if done is not None:
            results[i] = done
        else:
            corners = plan.grid.lower_corner(voxels)
            tasks.append(ChunkTask(i, voxels, corners, plan.grid.resolution, options_json, model_hash))
    return results, tasks


def _run_chunks(tasks: list[ChunkTask], run: RunOptions, on_result: ResultHandler) -> None:
    """Run ``tasks`` on Ray or the local pool, ``on_result`` after each, with a progress bar."""
    if not tasks:
        return
    bar = None
    if run.progress:
        from tqdm import tqdm

        total = int(sum(t.voxels.size for t in tasks))
        bar = tqdm(total=total, unit="voxel", smoothing=0.05, dynamic_ncols=True, file=sys.stderr)
    attempts_done = 0
    t_run = time.perf_counter()

    def done(task: ChunkTask, result: dict[str, Any]) -> None:
        nonlocal attempts_done
        on_result(task, result)
        attempts_done += int(np.sum(result["attempts"]))
        if bar is not None:
            rate = attempts_done / max(time.perf_counter() - t_run, 1e-9)
            bar.set_postfix_str(f"{rate:,.0f} IK/s", refresh=False)
            bar.update(int(task.voxels.size))

    try:
        if run.ray_address:
            run_ray(tasks, run.ray_address, run.workers, done)
        else:
            run_local(tasks, run.workers, done)
    finally:
        if bar is not None:
            bar.close()


def _table_metadata(
    robot_name: str,
    model_hash: str,
    plan: BuildPlan,
    options: BuildOptions,
    content_hash: str,
    started_utc: dt.datetime,
    stats: dict[str, Any],
) -> dict[str, Any]:
    """The table file's metadata (accuracy and recalibration are added once measured)."""
    return {
        "format_version": 2,  # 3 once a post-model is fitted (build_table)
        "robot_name": robot_name,
        "model_hash": model_hash,
        "representation": options.representation,
        "resolution": plan.grid.resolution,
        "grid": {
            "origin": plan.grid.origin.tolist(),
            "shape": list(plan.grid.shape),
            "reach_center": plan.center.tolist(),
            "reach_radius": plan.radius,
        },
        "build": {**options.model_dump(mode="json"), "content_hash": content_hash},
        "code_version": code_version(),
        "created_utc": started_utc.isoformat(timespec="seconds"),
        "stats": stats,
    }


def draw_report(robot: Robot, table: ReachabilityTable, out: Path, options: ReportOptions) -> Path | None:
    """The report of the table just written to ``out``, in ``<out stem>.report/``; its index.html, or
    None (with a warning on stderr) when it could not be drawn."""
    folder = out.with_name(out.stem + ".report")
    # an earlier build's report describes another table: never leave it next to this one
    shutil.rmtree(folder, ignore_errors=True)
    t0 = time.perf_counter()
    try:
        from gmmgrasp.report import write_table_report  # needs matplotlib (the report extra)

        drawn = write_table_report(
            robot,
            table,
            out,
            folder,
            poses=options.poses,
            grasps_per_position=options.grasps_per_position,
            seed=options.seed,
        )
    except Exception as exc:  # any: the table is built and checked, a figure must not fail it
        shutil.rmtree(folder, ignore_errors=True)
        print(
            f"warning: build-table: the table is built but its report was not drawn "
            f"({type(exc).__name__}: {exc})",
            file=sys.stderr,
            flush=True,
        )
        return None
    print(
        f"build-table {robot.name}: report {drawn.index} ({time.perf_counter() - t0:.1f} s)",
        file=sys.stderr,
        flush=True,
    )
    return drawn.index


def assemble(
    plan: BuildPlan, chunks: list[dict[str, Any]], options: BuildOptions
) -> tuple[dict[str, Any], dict[str, Any]]:
    """Table arrays (``format.ARRAY_SPEC``) and build statistics from the chunk results, in voxel order."""
    return _assemble(plan, chunks, options, _concatenated(chunks, options))


def _concatenated(chunks: list[dict[str, Any]], options: BuildOptions) -> dict[str, Any]:
    """Every chunk's per-voxel results concatenated (typed empty arrays when no chunk has any)."""
    D = 4 if options.representation == "quaternion" else 3
    M_opt = options.gmm.max_components
    empty: dict[str, Any] = {
        "voxels": np.zeros(0, np.int64),
        "attempts": np.zeros(0, np.int64),
        "reachable": np.zeros(0, np.int64),
        "ref_quat": np.zeros((0, 4), np.float32),
    }
    for p in ("", "c_"):
        empty[p + "n_components"] = np.zeros(0, np.int8)
        empty[p + "weights"] = np.zeros((0, M_opt), np.float32)
        empty[p + "means"] = np.zeros((0, M_opt, D), np.float32)
        empty[p + "chol"] = np.zeros((0, M_opt, D, D), np.float32)
        empty[p + "log_z"] = np.zeros(0, np.float32)
    return {k: np.concatenate([empty[k]] + [np.asarray(c[k]) for c in chunks]) for k in CHUNK_KEYS}


def _assemble(
    plan: BuildPlan, chunks: list[dict[str, Any]], options: BuildOptions, cat: dict[str, Any]
) -> tuple[dict[str, Any], dict[str, Any]]:
    V = plan.grid.size
    voxel_slot = np.full(V, SLOT_NOT_SAMPLED, dtype=np.int32)
    voxel_slot[plan.sampled] = SLOT_EMPTY
    voxel_attempts = np.zeros(V, dtype=np.int64)
    voxel_reachable = np.zeros(V, dtype=np.int64)
    vox = cat["voxels"].astype(np.int64)
    voxel_attempts[vox] = cat["attempts"]
    voxel_reachable[vox] = cat["reachable"]
    keep = cat["reachable"] > 0
    order = np.argsort(vox[keep], kind="stable")
    idx = np.flatnonzero(keep)[order]
    slot_voxel = vox[idx]
    voxel_slot[slot_voxel] = np.arange(slot_voxel.size, dtype=np.int32)
    n_comp = cat["n_components"][idx].astype(np.int8)
    c_comp = cat["c_n_components"][idx].astype(np.int8)
    M = max(1, int(n_comp.max()) if n_comp.size else 1)
    Mc = max(1, int(c_comp.max()) if c_comp.size else 1)
    arrays: dict[str, Any] = {
        "grid_origin": plan.grid.origin.astype(np.float32),
        "grid_resolution": np.float32(plan.grid.resolution),
        "grid_shape": np.asarray(plan.grid.shape, dtype=np.int32),
        "voxel_slot": voxel_slot,
        "voxel_attempts": voxel_attempts.astype(np.int32),
        "voxel_reachable": voxel_reachable.astype(np.int32),
        "slot_voxel": slot_voxel.astype(np.int32),
        "slot_r": (voxel_reachable[slot_voxel] / np.maximum(voxel_attempts[slot_voxel], 1)).astype(
            np.float32
        ),
        "slot_log_z": cat["log_z"][idx],
        "slot_ref_quat": cat["ref_quat"][idx],
        "slot_n_components": n_comp,
        "weights": cat["weights"][idx, :M],
        "means": cat["means"][idx, :M],
        "chol": cat["chol"][idx, :M],
        "slot_c_n_components": c_comp,
        "slot_c_log_z": cat["c_log_z"][idx],
        "c_weights": cat["c_weights"][idx, :Mc],
        "c_means": cat["c_means"][idx, :Mc],
        "c_chol": cat["c_chol"][idx, :Mc],
        "calib_x": np.zeros(0, np.float32),
        "calib_y": np.zeros(0, np.float32),
    }
    counts = (voxel_attempts, voxel_reachable, slot_voxel)
    return arrays, _build_stats(plan, chunks, options, counts, n_comp, c_comp)


def _build_stats(
    plan: BuildPlan,
    chunks: list[dict[str, Any]],
    options: BuildOptions,
    counts: tuple[npt.NDArray[np.int64], npt.NDArray[np.int64], npt.NDArray[np.int64]],
    n_comp: npt.NDArray[np.int8],
    c_comp: npt.NDArray[np.int8],
) -> dict[str, Any]:
    """The build's statistics (metadata ``stats``): voxel counts, IK and fit cost, component counts.

    ``counts``: IK attempts and reachable samples per grid voxel, and each slot's voxel."""
    voxel_attempts, voxel_reachable, slot_voxel = counts
    V = plan.grid.size
    M = max(1, int(n_comp.max()) if n_comp.size else 1)
    Mc = max(1, int(c_comp.max()) if c_comp.size else 1)
    reach_kept = voxel_reachable[slot_voxel]
    attempts_total = int(voxel_attempts.sum())
    ik_s = float(sum(float(c.get("ik_seconds", 0.0)) for c in chunks))
    fit_s = float(sum(float(c.get("fit_seconds", 0.0)) for c in chunks))
    stats: dict[str, Any] = {
        "voxels_in_grid": int(V),
        "voxels_in_reach": int(plan.sampled.sum()),
        "voxels_skipped_by_fk_prepass": int((plan.sampled & ~plan.candidate).sum()),
        "voxels_ik_sampled": int(plan.candidate.sum()),
        "voxels_nonempty": int(slot_voxel.size),
        "voxels_empty": int(plan.sampled.sum() - slot_voxel.size),
        "voxels_at_target": int(np.count_nonzero(reach_kept >= options.samples)),
        "voxels_uniform_model": int(np.count_nonzero(n_comp == 0)),
        "voxels_complement_model": int(np.count_nonzero(c_comp >= 0)),
        "reachable_per_nonempty_voxel_min": int(reach_kept.min()) if reach_kept.size else 0,
        "reachable_per_nonempty_voxel_median": float(np.median(np.minimum(reach_kept, options.samples)))
        if reach_kept.size
        else 0.0,
        "ik_attempts": attempts_total,
        "ik_reachable": int(voxel_reachable.sum()),
        "ik_cpu_seconds": ik_s,
        "fit_cpu_seconds": fit_s,
        "ik_attempts_per_s_per_core": attempts_total / ik_s if ik_s > 0 else None,
        "fit_seconds_per_voxel": fit_s / slot_voxel.size if slot_voxel.size else None,
        "components_histogram": {str(m): int(np.count_nonzero(n_comp == m)) for m in range(M + 1)},
        "complement_components_histogram": {
            str(m): int(np.count_nonzero(c_comp == m)) for m in range(-1, Mc + 1)
        },
    }
    return stats


def accuracy_poses(plan: BuildPlan, n: int, rng: np.random.Generator) -> FloatArray:
    """``n`` fresh poses: a voxel uniform among the sampled ones, a position uniform in it, Haar rotation."""
    sampled = np.flatnonzero(plan.sampled)
    if sampled.size == 0:
        raise InvalidInputError("no voxel to sample accuracy poses from")
    v = rng.choice(sampled, size=n)
    return random_poses_in_boxes(plan.grid.lower_corner(v), plan.grid.resolution, rng)


def calibrate(
    robot: Robot, kin: ArmKinematics, arrays: dict[str, Any], metadata: dict[str, Any], options: BuildOptions
) -> tuple[npt.NDArray[np.float32], npt.NDArray[np.float32], dict[str, Any]]:
    """The table's format-2 calibration (``tables.calibration.calibrate_table_arrays``: per-class score
    maps, no floor, fitted on fresh oracle-labelled uniform and grasp-region poses, never a report's),
    exactly as ``gmmgrasp recalibrate-table`` with the same pose counts fits it on the built table.

    The models' own probabilities rank poses well but are biased low in the middle range: the build's
    cheap IK misses some reachable poses and the mixtures smooth sharp reachability edges. The monotone
    maps fix the scale per voxel class without changing the ranking inside a class."""
    cx, cy, info = calibrate_table_arrays(
        robot, kin, options.oracle_ik, arrays, metadata, seed=options.seed,
        uniform_poses=options.recalibration_poses, region_poses_per_kind=options.recalibration_region_poses,
    )  # fmt: skip
    info["code_version"] = code_version()
    info["utc"] = dt.datetime.now(dt.UTC).isoformat(timespec="seconds")
    return cx, cy, info


def _calibrated(
    robot: Robot, kin: ArmKinematics, arrays: dict[str, Any], metadata: dict[str, Any], options: BuildOptions
) -> ReachabilityTable:
    """Fit the maps (``calibrate``), then the post-model (``tables.postmodel``, format 3) unless
    ``options.post_model_poses`` is 0 (None: ``calibration.auto_post_model_poses``), into ``arrays`` /
    ``metadata``; the calibrated table."""
    cal = calibrate(robot, kin, arrays, metadata, options)
    arrays["calib_x"], arrays["calib_y"], metadata["recalibration"] = cal
    metadata["query"] = {"position": "simplex"}
    post = None
    if options.post_model_poses != 0:
        post = fit_table_post_model(
            robot, kin, options.oracle_ik, arrays, metadata, seed=options.seed,
            uniform_poses=options.post_model_poses,
        )  # fmt: skip
    if post is not None:
        arrays.update(post[0])
        metadata["post_model"] = post[1]
        metadata["format_version"] = POST_MODEL_FORMAT
    return ReachabilityTable(arrays, metadata, None)


def measure_accuracy(
    table: ReachabilityTable,
    plan: BuildPlan,
    kin: ArmKinematics,
    options: BuildOptions,
    uncalibrated: ReachabilityTable | None = None,
) -> dict[str, Any]:
    """The accuracy report on ``options.accuracy_poses`` fresh poses against the IK oracle."""
    rng = np.random.default_rng(np.random.SeedSequence(options.seed, spawn_key=(ACCURACY_STREAM,)))
    T = accuracy_poses(plan, options.accuracy_poses, rng)
    t0 = time.perf_counter()
    oracle = kin.ik_batch(T, options=options.oracle_ik, rng=int(rng.integers(0, 2**62)))
    oracle_s = time.perf_counter() - t0
    build_ik = kin.ik_batch(T, options=options.ik, rng=int(rng.integers(0, 2**62)))
    q = table.query(T)
    y = oracle.success
    report = accuracy_report(q.probability, q.density, y)
    if uncalibrated is not None and uncalibrated is not table:
        raw = accuracy_report(uncalibrated.query(T).probability, q.density, y)
        report["bayes_before_recalibration"] = {
            k: raw[k]
            for k in ("precision_at_recall_90", "brier", "auc", "precision", "recall", "calibration")
        }
    n_pos = max(int(y.sum()), 1)
    report["oracle"] = {
        "ik": options.oracle_ik.model_dump(mode="json"),
        "seconds": oracle_s,
        "pose_sampling": "voxel uniform among the sampled voxels (reach ball ∩ region), position uniform "
        "in it, Haar-uniform orientation; seeded apart from the training poses",
    }
    report["ik_bias"] = {
        "oracle_success_rate": float(y.mean()),
        "build_ik_success_rate": float(build_ik.success.mean()),
        "build_ik_misses_of_oracle_reachable": float(np.count_nonzero(y & ~build_ik.success) / n_pos),
        "build_ik_false_successes": int(np.count_nonzero(build_ik.success & ~y)),
    }
    # the attempt cap stops voxels with r_v < samples / max_attempts short of the target: how do
    # poses there fare against voxels that reached it?
    voxel = np.maximum(q.voxel, 0)
    count = np.where(q.in_workspace, table.voxel_reachable[voxel], 0)
    report["by_voxel_sampling"] = group_report(
        q.probability,
        y,
        {
            "at_target": q.in_workspace & (count >= options.samples),
            "capped_below_target": q.in_workspace & (count < options.samples),
            "no_model": ~q.in_workspace,
        },
        report["threshold_at_recall_90"] if report["threshold_at_recall_90"] is not None else math.inf,
    )
    report["reachable_outside_model"] = {
        "count": int(np.count_nonzero(y & ~q.in_workspace)),
        "fraction_of_reachable": float(np.count_nonzero(y & ~q.in_workspace) / n_pos),
        "in_fk_skipped_voxels": int(
            np.count_nonzero(y & ~plan.candidate[np.maximum(q.voxel, 0)] & (q.voxel >= 0))
        ),
    }
    return report


#: The accuracy figures a manifest repeats from the table's report.
HEADLINE_KEYS = ("n_poses", "n_reachable", "precision_at_recall_90", "recall_at_recall_90", "brier", "auc")


def accuracy_headline(accuracy: dict[str, Any]) -> dict[str, Any]:
    """A manifest's ``accuracy_headline``: the ``HEADLINE_KEYS`` of an accuracy report (None if absent)."""
    return {k: accuracy.get(k) for k in HEADLINE_KEYS}


def _write_manifest(
    out: Path,
    summary: BuildSummary,
    command: str,
    started_utc: dt.datetime,
    run: RunOptions,
    runs: dict[str, Any],
) -> None:
    meta = summary.metadata
    acc = meta.get("accuracy") or {}
    manifest = {
        "table": out.name,
        "command": command,
        "seed": meta["build"]["seed"],
        "started_utc": started_utc.isoformat(timespec="seconds"),
        "finished_utc": dt.datetime.now(dt.UTC).isoformat(timespec="seconds"),
        "wall_seconds_this_run": summary.wall_seconds,
        "wall_seconds_all_runs": float(sum(r["wall_seconds"] for r in runs.values())),
        "runs": runs,
        "chunks": {
            "total": summary.chunks_total,
            "resumed_from_checkpoints": summary.chunks_resumed,
            "computed_this_run": summary.chunks_computed,
        },
        "backend": {"ray_address": run.ray_address, "workers": run.workers},
        "machine": machine_info(),
        "file_bytes": out.stat().st_size,
        "arrays_sha256": meta["arrays_sha256"],
        "robot_name": meta["robot_name"],
        "model_hash": meta["model_hash"],
        "representation": meta["representation"],
        "build": meta["build"],
        "stats": meta["stats"],
        "accuracy_headline": accuracy_headline(acc),
        "code_version": meta["code_version"],
        # relative to the manifest's folder; null when the build drew none (or it failed: see stderr)
        "report": summary.report.relative_to(out.parent).as_posix() if summary.report else None,
    }
    path = out.with_name(out.stem + ".manifest.json")
    _atomic_write_text(path, json.dumps(manifest, indent=2, sort_keys=True) + "\n")
