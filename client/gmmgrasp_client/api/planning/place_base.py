from http import HTTPStatus
from typing import Any
from urllib.parse import quote

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.base_placement_request import BasePlacementRequest
from ...models.base_placement_response import BasePlacementResponse
from ...models.problem import Problem
from ...types import Response


def _get_kwargs(
    robot: str,
    *,
    body: BasePlacementRequest,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/robots/{robot}/base-placement".format(
            robot=quote(str(robot), safe=""),
        ),
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> BasePlacementResponse | Problem | None:
    if response.status_code == 200:
        response_200 = BasePlacementResponse.from_dict(response.json())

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

    if response.status_code == 409:
        response_409 = Problem.from_dict(response.json())

        return response_409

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
) -> Response[BasePlacementResponse | Problem]:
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
    body: BasePlacementRequest,
) -> Response[BasePlacementResponse | Problem]:
    """Rank mobile-base poses in a floor region from which the arm can grasp the object

     Every pose is in one map frame (floor z = 0). Candidate bases (a coarse grid over the `region` x
    yaws, refined around the best) clear of the `floor_obstacles` are scored against candidate grasps of
    the object in one batched table query, no IK; the best are then verified with IK, goal collision and
    approach checks, and the first placement is one that passed. No placement is a 200 with `success:
    false` and a `reason` (`empty_region`, `region_blocked`, `out_of_reach`, `not_verified`); bad input
    is a 422, a request over a bound a 413, a full planning pool a 503 with Retry-After. A robot whose
    spec has no `mobile_base` needs `footprint` and `mount_height`.

    Args:
        robot (str): robot name, as listed by GET /v1/robots
        body (BasePlacementRequest): Where should the mobile base stand to grasp the object? Every
            pose and obstacle is in one map
            frame whose floor is z = 0 (not the robot's base frame).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[BasePlacementResponse | Problem]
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
    body: BasePlacementRequest,
) -> BasePlacementResponse | Problem | None:
    """Rank mobile-base poses in a floor region from which the arm can grasp the object

     Every pose is in one map frame (floor z = 0). Candidate bases (a coarse grid over the `region` x
    yaws, refined around the best) clear of the `floor_obstacles` are scored against candidate grasps of
    the object in one batched table query, no IK; the best are then verified with IK, goal collision and
    approach checks, and the first placement is one that passed. No placement is a 200 with `success:
    false` and a `reason` (`empty_region`, `region_blocked`, `out_of_reach`, `not_verified`); bad input
    is a 422, a request over a bound a 413, a full planning pool a 503 with Retry-After. A robot whose
    spec has no `mobile_base` needs `footprint` and `mount_height`.

    Args:
        robot (str): robot name, as listed by GET /v1/robots
        body (BasePlacementRequest): Where should the mobile base stand to grasp the object? Every
            pose and obstacle is in one map
            frame whose floor is z = 0 (not the robot's base frame).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        BasePlacementResponse | Problem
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
    body: BasePlacementRequest,
) -> Response[BasePlacementResponse | Problem]:
    """Rank mobile-base poses in a floor region from which the arm can grasp the object

     Every pose is in one map frame (floor z = 0). Candidate bases (a coarse grid over the `region` x
    yaws, refined around the best) clear of the `floor_obstacles` are scored against candidate grasps of
    the object in one batched table query, no IK; the best are then verified with IK, goal collision and
    approach checks, and the first placement is one that passed. No placement is a 200 with `success:
    false` and a `reason` (`empty_region`, `region_blocked`, `out_of_reach`, `not_verified`); bad input
    is a 422, a request over a bound a 413, a full planning pool a 503 with Retry-After. A robot whose
    spec has no `mobile_base` needs `footprint` and `mount_height`.

    Args:
        robot (str): robot name, as listed by GET /v1/robots
        body (BasePlacementRequest): Where should the mobile base stand to grasp the object? Every
            pose and obstacle is in one map
            frame whose floor is z = 0 (not the robot's base frame).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[BasePlacementResponse | Problem]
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
    body: BasePlacementRequest,
) -> BasePlacementResponse | Problem | None:
    """Rank mobile-base poses in a floor region from which the arm can grasp the object

     Every pose is in one map frame (floor z = 0). Candidate bases (a coarse grid over the `region` x
    yaws, refined around the best) clear of the `floor_obstacles` are scored against candidate grasps of
    the object in one batched table query, no IK; the best are then verified with IK, goal collision and
    approach checks, and the first placement is one that passed. No placement is a 200 with `success:
    false` and a `reason` (`empty_region`, `region_blocked`, `out_of_reach`, `not_verified`); bad input
    is a 422, a request over a bound a 413, a full planning pool a 503 with Retry-After. A robot whose
    spec has no `mobile_base` needs `footprint` and `mount_height`.

    Args:
        robot (str): robot name, as listed by GET /v1/robots
        body (BasePlacementRequest): Where should the mobile base stand to grasp the object? Every
            pose and obstacle is in one map
            frame whose floor is z = 0 (not the robot's base frame).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        BasePlacementResponse | Problem
    """

    return (
        await asyncio_detailed(
            robot=robot,
            client=client,
            body=body,
        )
    ).parsed
