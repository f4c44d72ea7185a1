#!/usr/bin/env bash
# Regenerates the synthetic sessions under recordings/sessions/synth/ from the
# scripts kept beside them: NAME.script.jsonl -> NAME.sqlite, with c3d-sim
# synth's defaults (120 Hz, seed 1, no noise). The output is deterministic:
# running this again gives byte-identical files (tests/sim/synth_sessions.cpp
# checks it).
#   scripts/make_synth_sessions.sh [PATH/TO/c3d-sim]   (default: build/bin/c3d-sim)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
sim="${1:-${C3D_SIM:-$root/build/bin/c3d-sim}}"
if [[ ! -x "$sim" ]]; then
  echo "make_synth_sessions.sh: no c3d-sim at $sim (build it: cmake --build build --target c3d-sim)" >&2
  exit 2
fi
dir="$root/recordings/sessions/synth"
for script in "$dir"/*.script.jsonl; do
  name="$(basename "$script" .script.jsonl)"
  out="$dir/$name.sqlite"
  rm -f "$out" "$out-wal" "$out-shm" "$out-journal"
  "$sim" synth "$script" -o "$out"
done
