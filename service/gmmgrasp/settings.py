"""Service settings: one pydantic-settings class, read from ``GMMGRASP_*`` environment variables."""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Annotated, Literal

from pydantic import BaseModel, Field, SecretStr, field_validator, model_validator
from pydantic_settings import BaseSettings, NoDecode, SettingsConfigDict

#: The repository's ``tables/`` folder (the shipped tables) when running from a source tree.
DEFAULT_TABLES_DIR = Path(__file__).resolve().parents[2] / "tables"


class Limits(BaseModel):
    """Per-request bounds. Over a bound the service answers 413 with a problem naming the bound."""

    max_poses_per_request: int = Field(default=10_000, ge=1, description="poses per reachability call")
    max_grasps: int = Field(default=1_000, ge=1, description="N grasps per grasps call")
    max_tsrs: int = Field(default=64, ge=1, description="TSRs per grasps or plan call")
    max_obstacles: int = Field(default=256, ge=0, description="scene obstacles per plan call")
    max_mesh_triangles: int = Field(default=20_000, ge=1, description="triangles over all meshes of a scene")
    max_mesh_vertices: int = Field(default=60_000, ge=3, description="vertices over all meshes of a scene")
    max_plan_time: float = Field(default=10.0, gt=0.0, description="largest plan time budget, in [s]")
    max_placement_bases: int = Field(
        default=20_000, ge=1, description="coarse base poses (cells x yaws) per base-placement call"
    )
    max_placement_grasps: int = Field(default=256, ge=1, description="grasps per base-placement call")
    max_region_vertices: int = Field(default=64, ge=3, description="vertices of a base-placement region")
    max_body_bytes: int = Field(default=8 * 1024 * 1024, ge=1024, description="HTTP body / Zenoh payload")


class Pools(BaseModel):
    """Worker pools that keep CPU-heavy work off the event loop (and off Zenoh's threads)."""

    # Plans hold the GIL for part of their time (collision checks, OMPL callbacks): more plan threads
    # than cores only adds contention and delays the event loop (/livez p99 under 4 plans on 2 cores:
    # 24-67 ms with 4 workers, 15-38 ms with 2; bench/service.py). Extra plans wait in the queue.
    plan_workers: int = Field(
        default_factory=lambda: max(1, min(4, os.cpu_count() or 1)),
        ge=1,
        description="plans running at once (default: the CPU count, at most 4)",
    )
    plan_queue: int = Field(default=4, ge=0, description="plans waiting for a worker before 503")
    # Every pool thread takes the GIL for its Python steps, and the event loop queues for it behind
    # them: bench/load.py (16 clients, 30 s, same 2 cores), compute_workers 4 / 2 / 1 gave /livez p99
    # 55-49 / 44 / 25-29 ms at the same requests/s. IK gets a lane of its own so that it never waits
    # behind grasps on a one-thread compute pool.
    compute_workers: int = Field(
        default=1, ge=1, description="threads for grasps and large reachability batches"
    )
    quick_workers: int = Field(
        default=1, ge=1, description="threads for IK, short jobs kept apart from grasps so they do not queue"
    )
    retry_after: float = Field(default=1.0, gt=0.0, description="Retry-After sent with 503, in [s]")
    # Linux keeps a nice value per thread: pool threads nicer than the event loop let it answer /livez
    # and hand out results while plans and IK fill the cores. bench/load.py, 16 clients on the same 2
    # cores, 30 s each: /livez p99 124 ms at 0, 112 at 5, 34 at 10; requests/s 221 / 221 / 278.
    worker_nice: int = Field(
        default=10,
        ge=0,
        le=19,
        description="nice increment of the plan and compute threads over the event loop's (Linux; 0: none)",
    )
    # Decoding holds the GIL (pydantic-core): a large body is checked in another process first, so a
    # flood of tiny invalid elements never stalls the event loop or Zenoh's threads (vetting.py).
    decode_workers: int = Field(
        default=1, ge=0, description="processes vetting large request bodies (0: decode in the service)"
    )
    decode_queue: int = Field(
        default=8, ge=0, description="large bodies waiting for a vetting process before 503"
    )
    decode_inline_bytes: int = Field(
        default=262_144,
        ge=0,
        description="bodies up to this size with at most decode_inline_values JSON values are decoded in "
        "the service process, larger ones in a vetting process, in [B]",
    )
    decode_inline_values: int = Field(
        default=2048,
        ge=0,
        description="JSON values (commas and colons) of a body decoded in the service process; a body "
        "with more is decoded in a vetting process (decoding costs ~1-5 us a value)",
    )


class Auth(BaseModel):
    """HTTP bearer API keys (``api/auth.py``). A key line: ``<name> <scopes> sha256:<hex>``, as printed by
    ``gmmgrasp keys create``; scopes ``query``, ``plan``, ``metrics`` (comma-separated) or ``*``."""

    required: bool | None = Field(
        default=None,
        description="require an API key on HTTP (not /livez, /readyz); default: required unless the HTTP "
        "address is loopback. Required without any key configured: the service refuses to start",
    )
    keys: list[str] = Field(
        default_factory=list, description="key lines (GMMGRASP_AUTH__KEYS as a JSON list of strings)"
    )
    keys_file: Path | None = Field(
        default=None, description="a file of key lines (# comments), read at start-up; adds to `keys`"
    )
    open_metrics: bool = Field(default=False, description="/metrics without a key (else: the metrics scope)")
    open_docs: bool = Field(
        default=False, description="/docs, /redoc and /openapi.json without a key (else: any valid key)"
    )


