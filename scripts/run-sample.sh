#!/usr/bin/env bash
# Set-up, then the main job on the bundled sample Data/bracket.stl:
#   out/bracket-remeshed.vtp + out/bracket-report.json   the advancing-front remesh
#   out/bracket-remeshed-lines.vtp                        the lines of the new mesh
#   out/bracket-features.vtp + out/bracket-lines.vtp      the recovered patches and lines
#   out/bracket-features-report.json
# Extra arguments go to the remesh (e.g. --relative-edge-length 0.01).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
mkdir -p out
build/bin/surface-remesh Data/bracket.stl out/bracket-features.vtp --features-only \
  --lines out/bracket-lines.vtp --report out/bracket-features-report.json
build/bin/surface-remesh Data/bracket.stl out/bracket-remeshed.vtp \
  --lines out/bracket-remeshed-lines.vtp --report out/bracket-report.json "$@"
cat out/bracket-report.json
