# SPDX-License-Identifier: MIT
# Sourced by benchmarks/vs_lammps*.sh: the common set-up and the timed comparison itself.
# Sourcing sets ROOT, BUILD ($DEMCHECK_BUILD_DIR, default build/) and LMP ($LMP, default lmp);
# need_codes NAME then checks that lmp exists and builds demcheck in BUILD if it is missing
# (DEMCHECK). For alternate_runs the caller defines
#   core_run    prints "particle-steps/s list-builds" of one core run
#   lammps_run  the same for one LAMMPS run (its log's "Loop time" and "Neighbor list builds")
# and sets RUNS and tmp (a scratch folder), and has run one untimed warm-up of each. alternate_runs
# then times RUNS alternated pairs (core, LAMMPS, core, ...) so that the load of a shared machine
# hits both alike, and prints every run and the ratio of the medians.
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${DEMCHECK_BUILD_DIR:-$ROOT/build}"
LMP="${LMP:-lmp}"
need_codes() {
  command -v "$LMP" >/dev/null || { echo "$1: $LMP not found (Debian package lammps)" >&2; exit 2; }
  if [ ! -x "$BUILD/demcheck" ]; then
    cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release >/dev/null
    cmake --build "$BUILD" --target demcheck -j "$(nproc 2>/dev/null || echo 2)" >/dev/null
  fi
  DEMCHECK="$BUILD/demcheck"
}
lammps_loop_rate() {  # LAMMPS log -> "particle-steps/s list-builds"
  awk '/^Loop time of/ {t = $4; s = $9; a = $12} /^Neighbor list builds/ {b = $5}
       END {if (t > 0) printf "%.6g %d\n", a * s / t, b}' "$1"
}
alternate_runs() {
  : >"$tmp/core.rates"
  : >"$tmp/lmp.rates"
  local r c cb l lb
  for r in $(seq 1 "$RUNS"); do
    read -r c cb < <(core_run)
    read -r l lb < <(lammps_run)
    echo "$c" >>"$tmp/core.rates"
    echo "$l" >>"$tmp/lmp.rates"
    printf 'run %d: core %.4g particle-steps/s (%s list builds), LAMMPS %.4g particle-steps/s (%s list builds), ratio %.3f\n' \
           "$r" "$c" "$cb" "$l" "$lb" "$(awk -v a="$c" -v b="$l" 'BEGIN {print a / b}')"
  done
  local mc ml
  mc="$(median "$tmp/core.rates")"
  ml="$(median "$tmp/lmp.rates")"
  printf 'median: core %.4g, LAMMPS %.4g particle-steps/s; core/LAMMPS = %.3f (target >= 3)\n' "$mc" "$ml" \
         "$(awk -v a="$mc" -v b="$ml" 'BEGIN {print a / b}')"
}
median() { sort -g "$1" | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : 0.5 * (v[NR / 2] + v[NR / 2 + 1])}'; }
