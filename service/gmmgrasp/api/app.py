"""The FastAPI app factory: routers under ``/v1``, problem+json errors, limits, health and metrics."""

from __future__ import annotations

import asyncio
import contextlib
from collections.abc import AsyncIterator, Iterator
from contextlib import asynccontextmanager
from typing import Any

from fastapi import FastAPI
from fastapi.openapi.utils import get_openapi
from fastapi.routing import APIRoute
from fastapi.staticfiles import StaticFiles
from pydantic import BaseModel
from pydantic.json_schema import models_json_schema

from gmmgrasp import __version__
from gmmgrasp import schemas as wire_schemas
from gmmgrasp.api.auth import SCHEME, AuthMiddleware, key_ring, required_scope
from gmmgrasp.api.body import BODY_MODELS
from gmmgrasp.api.deps import BusStatus, ServiceState
from gmmgrasp.api.errors import install_error_handlers, problem_responses
from gmmgrasp.api.examples import add_examples
from gmmgrasp.api.middleware import BodyLimitMiddleware, MetricsMiddleware
from gmmgrasp.api.routers import health, robots, viewer
from gmmgrasp.api.routers import model as robot_model
from gmmgrasp.api.routers.operations import operations_router
from gmmgrasp.boundary import metrics
from gmmgrasp.pools import WorkPools
from gmmgrasp.registry import Registry
from gmmgrasp.schemas import JOINTS_KEY, LIMIT_KEY, Problem
from gmmgrasp.settings import Limits, Settings
from gmmgrasp.viewer import STATIC_DIR

API_PREFIX = "/v1"

DESCRIPTION = """\
Reachability probabilities, grasp sampling from Task Space Regions, IK, full grasp plans, motions
to joint, pose or TSR goals and mobile-base placements for robot arms.
SI units (m, rad, s); poses are `geometry_msgs/Pose` in
the robot's base frame with quaternions (x, y, z, w); joint vectors follow the robot's
`joint_names`. Errors are RFC 9457 `application/problem+json` with one problem type per error class
(`urn:gmmgrasp:problem:<code>`).
The same operations are served over Zenoh (`gmmgrasp/v1/<robot>/<op>`) with the same JSON bodies.
Authentication: `Authorization: Bearer <API key>` (scheme `bearerAuth`), required unless the service
is bound to loopback (setting `auth.required`; on in the container image). Each operation names the
key scope it needs in `x-gmmgrasp-scope`: `query` (robots, reachability, grasps, ik), `plan` (plan,
motion, base-placement) or `metrics`; `/livez` and `/readyz` are always open.

The schemas state every rule they can (types without coercion, required tags, bounds with the
served limits, the non-zero quaternion, `object` xor `tsrs`); an integer field takes any JSON
number without a fraction (`3.0` is 3). The rules below depend on the robot or on the request's
geometry, which JSON Schema cannot compare; breaking one is a 422 (or the 413 named):
- a joint vector (`start`, an IK `seed`, a joint goal) holds exactly the robot's `dof` values;
- an interval has `lower <= upper`;
- a mesh's triangle indices are below its vertex count and its triangles have a positive area;
  the mesh bounds hold for all meshes of a request together, `max_obstacles` for `obstacles` and
  `floor_obstacles` together;
- every obstacle lies within 50 m of the base (its frame's distance plus its bounding radius;
  413 `max_extent`);
- an object template has a grasp for the gripper (the robot's or the request's) and the
  template options, and at most `max_tsrs` TSRs (413; cylinder side grasps come in 4 mm levels
  over the finger depth);
- the grasp poses composed from the object pose and its TSRs stay within 1e6 m;
- a base placement's search grid (region area over the grid step, times the yaw steps) stays
  within `max_placement_bases` (413); a robot without a mobile base in its spec needs
  `footprint` and `mount_height`.
"""

#: The routers' tags, declared in the document in this order.
TAGS = [
    {"name": "robots", "description": "The served robots: joints, limits, frames, TCP, tables"},
    {"name": "reachability", "description": "Calibrated reachability of TCP poses from the GMM table"},
    {"name": "grasps", "description": "Grasps sampled from TSRs or object templates"},
    {"name": "kinematics", "description": "Inverse kinematics"},
    {"name": "planning", "description": "Collision-free trajectories to grasps, to joint, pose or TSR goals"},
    {"name": "health", "description": "Liveness, readiness and Prometheus metrics (unversioned)"},
]

#: Port of ``gmmgrasp serve`` by default (the document's ``servers`` entry).
DEFAULT_PORT = Settings.model_fields["port"].default

BEARER_SCHEME = {
    "type": "http",
    "scheme": "bearer",
    "description": "An API key made by `gmmgrasp keys create` (the service stores only its sha256). "
    "Without one: 401 `unauthorized`; an unknown key: 401 `invalid-api-key`; a key without the "
    "operation's scope (`x-gmmgrasp-scope`): 403 `forbidden`.",
}


