"""The base-frame kernels (``query_from_frames_kernel``, ``lookup_from_frames_kernel``) tell a voxel
off the grid from the file's slot codes (-1 sampled and empty, -2 not sampled), on the shipped panda
table, whose grid holds both: only pairs off the grid are skipped, the others are answered."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from gmmgrasp.reachability import _kernels as K  # noqa: N812  # K reads as the kernels' namespace
from gmmgrasp.registry import load_registry
from gmmgrasp.tables import ReachabilityTable
from gmmgrasp.tables.format import SLOT_EMPTY, SLOT_NOT_SAMPLED
from gmmgrasp.tables.lookup import N_ALPHA, N_BETA, N_GAMMA

TABLES = Path(__file__).resolve().parents[3] / "tables"


@pytest.fixture(scope="module")
def table() -> ReachabilityTable:
    loaded = load_registry(TABLES, ["panda"]).get("panda")
    assert loaded.table is not None
    return loaded.table


def _frames(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Upright bases around the robot and TCP poses from inside the grid to beyond it."""
    Tb = np.tile(np.eye(4), (40, 1, 1))
    Tb[:, :3, :3] = Rotation.from_euler("z", rng.uniform(-np.pi, np.pi, (40, 1))).as_matrix()
    Tb[:, :2, 3] = rng.uniform(-0.6, 0.6, (40, 2))
    Tt = np.tile(np.eye(4), (48, 1, 1))
    Tt[:, :3, :3] = Rotation.random(48, random_state=7).as_matrix()
    Tt[:, :3, 3] = rng.uniform([-0.2, -0.8, -0.2], [1.2, 0.8, 1.3], (48, 3))
    return Tb, Tt


def _slot_codes(table: ReachabilityTable, Tb: np.ndarray, Tt: np.ndarray) -> np.ndarray:
    """The slot code of every pair's voxel (numpy), ``K.OUTSIDE`` off the grid."""
    p = np.einsum("nji,nkj->nki", Tb[:, :3, :3], Tt[None, :, :3, 3] - Tb[:, None, :3, 3])
    f = (p - table.grid.origin) / table.grid.resolution
    shape = np.asarray(table._shape)
    inside = np.all((f >= 0.0) & (f < shape), axis=2)
    idx = np.where(inside[..., None], f, 0.0).astype(np.int64)
    codes = table.voxel_slot[(idx[..., 0] * shape[1] + idx[..., 1]) * shape[2] + idx[..., 2]]
    return np.where(inside, codes, K.OUTSIDE)


def test_the_grid_codes_are_told_from_off_the_grid(table: ReachabilityTable) -> None:
    assert K.OUTSIDE not in (SLOT_EMPTY, SLOT_NOT_SAMPLED)
    Tb, Tt = _frames(np.random.default_rng(5))
    codes = _slot_codes(table, Tb, Tt)
    # the scene is not vacuous: every kind of pair occurs
    assert {K.OUTSIDE, SLOT_EMPTY, SLOT_NOT_SAMPLED} <= set(np.unique(codes).tolist()) and (codes >= 0).any()
    t = table
    for interpolate in (True, False):
        probability = np.zeros(codes.shape)
        exact = K.lookup_from_frames_kernel(
            Tb, Tt, t.grid.origin, t.grid.resolution, t._shape, t.voxel_slot, N_ALPHA, N_BETA, N_GAMMA,
            np.zeros((t.n_slots, N_ALPHA * N_BETA * N_GAMMA), dtype=np.uint8),
            np.zeros(t.n_slots, dtype=np.bool_), t.rep.code, t.rep.dim, t.slot_ref_quat, t._log_coef,
            t._kmeans, t._prec, t._log_scale, t._uniform, t.slot_c_n_components, t._c_log_coef,
            t._c_kmeans, t._c_prec, t._c_log_scale, t._r_v, t.calib_x, t.calib_y, interpolate, probability,
        )  # fmt: skip
        # no row built: every pair on the grid is evaluated exactly (empty voxels too when interpolating)
        answered = codes != K.OUTSIDE if interpolate else codes >= 0
        assert exact == int(answered.sum())
        exact_p = np.zeros(codes.shape)
        K.query_from_frames_kernel(
            Tb, Tt, t.grid.origin, t.grid.resolution, t._shape, t.voxel_slot, t.rep.code, t.rep.dim,
            t.slot_ref_quat, t._log_coef, t._kmeans, t._prec, t._log_scale, t._uniform,
            t.slot_c_n_components, t._c_log_coef, t._c_kmeans, t._c_prec, t._c_log_scale, t._r_v,
            t.calib_x, t.calib_y, interpolate, exact_p,
        )  # fmt: skip
        assert np.array_equal(probability, exact_p)  # no row: the lookup answers as the exact query
        assert not probability[codes == K.OUTSIDE].any()
