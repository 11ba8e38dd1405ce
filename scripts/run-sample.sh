#!/usr/bin/env bash
# Set-up, then the main job on the bundled sample: feature recovery on
# Data/bracket.stl, writing out/bracket-features.vtp, out/bracket-lines.vtp and
# the JSON report out/bracket-report.json.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
mkdir -p out
build/bin/surface-remesh Data/bracket.stl out/bracket-features.vtp --features-only \
  --lines out/bracket-lines.vtp --report out/bracket-report.json "$@"
cat out/bracket-report.json
