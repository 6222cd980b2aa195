"""Shared fixtures: shipped robots loaded once per session."""

from __future__ import annotations

import pytest

from gmmgrasp.robots import Robot, load_robot

ROBOT_NAMES = ["panda", "baxter_left", "ur5"]


@pytest.fixture(scope="session")
def panda() -> Robot:
    return load_robot("panda")


@pytest.fixture(scope="session", params=ROBOT_NAMES)
def any_robot(request: pytest.FixtureRequest) -> Robot:
    return load_robot(request.param)


@pytest.fixture(scope="session", autouse=True)
def _compiled_planner_ready() -> None:
    """The compiled RRT-Connect and trajectory kernels loaded once (compiled on a fresh clone), as the
    service does at start-up: a test's plan budget must not pay for numba's compiler."""
    from gmmgrasp.planning import fast_rrt, smoothing

    panda = load_robot("panda")
    fast_rrt.warm_up(panda)
    smoothing.warm_up(panda)
