"""Command line: ``gmmgrasp serve | build-table | verify-table | bench | report | robots``.

Each subcommand lives next to the code it drives and is registered here, so this file stays a list.
"""

from __future__ import annotations

import json

import typer

app = typer.Typer(add_completion=False, no_args_is_help=True, help=__doc__)


@app.callback()
def _root() -> None:
    """gmmgrasp: reachability tables, grasp sampling and grasp planning for robot arms."""


@app.command("robots")
def robots_command(as_json: bool = typer.Option(False, "--json", help="print JSON")) -> None:
    """List the robot specs this install knows, with DOF and model hash."""
    from gmmgrasp.robots import available_robots, load_robot

    rows = []
    for name in available_robots():
        robot = load_robot(name)
        rows.append(
            {
                "name": name,
                "dof": robot.dof,
                "joints": list(robot.joint_names),
                "base_frame": robot.spec.base_frame,
                "model_hash": robot.model_hash,
            }
        )
    if as_json:
        typer.echo(json.dumps(rows, indent=2))
        return
    for row in rows:
        typer.echo(
            f"{row['name']:<14} {row['dof']} DOF  base={row['base_frame']:<12} hash={row['model_hash'][:12]}"
        )


def main() -> None:
    app()


if __name__ == "__main__":
    main()
