# syntax=docker/dockerfile:1.7
# gmmgrasp images. Targets:
#   service (default): `gmmgrasp serve` on the shipped tables, HTTP :8000, Zenoh client/peer
#   worker:            `gmmgrasp build-table` (tables written to /data/tables); also the Ray nodes' image
#   tests:             the integration suite, run against a deployment via GMMGRASP_URL / GMMGRASP_ZENOH_CONNECT
# Build from the repository root (the root .dockerignore keeps .venv, .git and caches out):
#   docker build -f docker/Dockerfile -t gmmgrasp .

ARG PYTHON_IMAGE=python:3.11-slim-bookworm

FROM ${PYTHON_IMAGE} AS build
ENV PIP_NO_CACHE_DIR=1 PIP_DISABLE_PIP_VERSION_CHECK=1
WORKDIR /src
RUN python -m venv /opt/venv
ENV PATH=/opt/venv/bin:$PATH
# Dependencies first (a cached layer), pinned by the constraints file CI uses. The list is
# pyproject.toml's [project.dependencies] plus the ray extra; tests/deploy checks they agree.
COPY constraints.txt ./
RUN pip install -c constraints.txt numpy scipy scikit-learn numba pin example-robot-data python-fcl ompl toppra \
      eclipse-zenoh fastapi uvicorn pydantic pydantic-settings prometheus-client typer tqdm rich pyyaml "ray[default]"
COPY pyproject.toml README.md ./
COPY service ./service
RUN pip install -c constraints.txt --no-deps . && python -c "import gmmgrasp.cli"

FROM ${PYTHON_IMAGE} AS service
LABEL org.opencontainers.image.title="gmmgrasp" \
      org.opencontainers.image.description="GMM reachability, TSR grasp sampling and grasp planning over HTTP and Zenoh"
RUN groupadd --gid 10001 gmmgrasp && useradd --uid 10001 --gid gmmgrasp --create-home gmmgrasp \
 && mkdir -p /opt/gmmgrasp/tables /opt/gmmgrasp/numba-cache /data/tables \
 && chown gmmgrasp:gmmgrasp /opt/gmmgrasp/tables /opt/gmmgrasp/numba-cache /data/tables
COPY --from=build /opt/venv /opt/venv
COPY --chown=gmmgrasp:gmmgrasp tables /opt/gmmgrasp/tables
COPY docker/service_health.py docker/worker_health.py docker/warm_cache.py /opt/gmmgrasp/docker/
ENV PATH=/opt/venv/bin:$PATH \
    NUMBA_CACHE_DIR=/opt/gmmgrasp/numba-cache \
    GMMGRASP_TABLES_DIR=/opt/gmmgrasp/tables \
    GMMGRASP_HOST=0.0.0.0 \
    GMMGRASP_PORT=8000 \
    GMMGRASP_ZENOH_LISTEN=tcp/0.0.0.0:7447 \
    GMMGRASP_AUTH__REQUIRED=true \
    RAY_USAGE_STATS_ENABLED=0
# HTTP needs API keys (GMMGRASP_AUTH__REQUIRED): give the key lines of `gmmgrasp keys create` in
# GMMGRASP_AUTH__KEYS_FILE (compose mounts a secret) or GMMGRASP_AUTH__KEYS; without any the service
# refuses to start. /livez and /readyz stay open for health checks.
USER 10001:10001
WORKDIR /home/gmmgrasp
# Compile the kernels now (as the runtime user, into NUMBA_CACHE_DIR): a start takes seconds, not a minute.
RUN python /opt/gmmgrasp/docker/warm_cache.py
EXPOSE 8000 7447
# /readyz is 200 only when the tables are loaded and the bus is up (GMMGRASP_PORT honoured).
HEALTHCHECK --interval=10s --timeout=3s --start-period=120s --retries=3 \
  CMD ["python", "/opt/gmmgrasp/docker/service_health.py"]
ENTRYPOINT ["gmmgrasp"]
CMD ["serve"]

FROM service AS worker
# Tables go to a volume; mount one at /data/tables and pass build-table arguments as the command.
# The Ray head and workers run this image too (compose overrides the entry point with `ray start`).
VOLUME ["/data/tables"]
HEALTHCHECK NONE
ENTRYPOINT ["gmmgrasp", "build-table"]
CMD ["--robot", "panda", "--out", "/data/tables/panda.npz"]

FROM build AS tests
# The integration suite, pointed at a running deployment through GMMGRASP_URL / GMMGRASP_ZENOH_CONNECT.
# The client's declared python-dateutil is unused by the generated code, hence --no-deps.
RUN pip install -c constraints.txt pytest pytest-timeout hypothesis httpx schemathesis
COPY tests ./tests
COPY client ./client
COPY openapi.yaml ./
RUN pip install --no-deps ./client
HEALTHCHECK NONE
# scripts/local_deploy.py runs exactly this command (it reads it from here) against a local deployment.
ENTRYPOINT ["python", "-m", "pytest", "-q", "tests/integration", "-m", "integration"]
