"""The viewer's read-only routes: the robot's URDF and meshes, the table's voxels, the static page."""

from __future__ import annotations

import numpy as np
from fastapi.testclient import TestClient

from gmmgrasp.registry import Registry

PANDA_MESH = "example-robot-data/robots/panda_description/meshes/collision/link0.stl"


def test_urdf_names_only_served_meshes(client: TestClient) -> None:
    r = client.get("/v1/robots/panda/model/urdf")
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/xml")
    assert "<robot" in r.text and f"package://{PANDA_MESH}" in r.text
    mesh = client.get(f"/v1/robots/panda/model/files/{PANDA_MESH}")
    assert mesh.status_code == 200 and mesh.headers["content-type"] == "model/stl"
    assert len(mesh.content) > 1000 and "max-age" in mesh.headers["cache-control"]


def test_model_file_outside_the_urdf_is_a_404_listing_the_valid_ones(client: TestClient) -> None:
    for path in ("example-robot-data/robots/panda_description/urdf/panda.urdf", "..%2F..%2Fetc%2Fpasswd"):
        r = client.get(f"/v1/robots/panda/model/files/{path}")
        assert r.status_code == 404, path
        body = r.json()
        assert body["type"] == "urn:gmmgrasp:problem:unknown-model-file"
        assert PANDA_MESH in body["valid"]
    assert client.get("/v1/robots/nope/model/urdf").status_code == 404


def test_voxels_match_the_table_and_revalidate_by_etag(
    table_client: TestClient, registry_with_table: Registry
) -> None:
    r = table_client.get("/v1/robots/panda/voxels")
    assert r.status_code == 200, r.text
    body = r.json()
    table = registry_with_table.get("panda").table
    assert table is not None
    sampled = np.flatnonzero(table.voxel_attempts > 0)
    assert body["voxels"] == sampled.tolist()
    assert (body["nx"], body["ny"], body["nz"]) == table.grid.shape
    attempts = np.asarray(body["attempts"])
    reachable = np.asarray(body["reachable"])
    assert np.all(reachable <= attempts) and np.all(attempts > 0)
    r_v = np.asarray(body["r_v"])
    # r_v is the fitted voxels' reachable fraction; voxels without a GMM report 0 and -1 components
    slot = table.voxel_slot[sampled]
    np.testing.assert_allclose(r_v[slot >= 0], table.slot_r[slot[slot >= 0]], atol=1e-4)
    assert np.all(np.asarray(body["components"])[slot < 0] == -1)
    etag = r.headers["etag"]
    assert etag.strip('"') == body["table_sha256"]
    again = table_client.get("/v1/robots/panda/voxels", headers={"If-None-Match": etag})
    assert again.status_code == 304 and again.content == b""


def test_voxels_without_a_table_is_a_409(client: TestClient) -> None:
    r = client.get("/v1/robots/panda/voxels")
    assert r.status_code == 409 and r.json()["type"] == "urn:gmmgrasp:problem:no-table"


def test_viewer_page_and_bundle_are_served(client: TestClient) -> None:
    page = client.get("/viewer")
    assert page.status_code == 200 and page.headers["content-type"].startswith("text/html")
    assert "/viewer/assets/viewer.js" in page.text
    bundle = client.get("/viewer/assets/viewer.js")
    assert bundle.status_code == 200 and "javascript" in bundle.headers["content-type"]
    assert client.get("/viewer/assets/missing.js").status_code == 404
