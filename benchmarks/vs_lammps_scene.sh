#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Any scene in the reference core and in LAMMPS, one core each, with the same physics: LAMMPS runs
# the translator's deck (demcheck crosscheck lammps SCENE --translate-only, docs/lammps_translation.md),
# without its dumps, so both codes time their step loops alone. Runs alternate (core, LAMMPS, ...)
# so that the load of a shared machine hits both alike; prints every run and the ratio of medians.
#   benchmarks/vs_lammps_scene.sh SCENE [--steps N] [--settle S] [--runs R] [--allow-approximate]
#     SCENE                a scene file or embedded:NAME (default benchmarks/scenes/drum_3d_linear.yaml)
#     --steps N            steps per timed run (default 10000)
#     --settle S           first run the core S steps (untimed) and start both codes from that state
#                          (a checkpoint; LAMMPS through --translate-only --resume), default 0
#     --runs R             timed runs of each code (default 3), after one untimed warm-up run of each
#     --allow-approximate  time a scene LAMMPS only approximates (the notes say how)
# particle-steps/s: core = N x steps / wall time of the step loop (demcheck run's own figure);
# LAMMPS = atoms x steps / "Loop time". Environment: DEMCHECK_BUILD_DIR (default build/), LMP (lmp).
set -euo pipefail
# shellcheck source=benchmarks/vs_lammps_runs.sh
source "$(dirname "${BASH_SOURCE[0]}")/vs_lammps_runs.sh"
SCENE="$ROOT/benchmarks/scenes/drum_3d_linear.yaml"
STEPS=10000
SETTLE=0
RUNS=3
APPROX=""
while [ $# -gt 0 ]; do
  case "$1" in
    --steps) STEPS="$2"; shift 2 ;;
    --runs) RUNS="$2"; shift 2 ;;
    --settle) SETTLE="$2"; shift 2 ;;
    --allow-approximate) APPROX="--allow-approximate"; shift ;;
    -h|--help) sed -n '3,15p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "vs_lammps_scene: unknown option '$1'" >&2; exit 2 ;;
    *) SCENE="$1"; shift ;;
  esac
done
[[ "$STEPS" =~ ^[1-9][0-9]*$ && "$RUNS" =~ ^[1-9][0-9]*$ && "$SETTLE" =~ ^[0-9]+$ ]] ||
  { echo "vs_lammps_scene: --steps and --runs take positive integers, --settle a non-negative one" >&2; exit 2; }
need_codes vs_lammps_scene
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# The starting state: the scene's, or the core's after --settle steps.
RESUME=()
SETTLE_BUILDS=0
if [ "$SETTLE" -gt 0 ]; then
  "$DEMCHECK" run "$SCENE" --steps "$SETTLE" --no-progress -o "$tmp/settle.h5" --checkpoint "$tmp/settle.ckpt.h5" \
    >"$tmp/settle.txt"
  SETTLE_BUILDS="$(sed -n 's/.*, \([0-9]*\) neighbour-list builds.*/\1/p' "$tmp/settle.txt")"
  RESUME=(--resume "$tmp/settle.ckpt.h5")
fi
# The deck, without dumps (and the computes that feed them): only the step loop is timed.
"$DEMCHECK" crosscheck lammps "$SCENE" --translate-only --steps "$STEPS" $APPROX "${RESUME[@]}" -o "$tmp/x" \
  >"$tmp/translate.txt" || { cat "$tmp/translate.txt" >&2; exit 2; }
deck="$tmp/x/lammps"
sed -i -e '/^dump/d' -e '/^compute p[id]\{0,1\}[f]\{0,1\} /d' "$deck/in.lammps"
translation="$(sed -n 's/.*(\(exact\|APPROXIMATE\) translation).*/\1/p' "$tmp/translate.txt")"

core_run() {  # prints particle-steps/s and neighbour builds
  "$DEMCHECK" run "$SCENE" --steps "$((SETTLE + STEPS))" "${RESUME[@]}" --no-progress -o "$tmp/core.h5" \
    --checkpoint "$tmp/core.ckpt.h5" >"$tmp/core.txt"
  # a resumed run counts the list builds from the scene's start: those of the settling run are not this run's
  sed -n 's/.* s: \([0-9.e+-]*\) particle-steps\/s, \([0-9]*\) neighbour-list builds.*/\1 \2/p' "$tmp/core.txt" |
    awk -v s="$SETTLE_BUILDS" '{print $1, $2 - s}'
}
lammps_run() {
  (cd "$deck" && "$LMP" -in in.lammps -log log.lammps -screen none)
  lammps_loop_rate "$deck/log.lammps"
}

n="$(sed -n 's/^\([0-9]*\) atoms$/\1/p' "$deck/data.lammps")"
echo "case: $SCENE, $n particles, $STEPS steps after $SETTLE settling steps, $translation translation; $RUNS runs each, alternated"
core_run >/dev/null
lammps_run >/dev/null
head -1 "$deck/log.lammps"
alternate_runs
