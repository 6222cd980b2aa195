"""The Zenoh queryable's fast way through a small, plain reachability request.

A one-pose reachability query is answered in tens of microseconds, so the general decoding
(``wire.decode_request`` through ``vetting``: size, value-count and shape scans, the parse, the list
bounds, the member bound, pydantic's validation, the request model) and reading the poses back out
of that model are a large part of it. ``small_reachability_rows`` takes the parsed body and accepts
only what that decoding is known to accept and to give as it is: an object with ``poses`` alone, 1
to ``MAX_POSES`` poses (and at most ``max_poses_per_request``), each exactly ``position`` {x, y, z}
and ``orientation`` {x, y, z, w} of numbers within the wire's ``Coordinate`` bounds (finite, within
+-1e6; an integer becomes the float pydantic's strict float makes of it). It returns the poses as
the rows ``x, y, z, qx, qy, qz, qw`` that ``conversions.wire_poses_to_matrices`` reads from the
decoded request, for ``operations.reachability_of_rows``; ``None`` for anything else (a body over
``MAX_BYTES``, invalid JSON, another key, a string, a boolean, a number out of bounds, more poses):
that goes the general way, so every refusal keeps its status, body and metrics. The zero quaternion
passes here as it passes pydantic (the conversion refuses it, either way).

``tests/unit/bus/test_fastpath.py`` checks both ways read the same numbers and give the same answer
bytes, problem bodies and counts, on random, edge-case and mutated bodies.
"""

from __future__ import annotations

from typing import Any

import pydantic_core

from gmmgrasp.settings import Limits

#: Bodies up to this size are tried (16 poses of full-precision floats, with spaces: ~4 kB).
MAX_BYTES = 8192
#: At most this many poses (``conversions.SCALAR_POSES``: the per-pose path of the conversion).
MAX_POSES = 16
#: ``schemas.Coordinate``'s bounds.
_BOUND = 1e6


def small_reachability_rows(raw: bytes, limits: Limits) -> list[list[float]] | None:
    """The poses ``wire.decode_request(ReachabilityRequest, raw, limits)`` gives, as pose rows, for a
    small plain body; ``None`` (decode it the general way) for anything else."""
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
    rows = []
    for pose in poses:
        if type(pose) is not dict or len(pose) != 2:
            return None
        p, q = pose.get("position"), pose.get("orientation")
        if type(p) is not dict or len(p) != 3 or type(q) is not dict or len(q) != 4:
            return None
        row = _numbers((p.get("x"), p.get("y"), p.get("z"), q.get("x"), q.get("y"), q.get("z"), q.get("w")))
        if row is None:
            return None
        rows.append(row)
    return rows


def _numbers(values: tuple[Any, ...]) -> list[float] | None:
    """``values`` as floats when each is an in-bounds number, else ``None`` (a missing key is None)."""
    for value in values:
        kind = type(value)
        if kind is not float and kind is not int:  # type(True) is bool, not int: refused
            return None
        if not -_BOUND <= value <= _BOUND:  # also NaN and the infinities (from_json reads them)
            return None
    return [float(v) for v in values]  # an int within the bounds converts exactly, as pydantic's does
