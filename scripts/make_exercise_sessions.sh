#!/usr/bin/env bash
# Regenerates the sessions of the bundled exercises (recordings/exercises/*/):
# for each answers/NAME.jsonl a command session sessions/NAME.jsonl holding
# the exercise's given commands and the answer (with the state hash after
# every command); placed.jsonl also gets every task's reference answer placed
# by eye (free points at its numbers). Deterministic: same files, same bytes.
# Usage: scripts/make_exercise_sessions.sh [BUILD_DIR]   (default build)
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
grade="$build/bin/c3d-grade"
[ -x "$grade" ] || { echo "no $grade: build the c3d-grade target first" >&2; exit 2; }
for dir in recordings/exercises/*/; do
  dir="${dir%/}"
  exercise="$dir/exercise.json"
  [ -f "$exercise" ] || continue
  mkdir -p "$dir/sessions"
  for answer in "$dir"/answers/*.jsonl; do
    name="$(basename "$answer" .jsonl)"
    student="$(basename "$dir")-$name"
    extra=()
    [ "$name" = placed ] && extra=(--place-reference)
    "$grade" make-session "$exercise" "$answer" --student "$student" -o "$dir/sessions/$name.jsonl" "${extra[@]}"
  done
  echo "$dir: $(ls "$dir"/sessions/*.jsonl | wc -l) sessions"
done
