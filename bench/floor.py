"""The layer-cost floor of bench/service.py: a minimal FastAPI route and a bare Zenoh queryable.

Both answer every request with the same fixed JSON (a one-pose reachability answer) and do nothing
else: no robot, no validation, no metrics. They run under ``gmmgrasp serve``'s own settings
(``serve.uvicorn_config``, ``bus.config.config_from_settings``, the GIL switch interval), so what a
real operation costs above them is what our layers and the domain function add.

    python bench/floor.py --port 8123 --zenoh-listen tcp/127.0.0.1:7449

prints "ready" once both listen, and exits on SIGTERM or SIGINT.
"""

from __future__ import annotations

import argparse
import sys

import uvicorn
import zenoh
from fastapi import FastAPI, Request, Response

from gmmgrasp.bus.config import config_from_settings
from gmmgrasp.serve import uvicorn_config
from gmmgrasp.settings import Settings

#: The HTTP path and Zenoh key of the floor.
PATH = "/floor"
KEY = "bench/floor"
#: A one-pose reachability answer, as the service sends it.
ANSWER = b'{"probability":[0.0],"in_workspace":[true]}'


def floor_app() -> FastAPI:
    app = FastAPI(openapi_url=None, docs_url=None, redoc_url=None)

    @app.post(PATH)
    async def floor(request: Request) -> Response:
        await request.body()  # read like a real route reads its body
        return Response(ANSWER, media_type="application/json")

    return app


def on_query(query: zenoh.Query) -> None:
    query.reply(query.key_expr, ANSWER, encoding=zenoh.Encoding.APPLICATION_JSON)
    query.drop()  # as the service's replies: the querier's get() completes now


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--port", type=int, required=True)
    parser.add_argument("--zenoh-listen", required=True, help="peer-mode endpoint, e.g. tcp/127.0.0.1:7449")
    args = parser.parse_args(argv)
    settings = Settings(
        host="127.0.0.1",
        port=args.port,
        zenoh_mode="peer",
        zenoh_listen=[args.zenoh_listen],
        log_level="warning",
    )
    sys.setswitchinterval(settings.gil_switch_interval)
    config = uvicorn_config(floor_app(), settings)
    server = uvicorn.Server(config)
    with zenoh.open(config_from_settings(settings)) as session:
        queryable = session.declare_queryable(KEY, on_query, complete=True)
        try:
            print("ready", flush=True)
            server.run()
        finally:
            queryable.undeclare()
    return 0


if __name__ == "__main__":
    sys.exit(main())