class Settings(BaseSettings):
    """Everything ``gmmgrasp serve`` needs. Nested fields use ``__``: ``GMMGRASP_LIMITS__MAX_GRASPS``."""

    model_config = SettingsConfigDict(
        env_prefix="GMMGRASP_", env_nested_delimiter="__", extra="ignore", frozen=True
    )

    tables_dir: Path = Field(default=DEFAULT_TABLES_DIR, description="folder with <robot>.npz tables")
    shipped_tables: bool = Field(
        default=True,
        description=(
            "also serve the shipped tables (tables/) beside a tables_dir of your own; a table there "
            "shadows the shipped one of the same robot"
        ),
    )
    robots: Annotated[list[str] | None, NoDecode] = Field(
        default=None,
        description="robots to serve (names or spec files); default: every robot with a table",
    )
    require_tables: bool = Field(
        default=True,
        description="refuse to start when a served robot has no table (False: IK/info only for it)",
    )
    robot_specs_dir: Path | None = Field(
        default=None, description="your robot spec folder, searched before the shipped specs"
    )

    host: str = Field(default="127.0.0.1", description="HTTP bind address")
    port: int = Field(default=8000, ge=0, le=65535, description="HTTP port (0: any free port)")
    http_enabled: bool = True
    http_parser: Literal["auto", "h11", "httptools"] = Field(
        default="auto", description="uvicorn HTTP parser; auto: httptools when installed"
    )
    event_loop: Literal["auto", "asyncio", "uvloop"] = Field(
        default="auto", description="uvicorn event loop; auto: uvloop when installed"
    )
    http_keep_alive_timeout: int = Field(
        default=5, ge=1, description="close a keep-alive connection idle this long after a response, in [s]"
    )
    http_header_timeout: float = Field(
        default=10.0,
        gt=0.0,
        description="close a connection whose request headers are not complete this long after it opened "
        "or after its last response (idle or trickling clients), in [s]",
    )
    http_body_timeout: float = Field(
        default=30.0, gt=0.0, description="answer 408 to a request whose body takes longer to arrive, in [s]"
    )
    http_max_connections: int = Field(
        default=256,
        ge=1,
        description="open connections (or requests in flight) beyond which new requests get a 503 "
        "(uvicorn limit_concurrency)",
    )
    http_max_header_bytes: int = Field(
        default=64 * 1024, ge=1024, description="request line + headers, in bytes (h11 parser only)"
    )

    zenoh_enabled: bool = True
    zenoh_mode: Literal["peer", "client", "router"] = "peer"
    zenoh_listen: Annotated[list[str], NoDecode] = Field(
        default_factory=lambda: ["tcp/127.0.0.1:7447"], description="Zenoh listen endpoints"
    )
    zenoh_connect: Annotated[list[str], NoDecode] = Field(
        default_factory=list, description="Zenoh endpoints to connect to"
    )
    zenoh_multicast_scouting: bool = False
    zenoh_config_file: Path | None = Field(default=None, description="a zenoh JSON5 config to start from")
    zenoh_username: str | None = Field(
        default=None, description="user name for the router's usrpwd authentication (transport/auth/usrpwd)"
    )
    zenoh_password: SecretStr | None = Field(default=None, description="password for zenoh_username")
    zenoh_tls_root_ca: Path | None = Field(
        default=None,
        description="CA certificate (PEM) that verifies the router's TLS certificate, for tls/ endpoints",
    )

    warm_up: Literal["before-ready", "background", "off"] = Field(
        default="before-ready",
        description="the start-up warm-up (kernels, collision models; gmmgrasp.warmup): before /readyz "
        "says ready, in a thread from ready on (background: the container image, whose kernels are "
        "compiled at build), or not at all (off: each loads at its first call); answers are the same",
    )
    gil_switch_interval: float = Field(
        default=0.001,
        gt=0.0,
        le=0.1,
        description="sys.setswitchinterval, in [s]: short, so the event loop gets the GIL back quickly "
        "from plan threads (/livez and reachability stay responsive under plan load)",
    )
    gc_freeze: bool = Field(
        default=True,
        description="move every object alive when serving starts out of the cyclic GC's reach "
        "(gc.freeze): a full collection then walks what requests made, not the start-up's 125,000 "
        "objects, which held the GIL for 185-460 ms each",
    )
    limits: Limits = Limits()
    pools: Pools = Pools()
    auth: Auth = Auth()
    log_level: str = "info"

    @model_validator(mode="after")
    def _zenoh_credentials_in_pairs(self) -> Settings:
        if (self.zenoh_username is None) != (self.zenoh_password is None):
            raise ValueError("zenoh_username and zenoh_password are set together (usrpwd needs both)")
        return self

    @field_validator("robots", "zenoh_listen", "zenoh_connect", mode="before")
    @classmethod
    def _comma_list(cls, v: object) -> object:
        # Allow GMMGRASP_ROBOTS=panda,ur5 as well as the JSON list pydantic-settings expects.
        if isinstance(v, str):
            if v.strip().startswith("["):
                return json.loads(v)
            return [s.strip() for s in v.split(",") if s.strip()]
        return v
