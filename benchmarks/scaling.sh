#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Cost per particle-step against N (issue 8: flat within 10 % from 1e3 to 1e6 particles): the
# embedded shear3d_le scene (phi = 0.363, Lees-Edwards at shear rate 0.1, friction, the Consistent
# scheme) grown to N spheres in a box scaled by (N / 4000)^(1/3), the same steps at every N, no
# output, one thread. Each N runs --runs times, the sizes alternating so that the load of a shared
# machine hits all alike; the median of each N's step-loop rates (demcheck run's own figure, which
# leaves out the scene's build and the first list build) is reported with its cost in ns, its ratio
# to the first size's rate, the least-squares slope of log(cost) against log(N), and max/min cost.
#   benchmarks/scaling.sh [--sizes "1000 4000 ..."] [--steps S] [--runs R] [--json FILE]
#     (defaults: 1000 4000 16000 64000 256000 1000000, 600 steps, 3 runs: about 45 s)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${DEMCHECK_BUILD_DIR:-$ROOT/build}"
SIZES="1000 4000 16000 64000 256000 1000000"
STEPS=600
RUNS=3
JSON=""
while [ $# -gt 0 ]; do
  case "$1" in
    --sizes) SIZES="$2"; shift 2 ;;
    --steps) STEPS="$2"; shift 2 ;;
    --runs) RUNS="$2"; shift 2 ;;
    --json) JSON="$2"; shift 2 ;;
    -h|--help) sed -n '3,12p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "scaling.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
[[ "$STEPS" =~ ^[1-9][0-9]*$ && "$RUNS" =~ ^[1-9][0-9]*$ ]] || { echo "scaling.sh: --steps and --runs take positive integers" >&2; exit 2; }
read -r -a sizes <<<"$SIZES"
[ "${#sizes[@]}" -ge 2 ] || { echo "scaling.sh: --sizes needs at least two sizes" >&2; exit 2; }
for n in "${sizes[@]}"; do
  [[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "scaling.sh: a size must be a positive integer, not '$n'" >&2; exit 2; }
done
[ "$(printf '%s\n' "${sizes[@]}" | sort -u | wc -l)" -eq "${#sizes[@]}" ] ||
  { echo "scaling.sh: each size once (a repeated size leaves the slope undefined)" >&2; exit 2; }
if [ ! -x "$BUILD/demcheck" ]; then
  cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$BUILD" --target demcheck -j "$(nproc 2>/dev/null || echo 2)" >/dev/null
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
for n in "${sizes[@]}"; do
  "$ROOT/benchmarks/grow_scene.sh" "$n" "$tmp/n$n.yaml" --no-output >/dev/null
done
for r in $(seq "$RUNS"); do
  for n in "${sizes[@]}"; do
    (cd "$tmp" && OMP_NUM_THREADS=1 "$BUILD/demcheck" run "n$n.yaml" --steps "$STEPS" --no-progress >"run.txt") ||
      { cat "$tmp/run.txt" >&2; exit 1; }
    rate="$(sed -n 's/.* \([0-9.e+]*\) particle-steps\/s.*/\1/p' "$tmp/run.txt")"
    [ -n "$rate" ] || { cat "$tmp/run.txt" >&2; echo "scaling.sh: no rate in the run's output" >&2; exit 1; }
    echo "$n $rate" >>"$tmp/rates.txt"
    echo "run $r, N = $n: $rate particle-steps/s" >&2
  done
done
version="$("$BUILD/demcheck" --version 2>/dev/null)"
field() { sed -n "s/^$1: *//p" <<<"$version" | tr -d '"\\'; }
awk -v steps="$STEPS" -v runs="$RUNS" -v json="$JSON" -v order="$SIZES" \
    -v rev="$(field git_revision)" -v compiler="$(field compiler)" -v flags="$(field cxx_flags)" '
  { v[$1] = v[$1] " " $2 }
  END {
    m = split(order, ns, " ");
    printf "%10s %16s %10s %12s\n", "N", "particle-steps/s", "ns each", "rate/rate0";
    sx = sy = sxx = sxy = 0; cmin = 1e300; cmax = 0;
    for (k = 1; k <= m; ++k) {
      c = split(substr(v[ns[k]], 2), r, " ");
      for (a = 1; a <= c; ++a) for (b = a + 1; b <= c; ++b) if (r[b] < r[a]) { t = r[a]; r[a] = r[b]; r[b] = t }
      med[k] = (c % 2) ? r[(c + 1) / 2] : 0.5 * (r[c / 2] + r[c / 2 + 1]);
      cost = 1e9 / med[k];
      if (cost < cmin) cmin = cost;
      if (cost > cmax) cmax = cost;
      x = log(ns[k]); y = log(cost);
      sx += x; sy += y; sxx += x * x; sxy += x * y;
      printf "%10d %16.4g %10.2f %12.3f\n", ns[k], med[k], cost, med[k] / med[1];
    }
    slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
    printf "log-log slope of the cost per particle-step against N: %.3f (0: flat)\n", slope;
    printf "largest / smallest cost: %.3f (the target: flat within 10 %%, at most 1.10)\n", cmax / cmin;
    if (json != "") {
      printf "{\"benchmark\": \"scaling\", \"scene\": \"shear3d_le grown to N\", \"steps\": %d, \"runs\": %d, \"threads\": 1, \"git_revision\": \"%s\", \"compiler\": \"%s\", \"cxx_flags\": \"%s\", \"points\": [", steps, runs, rev, compiler, flags > json;
      for (k = 1; k <= m; ++k) printf "%s{\"n\": %d, \"particle_steps_per_second\": %.6g}", (k > 1 ? ", " : ""), ns[k], med[k] > json;
      printf "], \"log_log_slope\": %.6g, \"max_over_min_cost\": %.6g}\n", slope, cmax / cmin > json;
    }
  }' "$tmp/rates.txt"
