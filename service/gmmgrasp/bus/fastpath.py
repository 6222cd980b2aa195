"""The Zenoh queryable's fast decoding of a small, plain reachability request.

A one-pose reachability query is answered in tens of microseconds, so the general decoding
(``wire.decode_request`` through ``vetting``: size, value-count and shape scans, the parse, the list
bounds, the member bound, pydantic's validation) is a large part of it. ``small_reachability_request``
takes the parsed body and accepts only what that decoding is known to accept and to give as it is:
an object with ``poses`` alone, 1 to ``MAX_POSES`` poses (and at most ``max_poses_per_request``),
each exactly ``position`` {x, y, z} and ``orientation`` {x, y, z, w} of numbers within the wire's
``Coordinate`` bounds (finite, within +-1e6; an integer becomes the float pydantic's strict float
makes of it). It returns the request that decoding would, or ``None`` for anything else (a body
over ``MAX_BYTES``, invalid JSON, another key, a string, a boolean, a number out of bounds, more
poses): that goes the general way, so every refusal keeps its status, body and metrics. The zero
quaternion passes here as it passes pydantic (``operations.reachability`` refuses it, either way).

``tests/unit/bus/test_fastpath.py`` checks both ways give the same request and the same answer
bytes on random and edge-case bodies.
"""

from __future__ import annotations

from typing import Any, cast

import pydantic_core

from gmmgrasp.schemas import Pose, ReachabilityRequest
from gmmgrasp.settings import Limits

#: Bodies up to this size are tried (16 poses of full-precision floats, with spaces: ~4 kB).
MAX_BYTES = 8192
#: At most this many poses (``conversions.SCALAR_POSES``: the per-pose path of the conversion).
MAX_POSES = 16
#: ``schemas.Coordinate``'s bounds.
_BOUND = 1e6
_POSITION = ("x", "y", "z")
_ORIENTATION = ("x", "y", "z", "w")


def small_reachability_request(raw: bytes, limits: Limits) -> ReachabilityRequest | None:
    """The request ``wire.decode_request(ReachabilityRequest, raw, limits)`` gives, for a small plain
    body; ``None`` (decode it the general way) for anything else."""
    if len(raw) > MAX_BYTES or len(raw) > limits.max_body_bytes:
        return None
    try:
        data = pydantic_core.from_json(raw)  # the general decoding's parser: the same floats
    except ValueError:
        return None
    if type(data) is not dict or len(data) != 1:
        return None
    poses = data.get("poses")
    if type(poses) is not list or not 0 < len(poses) <= min(MAX_POSES, limits.max_poses_per_request):
        return None
    out: list[Pose] = []
    for pose in poses:
        if type(pose) is not dict or len(pose) != 2:
            return None
        position = _numbers(pose.get("position"), _POSITION)
        orientation = _numbers(pose.get("orientation"), _ORIENTATION)
        if position is None or orientation is None:
            return None
        out.append(cast(Pose, {"position": position, "orientation": orientation}))
    return ReachabilityRequest.model_construct(poses=out)


def _numbers(obj: Any, names: tuple[str, ...]) -> dict[str, float] | None:
    """``obj`` as ``{name: float}`` when it is exactly ``names`` of in-bounds numbers, else ``None``."""
    if type(obj) is not dict or len(obj) != len(names):
        return None
    out: dict[str, float] = {}
    for name in names:
        value: Any = obj.get(name)
        kind = type(value)
        if kind is not float and kind is not int:  # type(True) is bool, not int: refused
            return None
        if not -_BOUND <= value <= _BOUND:  # also NaN and the infinities (from_json reads them)
            return None
        out[name] = float(value)  # an int within the bounds converts exactly, as pydantic's does
    return out
