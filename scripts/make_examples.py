"""Record the answers of the OpenAPI examples (``service/gmmgrasp/api/examples.py``) from the real app.

Sends every example request to the app in-process on the shipped tables and writes what it answered to
``service/gmmgrasp/api/answers.json`` (then run ``scripts/export_openapi.py``). To keep the document
readable, long lists are shortened: a trajectory keeps its first, middle and last points, a voxel table
its first 5 voxels, and a table's
``metadata`` keeps its scalar members (the build parameters and accuracy report stay in
``GET /v1/robots/{robot}``). Everything written still validates against its schema (a test checks).
"""

from __future__ import annotations

import json
import sys
from typing import Any

from fastapi.testclient import TestClient

from gmmgrasp.api.app import create_app
from gmmgrasp.api.examples import ANSWERS_FILE, GETS, REQUESTS
from gmmgrasp.serve import load_for_serving
from gmmgrasp.settings import Settings

PATHS = {
    "query_reachability": "reachability",
    "sample_grasps": "grasps",
    "solve_ik": "ik",
    "plan_grasp": "plan",
    "plan_motion": "motion",
    "place_base": "base-placement",
}
GET_PATHS = {
    "list_robots": "/v1/robots",
    "get_robot": "/v1/robots/panda",
    "get_table_voxels": "/v1/robots/panda/voxels",
    "livez": "/livez",
    "readyz": "/readyz",
}


def _shorten(node: Any) -> Any:
    if isinstance(node, dict):
        out = {k: _shorten(v) for k, v in node.items()}
        points = out.get("points")
        if isinstance(points, list) and len(points) > 3 and "joint_names" in out:
            out["points"] = [points[0], points[len(points) // 2], points[-1]]
        if isinstance(out.get("metadata"), dict) and "sha256" in out:  # a TableInfo
            out["metadata"] = {k: v for k, v in out["metadata"].items() if not isinstance(v, dict | list)}
        if isinstance(out.get("grid"), dict):  # a base placement's score grid
            out["grid"] = None
        if isinstance(out.get("voxels"), list) and isinstance(out.get("r_v"), list):  # a VoxelTable
            for column in ("voxels", "r_v", "attempts", "reachable", "components"):
                out[column] = out[column][:5]
        return out
    if isinstance(node, list):
        return [_shorten(v) for v in node]
    if isinstance(node, float):
        return round(node, 6)
    return node


def record() -> dict[str, dict[str, Any]]:
    """operationId -> example name -> the app's answer to it (shortened)."""
    settings = Settings(robots=["panda"], zenoh_enabled=False)
    registry = load_for_serving(settings)  # warmed as at start-up: no first plan spent compiling
    answers: dict[str, dict[str, Any]] = {}
    with TestClient(create_app(settings, registry)) as client:
        for op, examples in REQUESTS.items():
            for name, (_, body) in examples.items():
                r = client.post(f"/v1/robots/panda/{PATHS[op]}", json=body)
                if r.status_code != 200 or r.json().get("success") is False:
                    raise SystemExit(f"{op}/{name}: {r.status_code} {r.text[:500]}")
                answers.setdefault(op, {})[name] = _shorten(r.json())
        for op in GETS:
            r = client.get(GET_PATHS[op])
            if r.status_code != 200:
                raise SystemExit(f"{op}: {r.status_code} {r.text[:500]}")
            answers.setdefault(op, {})["panda"] = _shorten(r.json())
    return answers


def main() -> int:
    ANSWERS_FILE.write_text(json.dumps(record(), indent=1, sort_keys=True) + "\n")
    print(f"wrote {ANSWERS_FILE}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
