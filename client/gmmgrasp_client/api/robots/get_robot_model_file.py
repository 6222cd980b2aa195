from http import HTTPStatus
from io import BytesIO
from typing import Any
from urllib.parse import quote

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.problem import Problem
from ...types import File, Response


def _get_kwargs(
    robot: str,
    path: str,
) -> dict[str, Any]:

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/v1/robots/{robot}/model/files/{path}".format(
            robot=quote(str(robot), safe=""),
            path=quote(str(path), safe=""),
        ),
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> File | Problem | None:
    if response.status_code == 200:
        response_200 = File(payload=BytesIO(response.content))

        return response_200

    if response.status_code == 401:
        response_401 = Problem.from_dict(response.json())

        return response_401

    if response.status_code == 403:
        response_403 = Problem.from_dict(response.json())

        return response_403

    if response.status_code == 404:
        response_404 = Problem.from_dict(response.json())

        return response_404

    if response.status_code == 422:
        response_422 = Problem.from_dict(response.json())

        return response_422

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Response[File | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    robot: str,
    path: str,
    *,
    client: AuthenticatedClient | Client,
) -> Response[File | Problem]:
    """One mesh file the robot's URDF references

     Only files named by a `<mesh filename>` of the URDF are served; any other path is a 404 listing the
    valid ones.

    Args:
        robot (str): robot name, as listed by GET /v1/robots
        path (str): package-relative path, as in the URDF's package:// URI

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[File | Problem]
    """

    kwargs = _get_kwargs(
        robot=robot,
        path=path,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    robot: str,
    path: str,
    *,
    client: AuthenticatedClient | Client,
) -> File | Problem | None:
    """One mesh file the robot's URDF references

     Only files named by a `<mesh filename>` of the URDF are served; any other path is a 404 listing the
    valid ones.

    Args:
        robot (str): robot name, as listed by GET /v1/robots
        path (str): package-relative path, as in the URDF's package:// URI

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        File | Problem
    """

    return sync_detailed(
        robot=robot,
        path=path,
        client=client,
    ).parsed


async def asyncio_detailed(
    robot: str,
    path: str,
    *,
    client: AuthenticatedClient | Client,
) -> Response[File | Problem]:
    """One mesh file the robot's URDF references

     Only files named by a `<mesh filename>` of the URDF are served; any other path is a 404 listing the
    valid ones.

    Args:
        robot (str): robot name, as listed by GET /v1/robots
        path (str): package-relative path, as in the URDF's package:// URI

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[File | Problem]
    """

    kwargs = _get_kwargs(
        robot=robot,
        path=path,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    robot: str,
    path: str,
    *,
    client: AuthenticatedClient | Client,
) -> File | Problem | None:
    """One mesh file the robot's URDF references

     Only files named by a `<mesh filename>` of the URDF are served; any other path is a 404 listing the
    valid ones.

    Args:
        robot (str): robot name, as listed by GET /v1/robots
        path (str): package-relative path, as in the URDF's package:// URI

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        File | Problem
    """

    return (
        await asyncio_detailed(
            robot=robot,
            path=path,
            client=client,
        )
    ).parsed
