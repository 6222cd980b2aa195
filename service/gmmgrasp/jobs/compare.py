"""The four rotation representations fitted to the same IK data, compared like the paper's Table 2.

For a random sample of non-empty voxels, one set of IK-labelled Haar poses is collected per voxel
and every representation is fitted to it. Reported per representation:

* held-out log-likelihood of reachable rotations *on SO(3)*, ``log(p(x) / (Z h(x)))`` in nats
  relative to the uniform (Haar) model: the only log-likelihood comparable across charts (the raw
  densities live in different coordinates);
* accuracy of the calibrated probability on fresh poses labelled by the thorough IK oracle
  (precision at 90 % recall, Brier, AUC);
* the paper's metric: the fraction of orientations sampled from each voxel's GMM that IK solves.
"""

from __future__ import annotations

import math
import time
from typing import Any

import numpy as np
import numpy.typing as npt

from gmmgrasp.jobs.build import BuildPlan, plan_build
from gmmgrasp.jobs.chunk import collect_voxel, voxel_coords, voxel_rng
from gmmgrasp.jobs.options import BuildOptions
from gmmgrasp.kinematics import ArmKinematics, kinematics_for
from gmmgrasp.reachability.gmm import FitResult, fit_voxel
from gmmgrasp.reachability.representations import REPRESENTATIONS, Representation
from gmmgrasp.reachability.sampling import random_poses_in_boxes
from gmmgrasp.robots import load_robot
from gmmgrasp.tables.accuracy import accuracy_report

FloatArray = npt.NDArray[np.float64]


def calibrated_probability(
    x: FloatArray, rep: Representation, fit: FitResult, complement: FitResult | None, r_v: float
) -> FloatArray:
    """The table's calibrated probability for coordinates ``x`` ``(N, D)`` of one voxel (numpy)."""
    lh = rep.log_haar_density(x)
    if complement is not None:
        if complement.params.n_components == 0:
            return np.full(x.shape[0], r_v)
        z = complement.params.log_pdf(x) - lh - complement.log_z + math.log1p(-r_v)
        return np.asarray(1.0 - np.minimum(1.0, np.exp(np.minimum(z, 0.0))))
    if fit.params.n_components == 0:
        return np.full(x.shape[0], r_v)
    z = fit.params.log_pdf(x) - lh - fit.log_z + math.log(r_v)
    return np.asarray(np.minimum(1.0, np.exp(np.minimum(z, 0.0))))


def compare_representations(
    options: BuildOptions,
    n_voxels: int = 40,
    test_poses_per_voxel: int = 200,
    samples_per_voxel_check: int = 100,
    held_out_fraction: float = 0.2,
    seed: int = 0,
) -> dict[str, Any]:
    """Fit every representation on the same data of ``n_voxels`` random non-empty voxels."""
    robot = load_robot(options.robot)
    kin = kinematics_for(robot)
    plan = plan_build(robot, kin, options)
    rng = np.random.default_rng(seed)
    voxels = _sample_voxels(kin, plan, options, rng, n_voxels, test_poses_per_voxel, held_out_fraction)
    rows = {
        name: _score(rep, voxels, kin, plan.grid.resolution, options, samples_per_voxel_check, seed)
        for name, rep in REPRESENTATIONS.items()
    }
    haar_success = float(np.mean(np.concatenate([v["y"] for v in voxels]))) if voxels else float("nan")
    best = max(rows, key=lambda k: rows[k]["held_out_loglik_so3"]) if rows else None
    return {
        "robot": robot.name,
        "voxels": len(voxels),
        "samples_per_voxel": options.samples,
        "test_poses": int(sum(v["y"].size for v in voxels)),
        "haar_ik_success": haar_success,
        "representations": rows,
        "best_by_held_out_loglik": best,
    }


