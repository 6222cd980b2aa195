"""The paper reproduction (PAPER.md): IK success per sampler, classifier precision, representations, first IK.

The object is the paper's can (radius 0.033 m, height 0.115 m, upright, frame at the centroid) with the
cylinder template's TSRs (side, side flipped, top) for the robot's gripper. Per robot (panda,
baxter_left), with the shipped table ``tables/<robot>.npz``:

* **Table 1**: at 5 named can positions (near, far, left, right, high, towards the workspace edge;
  see ``POSITIONS``) and a ``center`` control, ``--grasps`` grasps per method, IK success number:
  ``uniform`` (Berenson); the ``paper`` sampler (one GMM at the can's voxel, Euler angles) with m
  fixed to 1..4 and auto-selected; our ``gmm`` sampler with m fixed to 1..4, auto-selected, and the
  shipped table. The fixed-m mixtures are fitted here, from fresh IK data, for every voxel the can's
  grasps touch (the table build's ``collect_voxel`` and fitting code; auto = its model selection).
* **Fig. 4**: 5000 poses at one position with Haar-random orientations, labelled by IK; precision of
  the raw-density classifier (the paper's) and of the calibrated probability (ours) at 90 % recall,
  plus precision/recall at the paper's density threshold 0.0075 (Euler density).
* **Table 2**: IK success of ``--grasps`` grasps per rotation representation (euler, quaternion,
  rotvec, tangent) at the Fig. 4 position, each from mixtures fitted (auto m) to the same fresh data;
  the ``gmm`` sampler (headline) and the ``paper`` sampler (the paper's own Table 2 setting).
* **First IK**: 50 random can placements (upright, random yaw, graspable: some uniform grasp has an IK
  solution, checked beforehand), time from the start of grasp generation to the first IK solution,
  ``gmm`` vs ``uniform``, the same IK (``IKOptions.planning()``, seeded at home), batches of 10 grasps,
  the samplers configured as ``plan_grasp`` uses them (``PlanOptions().sampler_options``: the planner
  is what waits for the first IK). Each placement is timed ``first_ik_trials`` times per sampler with
  fresh seeds, interleaved, and p50 / mean / p90 are over all trials: one trial per placement leaves
  the p50 on a knife edge, because about half of uniform's first grasps solve (one IK, ~0.05 ms) and
  the other half fail first (~0.5 ms per failed IK).
* **In-process timing**: ``sample_grasps(..., 100, "gmm")`` and ``reachability`` of one pose.

IK success is the kinematics package's verdict with ``IKOptions.planning()`` (1 mm, 0.01 rad).

    python bench/paper.py [--quick] [--json PATH] [--robots panda baxter_left] [--tables-dir tables]
"""

from __future__ import annotations

import argparse
import math
import sys
import time
import warnings
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np
from sklearn.exceptions import ConvergenceWarning
from sklearn.mixture import GaussianMixture

from common import default_json_path, machine_info, percentiles_ms, pin_to_one_core, write_json
from gmmgrasp.grasps import (
    PAPER_CAN,
    SamplerOptions,
    TSRSet,
    reachability,
    sample_gmm,
    sample_grasps,
    sample_paper,
    sample_uniform,
)
from gmmgrasp.grasps.samplers import GraspSamples
from gmmgrasp.jobs.chunk import collect_voxel, limit_threads, voxel_coords, voxel_rng
from gmmgrasp.jobs.options import BuildOptions
from gmmgrasp.kinematics import ArmKinematics, IKOptions, kinematics_for
from gmmgrasp.planning import PlanOptions
from gmmgrasp.reachability.gmm import GMMOptions, MixtureParams, domain_log_mass, fit_voxel
from gmmgrasp.reachability.representations import get_representation
from gmmgrasp.reachability.sampling import haar_rotations
from gmmgrasp.robots import Robot, load_robot
from gmmgrasp.tables import ReachabilityTable, accuracy_report, load_table
from gmmgrasp.tables.format import ARRAY_SPEC, FORMAT_VERSION, SLOT_EMPTY, SLOT_NOT_SAMPLED
from gmmgrasp.tables.grid import VoxelGrid

ROOT = Path(__file__).resolve().parents[1]
ROBOTS = ["panda", "baxter_left"]
REPS = ["euler", "quaternion", "rotvec", "tangent"]
PAPER_DENSITY_THRESHOLD = 0.0075  # the paper's Fig. 4 threshold (Euler-angle density)
PROPORTIONAL = SamplerOptions(probability_exponent=1.0)  # gmm weights P instead of the default P**4
#: the first-IK timing draws gmm grasps as the planner does (64 candidates for a batch of 10)
FIRST_IK_SAMPLER = PlanOptions().sampler_options

