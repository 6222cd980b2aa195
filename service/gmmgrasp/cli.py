"""Command line: ``gmmgrasp robots | new-robot | check | build-table | verify-table | recalibrate-table
| topup-table | serve | plan | motion | report | keys``.

Each subcommand lives next to the code it drives and is registered here, so this file stays a list.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated, Any

import typer

_HELP = """gmmgrasp: reachability tables, grasp sampling and grasp planning for robot arms.

A ROBOT is a shipped spec name (see `gmmgrasp robots`), a spec in $GMMGRASP_ROBOT_SPECS_DIR, or a
spec file path (my_arm.toml). New arm: `gmmgrasp new-robot URDF --out my_arm.toml`, then
`gmmgrasp check my_arm.toml`."""

app = typer.Typer(add_completion=False, no_args_is_help=True, help=_HELP, rich_markup_mode=None)
_ROBOT_HELP = "robot: spec name or spec file (.toml)"
#: --post-model-poses of build-table and recalibrate-table; the defaults are tables.calibration's
#: AUTO_POST_POSES_PER_VOXEL, MAX_AUTO_POST_POSES and MIN_AUTO_POST_POSES, written out (the CLI starts
#: without numpy; tests/unit/tables/test_postmodel.py holds them equal).
_POST_POSES_HELP = (
    "uniform fit poses of the post-model (plus half as many top and side grasps each; default: "
    "16 per voxel with a model, at most 400,000, none below 1000; 0: none"
)


def _version(value: bool) -> None:
    if value:
        from importlib.metadata import version

        typer.echo(f"gmmgrasp {version('gmmgrasp')}")
        raise typer.Exit()


@app.callback()
def _root(
    version: Annotated[
        bool, typer.Option("--version", callback=_version, is_eager=True, help="print the version and exit")
    ] = False,
) -> None:
    pass


@app.command("robots")
def robots_command(as_json: bool = typer.Option(False, "--json", help="print JSON")) -> None:
    """List the robots: the shipped specs and those in $GMMGRASP_ROBOT_SPECS_DIR (which shadow them)."""
    from gmmgrasp.errors import GmmGraspError
    from gmmgrasp.robots import available_robots, load_robot

    rows: list[dict[str, Any]] = []
    for name, path in available_robots().items():
        row: dict[str, Any] = {"name": name, "spec": str(path)}
        try:
            robot = load_robot(name)
        except GmmGraspError as exc:  # one broken spec of yours must not hide the others
            row["error"] = str(exc)
        else:
            row.update(
                dof=robot.dof,
                joints=list(robot.joint_names),
                base_frame=robot.spec.base_frame,
                model_hash=robot.model_hash,
            )
        rows.append(row)
    if as_json:
        typer.echo(json.dumps(rows, indent=2))
        return
    for row in rows:
        if "error" in row:
            typer.echo(f"{row['name']:<14} error: {row['error']}")
            continue
        typer.echo(
            f"{row['name']:<14} {row['dof']} DOF  base={row['base_frame']:<12} "
            f"hash={row['model_hash'][:12]}  {row['spec']}"
        )


@app.command("new-robot")
def new_robot_command(
    urdf: Annotated[Path, typer.Argument(help="the arm's URDF")],
    out: Annotated[Path | None, typer.Option("--out", help="spec file to write; default: print it")] = None,
    name: Annotated[str | None, typer.Option(help="robot name, [a-z0-9_]; default: the file name")] = None,
    base: Annotated[str | None, typer.Option(help="base frame; default: where the first joint hangs")] = None,
    tip: Annotated[str | None, typer.Option(help="tip link; default: where the gripper starts")] = None,
    opening: Annotated[float, typer.Option(help="jaw opening wanted at the TCP (revolute jaw), [m]")] = 0.08,
) -> None:
    """Draft a robot spec from a URDF: base, tip, arm and locked joints, home, TCP and gripper from the
    hand's collision geometry; prints why it chose each. Then run `gmmgrasp check` on it."""
    from gmmgrasp.robots.onboard import draft_spec, write_draft

    out_dir = out.parent if out else None
    draft = draft_spec(urdf, name=name, base=base, tip=tip, opening=opening, out_dir=out_dir)
    if out is None:
        typer.echo(draft.toml())
        return
    write_draft(draft, out)
    for line in draft.reasons:
        typer.echo(f"  {line}")
    typer.echo(f"wrote {out}; next: gmmgrasp check {out}")


