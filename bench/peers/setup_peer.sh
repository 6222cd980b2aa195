#!/usr/bin/env bash
# Create the peer planner's venv (.venv-peer, next to .venv) with mplib 0.2.1 (bench/requirements-peer.txt).
# Separate from .venv because mplib needs numpy < 2. Idempotent; PYTHON=... picks the interpreter
# (default: the one .venv was made with, else python3.11).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
VENV="${PEER_VENV:-$ROOT/.venv-peer}"
if [[ -z "${PYTHON:-}" ]]; then
  if [[ -x "$ROOT/.venv/bin/python" ]]; then
    PYTHON="$(readlink -f "$ROOT/.venv/bin/python")"
  else
    PYTHON="$(command -v python3.11)"
  fi
fi
if [[ ! -x "$VENV/bin/python" ]]; then
  "$PYTHON" -m venv "$VENV"
fi
echo '*' > "$VENV/.gitignore"  # keep the venv out of git (the repo's .gitignore names only .venv/)
"$VENV/bin/python" -m pip install --quiet --disable-pip-version-check -r "$ROOT/bench/requirements-peer.txt"
"$VENV/bin/python" -c "import mplib, numpy; print('mplib', mplib.__version__, 'numpy', numpy.__version__, 'in', '$VENV')"
