"""Table queries: the numba kernel against a numpy reference, bounds, voxel models, accuracy."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import pytest

from gmmgrasp.errors import InvalidInputError
from gmmgrasp.kinematics import kinematics_for
from gmmgrasp.reachability import _kernels as K  # noqa: N812  # K reads as the kernels' namespace
from gmmgrasp.reachability import haar_rotations
from gmmgrasp.robots import Robot
from gmmgrasp.tables import ReachabilityTable, load_table
from gmmgrasp.tables.accuracy import accuracy_report, group_report, threshold_for_recall
from gmmgrasp.tables.calibration import class_scores
from gmmgrasp.tables.format import read_table_file, write_table_file

#: A format-1 recalibration map (clipped Bayes probability -> P) for the format-1 query path.
FORMAT1_X = np.array([0.0, 0.1, 0.5, 1.0], np.float32)
FORMAT1_Y = np.array([0.02, 0.15, 0.8, 0.98], np.float32)


@pytest.fixture(scope="module")
def table(tiny_table_path: Path, panda: Robot, tmp_path_factory: pytest.TempPathFactory) -> ReachabilityTable:
    """The tiny build's models as a format-1 table (an isotonic-style map of the clipped Bayes
    probability, each pose answered from its own voxel): the path the numpy reference follows."""
    arrays, meta = read_table_file(tiny_table_path)
    arrays = {**arrays, "calib_x": FORMAT1_X, "calib_y": FORMAT1_Y}
    meta = {**{k: v for k, v in meta.items() if k != "query"}, "format_version": 1}
    path = tmp_path_factory.mktemp("format1") / "panda_tiny_v1.npz"
    write_table_file(path, arrays, meta)
    return load_table(path, panda)


@pytest.fixture(scope="module")
def built(tiny_table_path: Path, panda: Robot) -> ReachabilityTable:
    """The tiny table as the build wrote it (format 2)."""
    return load_table(tiny_table_path, panda)


def _poses(table: ReachabilityTable, n: int, seed: int, margin: float = 0.1) -> np.ndarray:
    rng = np.random.default_rng(seed)
    lo = table.grid.origin - margin
    hi = table.grid.origin + table.resolution * np.asarray(table.grid.shape) + margin
    T = np.zeros((n, 4, 4))
    T[:, :3, 3] = rng.uniform(lo, hi, size=(n, 3))
    T[:, :3, :3] = haar_rotations(n, rng)
    T[:, 3, 3] = 1.0
    return T


def _reference(table: ReachabilityTable, T: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Probability and density per pose from the per-voxel models, in plain numpy."""
    P = np.zeros(len(T))
    dens = np.zeros(len(T))
    for i, Ti in enumerate(T):
        g = table.voxel_gmm(Ti[:3, 3])
        if g is None:
            continue
        x = g.to_coords(Ti[None, :3, :3])
        lh = g.representation.log_haar_density(x)[0]
        if g.params.n_components:
            dens[i] = np.exp(g.params.log_pdf(x)[0])
        else:
            dens[i] = np.exp(lh)
        if g.complement is not None:
            if g.complement.n_components == 0:
                P[i] = g.r_v
            else:
                z = g.complement.log_pdf(x)[0] - lh - g.complement_log_z
                P[i] = 1.0 - min(1.0, (1.0 - g.r_v) * np.exp(z))
        elif g.params.n_components == 0:
            P[i] = g.r_v
        else:
            P[i] = min(1.0, g.r_v * np.exp(g.params.log_pdf(x)[0] - lh - g.log_z))
        if table.calib_x.size:
            P[i] = np.interp(P[i], table.calib_x, table.calib_y)
    return P, dens


def test_query_matches_reference(table: ReachabilityTable) -> None:
    T = _poses(table, 600, 0)
    q = table.query(T)
    P, dens = _reference(table, T)
    np.testing.assert_allclose(q.probability, P, atol=1e-6)
    np.testing.assert_allclose(q.density, dens, rtol=1e-6, atol=1e-12)
    assert np.all((q.probability >= 0) & (q.probability <= 1))
    outside = q.voxel < 0
    assert outside.any() and q.in_workspace.any()
    assert np.all(q.probability[~q.in_workspace] == 0) and np.all(q.density[~q.in_workspace] == 0)
    np.testing.assert_array_equal(q.voxel, table.voxel_index(T[:, :3, 3]))