@app.command("check")
def check_command(robot: Annotated[str, typer.Argument(help=_ROBOT_HELP)]) -> None:
    """Check a robot spec: unique frames, joints and limits, home free of self-collision, IK at home, the
    TCP between the jaws with z along the approach (by the hand's collision geometry), the gripper's
    opening and depth. One line per problem; exit 1 on an error."""
    from gmmgrasp.robots.onboard import check_spec

    loaded, problems = check_spec(robot)
    for p in problems:
        typer.echo(str(p))
    errors = sum(p.level == "error" for p in problems)
    if loaded is not None:
        typer.echo(
            f"{loaded.name}: {loaded.dof} joints, base {loaded.spec.base_frame}, tip "
            f"{loaded.spec.tip_frame}, model {loaded.model_hash[:12]}: {errors} error(s), "
            f"{len(problems) - errors} warning(s)"
        )
    raise typer.Exit(code=1 if errors else 0)


@app.command("build-table")
def build_table_command(
    robot: Annotated[str, typer.Option("--robot", help=_ROBOT_HELP)],
    out: Annotated[Path, typer.Option("--out", help="table file to write (.npz)")],
    resolution: Annotated[float, typer.Option(help="voxel edge [m]")] = 0.05,
    samples: Annotated[int, typer.Option(help="target reachable orientations per voxel")] = 1000,
    representation: Annotated[str, typer.Option(help="euler | quaternion | rotvec | tangent")] = "tangent",
    workers: Annotated[int, typer.Option(help="local worker processes (Ray CPUs with 'local')")] = 2,
    ray_address: Annotated[str | None, typer.Option(help="Ray cluster address, or 'local'")] = None,
    region: Annotated[str | None, typer.Option(help="xmin,xmax,ymin,ymax,zmin,zmax [m], base frame")] = None,
    seed: Annotated[int, typer.Option(help="root seed")] = 0,
    max_attempts: Annotated[int, typer.Option(help="IK attempts cap per voxel")] = 5000,
    chunk_size: Annotated[int, typer.Option(help="voxels per chunk / checkpoint")] = 16,
    selection: Annotated[str, typer.Option(help="component count by 'cv' or 'bic'")] = "cv",
    max_components: Annotated[int, typer.Option(help="largest m tried")] = 6,
    accuracy_poses: Annotated[int, typer.Option(help="fresh poses of the accuracy report")] = 5000,
    ik_restarts: Annotated[int, typer.Option(help="random restarts of the build's IK")] = 4,
    ik_iterations: Annotated[int, typer.Option(help="iteration budget per attempt of the build's IK")] = 250,
    wrist_rejection: Annotated[
        bool, typer.Option("--wrist-rejection", help="no IK for poses whose wrist point is beyond reach")
    ] = False,
    post_model_poses: Annotated[
        int | None,
        typer.Option(
            min=0,
            help=f"{_POST_POSES_HELP})",
        ),
    ] = None,
    checkpoint_dir: Annotated[Path | None, typer.Option(help="default: <out>.chunks/")] = None,
    fresh: Annotated[bool, typer.Option("--fresh", help="discard checkpoints instead of resuming")] = False,
    progress: Annotated[bool, typer.Option("--progress/--no-progress", help="progress bar")] = True,
    report: Annotated[
        bool, typer.Option("--report/--no-report", help="draw the table's report into <out stem>.report/")
    ] = True,
    report_poses: Annotated[int, typer.Option(help="report: fresh uniform poses for the curves")] = 3000,
    report_grasps: Annotated[int, typer.Option(help="report: uniform can grasps per named position")] = 200,
) -> None:
    """Build a reachability table (chunked, checkpointed, resumable; local pool or Ray), then draw its
    report (``gmmgrasp report``'s figures) next to it; a report that fails only warns."""
    from gmmgrasp.jobs.command import build_command

    code = build_command(
        robot=robot, resolution=resolution, samples=samples, representation=representation, out=out,
        workers=workers, ray_address=ray_address, region=region, seed=seed, max_attempts=max_attempts,
        chunk_size=chunk_size, selection=selection, max_components=max_components,
        accuracy_poses=accuracy_poses, checkpoint_dir=checkpoint_dir, fresh=fresh, progress=progress,
        ik_restarts=ik_restarts, ik_iterations=ik_iterations, report=report, report_poses=report_poses,
        report_grasps=report_grasps, wrist_rejection=wrist_rejection, post_model_poses=post_model_poses,
    )  # fmt: skip
    raise typer.Exit(code=code)


