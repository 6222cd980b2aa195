"""Grasp samplers over a TSR set: ``uniform`` (Berenson), ``gmm`` (TSR x reachability), ``paper``.

All three take the object pose ``T_base_object`` ``(4, 4)``, a ``TSRSet`` whose ``T0_w`` are in the
object frame, a loaded ``ReachabilityTable`` and a ``numpy.random.Generator``; all are vectorised (no
Python loop per grasp) and deterministic for a generator state. Each returns ``GraspSamples``: poses
``T_base_tcp = T_base_object @ T0_w @ Tw(d) @ Tw_e`` with the table's calibrated probability.

* ``uniform``: pick a TSR in proportion to its weight (volume), draw ``d`` uniform in its bounds; the
  paper's baseline. Returned in draw order.
* ``gmm``: draw ``C = clip(candidates_per_grasp * n, min_candidates, max_candidates)`` uniform
  candidates, look up each candidate's *own* voxel (so grasps spread over several voxels are scored
  where they are), and draw ``n`` of them without replacement with probability proportional to
  ``P ** probability_exponent``, ``P`` the calibrated probability (Efraimidis-Spirakis keys
  ``log(u) / w``: one vectorised pass and a partial sort). With exponent 1 the draws approximate the
  product "TSR-uniform x reachability" (uniform grasps conditioned on reachable); the default 4
  tempers it towards the most reachable grasps, because the table's P is a coarse per-voxel estimate
  and proportional resampling keeps many P ~ 0.3-0.5 candidates that IK then rejects (measured in
  bench/paper.py, which reports both). Zero-probability candidates come last, in random order, only
  when fewer than ``n`` have a positive probability. The result is ordered by probability, highest
  first (reachable grasps first).
* ``paper``: the paper's variant, kept for the reproduction. One mixture, the voxel that holds the
  object's origin, in the table's own representation (Euler angles for a paper-style table). Draw
  orientations ``R_base_tcp`` from it, express each in every TSR's frame
  (``R_w = (R_base_object R0_w)^T R_base_tcp Rw_e^T``), and keep it for the TSR whose roll-pitch-yaw box
  it is closest to if that angular excess is at most ``paper_angle_tolerance``; the kept orientation
  is snapped onto the box (nearest point, so the grasp lies exactly in the TSR) and its translation
  drawn uniform in the TSR's translation bounds. Rounds of ``paper_draws_per_round`` draws repeat up to
  ``paper_max_rounds``; grasps still missing are filled with uniform TSR samples (``n_fallback``).
  Deviations from the paper: the paper conditions the Gaussian on the TSR in the object frame in a
  way it does not spell out; a TSR with zero-width angle bounds (the can's side grasps fix roll and
  pitch) has probability zero under any density, so some tolerance is unavoidable, and we use
  rejection within a tolerance plus projection. Positions are not drawn from the GMM (the table's GMMs
  are over orientation only, as in the paper). Draw order is kept.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
import numpy.typing as npt
from pydantic import BaseModel, ConfigDict, Field

from gmmgrasp.errors import InvalidInputError
from gmmgrasp.grasps.tsr import TWO_PI, TSRSet, matrices_to_rpy
from gmmgrasp.se3 import FloatArray
from gmmgrasp.tables.table import ReachabilityQuery, ReachabilityTable

IntArray = npt.NDArray[np.int64]
BoolArray = npt.NDArray[np.bool_]

SamplerName = Literal["uniform", "gmm", "paper"]
SAMPLERS: tuple[SamplerName, ...] = ("uniform", "gmm", "paper")

# Below this every weight counts as zero; keeps log(u) / w finite and orders zero-weight candidates by u.
_TINY_WEIGHT = 1e-300


class SamplerOptions(BaseModel):
    """Tunables of the grasp samplers."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    candidates_per_grasp: int = Field(
        default=20, ge=1, le=1000, description="gmm: uniform TSR candidates drawn per requested grasp"
    )
    min_candidates: int = Field(default=100, ge=1, description="gmm: least candidates drawn")
    max_candidates: int = Field(
        default=20000, ge=1, description="gmm: most candidates drawn (bounds time and memory)"
    )
    probability_exponent: float = Field(
        default=4.0,
        ge=0.0,
        le=64.0,
        description="gmm: candidates are drawn with weight P**exponent; 1 samples the product "
        "'TSR x reachability' exactly, larger values concentrate on the most reachable grasps (at 4 a "
        "candidate with P = 0.5 weighs 1/16 of one with P = 1), 0 is uniform",
    )
    paper_angle_tolerance: float = Field(
        default=0.15,
        gt=0.0,
        le=math.pi,
        description="paper: largest roll-pitch-yaw excess (norm) of a GMM orientation to a TSR, [rad]",
    )
    paper_draws_per_round: int = Field(default=20000, ge=1, description="paper: GMM draws per round")
    paper_max_rounds: int = Field(default=10, ge=1, description="paper: rounds before uniform fill")


