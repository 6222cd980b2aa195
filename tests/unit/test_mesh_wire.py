"""Mesh lists validated in vectorised blocks (``mesh_wire``) decide exactly as the item models did.

The reference is ``MeshObstacle`` as it was: ``list[Vector3]`` and ``list[MeshTriangle]``, validated
element by element by pydantic. Every body here gets the same verdict from both: valid or not, the
same issues (location, message, type) in the same order, and the same count.
"""

from __future__ import annotations

import copy
import pickle
import random
from typing import Any, Literal

import numpy as np
import pytest
from mesh_cases import CASES, FLOODS, MESH, N_TRIANGLES, N_VERTICES, POSE, damaged, wire_bytes
from pydantic import Field, ValidationError

from gmmgrasp import mesh_wire, wire
from gmmgrasp.errors import _RequestValidationFailedError
from gmmgrasp.mesh_wire import MeshFaces, MeshVertices
from gmmgrasp.schemas import Label, MeshObstacle, MeshTriangle, PlanRequest, Pose, Vector3, WireModel, limited
from gmmgrasp.settings import Limits


class ReferenceMesh(WireModel):
    """``MeshObstacle`` before ``mesh_wire``: the lists validated item by item."""

    type: Literal["mesh"]
    name: Label = ""
    pose: Pose
    vertices: list[Vector3] = Field(
        min_length=3,
        **limited("max_mesh_vertices", "vertices; the bound holds for all meshes of a request together"),
    )
    triangles: list[MeshTriangle] = Field(
        min_length=1,
        **limited(
            "max_mesh_triangles",
            "triangles, each index below the number of vertices; the bound holds for all meshes together",
        ),
    )


def _verdict(model: type[WireModel], body: Any) -> tuple[int, list[tuple[Any, ...]]] | None:
    try:
        model.model_validate(body)
    except ValidationError as exc:
        issues = [(tuple(e["loc"]), e["msg"], e["type"]) for e in exc.errors(include_url=False)]
        return exc.error_count(), issues
    return None


@pytest.mark.parametrize("case", CASES)
def test_the_verdict_is_the_item_models(case: str) -> None:
    body = CASES[case]
    assert _verdict(MeshObstacle, body) == _verdict(ReferenceMesh, body)


def test_random_damage_gets_the_item_models_verdict() -> None:
    rng = random.Random(13)
    bad_values: list[Any] = ["1", True, None, 1e7, -2e6, float("nan"), [], {}, 2**64, 1.5, -1, 2.0]
    for _ in range(60):
        mesh = copy.deepcopy(MESH)
        for _ in range(rng.randint(1, 4)):
            if rng.random() < 0.5:
                v = mesh["vertices"][rng.randrange(N_VERTICES)]
                v[rng.choice("xyzw")] = rng.choice(bad_values)
            else:
                t = mesh["triangles"][rng.randrange(N_TRIANGLES)]
                t["vertex_indices"][rng.randrange(3)] = rng.choice(bad_values)
        assert _verdict(MeshObstacle, mesh) == _verdict(ReferenceMesh, mesh)


def test_a_valid_mesh_is_held_as_arrays_and_dumps_as_sent() -> None:
    mesh = MeshObstacle.model_validate(MESH)
    assert isinstance(mesh.vertices, MeshVertices) and isinstance(mesh.triangles, MeshFaces)
    assert mesh.vertices.array.shape == (N_VERTICES, 3) and mesh.vertices.array.dtype == np.float64
    assert mesh.triangles.array.shape == (N_TRIANGLES, 3) and mesh.triangles.array.dtype == np.int64
    assert not mesh.vertices.array.flags.writeable
    reference = ReferenceMesh.model_validate(MESH)
    assert mesh.model_dump(mode="json") == reference.model_dump(mode="json")
    assert mesh.model_dump_json() == reference.model_dump_json()
    assert mesh.model_json_schema() == ReferenceMesh.model_json_schema() | {
        "description": mesh.model_json_schema()["description"],
        "title": "MeshObstacle",
    }
    again = pickle.loads(pickle.dumps(mesh))
    assert again == mesh and not again.vertices.array.flags.writeable
    assert MeshObstacle.model_validate(mesh.model_dump()) == mesh
    assert MeshObstacle(type="mesh", pose=mesh.pose, vertices=mesh.vertices, triangles=mesh.triangles) == mesh


