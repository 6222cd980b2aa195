#!/usr/bin/env bash
# Create .venv (Python 3.11) and install gmmgrasp with the pinned versions in constraints.txt.
#
#   scripts/setup.sh            what serving needs (scripts/serve.sh runs this)
#   scripts/setup.sh build      + table builds on the local pool (scikit-learn, tqdm)
#   scripts/setup.sh ray        + build + Ray (build-table --ray-address)
#   scripts/setup.sh dev        + build + ray + test and lint tools + the generated client (scripts/test.sh)
#
# Extras add up: a venv set up with `dev` stays a dev venv when serve.sh later runs this without one.
# Idempotent: a second run with nothing new to install only compares the stamp files (well under 1 s).
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3.11}
command -v "$PY" >/dev/null 2>&1 || PY=python3

extras=()
for arg in "$@"; do
  case $arg in
    build | ray | dev) extras+=("$arg") ;;
    *) echo "scripts/setup.sh: unknown extra '$arg' (build, ray or dev)" >&2; exit 2 ;;
  esac
done

start=$SECONDS
step() { printf '== setup [%3ds] %s\n' "$((SECONDS - start))" "$*"; }

if [[ ! -x .venv/bin/python ]]; then
  step "creating .venv with $("$PY" --version 2>&1)"
  "$PY" -m venv .venv
fi

# One stamp per installed set; a set is re-installed when pyproject.toml or the pins change.
install_set() {  # $1: stamp name, rest: pip requirement arguments
  local stamp=.venv/.gmmgrasp-$1
  shift
  if [[ -f $stamp && $stamp -nt pyproject.toml && $stamp -nt constraints.txt ]]; then
    return
  fi
  step "pip install $* (first time: about 30 s from pip's cache, a few minutes downloading)"
  # pip -q prints nothing for a minute; its normal output, less the already-satisfied lines, shows progress
  if ! .venv/bin/python -m pip install --disable-pip-version-check -c constraints.txt "$@" 2>&1 |
    { grep --line-buffered -v -e '^Requirement already satisfied' -e '^  Using cached' -e '^  Preparing' \
      -e '^  Building editable' -e '^  Getting requirements' -e '^  Checking if build backend' || true; }; then
    echo "scripts/setup.sh: pip install $* failed" >&2
    exit 1
  fi
  touch "$stamp"
  installed=1
}
installed=0

install_set serve -e .
for extra in "${extras[@]}"; do
  install_set "$extra" -e ".[$extra]"
done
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