def _sample_voxels(
    kin: ArmKinematics,
    plan: BuildPlan,
    options: BuildOptions,
    rng: np.random.Generator,
    n_voxels: int,
    test_poses_per_voxel: int,
    held_out_fraction: float,
) -> list[dict[str, Any]]:
    """Up to ``n_voxels`` random voxels with >= 20 reachable samples: training, held-out and
    unreachable rotations, and test poses labelled by the IK oracle."""
    voxels: list[dict[str, Any]] = []
    for v in rng.permutation(np.flatnonzero(plan.candidate)):
        if len(voxels) >= n_voxels:
            break
        lower = plan.grid.lower_corner(np.array([v]))[0]
        vrng = voxel_rng(options.seed, int(v))
        s = collect_voxel(kin, lower, plan.grid.resolution, options, options.ik, vrng)
        if s.reachable < 20:
            continue
        n_hold = max(5, int(held_out_fraction * s.R_reachable.shape[0]))
        T_test = random_poses_in_boxes(
            np.broadcast_to(lower, (test_poses_per_voxel, 3)), plan.grid.resolution, rng
        )
        y = kin.ik_batch(T_test, options=options.oracle_ik, rng=int(rng.integers(2**62))).success
        voxels.append(
            {
                "voxel": int(v),
                "lower": lower,
                "r_v": s.reachable / s.attempts,
                "R_train": s.R_reachable[n_hold:],
                "R_hold": s.R_reachable[:n_hold],
                "R_unreach": s.R_unreachable,
                "T_test": T_test,
                "y": y,
            }
        )
    return voxels


def _score(
    rep: Representation,
    voxels: list[dict[str, Any]],
    kin: ArmKinematics,
    resolution: float,
    options: BuildOptions,
    samples_per_voxel_check: int,
    seed: int,
) -> dict[str, Any]:
    """One representation's row: held-out log-likelihood, classifier accuracy, GMM-sample IK success."""
    ll: list[float] = []
    P_all: list[FloatArray] = []
    d_all: list[FloatArray] = []
    y_all: list[npt.NDArray[np.bool_]] = []
    sample_ok = sample_n = 0
    fit_s = 0.0
    for vox in voxels:
        frng = np.random.default_rng([seed, vox["voxel"]])
        t0 = time.perf_counter()
        X, q_ref = voxel_coords(vox["R_train"], rep)
        fit = fit_voxel(X, rep, options.gmm, frng)
        comp = None
        if vox["r_v"] > options.complement_threshold:
            comp = fit_voxel(rep.to_coords(vox["R_unreach"], q_ref), rep, options.gmm, frng)
        fit_s += time.perf_counter() - t0
        if fit.params.n_components == 0:
            continue
        xh = rep.to_coords(vox["R_hold"], q_ref)
        ll.append(float(np.mean(fit.params.log_pdf(xh) - rep.log_haar_density(xh) - fit.log_z)))
        T = vox["T_test"]
        xt = rep.to_coords(T[:, :3, :3], q_ref)
        P_all.append(calibrated_probability(xt, rep, fit, comp, vox["r_v"]))
        d_all.append(np.exp(fit.params.log_pdf(xt)))
        y_all.append(vox["y"])
        # the paper's Table 2: IK success of orientations drawn from the voxel's GMM
        xs = fit.params.sample(samples_per_voxel_check, frng)
        lowers = np.broadcast_to(vox["lower"], (samples_per_voxel_check, 3))
        Ts = random_poses_in_boxes(lowers, resolution, frng)
        Ts[:, :3, :3] = rep.from_coords(xs, q_ref)
        ok = kin.ik_batch(Ts, options=options.oracle_ik, rng=int(frng.integers(2**62))).success
        sample_ok += int(ok.sum())
        sample_n += ok.size
    acc = accuracy_report(np.concatenate(P_all), np.concatenate(d_all), np.concatenate(y_all))
    return {
        "held_out_loglik_so3": float(np.mean(ll)),
        "precision_at_recall_90": acc["precision_at_recall_90"],
        "brier": acc["brier"],
        "auc": acc["auc"],
        "density_precision_at_recall_90": acc["density_precision_at_recall_90"],
        "gmm_sample_ik_success": sample_ok / max(sample_n, 1),
        "fit_seconds_per_voxel": fit_s / max(len(voxels), 1),
    }
