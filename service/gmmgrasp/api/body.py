"""Request bodies of the POST routes: read raw, decoded by ``wire.decode_request`` (as over Zenoh).

Its JSON values are counted as it arrives: a flood over the value bound is refused without being
kept. A body over ``pools.decode_inline_bytes`` or ``decode_inline_values`` is decoded in a worker
process (``vetting.py``): the event loop waits for it without holding the GIL.

FastAPI's own body handling would parse and validate with unbounded error lists and turn every read
failure (a body over ``max_body_bytes``, a client gone mid-body) into a 400/422; reading the raw
bytes here lets the body-limit middleware answer 413 and keeps validation cost bounded by the
bytes received. The OpenAPI ``requestBody`` is declared by reference (``json_body``).
"""

from __future__ import annotations

from typing import Any, TypeVar

from fastapi import Request
from pydantic import BaseModel

from gmmgrasp.api.deps import get_state
from gmmgrasp.api.errors import problem_responses
from gmmgrasp.errors import LimitExceededError, UnsupportedMediaTypeError
from gmmgrasp.registry import LoadedRobot
from gmmgrasp.settings import Limits
from gmmgrasp.wire import count_values, value_bound

M = TypeVar("M", bound=BaseModel)

#: Request models whose schemas ``app._openapi`` adds to the components (bodies declared by reference).
BODY_MODELS: list[type[BaseModel]] = []


def json_body(model: type[BaseModel]) -> dict[str, Any]:
    """``openapi_extra`` declaring a required JSON body of ``model`` (registered in ``BODY_MODELS``) and
    the 415 of a body sent as anything but JSON."""
    if model not in BODY_MODELS:
        BODY_MODELS.append(model)
    ref = {"$ref": f"#/components/schemas/{model.__name__}"}
    return {
        "requestBody": {"required": True, "content": {"application/json": {"schema": ref}}},
        "responses": {str(k): v for k, v in problem_responses(415).items()},
    }


def is_json(content_type: str | None) -> bool:
    """``application/json`` or a ``+json`` media type (parameters such as ``charset`` aside)."""
    media = (content_type or "").split(";", 1)[0].strip().lower()
    return media == "application/json" or (media.startswith("application/") and media.endswith("+json"))


async def read_body(request: Request, model: type[M], robot: LoadedRobot, limits: Limits) -> M:
    """The request's body as ``model`` (joint vectors checked against ``robot``'s DOF first).

    A body not sent as JSON is a 415 on every route, whatever its bytes hold, before it is read."""
    content_type = request.headers.get("content-type")
    if not is_json(content_type):
        raise UnsupportedMediaTypeError(content_type.split(";", 1)[0].strip() if content_type else None)
    raw, values = await _read_counted(request, value_bound(model, limits, robot.robot.dof))
    bodies = get_state(request).pools.bodies
    return await bodies.decode_async(model, raw, limits, dof=robot.robot.dof, values=values)


async def _read_counted(request: Request, bound: int) -> tuple[bytes, int]:
    """The body, its JSON values counted chunk by chunk as they arrive (``wire.count_values``).

    Over ``bound`` (``wire.value_bound``; ``-1``: none) it is refused at once, the rest unread: 413
    ``max_json_values``, whose ``got`` is the count so far (over the bound; ``wire.check_values``, as
    over Zenoh, counts the whole body). uvicorn reads and drops the rest after the answer, and the
    connection stays usable. A 7.8 MB flood is thus never kept, joined nor scanned whole. Returns the
    body and its count (not counted again)."""
    chunks: list[bytes] = []
    values = 0
    async for chunk in request.stream():
        values += count_values(chunk)
        if 0 <= bound < values:
            raise LimitExceededError("max_json_values", bound, values)
        chunks.append(chunk)
    return b"".join(chunks), values
