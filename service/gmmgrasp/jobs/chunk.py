"""The chunk function: collect IK-labelled samples for a few voxels and fit their GMMs.

It is a plain top-level function of picklable inputs, run unchanged by the local process pool
and by Ray. Voxel ``v`` draws every random number from ``SeedSequence(seed, spawn_key=(0, v))``
(poses, IK restarts, EM initialisation, Monte Carlo), so its result depends on nothing else:
not the chunking, the backend, the worker, or whether the build was interrupted.
"""

from __future__ import annotations

import math
import os
import time
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from gmmgrasp.jobs.options import BuildOptions
from gmmgrasp.kinematics import ArmKinematics, IKOptions, kinematics_for
from gmmgrasp.reachability.gmm import FitResult, fit_voxel
from gmmgrasp.reachability.prefilter import wrist_reach
from gmmgrasp.reachability.representations import Representation, get_representation, mean_rotation_quat
from gmmgrasp.reachability.sampling import random_poses_in_boxes
from gmmgrasp.robots import Robot, load_robot

FloatArray = npt.NDArray[np.float64]

VOXEL_STREAM = 0
ACCURACY_STREAM = 1
PREPASS_STREAM = 2
CALIBRATION_STREAM = 3


def voxel_rng(seed: int, voxel: int) -> np.random.Generator:
    """The random stream of voxel ``voxel`` (flat index) for root ``seed``."""
    return np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(VOXEL_STREAM, int(voxel))))


@dataclass(frozen=True)
class ChunkTask:
    """One unit of work: voxels (flat indices) and their lower corners, plus the build options."""

    index: int
    voxels: npt.NDArray[np.int64]
    lower: FloatArray  # (n, 3) [m]
    resolution: float
    options_json: str
    model_hash: str


@dataclass(frozen=True)
class VoxelSamples:
    """What IK said about one voxel's random poses."""

    attempts: int
    reachable: int
    R_reachable: FloatArray  # (k, 3, 3), the first ``samples`` reachable orientations
    R_unreachable: FloatArray  # (k', 3, 3), the first ``samples`` unreachable orientations
    ik_seconds: float


def collect_voxel(
    kin: ArmKinematics,
    lower: FloatArray,
    resolution: float,
    options: BuildOptions,
    ik: IKOptions,
    rng: np.random.Generator,
) -> VoxelSamples:
    """Sample poses in one voxel until ``options.samples`` are reachable or the attempt cap is hit.

    Positions uniform in the voxel, orientations Haar-uniform; every attempt counts towards
    ``attempts``. A first probe batch with no success ends the voxel as empty. Later batches are
    sized from the success rate so far, so most voxels finish in two or three IK calls. A voxel
    that is mostly reachable (r_v > ``complement_threshold``) keeps sampling until it also has
    ``complement_samples`` unreachable orientations (or ``complement_max_attempts``): its calibrated
    probability is modelled on the minority class (see ``tables.table``). With
    ``options.wrist_rejection`` poses whose wrist point is beyond reach (``reachability.prefilter``)
    count as unreachable attempts without an IK call.
    """
    target, cap = options.samples, options.max_attempts
    c_target, c_cap = options.complement_samples, min(options.complement_max_attempts, cap)
    attempts = reachable = unreachable = 0
    kept: list[FloatArray] = []
    kept_u: list[FloatArray] = []
    batch = min(options.probe_attempts, cap)
    ik_seconds = 0.0
    wrist = wrist_reach(kin) if options.wrist_rejection else None
    while batch > 0:
        T = random_poses_in_boxes(np.broadcast_to(lower, (batch, 3)), resolution, rng)
        t0 = time.perf_counter()
        if wrist is None:
            ok = kin.ik_batch(T, options=ik, rng=rng).success
        else:
            # poses IK cannot solve (their wrist point is beyond reach) are labelled without it
            ok = np.zeros(batch, dtype=bool)
            tryable = ~wrist.beyond(T, ik)
            if tryable.any():
                ok[tryable] = kin.ik_batch(T[tryable], options=ik, rng=rng).success
        ik_seconds += time.perf_counter() - t0
        attempts += batch
        n_ok = int(np.count_nonzero(ok))
        if n_ok and reachable < target:
            kept.append(T[ok, :3, :3][: target - reachable])
        if n_ok < batch and unreachable < target:
            kept_u.append(T[~ok, :3, :3][: target - unreachable])
        reachable += n_ok
        unreachable += batch - n_ok
        if reachable == 0 and attempts >= options.probe_attempts:
            break
        if attempts >= cap:
            break
        rate = (reachable + 0.5) / (attempts + 1.0)
        if reachable < target:
            need = math.ceil((target - reachable) / rate * 1.15) + 8
            batch = int(min(max(need, 16), options.max_batch, cap - attempts))
            continue
        if rate > options.complement_threshold and unreachable < c_target and attempts < c_cap:
            need = math.ceil((c_target - unreachable) / (1.0 - rate) * 1.15) + 8
            batch = int(min(max(need, 16), options.max_batch, c_cap - attempts))
            continue
        break
    R = np.concatenate(kept) if kept else np.zeros((0, 3, 3))
    R_u = np.concatenate(kept_u) if kept_u else np.zeros((0, 3, 3))
    return VoxelSamples(attempts, reachable, R, R_u, ik_seconds)


