"""The representation comparison runs on real IK data and reports every representation."""

from __future__ import annotations

import math

from gmmgrasp.jobs.compare import compare_representations
from gmmgrasp.jobs.tiny import tiny_options
from gmmgrasp.kinematics import IKOptions


def test_compare_reports_all_four() -> None:
    options = tiny_options("panda", samples=80, oracle_ik=IKOptions.table_build())
    out = compare_representations(options, n_voxels=2, test_poses_per_voxel=60, samples_per_voxel_check=30)
    assert out["voxels"] == 2 and out["test_poses"] == 120
    assert set(out["representations"]) == {"euler", "quaternion", "rotvec", "tangent"}
    for row in out["representations"].values():
        assert math.isfinite(row["held_out_loglik_so3"])
        assert 0.0 <= row["gmm_sample_ik_success"] <= 1.0
        assert 0.0 <= row["brier"] <= 1.0
    assert out["best_by_held_out_loglik"] in out["representations"]
