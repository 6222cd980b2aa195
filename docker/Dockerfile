# gmmgrasp images. Targets:
#   service (default): `gmmgrasp serve` on the shipped tables, HTTP :8000, Zenoh client/peer; no Ray,
#                      no table-build or test tools (pyproject's base dependencies only)
#   worker:            `gmmgrasp build-table` (tables written to /data/tables); the service image plus
#                      the `ray` extra (Ray, scikit-learn); also the Ray nodes' image
#   tests:             the integration suite, run against a deployment via GMMGRASP_URL / GMMGRASP_ZENOH_CONNECT
# (docker/standins.Dockerfile has the zenohd and nginx stand-ins, for machines that cannot pull them.)
# Build from the repository root (the root .dockerignore keeps .venv, .git and caches out), naming the
# target (without one, a builder builds the last stage, tests):
#   docker build -f docker/Dockerfile --target service -t gmmgrasp .
# Build arguments:
#   PYTHON_IMAGE   the base: any Debian bookworm image with python 3.11 as `python` (default: the
#                  official slim image; scripts/container_test.sh makes one with debootstrap)
#   PIP_NO_INDEX=1 install only from the wheels in docker/wheelhouse/ (made on the host with
#                  `pip wheel`, see docs/DEPLOYING.md): air-gapped builds, or an index whose
#                  certificate the image cannot verify
# There is no `# syntax=` line and no BuildKit-only instruction: the legacy builder and an offline
# BuildKit (which would try to pull the syntax image) both build this file. The legacy builder builds
# every stage above its target, so the stages run in the order service, worker, tests. The service's
# own code is copied last in each of them (stages `build` and `tests`): an edit of service/ rebuilds
# a few small layers, not the dependency installs (Ray, the dev extra) or the venv's slimming.

ARG PYTHON_IMAGE=python:3.11-slim-bookworm

