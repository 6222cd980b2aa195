"""Every consistency rule of a table's arrays refuses a file that breaks it, naming the rule.

Each case corrupts one array of the shipped ur5 table (read by the real reader) and expects the
``TableError`` of check ``consistency`` with its message; a table that breaks two rules names the
first (the order in which ``ReachabilityTable`` checks them).
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt
import pytest

from gmmgrasp.errors import TableError
from gmmgrasp.tables.format import read_table_file
from gmmgrasp.tables.table import ReachabilityTable

UR5 = Path(__file__).resolve().parents[3] / "tables" / "ur5.npz"
Arrays = dict[str, npt.NDArray[Any]]


@pytest.fixture(scope="module")
def ur5() -> tuple[Arrays, dict[str, Any]]:
    return read_table_file(UR5)


def _first_used(a: Arrays, prefix: str = "") -> int:
    return int(np.argmax(a[f"slot_{prefix}n_components"] > 0))


S = "slot_r"
CASES: list[tuple[str, Callable[[Arrays], object], str]] = [
    ("voxel_slot_shape", lambda a: a.__setitem__("voxel_slot", a["voxel_slot"][:-1]), "voxel_slot has shape"),
    (
        "attempts_shape",
        lambda a: a.__setitem__("voxel_attempts", a["voxel_attempts"][:-1]),
        "voxel_attempts has shape",
    ),
    (
        "weights_rows",
        lambda a: a.__setitem__("weights", a["weights"][:-1]),
        "per-slot arrays disagree: weights",
    ),
    (
        "chol_dim",
        lambda a: a.__setitem__("chol", a["chol"][..., :2, :2]),
        "coordinates have dimension 3, representation tangent needs 3",
    ),
    ("slot_voxel_shape", lambda a: a.__setitem__("slot_voxel", a["slot_voxel"][:-1]), "slot_voxel has shape"),
    (
        "c_n_shape",
        lambda a: a.__setitem__("slot_c_n_components", a["slot_c_n_components"][:-1]),
        "slot_c_n_components has shape",
    ),
    (
        "c_logz_shape",
        lambda a: a.__setitem__("slot_c_log_z", a["slot_c_log_z"][:-1]),
        "slot_c_log_z has shape",
    ),
    (
        "refq_shape",
        lambda a: a.__setitem__("slot_ref_quat", a["slot_ref_quat"][:, :3]),
        "slot_ref_quat has shape",
    ),
    (
        "slot_oob",
        lambda a: a["voxel_slot"].__setitem__(0, a[S].shape[0] + 5),
        "voxel_slot holds an index outside",
    ),
    (
        "slot_map",
        lambda a: a["slot_voxel"].__setitem__(0, a["slot_voxel"][1]),
        "slot_voxel and voxel_slot are not inverse maps",
    ),
    ("r_zero", lambda a: a["slot_r"].__setitem__(0, 0.0), "slot_r must lie in (0, 1]"),
    ("logz_nan", lambda a: a["slot_log_z"].__setitem__(0, np.nan), "slot_log_z has non-finite entries"),
    ("w_nan", lambda a: a["weights"].__setitem__((0, 0), np.nan), "weights has non-finite entries"),
    ("chol_inf", lambda a: a["chol"].__setitem__((0, 0, 0, 0), np.inf), "chol has non-finite entries"),
    (
        "refq_small",
        lambda a: a["slot_ref_quat"].__setitem__(0, 0.1),
        "slot_ref_quat has non-unit quaternions",
    ),
    ("ncomp_big", lambda a: a["slot_n_components"].__setitem__(0, 99), "slot_n_components outside [0, M]"),
    (
        "w_pad",
        lambda a: a["weights"].__setitem__((0, -1), 0.3),
        "weights must be > 0 for used components and 0 for padding",
    ),
    (
        "w_sum",
        lambda a: a["weights"].__setitem__(
            (0, 0), a["weights"][0, 0] * 0.5 if a["weights"][0, 0] > 0 else 0.0
        ),
        "mixture weights do not sum to 1",
    ),
    (
        "diag_neg",
        lambda a: a["chol"].__setitem__((_first_used(a), 0, 0, 0), -1.0),
        "Cholesky factors need a positive diagonal",
    ),
    (
        "cw_rows",
        lambda a: a.__setitem__("c_weights", a["c_weights"][:-1]),
        "complement arrays disagree: c_weights",
    ),
    (
        "cmu_dim",
        lambda a: a.__setitem__("c_means", a["c_means"][..., :2]),
        "complement mixture has another coordinate dimension than the r",
    ),
    ("c_logz_nan", lambda a: a["slot_c_log_z"].__setitem__(0, np.nan), "slot_c_log_z has non-finite entries"),
    ("cw_nan", lambda a: a["c_weights"].__setitem__((0, 0), np.nan), "c_weights has non-finite entries"),
    ("cm_low", lambda a: a["slot_c_n_components"].__setitem__(0, -3), "slot_c_n_components outside [-1, Mc]"),
    (
        "cw_pad",
        lambda a: a["c_weights"].__setitem__((0, -1), 0.3),
        "complement weights must be > 0 for used components and 0 for p",
    ),
    (
        "cdiag",
        lambda a: a["c_chol"].__setitem__((_first_used(a, "c_"), 0, 0, 0), -1.0),
        "complement Cholesky factors need a positive diagonal",
    ),
    (
        "calib_len",
        lambda a: a.__setitem__("calib_x", a["calib_x"][:-1]),
        "calib_x and calib_y must be finite and of equal length",
    ),
    (
        "calib_mono",
        lambda a: a["calib_y"].__setitem__(0, 2.0),
        "the recalibration must be monotone and map into [0, 1]",
    ),
    (
        "reach_gt",
        lambda a: a["voxel_reachable"].__setitem__(0, a["voxel_attempts"][0] + 1),
        "voxel_reachable must lie in [0, voxel_attempts]",
    ),
    (
        "two_rules",
        lambda a: (a["calib_y"].__setitem__(0, 2.0), a["slot_r"].__setitem__(0, 0.0)),
        "slot_r must lie in",
    ),
]


def test_the_shipped_table_passes(ur5: tuple[Arrays, dict[str, Any]]) -> None:
    arrays, meta = ur5
    assert ReachabilityTable(arrays, meta, UR5).n_slots == arrays["slot_r"].shape[0]


@pytest.mark.parametrize(("name", "corrupt", "message"), CASES, ids=[c[0] for c in CASES])
def test_each_rule_refuses_its_corruption(
    ur5: tuple[Arrays, dict[str, Any]], name: str, corrupt: Callable[[Arrays], object], message: str
) -> None:
    arrays, meta = ur5
    a = {k: v.copy() for k, v in arrays.items()}
    corrupt(a)
    with pytest.raises(TableError) as info:
        ReachabilityTable(a, meta, UR5)
    assert info.value.check == "consistency"
    assert message in str(info.value), name
