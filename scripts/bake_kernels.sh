#!/usr/bin/env bash
# Compile the serving kernels and ship them in kernels/ (scripts/bake_kernels.py says how and when):
# run after editing a numba kernel, then commit kernels/. Uses the checkout's .venv (scripts/setup.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
[[ -x .venv/bin/python ]] || bash scripts/setup.sh
exec .venv/bin/python scripts/bake_kernels.py "$@"