def test_an_index_past_int64_is_kept_exactly() -> None:
    mesh = MeshObstacle.model_validate(damaged(("triangles", 3, "vertex_indices"), [0, 1, 2**63 + 5]))
    assert mesh.triangles.indices(3) == [0, 1, 2**63 + 5]
    assert mesh.triangles.array[3, 2] == np.iinfo(np.int64).max  # out of range of any vertex count
    assert mesh.model_dump()["triangles"][3] == {"vertex_indices": [0, 1, 2**63 + 5]}
    assert pickle.loads(pickle.dumps(mesh)).triangles.indices(3) == [0, 1, 2**63 + 5]


def test_issues_inside_a_plan_name_the_union_member() -> None:
    """The pointer runs through the tagged union, as pydantic gives it for the item models."""
    body = {
        "object_pose": POSE,
        "object": {"type": "cylinder", "radius": 0.03, "height": 0.1},
        "obstacles": [damaged(("vertices", 2500, "z"), "a")],
    }
    with pytest.raises(ValidationError) as info:
        PlanRequest.model_validate(body)
    assert [e["loc"] for e in info.value.errors()] == [("obstacles", 0, "mesh", "vertices", 2500, "z")]


def test_the_largest_mesh_decodes_with_its_bad_last_index_named() -> None:
    n, m = Limits().max_mesh_vertices, Limits().max_mesh_triangles
    rng = random.Random(2)
    vertices = [{"x": rng.random(), "y": rng.random(), "z": rng.random()} for _ in range(n)]
    triangles = [{"vertex_indices": [i % n, (i + 1) % n, (i + 2) % n]} for i in range(m)]
    body = {
        "object_pose": POSE,
        "object": {"type": "cylinder", "radius": 0.03, "height": 0.1},
        "obstacles": [{"type": "mesh", "pose": POSE, "vertices": vertices, "triangles": triangles}],
    }
    raw = wire_bytes(body)
    plan = wire.decode_request(PlanRequest, raw, Limits(), dof=7)
    mesh = plan.obstacles[0]
    assert isinstance(mesh, MeshObstacle)
    assert np.array_equal(mesh.vertices.array, [[v["x"], v["y"], v["z"]] for v in vertices])
    assert mesh.triangles.array.tolist() == [t["vertex_indices"] for t in triangles]
    triangles[-1] = {"vertex_indices": [0, 1, -1]}
    with pytest.raises(_RequestValidationFailedError) as info:
        wire.decode_request(PlanRequest, wire_bytes(body), Limits(), dof=7)
    assert info.value.total == 1
    assert [i["loc"] for i in info.value.issues] == [
        ("obstacles", 0, "mesh", "triangles", m - 1, "vertex_indices", 2)
    ]


def test_blocks_cover_every_item() -> None:
    assert mesh_wire.BLOCK < N_VERTICES and N_VERTICES % mesh_wire.BLOCK != 0
    assert mesh_wire.MAX_RELOCATED < N_VERTICES // 37  # "just over the relocation cap" is over it


def _counted_verdict(
    body: Any, model: type[WireModel] = MeshObstacle
) -> tuple[int, list[tuple[Any, ...]]] | None:
    """``model``'s verdict within ``counting_floods`` (as ``wire.decode_request`` validates): the listed
    issues and the count, the unlisted ones included."""
    with mesh_wire.counting_floods() as flood:
        try:
            model.model_validate(body)
        except ValidationError as exc:
            issues = [(tuple(e["loc"]), e["msg"], e["type"]) for e in exc.errors(include_url=False)]
            return exc.error_count() + flood.unlisted, issues
    return None


class Scene(WireModel):
    obstacles: list[MeshObstacle]
    target: MeshObstacle | None = None


class ReferenceScene(WireModel):
    obstacles: list[ReferenceMesh]
    target: ReferenceMesh | None = None


def _small(vertices: list[Any], triangles: list[Any] | None = None) -> dict[str, Any]:
    triangles = triangles or MESH["triangles"][:5]
    return {"type": "mesh", "pose": POSE, "vertices": vertices, "triangles": triangles}


