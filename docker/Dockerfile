# syntax=docker/dockerfile:1.7
# gmmgrasp images. Targets:
#   service (default): `gmmgrasp serve` on the shipped tables, HTTP :8000, Zenoh client/peer
#   worker:            `gmmgrasp build-table` (tables written to /data/tables)
#   tests:             the integration suite, run against a deployment via GMMGRASP_URL / GMMGRASP_ZENOH_CONNECT
# Build from the repository root:  docker build -f docker/Dockerfile -t gmmgrasp .

ARG PYTHON_IMAGE=python:3.11-slim-bookworm

FROM ${PYTHON_IMAGE} AS build
ENV PIP_NO_CACHE_DIR=1 PIP_DISABLE_PIP_VERSION_CHECK=1
WORKDIR /src
RUN python -m venv /opt/venv
ENV PATH=/opt/venv/bin:$PATH
# Dependencies first (cached layer), from the same constraints file CI uses.
COPY constraints.txt ./
RUN pip install -c constraints.txt numpy scipy scikit-learn numba pin example-robot-data python-fcl ompl \
      eclipse-zenoh fastapi uvicorn pydantic pydantic-settings prometheus-client typer tqdm rich pyyaml "ray[default]"
COPY pyproject.toml README.md ./
COPY service ./service
RUN pip install -c constraints.txt --no-deps . && python -c "import gmmgrasp.cli"

FROM ${PYTHON_IMAGE} AS service
LABEL org.opencontainers.image.title="gmmgrasp" \
      org.opencontainers.image.description="GMM reachability, TSR grasp sampling and grasp planning over HTTP and Zenoh"
RUN groupadd --gid 10001 gmmgrasp && useradd --uid 10001 --gid gmmgrasp --create-home gmmgrasp
COPY --from=build /opt/venv /opt/venv
COPY --chown=gmmgrasp:gmmgrasp tables /opt/gmmgrasp/tables
ENV PATH=/opt/venv/bin:$PATH \
    NUMBA_CACHE_DIR=/tmp/numba-cache \
    GMMGRASP_TABLES_DIR=/opt/gmmgrasp/tables \
    GMMGRASP_HOST=0.0.0.0 \
    GMMGRASP_PORT=8000 \
    GMMGRASP_ZENOH_LISTEN=tcp/0.0.0.0:7447
USER 10001:10001
WORKDIR /home/gmmgrasp
EXPOSE 8000 7447
# /readyz is 200 only when the tables are loaded and the bus is up.
HEALTHCHECK --interval=10s --timeout=3s --start-period=60s --retries=3 \
  CMD ["python", "-c", "import sys, urllib.request; sys.exit(0 if urllib.request.urlopen('http://127.0.0.1:8000/readyz', timeout=2).status == 200 else 1)"]
ENTRYPOINT ["gmmgrasp"]
CMD ["serve"]

FROM service AS worker
# Tables go to a volume; mount one at /data/tables and pass build-table arguments as the command.
USER 0
RUN mkdir -p /data/tables && chown gmmgrasp:gmmgrasp /data/tables
COPY docker/worker_health.py /opt/gmmgrasp/docker/worker_health.py
USER 10001:10001
VOLUME ["/data/tables"]
HEALTHCHECK NONE
ENTRYPOINT ["gmmgrasp", "build-table"]
CMD ["--robot", "panda", "--out", "/data/tables/panda.npz"]

FROM build AS tests
# The integration suite, pointed at a running deployment through GMMGRASP_URL / GMMGRASP_ZENOH_CONNECT.
COPY constraints.txt ./
RUN pip install -c constraints.txt pytest pytest-timeout hypothesis httpx schemathesis
COPY tests ./tests
COPY client ./client
COPY openapi.yaml ./
RUN pip install --no-deps ./client
HEALTHCHECK NONE
ENTRYPOINT ["python", "-m", "pytest", "-q", "tests/integration", "-m", "integration"]
