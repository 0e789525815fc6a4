#!/usr/bin/env bash
# The DBC agreement test: writes the firmware's test vectors and decodes them with candied (the
# pinned version of package-lock.json, installed by toolchain/setup.sh into
# tests/telemetry/dbc_check/node_modules, so that the test itself runs offline) against the DBC.
# Usage: run_dbc_check.sh <dbc_check source dir> <work dir> <telemetry_dbc_vectors> <hins.dbc>
# Exits 77 (the test's SKIP_RETURN_CODE) only when node is not installed.
set -euo pipefail
src=$1 work=$2 vectors=$3 dbc=$4

if ! command -v node >/dev/null 2>&1; then
  echo "SKIPPED: node not found on PATH, cannot check hins.dbc with candied (toolchain/setup.sh installs nodejs and npm)"
  exit 77
fi
if [ ! -f "$src/node_modules/candied/package.json" ]; then
  echo "dbc_check: $src/node_modules/candied is missing: run toolchain/setup.sh (it runs npm ci there)" >&2
  exit 1
fi

mkdir -p "$work"
"$vectors" "$work/vectors.json"
node "$src/check_dbc.js" "$dbc" "$work/vectors.json"