def test_many_small_floods_are_counted_past_the_listed_issues() -> None:
    """Once the mesh lists validated so far listed ``MAX_RELOCATED`` issues, a later list is counted
    whole (one ``mesh_flood`` issue stands for its issues): the count and the first issues are still
    the item models', over many meshes and both lists, valid ones between."""
    rng = random.Random(5)
    bad: list[Any] = [{}, {"x": "a"}, 1, None, {"x": 0, "y": 0, "z": 0, "w": 1}]
    for trial in range(30):
        obstacles = []
        for _ in range(rng.randint(2, 60)):
            if rng.random() < 0.3:
                obstacles.append(_small(MESH["vertices"][:200]))  # valid
            else:
                share = rng.choice([0.005, 0.02, 0.7])  # a few issues, or a flood
                vertices = [rng.choice(bad) if rng.random() < share else v for v in MESH["vertices"][:200]]
                forms = [{}, {"vertex_indices": [0, -1, 2]}]
                triangles = [rng.choice(forms) if rng.random() < share else t for t in MESH["triangles"][:50]]
                obstacles.append(_small(vertices, triangles if trial % 2 else None))
        body = {"obstacles": obstacles, "target": obstacles[0] if trial % 3 == 0 else None}
        reference = _verdict(ReferenceScene, body)
        counted = _counted_verdict(body, Scene)
        assert reference is not None and counted is not None
        assert counted[0] == reference[0]
        assert counted[1][: wire.MAX_ISSUES] == reference[1][: wire.MAX_ISSUES]
        assert wire.MAX_ISSUES <= mesh_wire.MAX_RELOCATED  # (what makes the first issues the same)
    valid = {"obstacles": [_small(MESH["vertices"][:200])] * 3}
    assert _counted_verdict(valid, Scene) is None


@pytest.mark.parametrize("case", FLOODS)
def test_a_flood_is_counted_as_pydantic_counts_it(case: str) -> None:
    """Past ``MAX_RELOCATED`` issues the rest of a mesh list is counted, not validated: the total is
    still pydantic's, and the issues listed are its first ones (the problem body lists 20)."""
    reference = _verdict(ReferenceMesh, FLOODS[case])
    counted = _counted_verdict(FLOODS[case])
    assert reference is not None and counted is not None
    assert counted[0] == reference[0]
    assert counted[1][: wire.MAX_ISSUES] == reference[1][: wire.MAX_ISSUES]
    assert len(counted[1]) <= mesh_wire.MAX_RELOCATED + mesh_wire.BLOCK * 4  # listed: a few blocks' worth


def test_random_floods_are_counted_as_pydantic_counts_them() -> None:
    rng = random.Random(7)
    bad_values: list[Any] = ["1", True, None, 1e7, float("inf"), [], {}, 2**70, 1.5, -1, -3.0]
    for _ in range(20):
        mesh = copy.deepcopy(MESH)
        for _ in range(rng.randint(100, 2000)):
            if rng.random() < 0.6:
                v = mesh["vertices"][rng.randrange(N_VERTICES)]
                key = rng.choice(["x", "y", "z", "w"])
                if rng.random() < 0.2:
                    v.pop(key, None)
                else:
                    v[key] = rng.choice(bad_values)
            else:
                t = mesh["triangles"][rng.randrange(N_TRIANGLES)]
                t["vertex_indices"][rng.randrange(3)] = rng.choice(bad_values)
        reference = _verdict(ReferenceMesh, mesh)
        counted = _counted_verdict(mesh)
        assert reference is not None and counted is not None
        assert counted[0] == reference[0]
        assert counted[1][: wire.MAX_ISSUES] == reference[1][: wire.MAX_ISSUES]


def test_decoding_a_mesh_flood_counts_every_issue() -> None:
    body = {
        "object_pose": POSE,
        "object": {"type": "cylinder", "radius": 0.03, "height": 0.1},
        "obstacles": [{**MESH, "vertices": [{}] * N_VERTICES}],
    }
    with pytest.raises(_RequestValidationFailedError) as info:
        wire.decode_request(PlanRequest, wire_bytes(body), Limits(), dof=7)
    assert info.value.total == 3 * N_VERTICES and len(info.value.issues) == wire.MAX_ISSUES
    assert info.value.issues[0]["loc"] == ("obstacles", 0, "mesh", "vertices", 0, "x")


def test_the_arrays_are_copies() -> None:
    """A caller's array stays its own (writable); the held one is read-only."""
    mine = np.zeros((3, 3))
    held = MeshVertices(mine)
    mine[0, 0] = 1.0
    assert held.array[0, 0] == 0.0 and not held.array.flags.writeable
    faces = np.array([[0, 1, 2]])
    assert MeshFaces(faces) == MeshFaces(faces.copy()) and faces.flags.writeable
