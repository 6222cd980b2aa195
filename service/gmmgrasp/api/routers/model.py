"""``/v1/robots/{robot}/model/...`` and ``/voxels``: the robot's URDF, its meshes and the table's voxels,
read-only and cacheable, for viewers (the browser viewer is one such client)."""

from __future__ import annotations

import functools
from typing import Annotated

from fastapi import APIRouter, Header, Path, Response
from fastapi.responses import FileResponse

from gmmgrasp import operations
from gmmgrasp.api.deps import RobotDep
from gmmgrasp.api.errors import problem_responses
from gmmgrasp.errors import UnknownModelFileError
from gmmgrasp.registry import LoadedRobot
from gmmgrasp.robots.assets import model_assets
from gmmgrasp.schemas import VoxelTable

router = APIRouter(prefix="/robots/{robot}", tags=["robots"])

#: The model and table of a running service never change (a new table is a new process), but a key
#: may be needed to read them: caches of the browser only, for an hour, revalidated by ETag.
CACHE_CONTROL = "private, max-age=3600"
MEDIA_TYPES = {".dae": "model/vnd.collada+xml", ".stl": "model/stl", ".obj": "model/obj"}
FILE_MEDIA = [*dict.fromkeys(MEDIA_TYPES.values()), "application/octet-stream"]


@router.get(
    "/model/urdf",
    name="get_robot_urdf",
    summary="The robot's URDF, as the service loads it",
    description="Mesh URIs are kept as written (`package://<package>/<path>`); each is served at "
    "`model/files/<package>/<path>`.",
    response_class=Response,
    responses={
        200: {"content": {"text/xml": {"schema": {"type": "string"}}}},
        **problem_responses(404, 422),
    },
)
async def get_robot_urdf(robot: RobotDep) -> Response:
    assets = model_assets(robot.robot)
    return Response(assets.urdf_text, media_type="text/xml", headers={"Cache-Control": CACHE_CONTROL})


@router.get(
    "/model/files/{path:path}",
    name="get_robot_model_file",
    summary="One mesh file the robot's URDF references",
    description="Only files named by a `<mesh filename>` of the URDF are served; any other path is a "
    "404 listing the valid ones.",
    response_class=FileResponse,
    responses={
        # the media type is the file's (FileResponse sends what MEDIA_TYPES names): declare each one
        200: {"content": {media: {"schema": {"type": "string", "format": "binary"}} for media in FILE_MEDIA}},
        **problem_responses(404, 422),
    },
)
async def get_robot_model_file(
    robot: RobotDep,
    path: Annotated[str, Path(description="package-relative path, as in the URDF's package:// URI")],
) -> FileResponse:
    files = model_assets(robot.robot).files
    found = files.get(path)
    if found is None:
        raise UnknownModelFileError(path, files)
    media = MEDIA_TYPES.get(found.suffix.lower(), "application/octet-stream")
    return FileResponse(found, media_type=media, headers={"Cache-Control": CACHE_CONTROL})


@functools.lru_cache(maxsize=8)
def _voxel_json(loaded: LoadedRobot) -> bytes:
    # ~35 k voxels for the panda: build the JSON once per served robot (about 1 MB).
    return operations.voxel_table(loaded).model_dump_json().encode()


@router.get(
    "/voxels",
    name="get_table_voxels",
    response_model=VoxelTable,
    summary="The table's per-voxel data: r_v, IK attempts, GMM components",
    description="Every voxel the build sampled, columnar. The ETag is the table file's sha256; send it "
    "back in `If-None-Match` for a 304.",
    responses={304: {"description": "not modified (the ETag matched)"}, **problem_responses(404, 409, 422)},
)
async def get_table_voxels(
    robot: RobotDep, if_none_match: Annotated[str | None, Header(include_in_schema=False)] = None
) -> Response:
    body = _voxel_json(robot)
    etag = f'"{robot.table_sha256}"'
    headers = {"Cache-Control": CACHE_CONTROL, "ETag": etag}
    if if_none_match is not None and etag in [t.strip() for t in if_none_match.split(",")]:
        return Response(status_code=304, headers=headers)
    return Response(body, media_type="application/json", headers=headers)
