#!/usr/bin/env bash
# The container images built and docker/compose.yaml's topology run for real, on this machine.
#
#   bash scripts/container_test.sh                      # everything (not run by scripts/test.sh nor CI)
#   GMMGRASP_CONTAINER_TESTS_IMAGE=0 bash scripts/container_test.sh   # without the tests image
#
# 1. A Docker engine: used if one answers; else Debian's docker.io is installed if absent and dockerd
#    started with no bridge network (--bridge=none --iptables=false: every container on the host's
#    network, listening on 127.0.0.1 only), and stopped again at the end.
# 2. The base image (PYTHON_IMAGE, default python:3.11-slim-bookworm): pulled, or when no registry
#    answers, made from Debian's packages with debootstrap (bookworm, python3.11, libgomp1) and
#    imported as gmmgrasp-base/python:3.11-bookworm.
# 3. The wheelhouse: docker/wheelhouse/ filled by the host's pip (`pip wheel`, constraints.txt), so
#    the images install with --no-index (pip inside an image made here cannot verify the index's
#    certificate; air-gapped builds work the same way).
# 4. The images, with the legacy builder (layer cache kept between runs): service, worker, tests
#    (docker/Dockerfile), and the zenohd and nginx stand-ins (docker/standins.Dockerfile) when
#    eclipse/zenoh and nginx cannot be pulled.
# 5. scripts/container_test.py: the compose topology with `docker run`, the tests image, a worker
#    build, a SIGKILL and restart, the listener check; it removes every container it made.
#
# Variables: PYTHON_IMAGE (a base to use), GMMGRASP_CONTAINER_WORK (work folder, default
# /var/tmp/gmmgrasp-container: the debootstrap cache, dockerd's log, the run's logs),
# GMMGRASP_CONTAINER_TESTS_IMAGE=0 (neither build nor run the tests image: the topology, the worker
# build, the SIGKILL and the listener check only; the suite itself runs in scripts/test.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
WORK=${GMMGRASP_CONTAINER_WORK:-/var/tmp/gmmgrasp-container}
mkdir -p "$WORK"
BASE=${PYTHON_IMAGE:-python:3.11-slim-bookworm}
LOCAL_BASE=gmmgrasp-base/python:3.11-bookworm
PULL_TIMEOUT=60  # [s] a registry that does not answer is given up on
t_start=$(date +%s)
say() { echo "[container-test $(date +%H:%M:%S)] $*"; }

[[ -x .venv/bin/python ]] || bash scripts/setup.sh
. .venv/bin/activate

# ------------------------------------------------------------------------------ 1. the engine
dockerd_pid=""
stop_engine() {
  if [[ -n $dockerd_pid ]]; then
    say "stopping the dockerd we started (pid $dockerd_pid)"
    kill -TERM "$dockerd_pid" 2>/dev/null || true
    for _ in $(seq 1 60); do kill -0 "$dockerd_pid" 2>/dev/null || break; sleep 0.5; done
    kill -KILL "$dockerd_pid" 2>/dev/null || true
  fi
}
trap stop_engine EXIT
if ! docker info >/dev/null 2>&1; then
  if ! command -v dockerd >/dev/null 2>&1; then
    say "installing Debian's docker.io"
    apt-get update -q >/dev/null
    DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=600 install -y -q docker.io >"$WORK/apt-docker.log"
  fi
  command -v docker >/dev/null 2>&1 || { echo "no docker client after installing docker.io" >&2; exit 1; }
  say "starting dockerd (no bridge, no iptables: containers on the host network)"
  dockerd --bridge=none --iptables=false --ip6tables=false >"$WORK/dockerd.log" 2>&1 &
  dockerd_pid=$!
  for _ in $(seq 1 120); do docker info >/dev/null 2>&1 && break; sleep 0.5; done
  docker info >/dev/null 2>&1 || { tail -20 "$WORK/dockerd.log" >&2; exit 1; }
fi
say "engine: $(docker version --format '{{.Server.Version}}')"

pull() {  # pull "$1" unless present; non-zero (quickly) when no registry answers
  docker image inspect "$1" >/dev/null 2>&1 && return 0
  timeout "$PULL_TIMEOUT" docker pull -q "$1" >/dev/null 2>&1
}

