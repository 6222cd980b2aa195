from http import HTTPStatus
from typing import Any
from urllib.parse import quote

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.ik_request import IKRequest
from ...models.ik_response import IKResponse
from ...models.problem import Problem
from ...types import Response


def _get_kwargs(
    robot: str,
    *,
    body: IKRequest,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/robots/{robot}/ik".format(
            robot=quote(str(robot), safe=""),
        ),
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> IKResponse | Problem | None:
    if response.status_code == 200:
        response_200 = IKResponse.from_dict(response.json())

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

    if response.status_code == 413:
        response_413 = Problem.from_dict(response.json())

        return response_413

    if response.status_code == 415:
        response_415 = Problem.from_dict(response.json())

        return response_415

    if response.status_code == 422:
        response_422 = Problem.from_dict(response.json())

        return response_422

    if response.status_code == 503:
        response_503 = Problem.from_dict(response.json())

        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Response[IKResponse | Problem]:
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
    body: IKRequest,
) -> Response[IKResponse | Problem]:
    """IK for one TCP pose in the base frame

     An unreachable pose is a 200 with `success: false` and the best residual found.

    Args:
        robot (str): robot name, as listed by GET /v1/robots
        body (IKRequest): IK for one TCP pose in the base frame, seeded from ``seed`` (default:
            the robot's home).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[IKResponse | Problem]
    """

    kwargs = _get_kwargs(
        robot=robot,
        body=body,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    robot: str,
    *,
    client: AuthenticatedClient | Client,
    body: IKRequest,
) -> IKResponse | Problem | None:
    """IK for one TCP pose in the base frame

     An unreachable pose is a 200 with `success: false` and the best residual found.

    Args:
        robot (str): robot name, as listed by GET /v1/robots
        body (IKRequest): IK for one TCP pose in the base frame, seeded from ``seed`` (default:
            the robot's home).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        IKResponse | Problem
    """

    return sync_detailed(
        robot=robot,
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    robot: str,
    *,
    client: AuthenticatedClient | Client,
    body: IKRequest,
) -> Response[IKResponse | Problem]:
    """IK for one TCP pose in the base frame

     An unreachable pose is a 200 with `success: false` and the best residual found.

    Args:
        robot (str): robot name, as listed by GET /v1/robots
        body (IKRequest): IK for one TCP pose in the base frame, seeded from ``seed`` (default:
            the robot's home).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[IKResponse | Problem]
    """

    kwargs = _get_kwargs(
        robot=robot,
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    robot: str,
    *,
    client: AuthenticatedClient | Client,
    body: IKRequest,
) -> IKResponse | Problem | None:
    """IK for one TCP pose in the base frame

     An unreachable pose is a 200 with `success: false` and the best residual found.

    Args:
        robot (str): robot name, as listed by GET /v1/robots
        body (IKRequest): IK for one TCP pose in the base frame, seeded from ``seed`` (default:
            the robot's home).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        IKResponse | Problem
    """

    return (
        await asyncio_detailed(
            robot=robot,
            client=client,
            body=body,
        )
    ).parsed
