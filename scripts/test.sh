#!/usr/bin/env bash
# The whole test suite: lint, types, unit and integration tests. Quick start command #2.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh dev
bash scripts/setup_viewer.sh  # node, npm ci in viewer/, chromium: the viewer's tests
. .venv/bin/activate
echo "== ruff"; ruff check service tests bench scripts
echo "== mypy"; mypy  # strict over service/gmmgrasp and tests/ (pyproject.toml's files)
# The checkout's numba kernels compiled once, one process, before any test starts a service (the
# image's build step): a fresh clone's dev venv caches kernels in-tree and has none yet, and the first
# services started would each compile them all (about 100 s of CPU) while their tests wait.
echo "== kernels"; python docker/warm_cache.py | cut -c1-160
echo "== pytest"; pytest "$@"