# ------------------------------------------------------------------------------ 2. the base image
if ! pull "$BASE"; then
  if ! docker image inspect "$LOCAL_BASE" >/dev/null 2>&1; then
    say "$BASE cannot be pulled: making $LOCAL_BASE from Debian's packages (debootstrap)"
    command -v debootstrap >/dev/null 2>&1 || DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=600 install -y -q debootstrap >/dev/null
    rootfs="$WORK/rootfs"
    rm -rf "$rootfs"
    mkdir -p "$WORK/debcache"
    # python3-distutils: python3.11-venv depends on the virtual python3.11-distutils, which debootstrap
    # cannot resolve by itself. libgomp1: pinocchio's OpenMP runtime (see the Dockerfile).
    debootstrap --variant=minbase --cache-dir="$WORK/debcache" \
      --include=python3.11,python3.11-venv,python3-distutils,ca-certificates,passwd,libgomp1 \
      bookworm "$rootfs" http://deb.debian.org/debian >"$WORK/debootstrap.log" 2>&1 \
      || { tail -20 "$WORK/debootstrap.log" >&2; exit 1; }
    ln -sf /usr/bin/python3.11 "$rootfs/usr/local/bin/python"
    ln -sf /usr/bin/python3.11 "$rootfs/usr/local/bin/python3"
    # Documentation, manuals and translations, as Debian's own slim images leave them out (the
    # copyright files stay), also for packages the images install later (dpkg path-exclude).
    rm -rf "$rootfs"/var/cache/apt/archives/*.deb "$rootfs"/var/lib/apt/lists/* \
      "$rootfs"/usr/share/man/* "$rootfs"/usr/share/locale/* "$rootfs"/usr/share/info/*
    find "$rootfs/usr/share/doc" -type f ! -name copyright -delete
    mkdir -p "$rootfs/etc/dpkg/dpkg.cfg.d"
    printf '%s\n' 'path-exclude=/usr/share/doc/*' 'path-include=/usr/share/doc/*/copyright' \
      'path-exclude=/usr/share/man/*' 'path-exclude=/usr/share/locale/*' 'path-exclude=/usr/share/info/*' \
      >"$rootfs/etc/dpkg/dpkg.cfg.d/01-gmmgrasp-nodoc"
    tar -C "$rootfs" -c . | docker import \
      -c 'ENV PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin' -c 'ENV LANG=C.UTF-8' \
      -c 'CMD ["python"]' - "$LOCAL_BASE" >/dev/null
    rm -rf "$rootfs"
  fi
  BASE=$LOCAL_BASE
fi
say "base image: $BASE ($(docker image inspect -f '{{.Size}}' "$BASE" | awk '{printf "%.0f MB", $1/1e6}'))"

# ------------------------------------------------------------------------------ 3. the wheelhouse
say "wheelhouse: docker/wheelhouse/ (host pip, constraints.txt)"
python docker/requirements.py pyproject.toml dev >"$WORK/wheel-requirements.txt"
printf 'setuptools>=68\nwheel\n' >>"$WORK/wheel-requirements.txt"  # build backends of . and client/
python -m pip wheel -q -c constraints.txt --find-links docker/wheelhouse -w docker/wheelhouse \
  -r "$WORK/wheel-requirements.txt" >"$WORK/pip-wheel.log" 2>&1 || { tail -20 "$WORK/pip-wheel.log" >&2; exit 1; }

# ------------------------------------------------------------------------------ 4. the images
python scripts/make_secrets.py  # docker/secrets/, compose's secret files (kept when present)
image_of() { python -c "import sys,yaml; print(yaml.safe_load(open('docker/compose.yaml'))['services'][sys.argv[1]]['image'])" "$1"; }
build() {  # build TARGET TAG [DOCKERFILE]
  local t0=$SECONDS
  DOCKER_BUILDKIT=0 docker build -q --network host -f "${3:-docker/Dockerfile}" \
    --build-arg PYTHON_IMAGE="$BASE" --build-arg PIP_NO_INDEX=1 --target "$1" -t "$2" . >"$WORK/build-$1.log" 2>&1 \
    || { tail -40 "$WORK/build-$1.log" >&2; exit 1; }
  say "built $2 (target $1) in $((SECONDS - t0)) s"
}
build service "$(image_of gmmgrasp)"
build worker "$(image_of worker)"
tests_image=(); if [[ ${GMMGRASP_CONTAINER_TESTS_IMAGE:-1} == 0 ]]; then tests_image=(--no-tests-image); else
  build tests "$(image_of tests)"; fi
standins=()
for svc_target in zenoh-router:zenohd proxy:nginx; do
  svc=${svc_target%%:*}; target=${svc_target##*:}; image=$(image_of "$svc")
  if ! pull "$image"; then
    local_image="gmmgrasp-standin/$target:${image##*:}"
    build "$target" "$local_image" docker/standins.Dockerfile
    standins+=(--image "$image=$local_image")
  fi
done
docker image prune -f >/dev/null  # the dangling layers of earlier builds, not the cache of these

# ------------------------------------------------------------------------------ 5. the topology
say "images ready after $(($(date +%s) - t_start)) s; running the topology"
python scripts/container_test.py --work "$WORK" "${standins[@]}" "${tests_image[@]}"
say "container test done in $(($(date +%s) - t_start)) s"
