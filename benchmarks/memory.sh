#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Peak memory per particle of a large 3D run: the embedded shear3d_le scene (4000 spheres,
# phi = 0.363, Lees-Edwards, friction, the Consistent scheme) grown to N spheres in a box scaled
# by (N / 4000)^(1/3), run for --steps steps on one thread with its frames written (first and
# last). Prints the peak resident set size (/usr/bin/time -v) and bytes a particle (RSS over N,
# the binary and its libraries included), with the particle-steps/s of the run.
#   benchmarks/memory.sh [--n N] [--steps S]     (defaults: 1000000, 300; about 10 s at 1e6)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${DEMCHECK_BUILD_DIR:-$ROOT/build}"
N=1000000
STEPS=300
while [ $# -gt 0 ]; do
  case "$1" in
    --n) N="$2"; shift 2 ;;
    --steps) STEPS="$2"; shift 2 ;;
    -h|--help) sed -n '3,8p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "memory.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
[[ "$N" =~ ^[1-9][0-9]*$ && "$STEPS" =~ ^[1-9][0-9]*$ ]] || { echo "memory.sh: --n and --steps take positive integers" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "memory.sh: /usr/bin/time not found (Debian package time)" >&2; exit 2; }
if [ ! -x "$BUILD/demcheck" ]; then
  cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$BUILD" --target demcheck -j "$(nproc 2>/dev/null || echo 2)" >/dev/null
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
edge="$("$ROOT/benchmarks/grow_scene.sh" "$N" "$tmp/scene.yaml" --output "$tmp/big.h5")"
OMP_NUM_THREADS=1 /usr/bin/time -v "$BUILD/demcheck" run "$tmp/scene.yaml" --steps "$STEPS" --no-progress \
  >"$tmp/run.txt" 2>"$tmp/time.txt" || { cat "$tmp/run.txt" "$tmp/time.txt" >&2; exit 1; }
kib="$(sed -n 's/.*Maximum resident set size (kbytes): *//p' "$tmp/time.txt")"
rate="$(sed -n 's/.* \([0-9.e+]*\) particle-steps\/s.*/\1/p' "$tmp/run.txt")"
echo "N = $N spheres in a $edge^3 box, $STEPS steps: $rate particle-steps/s"
awk -v k="$kib" -v n="$N" 'BEGIN {printf "peak RSS %d KiB = %.0f bytes a particle\n", k, k * 1024 / n}'
