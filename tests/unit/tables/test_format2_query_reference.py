"""The format-2 query kernels share work between a pose's interpolation corners (one quaternion per
pose, the own voxel's mixture reused, no log-Haar density where a two-mixture score has none): they
must answer as the kernels before that change (``format2_reference_kernels``, a frozen copy) do, bit
for bit, on every shipped robot's table: 12,000 poses over its sampled voxels, 3,000 on voxel centres
and faces (zero simplex weights, tied fractions) and off the grid; with and without interpolation;
and through the base-frame kernels and the lookup rows."""

from __future__ import annotations

import importlib.util
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np
import pytest

from gmmgrasp.reachability import _kernels as K  # noqa: N812  # K reads as the kernels' namespace
from gmmgrasp.reachability.sampling import haar_rotations
from gmmgrasp.registry import load_registry
from gmmgrasp.tables import ReachabilityTable

TABLES = Path(__file__).resolve().parents[3] / "tables"
ROBOTS = ["panda", "baxter_left", "ur5"]


def _reference() -> ModuleType:
    path = Path(__file__).with_name("format2_reference_kernels.py")
    spec = importlib.util.spec_from_file_location("format2_reference_kernels", path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


REF = _reference()


@pytest.fixture(scope="module", params=ROBOTS)
def table(request: pytest.FixtureRequest) -> ReachabilityTable:
    loaded = load_registry(TABLES, [request.param]).get(request.param)
    assert loaded.table is not None
    return loaded.table


def _model(t: ReachabilityTable) -> tuple[Any, ...]:
    """The kernels' model arguments after ``code, dim`` (``ReachabilityTable.query_poses``' order)."""
    return (
        t.slot_ref_quat, t._log_coef, t._kmeans, t._prec, t._log_scale, t._uniform, t.slot_c_n_components,
        t._c_log_coef, t._c_kmeans, t._c_prec, t._c_log_scale, t._r_v, t.calib_x, t.calib_y,
    )  # fmt: skip


def _poses(t: ReachabilityTable, rng: np.random.Generator) -> np.ndarray:
    sampled = np.flatnonzero(t.voxel_slot >= -1)
    n_random, n_faces = 12_000, 3_000
    n = n_random + n_faces
    T = np.tile(np.eye(4), (n, 1, 1))
    T[:, :3, :3] = haar_rotations(n, rng)
    v = rng.choice(sampled, size=n)
    corner = t.grid.lower_corner(v)
    T[:n_random, :3, 3] = corner[:n_random] + t.resolution * rng.random((n_random, 3))
    # centres, faces and edges: fractions 0, 0.5 and ties between axes
    frac = rng.choice([0.0, 0.25, 0.5, 0.75], size=(n_faces, 3))
    T[n_random:, :3, 3] = corner[n_random:] + t.resolution * frac
    T[n - 200 :, :3, 3] += rng.choice([-1.0, 1.0], size=(200, 3)) * 5.0  # off the grid
    return T


def _query(
    module: ModuleType, t: ReachabilityTable, T: np.ndarray, interpolate: bool
) -> tuple[np.ndarray, ...]:
    n = T.shape[0]
    out = (np.empty(n), np.empty(n), np.empty(n, dtype=np.int64), np.empty(n, dtype=np.bool_))
    module.query_kernel(
        T, t.grid.origin, t.grid.resolution, t._shape, t.voxel_slot, t.rep.code, t.rep.dim, *_model(t),
        interpolate, *out,
    )  # fmt: skip
    return out


@pytest.mark.parametrize("interpolate", [True, False])
def test_query_kernel_answers_as_the_reference(table: ReachabilityTable, interpolate: bool) -> None:
    T = _poses(table, np.random.default_rng(11))
    assert T.shape[0] >= K.ORDER_MIN_BATCH  # the batch is visited voxel by voxel; its head is not
    for batch in (T, T[: K.ORDER_MIN_BATCH - 1]):
        new = _query(K, table, batch, interpolate)
        ref = _query(REF, table, batch, interpolate)
        assert (ref[0] > 0.0).mean() > 0.3  # not vacuous
        np.testing.assert_array_equal(new[0].view(np.uint64), ref[0].view(np.uint64))  # P, bit for bit
        np.testing.assert_array_equal(new[1].view(np.uint64), ref[1].view(np.uint64))  # raw log-density
        np.testing.assert_array_equal(new[2], ref[2])
        np.testing.assert_array_equal(new[3], ref[3])


def test_frames_kernels_and_lookup_rows_answer_as_the_reference(table: ReachabilityTable) -> None:
    t = table
    rng = np.random.default_rng(12)
    Tt = _poses(t, rng)[::25]  # 600 TCP poses
    Tb = np.tile(np.eye(4), (8, 1, 1))
    Tb[1:, :3, :3] = haar_rotations(7, rng)
    Tb[1:, :3, 3] = rng.uniform(-0.05, 0.05, (7, 3))
    grid = (t.grid.origin, t.grid.resolution, t._shape, t.voxel_slot)
    modules: tuple[ModuleType, ModuleType] = (K, REF)
    for interpolate in (True, False):
        answers = []
        for module in modules:
            p = np.zeros((8, Tt.shape[0]))
            module.query_from_frames_kernel(Tb, Tt, *grid, t.rep.code, t.rep.dim, *_model(t), interpolate, p)
            answers.append(p)
        np.testing.assert_array_equal(answers[0].view(np.uint64), answers[1].view(np.uint64))
    slots = np.arange(0, t._r_v.shape[0], max(1, t._r_v.shape[0] // 40), dtype=np.int64)
    node_R = haar_rotations(64, rng)
    rows = []
    for module in modules:
        values = np.zeros((t._r_v.shape[0], node_R.shape[0]), dtype=np.uint8)
        built = np.zeros(t._r_v.shape[0], dtype=np.bool_)
        module.build_lookup_rows(slots, node_R, t.rep.code, t.rep.dim, *_model(t), values, built)
        rows.append(values)
    np.testing.assert_array_equal(rows[0], rows[1])


@pytest.mark.parametrize("dim", [3, 4])
def test_mixture_log_density_answers_as_the_reference(dim: int) -> None:
    """The unrolled 3-D Mahalanobis term and the one-term log-sum-exp, on random mixtures with padding."""
    rng = np.random.default_rng(13)
    n, m, packed = 4000, 6, dim * (dim + 1) // 2
    x = rng.normal(size=(n, dim))
    slot = rng.integers(-1, 50, size=n)
    log_coef = rng.normal(size=(50, m))
    log_coef[rng.random((50, m)) < 0.4] = -np.inf  # padding components; some slots keep one term
    means = rng.normal(size=(50, m, dim)).astype(np.float32)
    prec = rng.normal(size=(50, m, packed)) * 3.0
    modules: tuple[ModuleType, ModuleType] = (K, REF)
    new, ref = (mod.mixture_logpdf_batch(x, slot, log_coef, means, prec) for mod in modules)
    assert np.isfinite(ref).mean() > 0.5
    np.testing.assert_array_equal(new.view(np.uint64), ref.view(np.uint64))