@dataclass(frozen=True, eq=False)
class GraspSamples:
    """``N`` grasps for one object pose; every array has ``N`` rows, index ``i`` is one grasp.

    * ``T_base_tcp`` ``(N, 4, 4)``: TCP pose in the robot's base frame, [m];
    * ``probability`` ``(N,)``: calibrated P(reachable | pose) from the table, in [0, 1];
    * ``density`` ``(N,)``: the raw mixture density (the paper's score), representation units;
    * ``in_workspace`` ``(N,)``: the pose's voxel has a model;
    * ``tsr_index`` ``(N,)``: which TSR of the set the grasp came from;
    * ``displacement`` ``(N, 6)``: its TSR displacement (x, y, z [m], roll, pitch, yaw [rad]);
    * ``sampler``; ``n_candidates``: candidate poses scored (gmm) or orientations drawn (paper);
      ``n_fallback``: grasps the paper sampler had to fill with uniform samples.
    """

    T_base_tcp: FloatArray
    probability: FloatArray
    density: FloatArray
    in_workspace: BoolArray
    tsr_index: IntArray
    displacement: FloatArray
    sampler: SamplerName
    n_candidates: int
    n_fallback: int = 0

    def __len__(self) -> int:
        return int(self.T_base_tcp.shape[0])


def _check_n(n: int) -> int:
    if isinstance(n, bool) or not isinstance(n, int | np.integer) or n < 1:
        raise InvalidInputError(f"number of grasps must be an integer >= 1, got {n!r}", field="n")
    return int(n)


def _result(
    tsr_set: TSRSet,
    T_base_object: FloatArray,
    idx: IntArray,
    d: FloatArray,
    table: ReachabilityTable,
    sampler: SamplerName,
    n_candidates: int,
    n_fallback: int = 0,
    query: ReachabilityQuery | None = None,
) -> GraspSamples:
    T = tsr_set.displacements_to_transforms(idx, d, T_base_object)
    q = query if query is not None else table.query(T)
    return GraspSamples(
        T_base_tcp=T,
        probability=q.probability,
        density=q.density,
        in_workspace=q.in_workspace,
        tsr_index=idx,
        displacement=d,
        sampler=sampler,
        n_candidates=n_candidates,
        n_fallback=n_fallback,
    )


def sample_uniform(
    tsr_set: TSRSet, T_base_object: FloatArray, n: int, table: ReachabilityTable, rng: np.random.Generator
) -> GraspSamples:
    """Berenson's uniform TSR sampling; ``n`` grasps in draw order, scored by the table."""
    n = _check_n(n)
    T, idx, d = tsr_set.sample_with_displacements(n, rng, T_base_object)
    q = table.query(T)
    return GraspSamples(T, q.probability, q.density, q.in_workspace, idx, d, "uniform", n)


def weighted_sample_without_replacement(weights: FloatArray, n: int, rng: np.random.Generator) -> IntArray:
    """``n`` distinct indices drawn with probability proportional to ``weights`` (Efraimidis-Spirakis).

    Key ``log(u) / w`` per item, the ``n`` largest keys win (one pass plus a partial sort). Items of
    weight 0 get the keys of a vanishing weight, so they come only after every positive one, in random
    order. Returned in descending key order.
    """
    m = weights.shape[0]
    u = 1.0 - rng.random(m)  # (0, 1]: log(u) is finite
    keys = np.log(u) / np.maximum(weights, _TINY_WEIGHT)
    top = np.arange(m) if n >= m else np.argpartition(-keys, n - 1)[:n]
    return np.asarray(top[np.argsort(-keys[top], kind="stable")], dtype=np.int64)


def sample_gmm(
    tsr_set: TSRSet,
    T_base_object: FloatArray,
    n: int,
    table: ReachabilityTable,
    rng: np.random.Generator,
    options: SamplerOptions | None = None,
) -> GraspSamples:
    """TSR x reachability: ``n`` of many uniform candidates, resampled by calibrated probability."""
    n = _check_n(n)
    o = options or SamplerOptions()
    c = max(n, min(max(n * o.candidates_per_grasp, o.min_candidates), o.max_candidates))
    T, idx, d = tsr_set.sample_with_displacements(c, rng, T_base_object)
    q = table.query(T)
    weights = q.probability if o.probability_exponent == 1.0 else q.probability**o.probability_exponent
    pick = weighted_sample_without_replacement(weights, n, rng)
    # highest probability first; the key order from the draw breaks ties (e.g. among zeros)
    pick = pick[np.argsort(-q.probability[pick], kind="stable")]
    picked = ReachabilityQuery(q.probability[pick], q.density[pick], q.in_workspace[pick], q.voxel[pick])
    return GraspSamples(
        T_base_tcp=T[pick],
        probability=picked.probability,
        density=picked.density,
        in_workspace=picked.in_workspace,
        tsr_index=idx[pick],
        displacement=d[pick],
        sampler="gmm",
        n_candidates=c,
    )