@app.command("verify-table")
def verify_table_command(
    path: Annotated[Path, typer.Argument(help="table file (.npz)")],
    robot: Annotated[
        str | None, typer.Option("--robot", help=_ROBOT_HELP + "; default: the robot named in the table")
    ] = None,
    as_json: Annotated[bool, typer.Option("--json", help="print the metadata as JSON")] = False,
) -> None:
    """Check a table file (checksums, model hash, format version, consistency); print its accuracy."""
    from gmmgrasp.tables.verify import verify_command

    raise typer.Exit(code=verify_command(path, as_json, robot))


@app.command("recalibrate-table")
def recalibrate_table_command(
    path: Annotated[Path, typer.Argument(help="table file (.npz); rewritten in place unless --out")],
    out: Annotated[Path | None, typer.Option("--out", help="write the recalibrated table here")] = None,
    uniform_poses: Annotated[int, typer.Option(help="fresh uniform fit poses (oracle labels)")] = 10_000,
    region_poses: Annotated[int, typer.Option(help="fresh grasp-region fit poses per kind")] = 5000,
    seed: Annotated[int | None, typer.Option(help="seed of the fit poses (default: the build's)")] = None,
    interpolate: Annotated[
        bool, typer.Option("--interpolate/--no-interpolate", help="interpolate between voxel centres")
    ] = True,
    post_maps: Annotated[
        bool, typer.Option("--post-maps", help="per-approach maps after the interpolation (see docs)")
    ] = False,
    post_model_poses: Annotated[
        int | None,
        typer.Option(
            min=0,
            help=f"{_POST_POSES_HELP}, format 2)",
        ),
    ] = None,
    report_poses: Annotated[
        int, typer.Option(min=100, help="grasp-region report: uniform poses (half as many per grasp kind)")
    ] = 20_000,  # jobs.recalibrate.REPORT_POSES (imported there lazily: the CLI starts without numba)
) -> None:
    """Refit a table's calibration (per-class score maps, no floor, then the post-model: format 3),
    re-measure its accuracy report and grasp-region report on fresh poses, rewrite it and its manifest;
    the GMMs stay."""
    from gmmgrasp.errors import GmmGraspError
    from gmmgrasp.jobs.recalibrate import recalibrate_table
    from gmmgrasp.tables.verify import render_report, verify_table

    try:
        recalibrate_table(
            path, out, uniform_poses=uniform_poses, region_poses_per_kind=region_poses, seed=seed,
            interpolate=interpolate, post_maps=post_maps, post_model_poses=post_model_poses,
            report_poses=report_poses,
        )  # fmt: skip
        table, checks = verify_table(out or path)
    except GmmGraspError as exc:
        typer.echo(f"FAILED {exc}", err=True)
        raise typer.Exit(code=1) from None
    typer.echo(render_report(table, checks))