def operation_id(route: APIRoute) -> str:
    """Stable operationIds: the route's explicit ``name`` (``solve_ik``), never a generated path hash."""
    return route.name


def _body_schemas(app: FastAPI) -> dict[str, Any]:
    """Component schemas of ``BODY_MODELS`` as FastAPI renders body parameters (no validation errors)."""
    doc = FastAPI(separate_input_output_schemas=app.separate_input_output_schemas)
    for model in BODY_MODELS:

        def endpoint(body: Any) -> None:
            del body

        endpoint.__annotations__ = {"body": model, "return": None}
        doc.post(f"/{model.__name__}", name=model.__name__)(endpoint)
    bodies = get_openapi(title="bodies", version="0", routes=doc.routes)
    schemas: dict[str, Any] = bodies.get("components", {}).get("schemas", {})
    return {k: v for k, v in schemas.items() if k not in ("HTTPValidationError", "ValidationError")}


def _exact_schemas(components: dict[str, Any]) -> None:
    """Replace FastAPI's renderings of the wire models' schemas by pydantic's own.

    FastAPI passes schemas through its OpenAPI models, whose ``minimum``/``maximum`` are floats: an
    integer bound such as a seed's 2^63 - 1 would be written as 9.223372036854776e+18 (2^63)."""
    models = [
        m
        for m in vars(wire_schemas).values()
        if isinstance(m, type) and issubclass(m, BaseModel) and m.__name__ in components
    ]
    _, top = models_json_schema(
        [(m, "validation") for m in models], ref_template="#/components/schemas/{model}"
    )
    for name, sub in top.get("$defs", {}).items():
        if name in components:
            for node in _walk(sub):  # as FastAPI renders them: no `default: null`
                if "default" in node and node["default"] is None:
                    del node["default"]
            components[name] = sub


def _walk(node: Any) -> Iterator[dict[str, Any]]:
    if isinstance(node, dict):
        yield node
        for v in node.values():
            yield from _walk(v)
    elif isinstance(node, list):
        for v in node:
            yield from _walk(v)


def _schema_types(prop: dict[str, Any]) -> set[str]:
    """The JSON types a property schema (or its ``anyOf`` branches) admits, ``null`` aside."""
    kinds = {prop["type"]} if isinstance(prop.get("type"), str) else set()
    for branch in prop.get("anyOf", []):
        kinds |= _schema_types(branch)
    return kinds - {"null"}


def _write_limits(schemas: dict[str, Any], limits: Limits) -> None:
    """Each property marked with ``LIMIT_KEY`` gets the served bound: ``maxItems`` or ``maximum``."""
    for node in _walk(schemas):
        setting = node.get(LIMIT_KEY)
        if not isinstance(setting, str):
            continue
        value = getattr(limits, setting)
        kinds = _schema_types(node)
        if kinds == {"array"}:
            node["maxItems"] = value
        elif kinds <= {"number", "integer"} and kinds:
            node["maximum"] = value
            if isinstance(node.get("default"), int | float) and node["default"] > value:
                node["default"] = value  # the service caps a default over the bound (operations)
        else:
            raise TypeError(f"{LIMIT_KEY} on a property of types {kinds}: not an array or number")


def _write_robots(schema: dict[str, Any], registry: Registry) -> None:
    """What a served document knows of its robots (none in the exported openapi.yaml): the ``robot``
    path parameter's ``enum``, and joint vectors between the fewest and most joints of a served robot."""
    if not len(registry):
        return
    names = sorted(registry.names)
    for item in schema["paths"].values():
        for op in item.values():
            for param in op.get("parameters", []):
                if param.get("in") == "path" and param.get("name") == "robot":
                    param["schema"]["enum"] = names
    dofs = [loaded.robot.dof for loaded in registry]
    for node in _walk(schema["components"]["schemas"]):
        if node.get(JOINTS_KEY) is True:
            branch = next((b for b in node.get("anyOf", [node]) if b.get("type") == "array"), node)
            branch["minItems"], branch["maxItems"] = min(dofs), max(dofs)