def voxel_coords(R: FloatArray, rep: Representation) -> tuple[FloatArray, FloatArray]:
    """Chart coordinates of a voxel's reachable rotations and the chart's reference quaternion."""
    q_ref = mean_rotation_quat(R) if rep.uses_reference else np.array([0.0, 0.0, 0.0, 1.0])
    return rep.to_coords(R, q_ref), q_ref


def _store_fit(out: dict[str, Any], prefix: str, i: int, fit: FitResult) -> None:
    m = fit.params.n_components
    out[prefix + "n_components"][i] = m
    # float32 must not round a tiny weight to 0 (0 marks padding)
    w = np.maximum(fit.params.weights, 1e-20)
    out[prefix + "weights"][i, :m] = w / w.sum()
    out[prefix + "means"][i, :m] = fit.params.means
    out[prefix + "chol"][i, :m] = fit.params.chol
    out[prefix + "log_z"][i] = fit.log_z


_WORKER_CACHE: dict[str, tuple[Robot, ArmKinematics]] = {}


def _robot_and_kin(name: str, model_hash: str) -> tuple[Robot, ArmKinematics]:
    cached = _WORKER_CACHE.get(name)
    if cached is None:
        robot = load_robot(name)
        if robot.model_hash != model_hash:
            # a worker with a different robot spec (e.g. a stale Ray node) must not poison the table
            raise RuntimeError(
                f"worker's robot {name!r} has model hash {robot.model_hash[:12]}, "
                f"the build wants {model_hash[:12]}"
            )
        cached = (robot, kinematics_for(robot))
        _WORKER_CACHE[name] = cached
    return cached


def limit_threads() -> None:
    """One BLAS/OpenMP thread per worker: workers are the parallelism, and k-means stays bit-stable."""
    for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(var, "1")
    try:
        from threadpoolctl import threadpool_limits

        threadpool_limits(1)
    except ImportError:  # threadpoolctl comes with scikit-learn; without it the env vars still apply
        pass


def run_chunk(task: ChunkTask) -> dict[str, Any]:
    """Collect and fit every voxel of ``task``; returns plain arrays (the checkpoint's content).

    Keys: ``voxels``, ``attempts``, ``reachable`` (per voxel), ``ref_quat`` ``(n, 4)``; the
    reachable-class mixture ``n_components`` (int8, -1 for an empty voxel), ``weights`` ``(n, M)``,
    ``means`` ``(n, M, D)``, ``chol`` ``(n, M, D, D)``, ``log_z``; the same with prefix ``c_`` for
    the unreachable-class (complement) mixture of mostly reachable voxels (-1: none); timings
    ``ik_seconds``, ``fit_seconds``.
    """
    limit_threads()
    options = BuildOptions.model_validate_json(task.options_json)
    _, kin = _robot_and_kin(options.robot, task.model_hash)
    rep = get_representation(options.representation)
    n = int(task.voxels.shape[0])
    M, D = options.gmm.max_components, rep.dim
    out: dict[str, Any] = {
        "voxels": np.asarray(task.voxels, dtype=np.int64),
        "attempts": np.zeros(n, dtype=np.int64),
        "reachable": np.zeros(n, dtype=np.int64),
        "ref_quat": np.tile(np.array([0.0, 0.0, 0.0, 1.0], dtype=np.float32), (n, 1)),
    }
    for prefix in ("", "c_"):
        # n_components -1: no model (empty voxel, or no complement model for this voxel)
        out[prefix + "n_components"] = np.full(n, -1, dtype=np.int8)
        out[prefix + "weights"] = np.zeros((n, M), dtype=np.float32)
        out[prefix + "means"] = np.zeros((n, M, D), dtype=np.float32)
        out[prefix + "chol"] = np.zeros((n, M, D, D), dtype=np.float32)
        out[prefix + "log_z"] = np.zeros(n, dtype=np.float32)
    ik_seconds = fit_seconds = 0.0
    for i in range(n):
        rng = voxel_rng(options.seed, int(task.voxels[i]))
        samples = collect_voxel(kin, task.lower[i], task.resolution, options, options.ik, rng)
        ik_seconds += samples.ik_seconds
        out["attempts"][i] = samples.attempts
        out["reachable"][i] = samples.reachable
        if samples.reachable == 0:
            continue
        t0 = time.perf_counter()
        X, q_ref = voxel_coords(samples.R_reachable, rep)
        out["ref_quat"][i] = q_ref
        _store_fit(out, "", i, fit_voxel(X, rep, options.gmm, rng))
        if samples.reachable / samples.attempts > options.complement_threshold:
            X_u = rep.to_coords(samples.R_unreachable, q_ref)
            _store_fit(out, "c_", i, fit_voxel(X_u, rep, options.gmm, rng))
        fit_seconds += time.perf_counter() - t0
    out["ik_seconds"] = np.float64(ik_seconds)
    out["fit_seconds"] = np.float64(fit_seconds)
    return out
