"""Examples of every request body and answer in the OpenAPI document: real requests on the shipped panda.

``REQUESTS`` are written by hand: poses the shipped panda table reaches (TCP facing down in front of
the robot, a can on a table), so a docs UI's "try it" sends a request that succeeds. ``answers.json``
beside this module holds what the service answered to them: ``scripts/make_examples.py`` sends each
request to the app on the shipped tables and writes the answers (long lists shortened, see there);
a test checks that every request still succeeds and every answer validates against its schema.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

ANSWERS_FILE = Path(__file__).with_name("answers.json")

_DOWN = {"x": 1.0, "y": 0.0, "z": 0.0, "w": 0.0}  # quaternion (x, y, z, w): TCP z axis pointing down
_IDENTITY = {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}
_CAN = {"type": "cylinder", "radius": 0.033, "height": 0.115}  # the paper's can
_TABLE = {
    "type": "box",
    "name": "table",
    "pose": {"position": {"x": 0.5, "y": 0.0, "z": 0.1}, "orientation": _IDENTITY},
    "size": {"x": 0.6, "y": 1.0, "z": 0.085},
}
_START = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]  # the panda's home

#: operationId -> example name -> (summary, request body); the robot is ``panda``.
REQUESTS: dict[str, dict[str, tuple[str, dict[str, Any]]]] = {
    "query_reachability": {
        "two_poses": (
            "Two TCP poses facing down, one in front of the robot and one beyond its reach",
            {
                "poses": [
                    {"position": {"x": 0.5, "y": 0.0, "z": 0.3}, "orientation": _DOWN},
                    {"position": {"x": 1.5, "y": 0.0, "z": 0.3}, "orientation": _DOWN},
                ]
            },
        )
    },
    "sample_grasps": {
        "can": (
            "Ten grasps of the paper's can standing 0.5 m in front of the robot",
            {
                "object_pose": {"position": {"x": 0.5, "y": 0.0, "z": 0.2}, "orientation": _IDENTITY},
                "object": _CAN,
                "n": 10,
                "seed": 1,
            },
        )
    },
    "solve_ik": {
        "down": (
            "The TCP 0.3 m above the floor, 0.5 m in front, facing down",
            {"pose": {"position": {"x": 0.5, "y": 0.0, "z": 0.3}, "orientation": _DOWN}, "random_seed": 0},
        )
    },
    "plan_grasp": {
        "can_on_table": (
            "Grasp the can standing on a table",
            {
                "object_pose": {"position": {"x": 0.5, "y": 0.0, "z": 0.2}, "orientation": _IDENTITY},
                "object": _CAN,
                "obstacles": [_TABLE],
            },
        )
    },
    "plan_motion": {
        "joints": (
            "From home to a joint goal past a ball",
            {
                "start": _START,
                "goal": {"type": "joints", "positions": [0.3, 0.2, 0.0, -2.0, 0.0, 2.2, 1.1]},
                "obstacles": [
                    {
                        "type": "sphere",
                        "name": "ball",
                        "pose": {"position": {"x": 0.3, "y": 0.4, "z": 0.4}, "orientation": _IDENTITY},
                        "radius": 0.05,
                    }
                ],
            },
        ),
        "pose": (
            "From home to a TCP pose facing down",
            {
                "goal": {
                    "type": "pose",
                    "pose": {"position": {"x": 0.5, "y": 0.1, "z": 0.3}, "orientation": _DOWN},
                    "position_tolerance": 0.002,
                    "orientation_tolerance": 0.02,
                },
                "options": {"time_budget": 1.0},
            },
        ),
    },
    "place_base": {
        "can_on_table": (
            "Where to stand to grasp a can on a 0.75 m table",
            {
                "object_pose": {"position": {"x": 0.0, "y": 0.0, "z": 0.8085}, "orientation": _IDENTITY},
                "object": _CAN,
                "region": {
                    "type": "box",
                    "x": {"lower": -1.5, "upper": 1.5},
                    "y": {"lower": -1.5, "upper": 1.5},
                },
                "floor_obstacles": [
                    {
                        "type": "box",
                        "name": "table",
                        "pose": {"position": {"x": 0.2, "y": 0.0, "z": 0.375}, "orientation": _IDENTITY},
                        "size": {"x": 0.6, "y": 1.0, "z": 0.75},
                    }
                ],
            },
        )
    },
}

#: GET operations whose answers are examples too (``robot``: ``panda``).
GETS = ["list_robots", "get_robot", "get_table_voxels", "livez", "readyz"]


def answers() -> dict[str, dict[str, Any]]:
    """operationId -> example name -> the answer (``{}`` before ``scripts/make_examples.py`` ran)."""
    if not ANSWERS_FILE.exists():
        return {}
    data: dict[str, dict[str, Any]] = json.loads(ANSWERS_FILE.read_text())
    return data


def add_examples(doc: dict[str, Any]) -> None:
    """Write the request examples and the recorded answers into the operations of ``doc``."""
    recorded = answers()
    for item in doc["paths"].values():
        for op in item.values():
            name = op.get("operationId")
            body = op.get("requestBody", {}).get("content", {}).get("application/json")
            if body is not None and name in REQUESTS:
                body["examples"] = {
                    key: {"summary": summary, "value": value}
                    for key, (summary, value) in REQUESTS[name].items()
                }
            ok = op.get("responses", {}).get("200", {}).get("content", {}).get("application/json")
            if ok is not None and name in recorded:
                ok["examples"] = {key: {"value": value} for key, value in recorded[name].items()}