def _openapi(app: FastAPI) -> dict[str, Any]:
    if app.openapi_schema is not None:
        return app.openapi_schema
    schema = get_openapi(
        title=app.title,
        version=app.version,
        description=app.description,
        routes=app.routes,
        separate_input_output_schemas=app.separate_input_output_schemas,
        servers=app.servers,
        license_info=app.license_info,
        tags=app.openapi_tags,
    )
    components = schema.setdefault("components", {}).setdefault("schemas", {})
    problem_schema = Problem.model_json_schema(ref_template="#/components/schemas/{model}")
    for name, sub in problem_schema.pop("$defs", {}).items():
        components.setdefault(name, sub)
    components["Problem"] = problem_schema
    # Bodies decoded from raw bytes (api/body.py) are declared by reference; their schemas are
    # rendered by FastAPI as for a body parameter, so the document reads as if FastAPI parsed them.
    for name, sub in _body_schemas(app).items():
        components.setdefault(name, sub)
    _exact_schemas(components)
    _write_limits(components, app.state.service.settings.limits)
    _write_robots(schema, app.state.service.registry)
    schema["components"]["schemas"] = dict(sorted(components.items()))
    _declare_security(schema)
    add_examples(schema)
    app.openapi_schema = schema
    return schema


def _declare_security(schema: dict[str, Any]) -> None:
    """The bearer scheme for the whole API (top-level ``security``, so generated clients accept a plain
    or an authenticated client), open probes, and each operation's scope and 401/403 problems."""
    schema["components"]["securitySchemes"] = {SCHEME: BEARER_SCHEME}
    schema["security"] = [{SCHEME: []}]
    refused = problem_responses(401, 403)
    for path, item in schema["paths"].items():
        for op in item.values():
            need = required_scope(path)
            if need is None:
                op["security"] = []
                continue
            op["x-gmmgrasp-scope"] = need
            # /metrics too: it needs the `metrics` scope unless the setting auth.open_metrics opens it
            op["responses"].update({str(k): v for k, v in refused.items()})


async def watch_event_loop_lag(period: float = 0.05) -> None:
    """Sleep ``period`` again and again, observing how late each wake-up is into
    ``gmmgrasp_event_loop_lag_seconds``: the event loop's own responsiveness, which ``/livez`` latency
    adds the network and the client to."""
    loop = asyncio.get_running_loop()
    while True:
        start = loop.time()
        await asyncio.sleep(period)
        metrics.EVENT_LOOP_LAG.observe(max(0.0, loop.time() - start - period))


def create_app(
    settings: Settings,
    registry: Registry,
    *,
    pools: WorkPools | None = None,
    bus: BusStatus | None = None,
) -> FastAPI:
    """The HTTP app over a loaded ``registry``; ``pools`` default to fresh ones owned by the app.

    Raises ``KeyConfigError`` when API keys are required (``auth``) but missing or malformed."""
    state = ServiceState(
        settings=settings,
        registry=registry,
        pools=pools if pools is not None else WorkPools(settings.pools),
        bus=bus,
        owns_pools=pools is None,
    )

    @asynccontextmanager
    async def lifespan(_app: FastAPI) -> AsyncIterator[None]:
        watch = asyncio.create_task(watch_event_loop_lag())
        try:
            yield
        finally:
            watch.cancel()
            with contextlib.suppress(asyncio.CancelledError):
                await watch
            if state.owns_pools:
                state.pools.shutdown(wait=False)

    app = FastAPI(
        title="gmmgrasp",
        version=__version__,
        description=DESCRIPTION,
        generate_unique_id_function=operation_id,
        separate_input_output_schemas=False,
        lifespan=lifespan,
        # No 307 to the path without its slash: Starlette builds that Location from the Host header
        # the client sent. An unknown path with a trailing slash is a 404 naming the right path.
        redirect_slashes=False,
        servers=[{"url": f"http://127.0.0.1:{DEFAULT_PORT}", "description": "gmmgrasp serve, on this host"}],
        license_info={"name": "BSD-3-Clause", "identifier": "BSD-3-Clause"},
        openapi_tags=TAGS,
    )
    app.state.service = state
    install_error_handlers(app)
    app.include_router(health.router)
    # the POST operations come from one table (boundary/catalog.py), as the Zenoh queryables do
    for router in (robots.router, robot_model.router, operations_router()):
        app.include_router(router, prefix=API_PREFIX)
    app.include_router(viewer.router)
    app.mount(viewer.ASSETS_PATH, StaticFiles(directory=STATIC_DIR), name="viewer-assets")
    app.add_middleware(
        BodyLimitMiddleware, max_bytes=settings.limits.max_body_bytes, timeout=settings.http_body_timeout
    )
    docs = [
        u for u in (app.docs_url, app.redoc_url, app.openapi_url, app.swagger_ui_oauth2_redirect_url) if u
    ]
    app.add_middleware(
        AuthMiddleware,
        keys=key_ring(settings),  # before the body is read; raises KeyConfigError on bad key settings
        open_metrics=settings.auth.open_metrics,
        open_docs=settings.auth.open_docs,
        docs_paths=docs,
    )
    app.add_middleware(MetricsMiddleware)
    app.openapi = lambda: _openapi(app)  # type: ignore[method-assign]  # FastAPI's documented override
    for loaded in registry:
        metrics.TABLES_LOADED.labels(loaded.name).set(1 if loaded.table is not None else 0)
    return app