FROM ${PYTHON_IMAGE} AS base
SHELL ["/bin/bash", "-o", "pipefail", "-eu", "-c"]
# libgomp1: pinocchio's OpenMP runtime. Neither the slim image nor a minbase debootstrap is known to
# carry it, so it is installed unless the base already has it (then the build needs no apt at all).
# hadolint ignore=DL3008
RUN if ! ldconfig -p | grep -q 'libgomp\.so\.1'; then \
      apt-get update && apt-get install -y --no-install-recommends libgomp1 && rm -rf /var/lib/apt/lists/*; \
    fi \
 && groupadd --gid 10001 gmmgrasp && useradd --uid 10001 --gid gmmgrasp --create-home gmmgrasp

# The wheelhouse (docker/wheelhouse/: wheels made on the host, or only its README) and the constraints.
FROM base AS wheels
COPY constraints.txt docker/wheelhouse/ /wheels/
ENV PIP_NO_CACHE_DIR=1 PIP_DISABLE_PIP_VERSION_CHECK=1 PIP_FIND_LINKS=/wheels PIP_CONSTRAINT=/wheels/constraints.txt
# PIP_NO_INDEX (pip reads it from the environment) is declared again in every stage that installs:
# a build argument is scoped to its stage, and unset it leaves pip on the index.

# pyproject.toml's requirement lists, per extra. Only these lists reach the install layers below, so an
# edit elsewhere in pyproject.toml (tool settings, the version) keeps the dependency layers cached.
FROM base AS requirements
COPY pyproject.toml docker/requirements.py /src/
RUN mkdir /reqs \
 && python /src/requirements.py /src/pyproject.toml > /reqs/service.txt \
 && python /src/requirements.py /src/pyproject.toml --extras-only ray > /reqs/ray.txt \
 && python /src/requirements.py /src/pyproject.toml --extras-only build > /reqs/build.txt

# The service's dependencies, slimmed: every image's venv starts here.
FROM wheels AS deps
ARG PIP_NO_INDEX
# binutils: `strip` for slim_venv.py, in this stage only.
# hadolint ignore=DL3008
RUN if ! command -v strip >/dev/null; then \
      apt-get update && apt-get install -y --no-install-recommends binutils && rm -rf /var/lib/apt/lists/*; \
    fi
WORKDIR /src
RUN python -m venv /opt/venv
ENV PATH=/opt/venv/bin:$PATH
COPY --from=requirements /reqs/ /reqs/
RUN pip install -r /reqs/service.txt
# The dependencies' headers, static libraries, test suites, unused robots, duplicate and unlinked
# libraries and symbols out (1.4 GB -> about 0.6 GB); the robot specs say which robot data stays.
COPY docker/slim_venv.py /src/docker/
COPY service/gmmgrasp/robots/specs /src/specs
RUN python /src/docker/slim_venv.py /opt/venv /src/specs \
 && python -c "import pinocchio, coal, ompl, fcl, zenoh, numba, llvmlite.binding, scipy.spatial, uvloop"

# The service itself over its dependencies.
FROM deps AS build
COPY pyproject.toml README.md ./
COPY service ./service
RUN pip install --no-deps . && python -c "import gmmgrasp.serve"

# The service's venv without what only installing needs: pip, setuptools, and Cython (python-fcl
# declares it; its compiled module does not import it). The worker and tests stages keep pip.
FROM build AS service-venv
RUN python -m pip uninstall -q -y Cython setuptools pip

FROM base AS service
LABEL org.opencontainers.image.title="gmmgrasp" \
      org.opencontainers.image.description="GMM reachability, TSR grasp sampling and grasp planning over HTTP and Zenoh"
RUN mkdir -p /opt/gmmgrasp/tables /opt/gmmgrasp/numba-cache /opt/gmmgrasp/cache /data/tables \
 && chown gmmgrasp:gmmgrasp /opt/gmmgrasp/tables /opt/gmmgrasp/numba-cache /opt/gmmgrasp/cache /data/tables
COPY --from=service-venv /opt/venv /opt/venv
COPY --chown=gmmgrasp:gmmgrasp tables /opt/gmmgrasp/tables
# The repository's compiled kernels (kernels/, scripts/bake_kernels.sh): the build below copies those
# made for this CPU, numba version and kernel source into the kernel cache instead of compiling them.
COPY kernels /opt/gmmgrasp/kernels
COPY docker/service_health.py docker/worker_health.py docker/warm_cache.py /opt/gmmgrasp/docker/
# NUMBA_CACHE_LOCATOR_CLASSES: the package's kernels in the shared kernel cache, keyed by kernel digest
# (gmmgrasp.kernel_cache, as scripts/setup.sh sets up for a checkout), anything else in NUMBA_CACHE_DIR.
ENV PATH=/opt/venv/bin:$PATH \
    NUMBA_CACHE_DIR=/opt/gmmgrasp/numba-cache \
    NUMBA_CACHE_LOCATOR_CLASSES=gmmgrasp.kernel_cache.SharedSourceLocator,UserProvidedCacheLocator \
    GMMGRASP_KERNEL_CACHE_DIR=/opt/gmmgrasp/cache \
    GMMGRASP_SHIPPED_KERNELS_DIR=/opt/gmmgrasp/kernels \
    GMMGRASP_TABLES_DIR=/opt/gmmgrasp/tables \
    GMMGRASP_HOST=0.0.0.0 \
    GMMGRASP_PORT=8000 \
    GMMGRASP_ZENOH_LISTEN=tcp/0.0.0.0:7447 \
    GMMGRASP_AUTH__REQUIRED=true \
    GMMGRASP_WARM_UP=before-ready \
    RAY_USAGE_STATS_ENABLED=0
# GMMGRASP_WARM_UP=before-ready: /readyz answers once the kernels (cached in the image below),
# collision models and one small plan per robot are warm, so a replica a load balancer sends plans to
# plans at once. `background` answers /readyz once the tables are loaded and the bus is up (about half
# the CPU to ready), but a plan arriving during the warm-up waits for kernels within its time budget
# and may fail (gmmgrasp.warmup).
# HTTP needs API keys (GMMGRASP_AUTH__REQUIRED): give the key lines of `gmmgrasp keys create` in
# GMMGRASP_AUTH__KEYS_FILE (compose mounts a secret) or GMMGRASP_AUTH__KEYS; without any the service
# refuses to start. /livez and /readyz stay open for health checks.
USER 10001:10001
WORKDIR /home/gmmgrasp
# Cache the kernels now (as the runtime user): the shipped ones copied, any other compiled (all of them
# on a CPU or numba other than the bake's); and fit the robots' sphere covers (into
# GMMGRASP_KERNEL_CACHE_DIR, spheres.fit_mesh_spheres): a start takes seconds, not a minute.
RUN python /opt/gmmgrasp/docker/warm_cache.py
EXPOSE 8000 7447
# /readyz is 200 only when the tables are loaded and the bus is up (GMMGRASP_PORT honoured).
HEALTHCHECK --interval=10s --timeout=3s --start-period=120s --retries=3 \
  CMD ["python", "/opt/gmmgrasp/docker/service_health.py"]
ENTRYPOINT ["gmmgrasp"]
CMD ["serve"]

# Ray and the table-build extra over the service's dependencies. Only the files this install adds are
# kept (/opt/overlay), so the worker image is the service image plus one layer: the legacy builder has
# no RUN --mount to install from the wheelhouse without copying it into the worker's layers. From
# `deps`, not `build`: the service's code is not in the overlay, so its edits leave this layer cached.
FROM deps AS build-ray
SHELL ["/bin/bash", "-o", "pipefail", "-eu", "-c"]
ARG PIP_NO_INDEX
WORKDIR /opt/venv
RUN touch /tmp/before \
 && pip install -r /reqs/build.txt -r /reqs/ray.txt \
 && python -c "import ray, sklearn" \
 && mkdir /opt/overlay \
 && find . -newer /tmp/before ! -type d -print0 | tar --null -T - -cf - | tar -C /opt/overlay -xf -

FROM service AS worker
# Tables go to a volume; mount one at /data/tables and pass build-table arguments as the command.
# The Ray head and workers run this image too (compose overrides the entry point with `ray start`).
COPY --from=build-ray /opt/overlay/ /opt/venv/
VOLUME ["/data/tables"]
HEALTHCHECK NONE
ENTRYPOINT ["gmmgrasp", "build-table"]
CMD ["--robot", "panda", "--out", "/data/tables/panda.npz"]

# The dev extra's list, for the tests image (a stage of its own, so the service's layers stay cached).
FROM base AS requirements-dev
COPY pyproject.toml docker/requirements.py /src/
RUN mkdir /reqs && python /src/requirements.py /src/pyproject.toml --extras-only dev > /reqs/dev.txt

FROM deps AS tests
ARG PIP_NO_INDEX
# The integration suite, pointed at a running deployment through GMMGRASP_URL / GMMGRASP_ZENOH_CONNECT,
# in the environment scripts/test.sh gives it: the dev extra (test tools, Ray, the build extra).
# example-robot-data again whole: slim_venv.py kept only the shipped specs' robots, and tests build others.
COPY --from=requirements-dev /reqs/dev.txt /reqs/dev.txt
# hadolint ignore=DL3013
RUN pip install -r /reqs/dev.txt && pip install --force-reinstall --no-deps example-robot-data  # pinned: PIP_CONSTRAINT
# An editable install over a source tree with the shipped tables, as scripts/test.sh has it: the
# suite's own services (test_new_robot serves its robot beside the shipped ur5 table) find tables/.
COPY pyproject.toml README.md ./
COPY tables ./tables
COPY service ./service
RUN pip install --no-deps -e . && python -c "import gmmgrasp.serve"
# The kernels the suite's own processes need (serve's, and build-table's: test_build_table gives a
# tiny build 240 s), cached now rather than in every run of the image: in the shared kernel cache, as
# the service image has them (the shipped kernels/ copied, build-table's compiled).
COPY kernels ./kernels
ENV NUMBA_CACHE_LOCATOR_CLASSES=gmmgrasp.kernel_cache.SharedSourceLocator,InTreeCacheLocator \
    GMMGRASP_KERNEL_CACHE_DIR=/opt/gmmgrasp/cache
COPY docker/warm_cache.py ./docker/
RUN python docker/warm_cache.py \
 && gmmgrasp build-table --robot panda --resolution 0.25 --samples 150 --region 0.25,0.75,-0.25,0.25,0.0,0.75 \
      --max-attempts 1500 --chunk-size 4 --accuracy-poses 400 --selection bic --max-components 3 \
      --workers 1 --no-progress --no-report --out /tmp/warm/panda.npz \
 && rm -rf /tmp/warm
COPY tests ./tests
COPY client ./client
COPY openapi.yaml ./
# the router configs the Zenoh tests run (test_zenoh_secure.py reads docker/zenoh-router.secure.json5)
COPY docker/zenoh-router.json5 docker/zenoh-router.secure.json5 ./docker/
RUN pip install ./client
HEALTHCHECK NONE
# scripts/local_deploy.py runs exactly this command (it reads it from here) against a local deployment.
# Two modules test the checkout, not a deployment, and are left out: test_readme runs the README's
# commands (scripts/, a .venv) and test_ts_client runs client-ts under node with its node_modules;
# this image has neither, and scripts/test.sh runs both against its own live services. The Ray head
# test is left out too: Ray's gcs_server, raylet and agents listen on every interface whatever
# --node-ip-address says, and this image shares the host's network (seen: *:PORT and 0.0.0.0:PORT).
ENTRYPOINT ["python", "-m", "pytest", "-q", "tests/integration", "-m", "integration", "--ignore=tests/integration/test_readme.py", "--ignore=tests/integration/test_ts_client.py", "--deselect=tests/integration/test_build_table.py::test_ray_head_build_matches_local"]
