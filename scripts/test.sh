#!/usr/bin/env bash
# Set-up, then every test: GoogleTest units and filters, the command-line
# tool, the Python wrapping and a downstream project against the install.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cd build
ctest --output-on-failure -j "$(nproc 2>/dev/null || echo 2)" "$@"