@app.command("topup-table")
def topup_table_command(
    path: Annotated[Path, typer.Argument(help="built table (.npz) to top up; left unchanged")],
    out: Annotated[Path, typer.Option("--out", help="write the topped-up table here")],
    complement_samples: Annotated[
        int | None, typer.Option(help="unreachable orientations per mostly reachable voxel")
    ] = None,
    complement_max_attempts: Annotated[
        int | None, typer.Option(help="attempt cap while collecting them")
    ] = None,
    samples: Annotated[int | None, typer.Option(help="reachable orientations per voxel")] = None,
    max_attempts: Annotated[int | None, typer.Option(help="IK attempts cap per voxel")] = None,
    dilation: Annotated[int, typer.Option(help="grow the grasp-region voxels by this many voxels")] = 1,
    workers: Annotated[int, typer.Option(help="local worker processes")] = 2,
    checkpoint_dir: Annotated[
        Path | None, typer.Option(help="chunk checkpoints (default <out>.topup/)")
    ] = None,
    progress: Annotated[bool, typer.Option("--progress/--no-progress")] = True,
) -> None:
    """Re-sample a table's grasp-region voxels with more samples (the options given), splice them in,
    refit the calibration and re-measure the reports (as recalibrate-table), write it and its manifest."""
    from gmmgrasp.errors import GmmGraspError
    from gmmgrasp.jobs.options import RunOptions
    from gmmgrasp.jobs.topup import topup_table
    from gmmgrasp.tables.verify import render_report, verify_table

    given = {
        "complement_samples": complement_samples,
        "complement_max_attempts": complement_max_attempts,
        "samples": samples,
        "max_attempts": max_attempts,
    }
    overrides = {k: v for k, v in given.items() if v is not None}
    if not overrides:
        typer.echo("FAILED topup-table: give at least one option to change", err=True)
        raise typer.Exit(code=2)
    try:
        topup_table(
            path, out, overrides, dilation=dilation, checkpoint_dir=checkpoint_dir,
            run=RunOptions(workers=workers, progress=progress),
        )  # fmt: skip
        table, checks = verify_table(out)
    except GmmGraspError as exc:
        typer.echo(f"FAILED {exc}", err=True)
        raise typer.Exit(code=1) from None
    typer.echo(render_report(table, checks))


_SCENE_HELP = "MoveIt PlanningScene YAML (world.collision_objects)"
_START_HELP = "start joints q1,...,qn in rad (default: the request's, else home)"
_TABLES_HELP = "folder with <robot>.npz (default: the shipped tables)"


@app.command("report")
def report_command(
    robot: Annotated[str, typer.Argument(help="robot name (a shipped spec)")],
    out: Annotated[Path, typer.Option("--out", help="folder to write index.html and the PNG figures to")],
    tables_dir: Annotated[Path | None, typer.Option(help=_TABLES_HELP)] = None,
    poses: Annotated[int, typer.Option(help="fresh uniform poses labelled by the IK oracle")] = 3000,
    grasps: Annotated[int, typer.Option(help="uniform can grasps per named position for the curves")] = 200,
    seed: Annotated[int, typer.Option(help="seed of the fresh poses and grasps")] = 0,
) -> None:
    """Pictures of a robot's table: static HTML + PNGs (slices, accuracy curves, sample counts, grasps)."""
    try:
        from gmmgrasp.report import write_report
    except ImportError as exc:  # matplotlib is the report extra
        typer.echo(f"gmmgrasp report needs matplotlib: pip install 'gmmgrasp[report]' ({exc})", err=True)
        raise typer.Exit(code=2) from None
    from gmmgrasp.settings import Settings

    summary = write_report(
        robot, out, tables_dir or Settings().tables_dir, poses=poses, grasps_per_position=grasps, seed=seed
    )
    typer.echo(f"wrote {summary.index} and {len(summary.figures)} figures in {summary.numbers['seconds']} s")


