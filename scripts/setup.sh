#!/usr/bin/env bash
# Create .venv (Python 3.11) and install gmmgrasp with the pinned versions in constraints.txt.
#
#   scripts/setup.sh            what serving needs (scripts/serve.sh runs this), slimmed (below)
#   scripts/setup.sh build      + table builds on the local pool (scikit-learn, tqdm), all robot data
#   scripts/setup.sh ray        + build + Ray (build-table --ray-address)
#   scripts/setup.sh report     + matplotlib (gmmgrasp report, the HTML report of build-table)
#   scripts/setup.sh dev        + build + ray + test and lint tools + the generated client (scripts/test.sh)
#
# Installs with uv (PyPI's `uv`, installed once per machine into ~/.cache/gmmgrasp/uv-VERSION unless
# `uv` is on PATH; its wheel cache makes a second clone's install take seconds); with pip when uv
# cannot be had, or with GMMGRASP_INSTALLER=pip.
# A serving-only venv is slimmed by docker/slim_venv.py (headers, static libraries, test suites, the
# example-robot-data robots no shipped spec uses, duplicate libraries: 1.3 GB -> about 0.65 GB), and
# its compiled numba kernels are cached in ~/.cache/gmmgrasp/kernels, each under a digest of what it
# compiles from, so clones and later commits that leave a kernel as it is share it
# (service/gmmgrasp/kernel_cache.py; GMMGRASP_KERNEL_CACHE_DIR= turns it off); a kernel the cache lacks
# is copied from the compiled kernels shipped in kernels/ (scripts/bake_kernels.sh) when they match this
# CPU, numba and source, so a fresh clone compiles none. An extra asked
# for later rebuilds such a venv whole, so build, ray and dev venvs are never slimmed ones.
# Extras add up: a venv set up with `dev` stays a dev venv when serve.sh later runs this without one.
# Idempotent: a second run with nothing new to install only compares the stamp files (well under 1 s).
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3.11}
command -v "$PY" >/dev/null 2>&1 || PY=python3
UV_VERSION=0.13.15
CACHE=${XDG_CACHE_HOME:-$HOME/.cache}/gmmgrasp

extras=()
for arg in "$@"; do
  case $arg in
    build | ray | report | dev) extras+=("$arg") ;;
    *) echo "scripts/setup.sh: unknown extra '$arg' (build, ray, report or dev)" >&2; exit 2 ;;
  esac
done

start=$SECONDS
step() { printf '== setup [%3ds] %s\n' "$((SECONDS - start))" "$*"; }

