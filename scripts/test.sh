#!/usr/bin/env bash
# Set-up, then every fast test through ctest. Pass --long to add the tests
# labelled "long" (fuzzers, crash loops).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
if [[ "${1:-}" == "--long" ]]; then
  ctest --test-dir build --output-on-failure -j "$(nproc)"
else
  ctest --test-dir build --output-on-failure -j "$(nproc)" -LE long
fi