#: Can centroids in the base frame, [m]. Each named position sits towards the edge of the arm's
#: workspace in its direction, where roughly 30-50 % of uniform TSR grasps have an IK solution (found
#: by a 400-grasp scan along each direction; the paper's positions likewise left uniform sampling
#: wanting, or a +73.5 % gain would be impossible). The Panda reaches everything near its base at the
#: base's height, so its "near" position is near and low (a lower shelf). ``center`` is a control
#: where uniform sampling already succeeds: shown in Table 1, not part of the average.
POSITIONS: dict[str, dict[str, tuple[float, float, float]]] = {
    "panda": {
        "near": (0.30, 0.0, -0.28),
        "far": (0.80, 0.0, 0.10),
        "left": (0.45, 0.68, 0.10),
        "right": (0.45, -0.68, 0.10),
        "high": (0.45, 0.0, 0.92),
    },
    "baxter_left": {
        "near": (0.60, 0.45, 0.0),
        "far": (0.90, 0.45, 0.0),
        "left": (0.75, 0.80, 0.0),
        "right": (0.75, 0.10, 0.0),
        "high": (0.75, 0.45, 0.40),
    },
}
CONTROL = {"panda": (0.45, 0.0, 0.10), "baxter_left": (0.20, 0.45, 0.0)}
#: Random placements for the first-IK timing, uniform in this box ((xmin, xmax, ymin, ymax, zmin, zmax)
#: in [m], in front of the arm and generous) and kept if the can is graspable there at all.
PLACEMENT_REGION: dict[str, tuple[float, float, float, float, float, float]] = {
    "panda": (0.20, 1.00, -0.90, 0.90, -0.40, 1.10),
    "baxter_left": (0.30, 1.30, -0.30, 1.40, -0.60, 0.80),
}


@dataclass(frozen=True)
class Config:
    """Sizes of one run."""

    grasps: int  # per method per position (Table 1, Table 2)
    local_samples: int  # reachable orientations per voxel for the fixed-m fits
    fig4_poses: int
    placements: int
    first_ik_batch: int  # grasps sampled per batch in the first-IK timing
    first_ik_max_grasps: int  # give up on a placement after this many IK calls
    first_ik_trials: int  # timed trials per placement and sampler (fresh seeds)
    perf_repeats: int
    first_ik_sets: int  # independent sets of placements (set 0 is the headline)
    ms: tuple[int, ...]
    mc_samples: int  # Monte Carlo draws of the chart-domain mass per fit
    selection: str  # how "auto" picks m: "cv" (the paper's k-fold CV, as the table build) or "bic"


FULL = Config(
    grasps=1000,
    local_samples=2000,
    fig4_poses=5000,
    placements=50,
    first_ik_batch=10,
    first_ik_max_grasps=200,
    first_ik_trials=10,
    perf_repeats=300,
    first_ik_sets=5,
    ms=(1, 2, 3, 4),
    mc_samples=20000,
    selection="cv",
)
QUICK = Config(
    grasps=100,
    local_samples=150,
    fig4_poses=500,
    placements=8,
    first_ik_batch=10,
    first_ik_max_grasps=60,
    first_ik_trials=2,
    perf_repeats=40,
    first_ik_sets=1,
    ms=(1, 2, 3, 4),
    mc_samples=2000,
    selection="bic",
)


# ------------------------------------------------------------------------------------ local tables


@dataclass(frozen=True)
class VoxelData:
    voxel: int
    attempts: int
    reachable: int
    R: np.ndarray  # (k, 3, 3) reachable orientations


def collect(
    robot: Robot, kin: ArmKinematics, grid: VoxelGrid, voxels: np.ndarray, samples: int, seed: int
) -> list[VoxelData]:
    """Fresh IK data per voxel with the table build's own sampler (positions in the voxel, Haar)."""
    options = BuildOptions(robot=robot.name, samples=samples, max_attempts=max(20 * samples, 2000), seed=seed)
    out = []
    for v in voxels:
        rng = voxel_rng(seed, int(v))
        lower = grid.lower_corner(np.array([v]))[0]
        s = collect_voxel(kin, lower, grid.resolution, options, options.ik, rng)
        out.append(VoxelData(int(v), s.attempts, s.reachable, s.R_reachable))
    return out


