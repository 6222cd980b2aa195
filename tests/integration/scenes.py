"""Plan and motion requests shared by the live tests and ``bench/abuse.py``: one that succeeds fast and
one that runs its whole time budget (the arm walled off from its goal)."""

from __future__ import annotations

from typing import Any

HOME = [0.0, -0.785398, 0.0, -2.356194, 0.0, 1.570796, 0.785398]
START = [-1.2, *HOME[1:]]  # the arm swung to -y
GOAL = [1.2, *HOME[1:]]  # ... and to +y
IDENTITY = {"x": 0, "y": 0, "z": 0, "w": 1}
CAN = {"type": "cylinder", "radius": 0.033, "height": 0.115}


def box(name: str, x: float, z: float, size: tuple[float, float, float], y: float = 0.0) -> dict[str, Any]:
    """A box obstacle at (x, y, z) in the base frame, axis-aligned, ``size`` in [m]."""
    return {
        "type": "box",
        "name": name,
        "pose": {"position": {"x": x, "y": y, "z": z}, "orientation": IDENTITY},
        "size": {"x": size[0], "y": size[1], "z": size[2]},
    }


#: A wall through the base's y = 0 plane, open only at the base column, under a ceiling: the arm
#: cannot get from y < 0 to y > 0 (a plan to an object at +y runs its whole budget in RRT-Connect).
WALLS = [
    box("front", 1.065, 0.5, (1.87, 0.04, 3.0)),
    box("back", -1.065, 0.5, (1.87, 0.04, 3.0)),
    box("ceiling", 0.0, 0.87, (4.0, 4.0, 0.04)),
]


def blocked_plan(time_budget: float) -> dict[str, Any]:
    """A plan that cannot succeed and runs ``time_budget`` [s] (reason ``planning_timeout``)."""
    return {
        "start": START,
        "object_pose": {"position": {"x": 0.1, "y": 0.5, "z": 0.3}, "orientation": IDENTITY},
        "object": CAN,
        "obstacles": WALLS,
        "sampler": "uniform",
        "seed": 0,
        "options": {"time_budget": time_budget},
    }


def blocked_motion(time_budget: float) -> dict[str, Any]:
    """A joint-goal motion that cannot succeed and runs ``time_budget`` [s]."""
    return {
        "start": START,
        "goal": {"type": "joints", "positions": GOAL},
        "obstacles": WALLS,
        "seed": 0,
        "options": {"time_budget": time_budget},
    }


#: A plan that succeeds in well under a second: the can in front of the arm, nothing in the way.
PLAN = {
    "object_pose": {"position": {"x": 0.45, "y": 0.0, "z": 0.25}, "orientation": IDENTITY},
    "object": CAN,
    "seed": 0,
}
