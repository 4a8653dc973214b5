#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The reference core against LAMMPS, one core each, on the same case: the embedded scene
# shear3d_le (4000 spheres, 3D Lees-Edwards shear, linear contacts with friction) and its LAMMPS
# twin benchmarks/lammps/shear3d_le.in. Runs are alternated (core, LAMMPS, core, ...) so that the
# load of a shared machine hits both alike; prints every run and the ratio of the medians.
#   benchmarks/vs_lammps.sh [--steps N] [--runs R] [--scheme lammps]
#     --steps N        steps per run (default 10000, about t = 0.6; both codes run the same steps)
#     --runs R         timed runs of each code (default 3), after one untimed warm-up run of each
#     --scheme lammps  run the core as LAMMPS would (time.scheme: lammps, tangential.convention:
#                      lammps) instead of its defaults (consistent scheme, Coulomb sliding rule)
# particle-steps/s: core = N x steps / wall time of the step loop (demcheck run's own figure);
# LAMMPS = atoms x steps / "Loop time". Both exclude start-up and set-up; both are wall times.
# Environment: DEMCHECK_BUILD_DIR (default build/; demcheck is built there if missing), LMP (lmp).
set -euo pipefail
# shellcheck source=benchmarks/vs_lammps_runs.sh
source "$(dirname "${BASH_SOURCE[0]}")/vs_lammps_runs.sh"
INPUT="$ROOT/benchmarks/lammps/shear3d_le.in"
STEPS=10000
RUNS=3
SCHEME=default
while [ $# -gt 0 ]; do
  case "$1" in
    --steps) STEPS="$2"; shift 2 ;;
    --runs) RUNS="$2"; shift 2 ;;
    --scheme) SCHEME="$2"; shift 2 ;;
    -h|--help) sed -n '3,14p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "vs_lammps: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
[[ "$STEPS" =~ ^[1-9][0-9]*$ && "$RUNS" =~ ^[1-9][0-9]*$ ]] || { echo "vs_lammps: --steps and --runs take positive integers" >&2; exit 2; }
[[ "$SCHEME" == default || "$SCHEME" == lammps ]] || { echo "vs_lammps: --scheme is 'lammps' or absent" >&2; exit 2; }
need_codes vs_lammps

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
# The embedded scene with a fixed step count and no output (H5MD frames are not what is compared).
"$DEMCHECK" show shear3d_le >"$tmp/scene.full.yaml"
sed -e "s/duration: 5.0}/steps: $STEPS}/" -e '/^output:/d' "$tmp/scene.full.yaml" >"$tmp/scene.yaml"
if [ "$SCHEME" = lammps ]; then
  sed -i -e "s/steps: $STEPS}/steps: $STEPS, scheme: lammps}/" \
         -e 's/stiffness_ratio: 0.2857142857142857}/stiffness_ratio: 0.2857142857142857, convention: lammps}/' "$tmp/scene.yaml"
  grep -q 'convention: lammps' "$tmp/scene.yaml" || { echo "vs_lammps: the scene's tangential line changed; update this script" >&2; exit 2; }
fi
grep -q "steps: $STEPS" "$tmp/scene.yaml" || { echo "vs_lammps: the scene's time line changed; update this script" >&2; exit 2; }
for key in 'count: 4000' 'size: \[18, 18, 18\]' 'shear_rate: 0.1' 'stiffness: 200000' 'restitution: 0.9' 'friction: 0.5' 'skin: 0.3'; do
  grep -q "$key" "$tmp/scene.yaml" || { echo "vs_lammps: shear3d_le no longer has '$key': $INPUT needs the same change" >&2; exit 2; }
done

core_run() {  # prints particle-steps/s and neighbour builds
  "$DEMCHECK" run "$tmp/scene.yaml" --no-progress >"$tmp/core.txt"
  sed -n 's/.* s: \([0-9.e+-]*\) particle-steps\/s, \([0-9]*\) neighbour-list builds.*/\1 \2/p' "$tmp/core.txt"
}
lammps_run() {
  (cd "$tmp" && "$LMP" -in "$INPUT" -log "$tmp/lmp.log" -screen none -var steps "$STEPS")
  lammps_loop_rate "$tmp/lmp.log"
}

core_dt="$("$DEMCHECK" check "$tmp/scene.yaml" | sed -n 's/.*dt = \([0-9.e+-]*\),.*/\1/p')"
lmp_dt="$(awk '$1 == "timestep" {print $2}' "$INPUT")"
awk -v a="$core_dt" -v b="$lmp_dt" 'BEGIN {exit !(a > 0 && (a - b) / a < 1e-5 && (b - a) / a < 1e-5)}' ||
  { echo "vs_lammps: dt differs: core $core_dt, LAMMPS input $lmp_dt" >&2; exit 2; }
echo "case: shear3d_le, 4000 spheres, $STEPS steps, dt = $core_dt; core scheme: $SCHEME; $RUNS runs each, alternated"
core_run >/dev/null
lammps_run >/dev/null
echo "$(head -1 "$tmp/lmp.log")"
alternate_runs
