from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.problem import Problem
from ...models.voxel_table import VoxelTable
from ...types import Response


def _get_kwargs(
    robot: str,
) -> dict[str, Any]:

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/v1/robots/{robot}/voxels".format(
            robot=quote(str(robot), safe=""),
        ),
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Any | Problem | VoxelTable | None:
    if response.status_code == 200:
        response_200 = VoxelTable.from_dict(response.json())

        return response_200

    if response.status_code == 304:
        response_304 = cast(Any, None)
        return response_304

    if response.status_code == 401:
        response_401 = Problem.from_dict(response.json())

        return response_401

    if response.status_code == 403:
        response_403 = Problem.from_dict(response.json())

        return response_403

    if response.status_code == 404:
        response_404 = Problem.from_dict(response.json())

        return response_404

    if response.status_code == 409:
        response_409 = Problem.from_dict(response.json())

        return response_409

    if response.status_code == 422:
        response_422 = Problem.from_dict(response.json())

        return response_422

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Response[Any | Problem | VoxelTable]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    robot: str,
    *,
    client: AuthenticatedClient | Client,
) -> Response[Any | Problem | VoxelTable]:
    """The table's per-voxel data: r_v, IK attempts, GMM components

     Every voxel the build sampled, columnar. The ETag is the table file's sha256; send it back in `If-
    None-Match` for a 304.

    Args:
        robot (str): robot name, as listed by GET /v1/robots

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | Problem | VoxelTable]
    """

    kwargs = _get_kwargs(
        robot=robot,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    robot: str,
    *,
    client: AuthenticatedClient | Client,
) -> Any | Problem | VoxelTable | None:
    """The table's per-voxel data: r_v, IK attempts, GMM components

     Every voxel the build sampled, columnar. The ETag is the table file's sha256; send it back in `If-
    None-Match` for a 304.

    Args:
        robot (str): robot name, as listed by GET /v1/robots

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | Problem | VoxelTable
    """

    return sync_detailed(
        robot=robot,
        client=client,
    ).parsed


async def asyncio_detailed(
    robot: str,
    *,
    client: AuthenticatedClient | Client,
) -> Response[Any | Problem | VoxelTable]:
    """The table's per-voxel data: r_v, IK attempts, GMM components

     Every voxel the build sampled, columnar. The ETag is the table file's sha256; send it back in `If-
    None-Match` for a 304.

    Args:
        robot (str): robot name, as listed by GET /v1/robots

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | Problem | VoxelTable]
    """

    kwargs = _get_kwargs(
        robot=robot,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    robot: str,
    *,
    client: AuthenticatedClient | Client,
) -> Any | Problem | VoxelTable | None:
    """The table's per-voxel data: r_v, IK attempts, GMM components

     Every voxel the build sampled, columnar. The ETag is the table file's sha256; send it back in `If-
    None-Match` for a 304.

    Args:
        robot (str): robot name, as listed by GET /v1/robots

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | Problem | VoxelTable
    """

    return (
        await asyncio_detailed(
            robot=robot,
            client=client,
        )
    ).parsed
