#!/usr/bin/env bash
# What the viewer's tests need besides .venv: node + npm (the bundle's build, playwright-core from
# viewer/package-lock.json) and a headless Chromium from the system's packages. Installs what is
# missing: apt-get when run as root (as CI is), else it says what to install. Idempotent (< 1 s).
set -euo pipefail
cd "$(dirname "$0")/.."
start=$SECONDS
step() { printf '== viewer setup [%3ds] %s\n' "$((SECONDS - start))" "$*"; }

need=()
{ command -v node && command -v npm; } >/dev/null 2>&1 || need+=(nodejs npm)
command -v chromium >/dev/null 2>&1 || need+=(chromium)
if ((${#need[@]})); then
  if [[ $(id -u) -eq 0 ]] && command -v apt-get >/dev/null 2>&1; then
    step "apt-get install ${need[*]} (about a minute)"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need[@]}" >/dev/null
  else
    echo "scripts/setup_viewer.sh: missing ${need[*]} (Debian: apt-get install ${need[*]});" \
      "the viewer's browser and bundle tests need them" >&2
    exit 0
  fi
fi

stamp=viewer/node_modules/.gmmgrasp-installed
if [[ ! -f $stamp || viewer/package-lock.json -nt $stamp ]]; then
  step "npm ci in viewer/ (esbuild, three, urdf-loader, playwright-core; about 15 s)"
  (cd viewer && npm ci --no-audit --no-fund --loglevel=error)
  touch "$stamp"
fi
