#!/usr/bin/env bash
# Quick start command #1: set up what serving needs, then run the service on the shipped tables
# (HTTP on 127.0.0.1:8000, Zenoh in embedded peer mode on a loopback endpoint). Arguments go to
# `gmmgrasp serve` (e.g. --tables-dir my_tables); settings are GMMGRASP_* environment variables.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
echo "== serve: http://${GMMGRASP_HOST:-127.0.0.1}:${GMMGRASP_PORT:-8000} is ready when /readyz answers 200" \
  "(API docs at /docs); Ctrl-C stops it" >&2
exec .venv/bin/gmmgrasp serve "$@"
