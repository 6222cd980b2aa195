# Stand-ins for the eclipse/zenoh and nginx images compose names, for machines that cannot pull them
# (scripts/container_test.sh builds these). A file of their own, not stages of docker/Dockerfile: the
# legacy builder builds every stage above its target, so there they rebuilt the service's stages, and
# the service's edits invalidated them.
#   zenohd: a Zenoh router with zenohd's `-c CONFIG` interface, run by zenoh-python (the same Rust
#           zenoh core and version as the eclipse/zenoh image); Debian's netcat for compose's `nc -z`
#   nginx:  Debian's nginx (1.22: no `server ... resolve`), and wget for compose's check
# Build arguments as docker/Dockerfile's: PYTHON_IMAGE (a Debian bookworm image with python 3.11 as
# `python`), PIP_NO_INDEX=1 (install from docker/wheelhouse/ only).

ARG PYTHON_IMAGE=python:3.11-slim-bookworm

# One apt-get update for both stand-ins (the lists are not kept in either image).
FROM ${PYTHON_IMAGE} AS apt
SHELL ["/bin/bash", "-o", "pipefail", "-eu", "-c"]
RUN apt-get update

FROM ${PYTHON_IMAGE} AS zenoh-venv
ARG PIP_NO_INDEX
COPY constraints.txt docker/wheelhouse/ /wheels/
ENV PIP_NO_CACHE_DIR=1 PIP_DISABLE_PIP_VERSION_CHECK=1 PIP_FIND_LINKS=/wheels PIP_CONSTRAINT=/wheels/constraints.txt
RUN python -m venv /opt/zenoh && /opt/zenoh/bin/pip install eclipse-zenoh

FROM apt AS zenohd
# hadolint ignore=DL3008
RUN apt-get install -y --no-install-recommends netcat-openbsd && rm -rf /var/lib/apt/lists/*
COPY --from=zenoh-venv /opt/zenoh /opt/zenoh
COPY docker/zenohd.py /opt/zenoh/zenohd.py
EXPOSE 7447
ENTRYPOINT ["/opt/zenoh/bin/python", "/opt/zenoh/zenohd.py"]
CMD ["-c", "/zenoh/router.json5"]

FROM apt AS nginx
# hadolint ignore=DL3008
RUN apt-get install -y --no-install-recommends nginx-light wget && rm -rf /var/lib/apt/lists/* \
 && ln -sf /dev/stdout /var/log/nginx/access.log && ln -sf /dev/stderr /var/log/nginx/error.log
EXPOSE 80
ENTRYPOINT ["nginx", "-g", "daemon off;"]