def test_reachable_poses_score_higher(built: ReachabilityTable, panda: Robot) -> None:
    T = _poses(built, 3000, 1, margin=0.0)
    y = kinematics_for(panda).ik_batch(T, rng=0).success
    q = built.query(T)
    assert y.any() and (~y).any()
    assert q.probability[y].mean() > q.probability[~y].mean() + 0.2
    report = accuracy_report(q.probability, q.density, y)
    assert report["auc"] > 0.75


def test_build_calibration_is_monotone_per_class_and_keeps_its_ranking(built: ReachabilityTable) -> None:
    """The build's format-2 maps increase inside each class band, so a voxel class's ranking
    of poses by score is its ranking by P (without interpolation)."""
    assert built.calib_x.size > 1, built.metadata.get("recalibration")
    assert built.calib_x[0] < 0  # score mode
    for c in range(K.SCORE_CLASSES):
        band = np.abs(built.calib_x - c * K.SCORE_BAND) <= K.SCORE_SPAN
        assert band.sum() >= 2
        # strictly increasing where fitted; a class without fit poses keeps the saturating model map
        assert np.all(np.diff(built.calib_x[band]) > 0) and np.all(np.diff(built.calib_y[band]) >= 0)
    arrays, meta = read_table_file(built.path) if built.path else ({}, {})
    point = ReachabilityTable(arrays, {k: v for k, v in meta.items() if k != "query"}, None)
    T = _poses(point, 3000, 5, margin=0.0)
    cls, score = class_scores(point, T)
    p = point.query(T).probability
    for c in range(K.SCORE_CLASSES):
        sel = (cls == c) & np.isfinite(score)
        if sel.sum() < 2:
            continue
        order = np.argsort(score[sel], kind="stable")
        assert np.all(np.diff(p[sel][order]) >= -1e-6)


def test_query_input_checks(table: ReachabilityTable) -> None:
    T = _poses(table, 3, 2)
    single = table.query(T[0])
    assert single.probability.shape == (1,)
    T[1, 0, 0] = np.nan
    with pytest.raises(InvalidInputError, match="NaN"):
        table.query(T)
    with pytest.raises(InvalidInputError, match="shape"):
        table.query(np.zeros((3, 3, 3)))
    assert table.query(np.zeros((0, 4, 4))).probability.shape == (0,)


def test_voxel_gmm_samples_its_own_voxel(table: ReachabilityTable) -> None:
    slot = int(np.argmax(table.slot_n_components))
    center = table.grid.center(np.array([table.slot_voxel[slot]]))[0]
    g = table.voxel_gmm(center)
    assert g is not None and g.slot == slot
    assert g.weights.sum() == pytest.approx(1.0, abs=1e-5)
    R = g.sample_rotations(500, np.random.default_rng(0))
    assert R.shape == (500, 3, 3)
    np.testing.assert_allclose(
        np.einsum("nji,njk->nik", R, R), np.broadcast_to(np.eye(3), R.shape), atol=1e-9
    )
    # orientations drawn from the voxel's model are more reachable than Haar ones
    T = np.tile(np.eye(4), (500, 1, 1))
    T[:, :3, 3] = center
    T[:, :3, :3] = R
    T_haar = T.copy()
    T_haar[:, :3, :3] = haar_rotations(500, np.random.default_rng(1))
    assert table.query(T).density.mean() > table.query(T_haar).density.mean()
    assert table.voxel_gmm(np.array([10.0, 0.0, 0.0])) is None
    with pytest.raises(InvalidInputError):
        table.voxel_gmm(np.array([np.inf, 0.0, 0.0]))


def test_query_throughput(table: ReachabilityTable) -> None:
    """Not a benchmark (bench/table.py is): a regression guard well below the 1e6 poses/s target."""
    T = _poses(table, 100_000, 3, margin=0.0)
    table.query(T[:10])
    t0 = time.perf_counter()
    table.query(T)
    rate = T.shape[0] / (time.perf_counter() - t0)
    assert rate > 2e5, rate


