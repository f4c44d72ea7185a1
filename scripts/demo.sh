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
# Replay the bundled recorded sessions, checking every recorded state hash.
for session in recordings/sessions/*.jsonl; do
  echo "== replay --verify $session"
  build/bin/c3d replay --verify --hash "$session"
done