@app.command("motion")
def motion_command(
    robot: Annotated[str, typer.Option("--robot", help="robot spec name or spec file")],
    scene: Annotated[Path, typer.Option("--scene", help=_SCENE_HELP)],
    request: Annotated[
        Path | None, typer.Option("--request", help="MoveIt MotionPlanRequest YAML: start state, joint goal")
    ] = None,
    start: Annotated[str | None, typer.Option(help=_START_HELP)] = None,
    goal_joints: Annotated[str | None, typer.Option(help="goal joints q1,...,qn in rad")] = None,
    goal_pose: Annotated[
        str | None,
        typer.Option(help="goal TCP pose x,y,z,qx,qy,qz,qw in the base frame (m; quaternion x, y, z, w)"),
    ] = None,
    position_tolerance: Annotated[float, typer.Option(help="pose goal: position tolerance in m")] = 1e-3,
    orientation_tolerance: Annotated[float, typer.Option(help="pose goal: angle tolerance in rad")] = 1e-2,
    target: Annotated[
        str | None, typer.Option(help="collision object id held by the hand (only the hand may touch it)")
    ] = None,
    time_budget: Annotated[float, typer.Option(help="bound on the whole call in s (after start-up)")] = 2.0,
    seed: Annotated[int, typer.Option(help="IK and TSR sampling seed")] = 0,
    out: Annotated[Path | None, typer.Option("--out", help="write the trajectory JSON here")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="print the whole response as JSON")] = False,
) -> None:
    """Plan a motion to a joint or TCP pose goal in a MoveIt scene; exit 1 when there is no plan."""
    from gmmgrasp.plan_command import motion_command as run

    run(
        robot=robot, scene=scene, request=request, start=start, goal_joints=goal_joints, goal_pose=goal_pose,
        position_tolerance=position_tolerance, orientation_tolerance=orientation_tolerance, target=target,
        time_budget=time_budget, seed=seed, out=out, as_json=as_json,
    )  # fmt: skip


@app.command("plan")
def plan_command(
    robot: Annotated[str, typer.Option("--robot", help="robot spec name or spec file")],
    scene: Annotated[Path, typer.Option("--scene", help=_SCENE_HELP)],
    target: Annotated[str, typer.Option(help="collision object id to grasp (a cylinder or a box)")],
    request: Annotated[Path | None, typer.Option("--request", help="MoveIt request YAML (start)")] = None,
    start: Annotated[str | None, typer.Option(help=_START_HELP)] = None,
    sampler: Annotated[str, typer.Option(help="grasp sampler: gmm, uniform or paper")] = "gmm",
    tables_dir: Annotated[Path | None, typer.Option(help=_TABLES_HELP)] = None,
    time_budget: Annotated[float, typer.Option(help="bound on the whole call in s (after start-up)")] = 2.0,
    seed: Annotated[int, typer.Option(help="grasp sampling and IK seed")] = 0,
    out: Annotated[Path | None, typer.Option("--out", help="write the trajectory JSON here")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="print the whole response as JSON")] = False,
) -> None:
    """Plan a grasp of a scene object (its shape gives the template); exit 1 when there is no plan."""
    from gmmgrasp.plan_command import plan_command as run

    if sampler not in ("gmm", "uniform", "paper"):
        raise typer.BadParameter(f"{sampler!r} is not one of gmm, uniform, paper", param_hint="--sampler")
    run(
        robot=robot, scene=scene, request=request, start=start, target=target,
        sampler=sampler,  # type: ignore[arg-type]  # checked above
        tables_dir=tables_dir, time_budget=time_budget, seed=seed, out=out, as_json=as_json,
    )  # fmt: skip


