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
