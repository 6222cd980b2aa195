#!/usr/bin/env bash
# The whole test suite: lint, types, unit and integration tests. Quick start command #2.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh dev
bash scripts/setup_viewer.sh  # node, npm ci in viewer/, chromium: the viewer's tests
. .venv/bin/activate
echo "== ruff"; ruff check service tests bench scripts
echo "== mypy"; mypy  # strict over service/gmmgrasp and tests/ (pyproject.toml's files)
echo "== pytest"; pytest "$@"
