#!/usr/bin/env bash
# Quick start command #1: set up, then run the service on the shipped tables
# (HTTP on 127.0.0.1:8000, Zenoh in embedded peer mode on a loopback endpoint).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
exec .venv/bin/gmmgrasp serve "$@"
