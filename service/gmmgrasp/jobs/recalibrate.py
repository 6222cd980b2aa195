"""``gmmgrasp recalibrate-table``: refit a table's maps and post-model, re-measure, rewrite, re-manifest.

The GMMs, r_v and every other array stay as built; only ``calib_x`` / ``calib_y`` (score-mode maps,
``gmmgrasp.tables.calibration``) and the post-model (``post_nodes``, ``post_roots``, ``post_map``:
``gmmgrasp.tables.postmodel``) change. Steps: load and verify the table (all but its post-model, which
is replaced: one over inputs this reader does not compute must not stop the refit) -> draw fresh fit poses
(uniform as the build's report, plus grasp-region top and side grasps; seed stream
``FIT_STREAM``) labelled by the table's IK oracle -> fit the maps -> fit the post-model on poses of its
own stream (``POST_FIT_STREAM``; format 3) -> the build's accuracy report again, on the
very poses the build measured it on (same seed stream, so before -> after is like for like) -> the
grasp-region report on poses of another seed (``accuracy.regions``) -> atomic write -> reload with every
check -> the manifest next to the table gets the new hashes, size and headline (the build's command
and timings stay; ``recalibration`` records this step).
"""

from __future__ import annotations

import datetime as dt
import json
import shlex
import sys
import time
from pathlib import Path
from typing import Any

from gmmgrasp.jobs.build import (
    _atomic_write_text,
    accuracy_headline,
    code_version,
    measure_accuracy,
    plan_build,
)
from gmmgrasp.jobs.options import BuildOptions
from gmmgrasp.kinematics import IKOptions, kinematics_for
from gmmgrasp.robots import load_robot
from gmmgrasp.tables.calibration import (
    FIT_STREAM,
    calibrate_table_arrays,
    fit_table_post_model,
    uncalibrated,
    without_post_model,
)
from gmmgrasp.tables.evaluate import REPORT_SEED_OFFSET, region_report
from gmmgrasp.tables.format import POST_MODEL_FORMAT, read_table_file, write_table_file
from gmmgrasp.tables.table import ReachabilityTable, check_robot, load_table

__all__ = ["FIT_STREAM", "REPORT_POSES", "REPORT_SEED_OFFSET", "recalibrate_table"]

#: The grasp-region report's uniform poses (half as many per grasp kind, a fifth per kind FK-generated).
#: At 5,000 a robot's P >= 0.9 held about 500 uniform poses, too few to tell a 1 % miss rate from 2 %
#: (baxter_left's stored 10/503 against 0.86 % on 160,000 fresh poses).
REPORT_POSES = 20_000


def recalibrate_table(
    path: Path,
    out: Path | None = None,
    *,
    uniform_poses: int = 10_000,
    region_poses_per_kind: int = 5000,
    seed: int | None = None,
    interpolate: bool = True,
    post_maps: bool = False,
    post_model_poses: int | None = None,
    report_poses: int = REPORT_POSES,
    command: str | None = None,
) -> dict[str, Any]:
    """Refit ``path``'s calibration and write the table to ``out`` (default: in place); returns the
    new metadata. ``interpolate``: the table answers by linear interpolation between voxel centres
    (``metadata["query"]["position"] = "simplex"``); ``post_maps``: see ``fit_score_calibration``;
    ``post_model_poses``: uniform fit poses of the post-model (plus half as many top and half as many side
    grasps; None: ``calibration.auto_post_model_poses``; 0 or without ``interpolate``: no post-model,
    format 2); ``report_poses`` sizes the grasp-region report (uniform; half per grasp kind; a fifth per
    kind of FK-generated reachable poses; ``REPORT_POSES`` by default)."""
    started = time.perf_counter()
    out = out or path
    arrays, metadata = read_table_file(path)
    robot = load_robot(metadata["robot_name"])
    check_robot(path, metadata, robot)  # every check but the post-model's, which is refitted
    ReachabilityTable(*without_post_model(arrays, metadata), path)
    kin = kinematics_for(robot)
    build = dict(metadata["build"])
    build.pop("content_hash", None)
    options = BuildOptions.model_validate(build)
    seed = options.seed if seed is None else seed
    oracle = IKOptions(**options.oracle_ik.model_dump())

    bayes = uncalibrated(arrays, metadata)
    cx, cy, info = calibrate_table_arrays(
        robot, kin, oracle, arrays, metadata, seed=seed, uniform_poses=uniform_poses,
        region_poses_per_kind=region_poses_per_kind, interpolate=interpolate, post_maps=post_maps,
    )  # fmt: skip
    new_arrays, meta = without_post_model(arrays, metadata)
    new_arrays["calib_x"], new_arrays["calib_y"] = cx, cy
    meta["format_version"] = 2
    previous_accuracy = metadata.get("accuracy") or {}
    info.update(
        {
            "previous": metadata.get("recalibration"),
            "code_version": code_version(),
            "utc": dt.datetime.now(dt.UTC).isoformat(timespec="seconds"),
        }
    )
    meta["recalibration"] = info
    if interpolate:
        meta["query"] = {"position": "simplex"}
    else:
        meta.pop("query", None)
    post = None
    if interpolate and post_model_poses != 0:
        post = fit_table_post_model(
            robot, kin, oracle, new_arrays, meta, seed=seed, uniform_poses=post_model_poses
        )
    if post is not None:
        new_arrays.update(post[0])
        meta["post_model"] = post[1]
        meta["format_version"] = POST_MODEL_FORMAT
    table = ReachabilityTable(new_arrays, meta, None)
    plan = plan_build(robot, kin, options)
    accuracy = measure_accuracy(table, plan, kin, options, uncalibrated=bayes)
    accuracy["before_recalibration"] = {
        k: previous_accuracy.get(k)
        for k in ("precision_at_recall_90", "recall_at_recall_90", "brier", "auc", "calibration")
    }
    accuracy["regions"] = region_report(
        robot, table, kin, oracle, n_uniform=report_poses, n_region_per_kind=report_poses // 2,
        n_fk_per_kind=report_poses // 5, seed=seed + REPORT_SEED_OFFSET,
    )  # fmt: skip
    meta["accuracy"] = accuracy
    write_table_file(out, new_arrays, meta)
    loaded = load_table(out, robot)
    seconds = time.perf_counter() - started
    _update_manifest(path, out, loaded.metadata, command or shlex.join(sys.argv), seconds)
    return loaded.metadata


def _update_manifest(src: Path, out: Path, meta: dict[str, Any], command: str, seconds: float) -> None:
    src_manifest = src.with_name(src.stem + ".manifest.json")
    manifest: dict[str, Any] = json.loads(src_manifest.read_text()) if src_manifest.is_file() else {}
    acc = meta.get("accuracy") or {}
    manifest.update(
        {
            "table": out.name,
            "file_bytes": out.stat().st_size,
            "arrays_sha256": meta["arrays_sha256"],
            "code_version": meta["code_version"],
            "accuracy_headline": accuracy_headline(acc),
            "recalibration": {
                "command": command,
                "method": meta["recalibration"]["method"],
                "utc": meta["recalibration"]["utc"],
                "seconds": seconds,
                "code_version": meta["recalibration"]["code_version"],
            },
        }
    )
    path = out.with_name(out.stem + ".manifest.json")
    _atomic_write_text(path, json.dumps(manifest, indent=2, sort_keys=True) + "\n")