def _fit_fixed(X: np.ndarray, m: int, gmm: GMMOptions, seed: int) -> MixtureParams:
    gm = GaussianMixture(
        n_components=m,
        covariance_type="full",
        init_params="kmeans",
        reg_covar=gmm.reg_covar,
        max_iter=gmm.max_iter,
        tol=gmm.tol,
        random_state=seed,
    )
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ConvergenceWarning)
        gm.fit(X)
    return MixtureParams(
        weights=np.asarray(gm.weights_, dtype=np.float64),
        means=np.asarray(gm.means_, dtype=np.float64),
        chol=np.linalg.cholesky(np.asarray(gm.covariances_, dtype=np.float64)),
    )


def local_table(
    robot: Robot, grid: VoxelGrid, data: list[VoxelData], rep_name: str, m: int | str, seed: int, cfg: Config
) -> ReachabilityTable:
    """An in-memory table over the collected voxels: mixtures with exactly ``m`` components, or
    ``m="auto"`` (the build's k-fold CV selection). Voxels not collected are "not sampled" (P = 0)."""
    rep = get_representation(rep_name)
    gmm = GMMOptions(domain_mc_samples=cfg.mc_samples, selection=cfg.selection)
    fits: list[tuple[VoxelData, MixtureParams, float, np.ndarray]] = []
    for d in data:
        if d.reachable == 0:
            continue
        rng = np.random.default_rng([seed, d.voxel])
        X, q_ref = voxel_coords(d.R, rep)
        if X.shape[0] < gmm.min_samples:
            params = MixtureParams(np.zeros(0), np.zeros((0, rep.dim)), np.zeros((0, rep.dim, rep.dim)))
            log_z = 0.0
        elif m == "auto":
            fit = fit_voxel(X, rep, gmm, rng)
            params, log_z = fit.params, fit.log_z
        else:
            params = _fit_fixed(X, min(int(m), X.shape[0] // 2), gmm, seed + d.voxel)
            log_z = domain_log_mass(params, rep, gmm.domain_mc_samples, rng)
        fits.append((d, params, log_z, q_ref))
    S = len(fits)
    M = max([p.n_components for _, p, _, _ in fits] + [1])
    D = rep.dim
    arrays: dict[str, np.ndarray] = {
        "grid_origin": grid.origin,
        "grid_resolution": np.array(grid.resolution),
        "grid_shape": np.array(grid.shape),
        "voxel_slot": np.full(grid.size, SLOT_NOT_SAMPLED),
        "voxel_attempts": np.zeros(grid.size),
        "voxel_reachable": np.zeros(grid.size),
        "slot_voxel": np.zeros(S),
        "slot_r": np.zeros(S),
        "slot_log_z": np.zeros(S),
        "slot_ref_quat": np.tile([0.0, 0.0, 0.0, 1.0], (S, 1)),
        "slot_n_components": np.zeros(S),
        "weights": np.zeros((S, M)),
        "means": np.zeros((S, M, D)),
        "chol": np.zeros((S, M, D, D)),
        # no complement (unreachable-class) model: P = r_v p(x) / (Z h(x)), the paper-style estimate
        "slot_c_n_components": np.full(S, -1),
        "slot_c_log_z": np.zeros(S),
        "c_weights": np.zeros((S, 1)),
        "c_means": np.zeros((S, 1, D)),
        "c_chol": np.zeros((S, 1, D, D)),
        # no isotonic recalibration either: the local tables show the plain per-voxel model
        "calib_x": np.zeros(0),
        "calib_y": np.zeros(0),
    }
    for d in data:
        arrays["voxel_slot"][d.voxel] = SLOT_EMPTY
        arrays["voxel_attempts"][d.voxel] = d.attempts
        arrays["voxel_reachable"][d.voxel] = d.reachable
    for s, (d, p, log_z, q_ref) in enumerate(fits):
        k = p.n_components
        arrays["voxel_slot"][d.voxel] = s
        arrays["slot_voxel"][s] = d.voxel
        arrays["slot_r"][s] = d.reachable / d.attempts
        arrays["slot_log_z"][s] = log_z
        arrays["slot_ref_quat"][s] = q_ref
        arrays["slot_n_components"][s] = k
        w = np.maximum(p.weights, 1e-20)
        arrays["weights"][s, :k] = w / w.sum() if k else w
        arrays["means"][s, :k] = p.means
        arrays["chol"][s, :k] = p.chol
    missing = sorted(set(ARRAY_SPEC) - set(arrays))
    if missing:
        raise SystemExit(f"bench/paper.py: the table format gained arrays {missing}; teach local_table them")
    # the file's dtypes, so the in-memory table rounds exactly like a written one
    cast = {name: np.asarray(arrays[name], dtype=dt) for name, (dt, _) in ARRAY_SPEC.items()}
    meta = {
        "format_version": FORMAT_VERSION,
        "robot_name": robot.name,
        "model_hash": robot.model_hash,
        "representation": rep.name,
        "arrays_sha256": "in-memory",
        "build": {"source": "bench/paper.py local fit", "m": m, "seed": seed},
    }
    return ReachabilityTable(cast, meta, None)


def touched_voxels(
    table: ReachabilityTable, tsr_set: TSRSet, T_objs: list[np.ndarray], seed: int
) -> np.ndarray:
    """Every voxel that the can's grasps reach at the given object poses (from many uniform draws)."""
    rng = np.random.default_rng(seed)
    vox = []
    for T_obj in T_objs:
        T, _ = tsr_set.sample(20000, rng, T_obj)
        vox.append(table.grid.index_of(T[:, :3, 3]))
    v = np.unique(np.concatenate(vox))
    return v[v >= 0]


# ------------------------------------------------------------------------------------ experiments


def object_pose(position: np.ndarray, yaw: float = 0.0) -> np.ndarray:
    T = np.eye(4)
    c, s = math.cos(yaw), math.sin(yaw)
    T[:3, :3] = [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
    T[:3, 3] = position
    return T


def ik_successes(kin: ArmKinematics, g: GraspSamples, seed: int) -> int:
    res = kin.ik_batch(g.T_base_tcp, options=IKOptions.planning(), rng=seed)
    return int(np.count_nonzero(res.success))


def first_ik_time(
    kin: ArmKinematics,
    sampler: str,
    tsr_set: TSRSet,
    T_obj: np.ndarray,
    table: ReachabilityTable,
    cfg: Config,
    seed: int,
) -> tuple[float, bool, int]:
    """Seconds from the start of grasp generation to the first IK solution; (time, found, IK calls)."""
    opts = IKOptions.planning()
    home = kin.robot.home
    rng = np.random.default_rng(seed)
    calls = 0
    t0 = time.perf_counter()
    while calls < cfg.first_ik_max_grasps:
        if sampler == "gmm":
            g = sample_gmm(tsr_set, T_obj, cfg.first_ik_batch, table, rng, FIRST_IK_SAMPLER)
        else:
            g = sample_uniform(tsr_set, T_obj, cfg.first_ik_batch, table, rng)
        for T in g.T_base_tcp:
            calls += 1
            if kin.ik(T, seed=home, options=opts, rng=rng).success:
                return time.perf_counter() - t0, True, calls
    return time.perf_counter() - t0, False, calls


def precision_recall_at(score: np.ndarray, label: np.ndarray, threshold: float) -> tuple[float, float]:
    pred = score >= threshold
    tp = int(np.count_nonzero(pred & label))
    pp, pos = int(np.count_nonzero(pred)), int(np.count_nonzero(label))
    return (tp / pp if pp else 1.0), (tp / pos if pos else 1.0)


def pr_curve(score: np.ndarray, label: np.ndarray, recalls: tuple[float, ...]) -> list[dict[str, float]]:
    """Precision at a few recall levels (the points of the paper's Fig. 4 curve)."""
    order = np.argsort(-score, kind="stable")
    tp = np.cumsum(label[order])
    pos = max(int(label.sum()), 1)
    out = []
    for r in recalls:
        k = int(np.searchsorted(tp, math.ceil(r * pos - 1e-9)))
        k = min(k, score.size - 1)
        out.append({"recall": float(tp[k] / pos), "precision": float(tp[k] / (k + 1))})
    return out


def first_ik_experiment(
    name: str, kin: ArmKinematics, tsr_set: TSRSet, table: ReachabilityTable, cfg: Config, seed: int
) -> dict[str, Any]:
    """``cfg.placements`` random graspable placements; both samplers side by side on each."""
    rng = np.random.default_rng(seed + 21)
    lo = np.array(PLACEMENT_REGION[name][0::2])
    hi = np.array(PLACEMENT_REGION[name][1::2])
    placements: list[np.ndarray] = []
    tries = 0
    while len(placements) < cfg.placements and tries < 50 * cfg.placements:
        tries += 1
        T_obj = object_pose(lo + rng.random(3) * (hi - lo), float(rng.uniform(-math.pi, math.pi)))
        # graspable: some of 200 uniform grasps has an IK solution (untimed pre-check)
        g = sample_uniform(tsr_set, T_obj, 200, table, rng)
        if kin.ik_batch(g.T_base_tcp, options=IKOptions.planning(), rng=tries).success.any():
            placements.append(T_obj)
    # warm both paths once before timing
    first_ik_time(kin, "gmm", tsr_set, placements[0], table, cfg, 0)
    first_ik_time(kin, "uniform", tsr_set, placements[0], table, cfg, 0)
    times: dict[str, list[float]] = {"gmm": [], "uniform": []}
    found: dict[str, int] = {"gmm": 0, "uniform": 0}
    calls: dict[str, list[int]] = {"gmm": [], "uniform": []}
    for i, T_obj in enumerate(placements):
        for trial in range(cfg.first_ik_trials):
            trial_seed = seed + 100 + i * cfg.first_ik_trials + trial
            for sampler in ("gmm", "uniform"):  # side by side, same placement, same seed, same IK
                t, ok, c = first_ik_time(kin, sampler, tsr_set, T_obj, table, cfg, trial_seed)
                times[sampler].append(t)
                found[sampler] += int(ok)
                calls[sampler].append(c)
    out: dict[str, Any] = {
        s: {
            "p50_ms": float(np.median(times[s]) * 1e3),
            "mean_ms": float(np.mean(times[s]) * 1e3),
            **percentiles_ms(times[s], (90,)),
            "found": found[s],
            "mean_ik_calls": float(np.mean(calls[s])),
            "first_grasp_solved": float(np.mean(np.asarray(calls[s]) == 1)),
        }
        for s in times
    }
    out["ratio_p50"] = out["uniform"]["p50_ms"] / out["gmm"]["p50_ms"]
    out["ratio_mean"] = out["uniform"]["mean_ms"] / out["gmm"]["mean_ms"]
    out["placements"] = len(placements)
    out["trials_per_placement"] = cfg.first_ik_trials
    out["gmm_sampler_options"] = FIRST_IK_SAMPLER.model_dump()
    out["batch"] = cfg.first_ik_batch
    out["max_grasps"] = cfg.first_ik_max_grasps
    return out


def run_robot(name: str, cfg: Config, tables_dir: Path, seed: int, log: Any) -> dict[str, Any]:
    t_start = time.perf_counter()
    robot = load_robot(name)
    kin = kinematics_for(robot)
    kin.warmup()
    table_path = tables_dir / f"{name}.npz"
    table = load_table(table_path, robot)
    tsr_set = PAPER_CAN.tsr_set(robot.spec.gripper)
    positions = {k: np.asarray(p, dtype=np.float64) for k, p in POSITIONS[name].items()}
    positions["center"] = np.asarray(CONTROL[name], dtype=np.float64)
    T_objs = {k: object_pose(p) for k, p in positions.items()}
    log(
        f"[{name}] table {table_path} ({table.representation}, {table.n_slots} voxels); positions "
        + ", ".join(f"{k}=({p[0]:.3f}, {p[1]:.3f}, {p[2]:.3f})" for k, p in positions.items())
    )

    # fresh IK data for the voxels the can's grasps touch, then local fits per (representation, m)
    voxels = touched_voxels(table, tsr_set, list(T_objs.values()), seed)
    t0 = time.perf_counter()
    data = collect(robot, kin, table.grid, voxels, cfg.local_samples, seed)
    t_collect = time.perf_counter() - t0
    log(
        f"[{name}] collected {len(voxels)} voxels, {sum(d.attempts for d in data)} IK attempts "
        f"in {t_collect:.1f} s"
    )
    ms: list[int | str] = [*cfg.ms, "auto"]
    t0 = time.perf_counter()
    local: dict[tuple[str, int | str], ReachabilityTable] = {}
    for m in ms:
        local[("euler", m)] = local_table(robot, table.grid, data, "euler", m, seed, cfg)
        if table.representation != "euler":
            local[(table.representation, m)] = local_table(
                robot, table.grid, data, table.representation, m, seed, cfg
            )
    for rep in REPS:
        if (rep, "auto") not in local:
            local[(rep, "auto")] = local_table(robot, table.grid, data, rep, "auto", seed, cfg)
    log(f"[{name}] fitted {len(local)} local tables in {time.perf_counter() - t0:.1f} s")

    # ---------------------------------------------------------------- Table 1
    n = cfg.grasps
    table1: dict[str, dict[str, int]] = {}
    t0 = time.perf_counter()
    for pi, (pos_name, T_obj) in enumerate(T_objs.items()):
        row: dict[str, int] = {}
        s = seed + 1000 * pi
        row["uniform"] = ik_successes(
            kin, sample_uniform(tsr_set, T_obj, n, table, np.random.default_rng(s)), s
        )
        for m in ms:
            g = sample_paper(tsr_set, T_obj, n, local[("euler", m)], np.random.default_rng(s + 1))
            row[f"paper_m{m}"] = ik_successes(kin, g, s)
        for m in ms:
            g = sample_gmm(tsr_set, T_obj, n, local[(table.representation, m)], np.random.default_rng(s + 2))
            row[f"gmm_m{m}"] = ik_successes(kin, g, s)
        row["gmm_shipped"] = ik_successes(
            kin, sample_gmm(tsr_set, T_obj, n, table, np.random.default_rng(s + 3)), s
        )
        # the untempered product TSR x reachability (weights P instead of the default P**4)
        g = sample_gmm(tsr_set, T_obj, n, table, np.random.default_rng(s + 3), PROPORTIONAL)
        row["gmm_shipped_exp1"] = ik_successes(kin, g, s)
        table1[pos_name] = row
    log(f"[{name}] Table 1 in {time.perf_counter() - t0:.1f} s")

    named = {k: r for k, r in table1.items() if k != "center"}  # the control is not averaged

    def improvement(key: str) -> float:
        vals = [100.0 * (r[key] - r["uniform"]) / r["uniform"] for r in named.values() if r["uniform"] > 0]
        return float(np.mean(vals)) if vals else float("nan")

    methods = [k for k in next(iter(table1.values())) if k != "uniform"]
    improvements = {k: improvement(k) for k in methods}
    best_gmm = [max(r[f"gmm_m{m}"] for m in cfg.ms) for r in named.values()]
    best_paper = [max(r[f"paper_m{m}"] for m in cfg.ms) for r in named.values()]
    uni = [r["uniform"] for r in named.values()]
    improvements["gmm_best_fixed_m"] = float(
        np.mean([100 * (b - u) / u for b, u in zip(best_gmm, uni, strict=True) if u])
    )
    improvements["paper_best_fixed_m"] = float(
        np.mean([100 * (b - u) / u for b, u in zip(best_paper, uni, strict=True) if u])
    )

    # ---------------------------------------------------------------- Fig. 4
    fig_pos_name = "near"
    rng = np.random.default_rng(seed + 7)
    T = np.tile(np.eye(4), (cfg.fig4_poses, 1, 1))
    T[:, :3, :3] = haar_rotations(cfg.fig4_poses, rng)
    T[:, :3, 3] = positions[fig_pos_name]
    label = kin.ik_batch(T, options=IKOptions.planning(), rng=seed + 8).success
    q_ship = table.query(T)
    q_euler = local[("euler", "auto")].query(T)
    rep_ship = accuracy_report(q_ship.probability, q_ship.density, label)
    rep_euler = accuracy_report(q_euler.probability, q_euler.density, label)
    paper_p, paper_r = precision_recall_at(q_euler.density, label, PAPER_DENSITY_THRESHOLD)
    recalls = (0.5, 0.7, 0.8, 0.9, 0.95, 0.99)
    fig4 = {
        "position": fig_pos_name,
        "n_poses": int(label.size),
        "n_reachable": int(label.sum()),
        "shipped_table": {
            "representation": table.representation,
            "density_precision_at_recall_90": rep_ship["density_precision_at_recall_90"],
            "calibrated_precision_at_recall_90": rep_ship["precision_at_recall_90"],
            "calibrated_threshold_at_recall_90": rep_ship["threshold_at_recall_90"],
            "auc_calibrated": rep_ship["auc"],
            "brier": rep_ship["brier"],
            "curve_density": pr_curve(q_ship.density, label, recalls),
            "curve_calibrated": pr_curve(q_ship.probability, label, recalls),
        },
        "local_euler": {
            "density_precision_at_recall_90": rep_euler["density_precision_at_recall_90"],
            "calibrated_precision_at_recall_90": rep_euler["precision_at_recall_90"],
            "paper_threshold": PAPER_DENSITY_THRESHOLD,
            "precision_at_paper_threshold": paper_p,
            "recall_at_paper_threshold": paper_r,
        },
    }

    # ---------------------------------------------------------------- Table 2
    T_rep = T_objs[fig_pos_name]
    table2 = {}
    table2_paper = {}
    for rep in REPS:
        g = sample_gmm(tsr_set, T_rep, n, local[(rep, "auto")], np.random.default_rng(seed + 11))
        table2[rep] = ik_successes(kin, g, seed + 12)
        g = sample_paper(tsr_set, T_rep, n, local[(rep, "auto")], np.random.default_rng(seed + 13))
        table2_paper[rep] = ik_successes(kin, g, seed + 12)

    # ---------------------------------------------------------------- first IK
    # set 0 is the headline (the paper's 50 trials); further sets of fresh placements show how much a
    # p50 over 50 placements moves: it sits where uniform's first grasp succeeds about half the time
    sets = [
        first_ik_experiment(name, kin, tsr_set, table, cfg, seed + 1000 * k) for k in range(cfg.first_ik_sets)
    ]
    first_ik = sets[0]
    ratio_p50 = first_ik["ratio_p50"]

    # ---------------------------------------------------------------- in-process timing
    T_obj = T_objs["near"]
    sample_grasps(robot, table, T_obj, PAPER_CAN, 100, "gmm", seed=0)
    t_sample = []
    for i in range(cfg.perf_repeats):
        t0 = time.perf_counter()
        sample_grasps(robot, table, T_obj, PAPER_CAN, 100, "gmm", seed=i)
        t_sample.append(time.perf_counter() - t0)
    one = T[:1].copy()
    reachability(table, one)
    t_reach = []
    for _ in range(cfg.perf_repeats * 10):
        t0 = time.perf_counter()
        reachability(table, one)
        t_reach.append(time.perf_counter() - t0)

    return {
        "ik_success_improvement_pct": improvements["gmm_shipped"],
        "first_ik_ms_p50": {"gmm": first_ik["gmm"]["p50_ms"], "uniform": first_ik["uniform"]["p50_ms"]},
        "first_ik_ratio": ratio_p50,
        "first_ik_ratio_mean": first_ik["ratio_mean"],
        "precision_at_recall_90": {
            "density": fig4["shipped_table"]["density_precision_at_recall_90"],
            "calibrated": fig4["shipped_table"]["calibrated_precision_at_recall_90"],
        },
        "representations": table2,
        "details": {
            "table": str(table_path.relative_to(ROOT) if table_path.is_relative_to(ROOT) else table_path),
            "table_representation": table.representation,
            "positions": {k: [float(x) for x in p] for k, p in positions.items()},
            "grasps_per_method": n,
            "local_fit": {
                "voxels": [int(v) for v in voxels],
                "reachable_per_voxel_target": cfg.local_samples,
                "attempts": int(sum(d.attempts for d in data)),
                "reachable_fraction": {int(d.voxel): d.reachable / max(d.attempts, 1) for d in data},
                "auto_components": {rep: _auto_components(local[(rep, "auto")], voxels) for rep in REPS},
            },
            "table1_ik_successes": table1,
            "table1_improvement_pct": improvements,
            "fig4": fig4,
            "table2_position": fig_pos_name,
            "table2_paper_sampler": table2_paper,
            "first_ik": first_ik,
            "first_ik_more_sets": [
                {k: v for k, v in st.items() if k in ("ratio_p50", "ratio_mean")}
                | {"gmm_p50_ms": st["gmm"]["p50_ms"], "uniform_p50_ms": st["uniform"]["p50_ms"]}
                for st in sets[1:]
            ],
            "sample_100_gmm_ms": percentiles_ms(t_sample),
            "reachability_1_pose_us_p50": float(np.median(t_reach) * 1e6),
            "seconds": time.perf_counter() - t_start,
        },
    }


def _auto_components(table: ReachabilityTable, voxels: np.ndarray) -> dict[int, int]:
    out = {}
    for v in voxels:
        s = int(table.voxel_slot[v])
        if s >= 0:
            out[int(v)] = int(table.slot_n_components[s])
    return out


# ------------------------------------------------------------------------------------ output


def markdown(headers: list[str], rows: list[list[Any]]) -> str:
    def cell(v: Any) -> str:
        if isinstance(v, float):
            return f"{v:.3g}" if abs(v) < 1000 else f"{v:.0f}"
        return str(v)

    lines = ["| " + " | ".join(headers) + " |", "|" + "|".join("---" for _ in headers) + "|"]
    lines += ["| " + " | ".join(cell(v) for v in r) + " |" for r in rows]
    return "\n".join(lines)


def report(results: dict[str, Any], cfg: Config) -> str:
    out = []
    for name, r in results["robots"].items():
        d = r["details"]
        t1 = d["table1_ik_successes"]
        cols = list(next(iter(t1.values())).keys())
        out.append(f"\n### {name}: Table 1, IK successes of {d['grasps_per_method']} grasps per method")
        rows = [[pos, *[row[c] for c in cols]] for pos, row in t1.items()]
        imp = d["table1_improvement_pct"]
        rows.append(["mean improvement % (named)", "", *[f"{imp[c]:+.1f}" for c in cols[1:]]])
        out.append(markdown(["position", *cols], rows))
        out.append(
            f"best fixed m per position: gmm {imp['gmm_best_fixed_m']:+.1f} %, "
            f"paper {imp['paper_best_fixed_m']:+.1f} % (paper: +73.5 %)"
        )
        f4 = d["fig4"]
        out.append(
            f"\n### {name}: Fig. 4, {f4['n_poses']} poses at '{f4['position']}', "
            f"{f4['n_reachable']} reachable"
        )
        st, le = f4["shipped_table"], f4["local_euler"]
        out.append(
            markdown(
                ["classifier", "precision @ recall 90 %"],
                [
                    [f"raw density ({st['representation']}, shipped)", st["density_precision_at_recall_90"]],
                    [
                        f"calibrated P ({st['representation']}, shipped)",
                        st["calibrated_precision_at_recall_90"],
                    ],
                    ["raw density (euler, local)", le["density_precision_at_recall_90"]],
                    ["calibrated P (euler, local)", le["calibrated_precision_at_recall_90"]],
                ],
            )
        )
        out.append(
            f"paper threshold {le['paper_threshold']} on the euler density: precision "
            f"{le['precision_at_paper_threshold']:.3f}, recall {le['recall_at_paper_threshold']:.3f} "
            "(paper: 0.808 at 0.901)"
        )
        out.append(
            f"\n### {name}: Table 2, IK successes of {d['grasps_per_method']} grasps per representation "
            f"at '{d['table2_position']}'"
        )
        reps = list(r["representations"])
        out.append(
            markdown(
                ["sampler", *reps],
                [
                    ["gmm", *[r["representations"][k] for k in reps]],
                    ["paper", *[d["table2_paper_sampler"][k] for k in reps]],
                ],
            )
        )
        fi = d["first_ik"]
        out.append(
            f"\n### {name}: time to first IK solution, {fi['placements']} placements x "
            f"{fi['trials_per_placement']} trials (batches of {fi['batch']}, "
            f"give up after {fi['max_grasps']})"
        )
        out.append(
            markdown(
                ["sampler", "p50 ms", "mean ms", "p90 ms", "found (trials)", "mean IK calls"],
                [
                    [
                        s,
                        fi[s]["p50_ms"],
                        fi[s]["mean_ms"],
                        fi[s]["p90_ms"],
                        fi[s]["found"],
                        fi[s]["mean_ik_calls"],
                    ]
                    for s in ("gmm", "uniform")
                ],
            )
        )
        out.append(
            f"ratio uniform/gmm: p50 {fi['ratio_p50']:.2f}, mean {fi['ratio_mean']:.2f} "
            "(paper: 41.7/14.3 = 2.92)"
        )
        more = d["first_ik_more_sets"]
        if more:
            out.append(
                f"{len(more)} more sets of {fi['placements']} fresh placements, ratio p50: "
                + ", ".join(f"{m['ratio_p50']:.2f}" for m in more)
                + "; ratio mean: "
                + ", ".join(f"{m['ratio_mean']:.2f}" for m in more)
                + f"; uniform's first grasp solved in {fi['uniform']['first_grasp_solved']:.0%} of the "
                f"headline trials, gmm's in {fi['gmm']['first_grasp_solved']:.0%}"
            )
        out.append(
            f"\nin-process: sample 100 gmm grasps p50 {d['sample_100_gmm_ms']['p50_ms']:.2f} ms; "
            f"reachability of one pose p50 {d['reachability_1_pose_us_p50']:.1f} us; run {d['seconds']:.0f} s"
        )
    return "\n".join(out)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="small sizes, under 60 s")
    ap.add_argument("--json", type=Path, default=None, help="output JSON (default bench/results/paper.json)")
    ap.add_argument("--robots", nargs="+", default=ROBOTS, choices=ROBOTS)
    ap.add_argument("--tables-dir", type=Path, default=ROOT / "tables")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--grasps", type=int, default=None, help="override grasps per method")
    args = ap.parse_args(argv)
    cfg = QUICK if args.quick else FULL
    if args.grasps:
        cfg = replace(cfg, grasps=args.grasps)
    cpu = pin_to_one_core()
    # one BLAS thread: pinned to one core, a multi-threaded BLAS would thrash (sklearn's EM slows 10x)
    limit_threads()
    info = machine_info()

    def log(msg: str) -> None:
        print(msg, file=sys.stderr, flush=True)

    log(
        f"paper reproduction ({'quick' if args.quick else 'full'}), pinned to CPU {cpu}, "
        f"load {info['loadavg_1_5_15']}"
    )
    robots = {name: run_robot(name, cfg, args.tables_dir, args.seed, log) for name in args.robots}
    results = {
        "robots": robots,
        "mode": "quick" if args.quick else "full",
        "config": cfg.__dict__,
        "machine": info,
    }
    print(report(results, cfg))
    path = write_json(args.json or default_json_path("paper"), results)
    log(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
