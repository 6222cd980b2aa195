#!/usr/bin/env bash
# The container images built and docker/compose.yaml's topology run for real, on this machine.
#
#   bash scripts/container_test.sh                      # everything (CI runs it after scripts/test.sh: .ci/run)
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

# Phases, timed: `phase NAME` ends the one before. At exit the table is printed and written to
# $WORK/phases.tsv and bench/results/container_phases.json (with the load average); a failure names
# the phase it happened in.
PHASES="$WORK/phases.tsv"
: >"$PHASES"
phase_name="" phase_t0=0
phase() {
  local now; now=$(date +%s.%N)
  [[ -n $phase_name ]] && awk -v n="$phase_name" -v a="$phase_t0" -v b="$now" 'BEGIN {printf "%s\t%.1f\n", n, b - a}' >>"$PHASES"
  phase_name=$1 phase_t0=$now
  [[ -n $1 ]] && say "phase: $1"
  return 0
}
report_phases() {
  local rc=$1 failed=$phase_name
  phase ""
  echo "[container-test] phases (s, wall; load average now $(cut -d' ' -f1-3 /proc/loadavg)):"
  awk -F'\t' '{printf "  %-34s %8.1f\n", $1, $2; t += $2} END {printf "  %-34s %8.1f\n", "total", t}' "$PHASES"
  python - "$PHASES" "$rc" "$failed" <<'PY' || true
import json, os, sys, time
rows = [line.rstrip("\n").split("\t") for line in open(sys.argv[1]) if line.strip()]
out = {"when": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()), "exit": int(sys.argv[2]),
       "failed_phase": sys.argv[3] if sys.argv[2] != "0" else None, "load_average_end": os.getloadavg(),
       "nice": os.nice(0), "phases_s": {name: float(s) for name, s in rows},
       "total_s": round(sum(float(s) for _, s in rows), 1)}
os.makedirs("bench/results", exist_ok=True)
open("bench/results/container_phases.json", "w").write(json.dumps(out, indent=2) + "\n")
PY
  if ((rc != 0)); then echo "[container-test] FAILED in phase: ${failed:-?} (exit $rc; logs in $WORK)" >&2; fi
}

if [[ ! -x .venv/bin/python ]]; then phase "venv (scripts/setup.sh)"; bash scripts/setup.sh; fi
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
on_exit() {
  local rc=$?
  report_phases "$rc"
  stop_engine
}
trap on_exit EXIT
if ! docker info >/dev/null 2>&1; then
  if ! command -v dockerd >/dev/null 2>&1; then
    phase "engine install (apt docker.io)"
    say "installing Debian's docker.io"
    apt-get update -q >/dev/null
    DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=600 install -y -q docker.io >"$WORK/apt-docker.log"
  fi
  command -v docker >/dev/null 2>&1 || { echo "no docker client after installing docker.io" >&2; exit 1; }
  phase "engine start"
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
phase "base image (pull, or debootstrap + import)"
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
phase "wheelhouse (host pip wheel)"
say "wheelhouse: docker/wheelhouse/ (host pip, constraints.txt)"
python docker/requirements.py pyproject.toml dev >"$WORK/wheel-requirements.txt"
printf 'setuptools>=68\nwheel\n' >>"$WORK/wheel-requirements.txt"  # build backends of . and client/
python -m pip wheel -q -c constraints.txt --find-links docker/wheelhouse -w docker/wheelhouse \
  -r "$WORK/wheel-requirements.txt" >"$WORK/pip-wheel.log" 2>&1 || { tail -20 "$WORK/pip-wheel.log" >&2; exit 1; }

# ------------------------------------------------------------------------------ 4. the images
python scripts/make_secrets.py  # docker/secrets/, compose's secret files (kept when present)
image_of() { python -c "import sys,yaml; print(yaml.safe_load(open('docker/compose.yaml'))['services'][sys.argv[1]]['image'])" "$1"; }
build() {  # build TARGET TAG [DOCKERFILE]
  phase "image $1"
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
# The containers' processes inherit the nice value of the containerd that starts them, and a replica's
# plan and compute threads run pools.worker_nice steps nicer than its event loop (what keeps /livez
# answering while plans fill the cores). Linux caps nice at 19: from an engine started at nice 19 every
# thread of a replica ran at 19, worker_nice did nothing, and the tests image's /livez-under-4-plans
# check failed at load 8 (p99 323 ms). So the containerd we started starts the topology at
# 19 - worker_nice (or the script's own nice, if lower). It changes no CPU share of the machine's other
# work: each container is a cgroup of the engine's `docker` group, whose share of the CPU is its
# weight (cgroup cpu.shares), whatever nice its tasks run at; nice orders the threads inside a replica.
if [[ -n $dockerd_pid ]]; then
  worker_nice=$(python -c 'from gmmgrasp.settings import Pools; print(Pools().worker_nice)')
  own_nice=$(nice)
  topology_nice=$((19 - worker_nice < own_nice ? 19 - worker_nice : own_nice))
  for pid in $(pgrep -P "$dockerd_pid" -x containerd || true); do
    # every thread: Linux keeps nice per thread, and a new shim inherits the thread that forks it
    renice -n "$topology_nice" -p $(ls "/proc/$pid/task") >/dev/null
    say "containerd (pid $pid) at nice $topology_nice for the topology (worker_nice $worker_nice)"
  done
fi
phase "topology, tests image, worker, SIGKILL"
say "images ready after $(($(date +%s) - t_start)) s; running the topology"
python scripts/container_test.py --work "$WORK" "${standins[@]}" "${tests_image[@]}"
phase ""
say "container test done in $(($(date +%s) - t_start)) s"
