#!/usr/bin/env bash
# Set-up, then the main job: a teacher's day. Evaluate the example scenes,
# replay the bundled sessions (checking every recorded hash), render one of
# them headlessly, then grade every bundled exercise's class of sessions into
# JSON, JUnit, a gradebook and an HTML report (build/demo/).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
out=build/demo
rm -rf "$out"
mkdir -p "$out"
for scene in recordings/scenes/*.jsonl; do
  echo "== $scene"
  build/bin/c3d eval --summary "$scene"
done
for session in recordings/sessions/*.jsonl recordings/sessions/synth/*.sqlite; do
  echo "== replay --verify $session"
  build/bin/c3d replay --verify --hash "$session"
done
echo "== render recordings/sessions/synth/curvature_circle_helix.sqlite"
build/bin/c3d-sim replay recordings/sessions/synth/curvature_circle_helix.sqlite -o "$out/render" \
  --view hmd0 --fps 10 --size 640x360 --video "$out/render/helix.mp4" \
  --contact-sheet "$out/render/contact_sheet.png"
for exercise in recordings/exercises/*/; do
  exercise=${exercise%/}
  name=$(basename "$exercise")
  echo "== grade $name"
  build/bin/c3d-grade "$exercise/exercise.json" "$exercise/sessions" --db "$out/gradebook.sqlite" \
    --report "$out/report/$name" --json "$out/$name.json" --junit "$out/$name.xml"
done
build/bin/c3d-grade report "$out/gradebook.sqlite" -o "$out/class"
echo "== the class report: $out/class/index.html"