@app.command("serve")
def serve_command(
    host: Annotated[str | None, typer.Option(help="HTTP bind address [GMMGRASP_HOST]")] = None,
    port: Annotated[int | None, typer.Option(help="HTTP port [GMMGRASP_PORT]")] = None,
    tables_dir: Annotated[
        Path | None, typer.Option(help="your folder of <robot>.npz, served with the shipped tables")
    ] = None,
    no_shipped_tables: Annotated[
        bool, typer.Option("--no-shipped-tables", help="serve only the tables in --tables-dir")
    ] = False,
    robot: Annotated[
        list[str] | None, typer.Option("--robot", help="robot to serve, name or spec file (repeat)")
    ] = None,
    zenoh_mode: Annotated[str | None, typer.Option(help="peer, client or router")] = None,
    zenoh_listen: Annotated[list[str] | None, typer.Option(help="Zenoh listen endpoint (repeat)")] = None,
    zenoh_connect: Annotated[list[str] | None, typer.Option(help="Zenoh endpoint to dial (repeat)")] = None,
    no_zenoh: Annotated[bool, typer.Option("--no-zenoh", help="HTTP only")] = False,
    allow_missing_tables: Annotated[
        bool, typer.Option("--allow-missing-tables", help="serve robots without a table (IK and info only)")
    ] = False,
) -> None:
    """Run the service: HTTP and Zenoh on the shipped tables and yours; refuses to start on a bad table.

    Ready when GET /readyz answers 200; stop it with Ctrl-C (or SIGTERM)."""
    from gmmgrasp.serve import StartupError, serve, settings_with_overrides

    settings = settings_with_overrides(
        host=host,
        port=port,
        tables_dir=tables_dir,
        robots=robot,
        zenoh_mode=zenoh_mode,
        zenoh_listen=zenoh_listen,
        zenoh_connect=zenoh_connect,
        no_zenoh=no_zenoh,
        allow_missing_tables=allow_missing_tables,
        no_shipped_tables=no_shipped_tables,
    )
    try:
        serve(settings)
    except StartupError as exc:
        typer.echo(f"gmmgrasp serve: {exc}", err=True)
        raise typer.Exit(code=2) from None


keys_app = typer.Typer(no_args_is_help=True, help="HTTP API keys (the service stores only their sha256).")
app.add_typer(keys_app, name="keys")


@keys_app.command("create")
def keys_create_command(
    name: Annotated[str, typer.Option(help="who holds the key (logs name it), [A-Za-z0-9_.@-]")],
    scopes: Annotated[str, typer.Option(help="query, plan, metrics (comma-separated) or *")] = "query,plan",
    keys_file: Annotated[
        Path | None, typer.Option("--keys-file", help="also append the key line to this keys file")
    ] = None,
) -> None:
    """Make a random API key: the key goes to the client (shown once, never stored), its key line to the
    service (GMMGRASP_AUTH__KEYS_FILE or GMMGRASP_AUTH__KEYS)."""
    from gmmgrasp.api.auth import KeyConfigError, key_line, new_token

    token = new_token()
    try:
        line = key_line(name, scopes, token)
    except KeyConfigError as exc:
        raise typer.BadParameter(str(exc)) from None
    if keys_file is None:
        typer.echo(f"key:      {token}\nkey line: {line}")
        return
    with keys_file.open("a") as f:
        f.write(line + "\n")  # hashes only: readable by the service's user is fine
    typer.echo(f"key line for {name!r} appended to {keys_file}; the key (shown once):", err=True)
    typer.echo(token)


@keys_app.command("hash")
def keys_hash_command(
    name: Annotated[str, typer.Option(help="who holds the key")],
    scopes: Annotated[str, typer.Option(help="query, plan, metrics (comma-separated) or *")] = "query,plan",
) -> None:
    """Print the key line of a key read from stdin (one line), e.g. one kept in a secret store."""
    from gmmgrasp.api.auth import KeyConfigError, key_line

    token = typer.get_text_stream("stdin").readline().strip()
    if not token:
        raise typer.BadParameter("no key on stdin")
    try:
        typer.echo(key_line(name, scopes, token))
    except KeyConfigError as exc:
        raise typer.BadParameter(str(exc)) from None


def main() -> None:
    """The ``gmmgrasp`` entry point: a bad spec, table or input is one line on stderr and exit 2."""
    from gmmgrasp.errors import GmmGraspError

    try:
        app()
    except GmmGraspError as exc:
        typer.echo(f"gmmgrasp: {exc}", err=True)
        raise SystemExit(2) from None


if __name__ == "__main__":
    main()