def test_accuracy_report_on_known_scores() -> None:
    y = np.array([1, 1, 1, 1, 0, 0, 0, 0, 1, 0], dtype=bool)
    p = np.array([0.9, 0.8, 0.7, 0.2, 0.6, 0.1, 0.1, 0.0, 0.95, 0.3])
    r = accuracy_report(p, p, y)
    assert r["precision"] == pytest.approx(4 / 5)  # P >= 0.5: 0.95 0.9 0.8 0.7 0.6
    assert r["recall"] == pytest.approx(4 / 5)
    assert threshold_for_recall(p, y, 0.9) == pytest.approx(0.2)
    assert r["precision_at_recall_90"] == pytest.approx(5 / 7)
    assert r["brier"] == pytest.approx(np.mean((p - y) ** 2))
    assert r["auc"] == pytest.approx(23 / 25)
    assert sum(b["count"] for b in r["calibration"]) == 10


def test_group_report_splits_at_one_threshold() -> None:
    y = np.array([1, 1, 0, 0, 1, 1, 0, 0], dtype=bool)
    p = np.array([0.9, 0.8, 0.1, 0.2, 0.6, 0.3, 0.7, 0.1])
    first = np.arange(8) < 4
    r = group_report(p, y, {"a": first, "b": ~first, "none": np.zeros(8, dtype=bool)}, 0.5)
    a, b, none = (r["groups"][k] for k in ("a", "b", "none"))
    assert r["threshold"] == 0.5
    assert (a["precision_at_threshold"], a["recall_at_threshold"], a["auc"]) == (1.0, 1.0, 1.0)
    # group b: P >= 0.5 picks 0.6 (reachable) and 0.7 (not); 0.3 (reachable) is missed
    assert b["precision_at_threshold"] == pytest.approx(0.5)
    assert b["recall_at_threshold"] == pytest.approx(0.5)
    assert b["brier"] == pytest.approx(np.mean((p[4:] - y[4:]) ** 2))
    assert none["n_poses"] == 0 and none["brier"] is None and none["auc"] is None


def test_voxel_gmm_widens_the_files_values_exactly(table: ReachabilityTable, tiny_table_path: Path) -> None:
    """The table keeps the file's float32 mixtures (Cholesky factors as packed lower triangles) and
    float64 packed precision factors; a voxel's model is the file's values widened, bit for bit."""
    arrays, _ = read_table_file(tiny_table_path)
    d = table.rep.dim
    assert table._means.dtype == table._weights.dtype == table._chol.dtype == np.float32
    assert table._chol.shape[-1] == table._prec.shape[-1] == d * (d + 1) // 2
    assert table._prec.dtype == np.float64
    for slot in np.flatnonzero(table.slot_c_n_components > 0)[:20]:
        g = table.voxel_gmm(table.grid.center(np.array([table.slot_voxel[slot]]))[0])
        assert g is not None and g.complement is not None
        m, mc = int(table.slot_n_components[slot]), int(table.slot_c_n_components[slot])
        for got, want in (
            (g.weights, arrays["weights"][slot, :m]),
            (g.means, arrays["means"][slot, :m]),
            (g.chol, arrays["chol"][slot, :m]),
            (g.complement.chol, arrays["c_chol"][slot, :mc]),
            (g.complement.means, arrays["c_means"][slot, :mc]),
        ):
            assert got.dtype == np.float64
            np.testing.assert_array_equal(got, want.astype(np.float64))
    # what stays in memory per slot: 1152 B for D = 3 and M = Mc = 6 (was 1776 with float64 copies)
    kept = (table._weights, table._means, table._chol, table._log_coef, table._prec)
    kept_c = (table._c_weights, table._c_means, table._c_chol, table._c_log_coef, table._c_prec)
    per_slot = sum(a.nbytes for a in (*kept, *kept_c)) / table.n_slots
    M, Mc = table._weights.shape[1], table._c_weights.shape[1]
    assert per_slot == (M + Mc) * (4 + 4 * d + 4 * d * (d + 1) // 2 + 8 + 8 * d * (d + 1) // 2)
