#!/usr/bin/env bash
# Set-up, then the main job: evaluate every bundled example scene and print
# what it contains.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
for scene in recordings/scenes/*.jsonl; do
  echo "== $scene"
  build/bin/c3d eval --summary "$scene"
done