def _snap_rotations_to_box(
    Rw: FloatArray, lower: FloatArray, upper: FloatArray
) -> tuple[FloatArray, FloatArray]:
    """For rotations ``(N, 3, 3)`` in a TSR's ``w`` frame: nearest roll-pitch-yaw in the box and excess.

    Both roll-pitch-yaw solutions are tried; per pose the one with the smaller excess norm wins. Each
    angle is snapped onto its arc (nearest end when outside). Returns ``(rpy (N, 3), excess (N,))``.
    """
    width = upper - lower
    rpy1 = matrices_to_rpy(Rw)
    rpy2 = np.stack([rpy1[:, 0] + math.pi, math.pi - rpy1[:, 1], rpy1[:, 2] + math.pi], axis=1)
    best_rpy = np.empty_like(rpy1)
    best_ex = np.full(rpy1.shape[0], np.inf)
    for rpy in (rpy1, rpy2):
        rel = (rpy - lower) % TWO_PI  # angle relative to the arc start, in [0, 2 pi)
        past = rel - width
        inside = past <= 0.0
        to_lower = TWO_PI - rel  # going backwards to the start
        snapped_rel = np.where(inside, rel, np.where(past <= to_lower, width, 0.0))
        ex = np.where(inside, 0.0, np.minimum(past, to_lower))
        norm = np.linalg.norm(ex, axis=1)
        better = norm < best_ex
        best_ex = np.where(better, norm, best_ex)
        best_rpy = np.where(better[:, None], lower + snapped_rel, best_rpy)
    return best_rpy, best_ex


def sample_paper(
    tsr_set: TSRSet,
    T_base_object: FloatArray,
    n: int,
    table: ReachabilityTable,
    rng: np.random.Generator,
    options: SamplerOptions | None = None,
) -> GraspSamples:
    """The paper's sampler: orientations from the object voxel's mixture, kept when they fit a TSR."""
    n = _check_n(n)
    o = options or SamplerOptions()
    gmm = table.voxel_gmm(T_base_object[:3, 3])
    if gmm is None:
        # no model at the object's position: nothing to draw from, the paper would fall back to uniform
        idx, d = tsr_set.sample_displacements(n, rng)
        return _result(tsr_set, T_base_object, idx, d, table, "paper", 0, n_fallback=n)
    T_base_w = np.asarray(T_base_object @ tsr_set.T0_w, dtype=np.float64)  # (K, 4, 4)
    R_w_base = np.swapaxes(T_base_w[:, :3, :3], 1, 2)
    R_e_w = np.swapaxes(tsr_set.Tw_e[:, :3, :3], 1, 2)
    K = len(tsr_set)
    got_idx: list[IntArray] = []
    got_d: list[FloatArray] = []
    have = 0
    drawn = 0
    for _ in range(o.paper_max_rounds):  # bounded rounds; each round is vectorised over its draws
        R = gmm.sample_rotations(o.paper_draws_per_round, rng)
        drawn += R.shape[0]
        best_k = np.zeros(R.shape[0], dtype=np.int64)
        best_ex = np.full(R.shape[0], np.inf)
        best_rpy = np.zeros((R.shape[0], 3))
        for k in range(K):  # K TSRs (a handful)
            Rw = R_w_base[k] @ R @ R_e_w[k]
            rpy, ex = _snap_rotations_to_box(Rw, tsr_set.lower[k, 3:], tsr_set.upper[k, 3:])
            better = ex < best_ex
            best_k = np.where(better, k, best_k)
            best_ex = np.where(better, ex, best_ex)
            best_rpy = np.where(better[:, None], rpy, best_rpy)
        keep = np.flatnonzero(best_ex <= o.paper_angle_tolerance)[: n - have]
        if keep.size:
            k_idx = best_k[keep]
            lo, hi = tsr_set.lower[k_idx, :3], tsr_set.upper[k_idx, :3]
            xyz = lo + rng.random((keep.size, 3)) * (hi - lo)
            got_idx.append(k_idx)
            got_d.append(np.concatenate([xyz, best_rpy[keep]], axis=1))
            have += keep.size
        if have >= n:
            break
    n_fallback = n - have
    if n_fallback:
        idx, d = tsr_set.sample_displacements(n_fallback, rng)
        got_idx.append(idx)
        got_d.append(d)
    return _result(
        tsr_set,
        T_base_object,
        np.concatenate(got_idx),
        np.concatenate(got_d),
        table,
        "paper",
        drawn,
        n_fallback=n_fallback,
    )
