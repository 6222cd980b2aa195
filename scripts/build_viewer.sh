#!/usr/bin/env bash
# Rebuild the viewer's bundle (viewer/src -> service/gmmgrasp/viewer/static/viewer.js) with esbuild.
# The built bundle is committed, so serving needs no node; run this after changing viewer/src and
# commit both (tests/unit/viewer checks that the committed bundle is what the sources build to).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup_viewer.sh
cd viewer && node build.mjs "${1:-../service/gmmgrasp/viewer/static/viewer.js}"