# A slimmed serving venv that is asked for an extra is rebuilt whole (slim_venv.py removed robot data
# and files that table builds and tests may need).
if [[ -f .venv/.gmmgrasp-slim && ${#extras[@]} -gt 0 ]]; then
  step "rebuilding .venv whole for '${extras[*]}' (it was a slimmed serving venv)"
  rm -rf .venv
fi

# uv: on PATH, in the per-machine cache, or installed there now from PyPI (one `pip install uv`).
UV=
find_uv() {
  [[ ${GMMGRASP_INSTALLER:-uv} == pip ]] && return
  if command -v uv >/dev/null 2>&1; then UV=$(command -v uv); return; fi
  local dir=$CACHE/uv-$UV_VERSION
  if [[ ! -x $dir/bin/uv ]]; then
    step "installing uv $UV_VERSION into $dir (once per machine)"
    rm -rf "$dir"
    if ! { "$PY" -m venv "$dir" && "$dir/bin/python" -m pip install -q --disable-pip-version-check \
      "uv==$UV_VERSION" && "$dir/bin/uv" --version >/dev/null; }; then
      rm -rf "$dir"
      step "uv could not be installed: installing with pip instead (slower)"
      return
    fi
  fi
  UV=$dir/bin/uv
}
mkdir -p "$CACHE"
find_uv

if [[ ! -x .venv/bin/python ]]; then
  step "creating .venv with $("$PY" --version 2>&1)"
  if [[ -n $UV ]]; then
    "$UV" venv -q --seed --python "$PY" .venv  # --seed: pip too (container_test.sh, README)
  else
    "$PY" -m venv .venv
  fi
fi

# One stamp per installed set; a set is re-installed when pyproject.toml or the pins change.
install_set() {  # $1: stamp name, rest: requirement arguments
  local stamp=.venv/.gmmgrasp-$1
  shift
  if [[ -f $stamp && $stamp -nt pyproject.toml && $stamp -nt constraints.txt ]]; then
    return
  fi
  if [[ -n $UV ]]; then
    step "uv pip install $* (seconds from uv's cache, under a minute downloading)"
    # uv's summary lines (resolved, prepared, installed), not one line per package
    if ! "$UV" pip install --python .venv/bin/python -c constraints.txt "$@" 2>&1 |
      { grep --line-buffered -v -e '^ [-+~] ' || true; }; then
      echo "scripts/setup.sh: uv pip install $* failed" >&2
      exit 1
    fi
  else
    step "pip install $* (first time: about 30 s from pip's cache, a few minutes downloading)"
    # pip -q prints nothing for a minute; its normal output, less the already-satisfied lines, shows progress
    if ! .venv/bin/python -m pip install --disable-pip-version-check -c constraints.txt "$@" 2>&1 |
      { grep --line-buffered -v -e '^Requirement already satisfied' -e '^  Using cached' -e '^  Preparing' \
        -e '^  Building editable' -e '^  Getting requirements' -e '^  Checking if build backend' || true; }; then
      echo "scripts/setup.sh: pip install $* failed" >&2
      exit 1
    fi
  fi
  touch "$stamp"
  installed=1
}
installed=0

install_set serve -e .
for extra in "${extras[@]}"; do
  install_set "$extra" -e ".[$extra]"
done

serving_only=1
for extra in build ray dev; do
  [[ -f .venv/.gmmgrasp-$extra ]] && serving_only=0
done
if ((serving_only && installed)); then
  step "slimming the serving venv (docker/slim_venv.py --no-strip)"
  .venv/bin/python docker/slim_venv.py --no-strip .venv service/gmmgrasp/robots/specs | sed 's/^/   /'
  touch .venv/.gmmgrasp-slim
fi
# The shared kernel cache, for every process of a serving or build venv (a .pth line runs at each
# interpreter start). Not in dev venvs (yet): they keep numba's in-tree cache in the checkout's
# __pycache__, which the test runs of a checkout share.
site=$(.venv/bin/python -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')
if [[ -f .venv/.gmmgrasp-dev ]]; then
  rm -f "$site/gmmgrasp-kernel-cache.pth"
elif [[ ! -f $site/gmmgrasp-kernel-cache.pth ]]; then
  cat >"$site/gmmgrasp-kernel-cache.pth" <<PTH
import os; os.environ.setdefault("GMMGRASP_KERNEL_CACHE_DIR", "$CACHE/kernels"); os.environ.setdefault("NUMBA_CACHE_LOCATOR_CLASSES", "gmmgrasp.kernel_cache.SharedSourceLocator,InTreeCacheLocator")
PTH
fi
# the five newest versions of each kernel are kept (files named <module>.<function>-<digest>.pyXY.*),
# and of each module's data folder (data/<folder>/<digest>); the per-source folders of the layout
# before kernel digests (kernels/<16 hex digits>) go
if [[ -d $CACHE/kernels ]]; then
  find "$CACHE/kernels" -mindepth 1 -maxdepth 1 -type d -regextype posix-extended -regex '.*/[0-9a-f]{16}' \
    -exec rm -rf {} +
  if [[ -d $CACHE/kernels/numba ]]; then
    find "$CACHE/kernels/numba" -name '*.nbi' -printf '%T@ %p\n' | sort -rn | cut -d' ' -f2- |
      awk '{ k = $0; sub(/-[0-9a-f]+\.py[0-9]+\.nbi$/, "", k); if (++n[k] > 5) print }' |
      while IFS= read -r index; do rm -f "$index" "${index%.nbi}".*.nbc; done
  fi
  if [[ -d $CACHE/kernels/data ]]; then
    find "$CACHE/kernels/data" -mindepth 2 -type d -regextype posix-extended -regex '.*/[0-9a-f]{16}' \
      -printf '%T@ %p\n' | sort -rn | cut -d' ' -f2- |
      awk '{ d = $0; sub(/\/[^\/]+$/, "", d); if (++n[d] > 5) print }' | while IFS= read -r dir; do
      rm -rf "$dir"
    done
  fi
fi

# npm ci in a folder with a committed package-lock.json, once per lock change (Node 18+ and npm: here,
# or from Debian's packages when running as root, as CI does).
npm_ci() {  # $1: the folder
  local dir=$1 stamp=$1/node_modules/.gmmgrasp-installed
  if [[ -f $stamp && $stamp -nt $dir/package-lock.json ]]; then
    return
  fi
  if ! command -v npm >/dev/null 2>&1; then
    if [[ $(id -u) == 0 ]] && command -v apt-get >/dev/null 2>&1; then
      step "apt-get install nodejs npm (for $dir)"
      apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq nodejs npm >/dev/null
    else
      echo "scripts/setup.sh: $dir needs Node.js 18+ and npm (apt-get install nodejs npm)" >&2
      exit 1
    fi
  fi
  step "npm ci in $dir"
  (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error)
  touch "$stamp"
  installed=1
}

if [[ " ${extras[*]} " == *" dev "* ]]; then
  # the generated client (client/): the README's client example and the client tests use it
  install_set client -e client/
  # the TypeScript client (client-ts/): its tests, the drift test and the OpenAPI lint use its tools
  npm_ci client-ts
fi
if ((installed)); then
  step "ready: .venv is $(du -sh .venv 2>/dev/null | cut -f1)"
fi
