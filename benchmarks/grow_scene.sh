#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Writes the embedded shear3d_le scene (4000 spheres, phi = 0.363, Lees-Edwards at shear rate 0.1,
# friction, the Consistent scheme) grown to N spheres: the box scaled by (N / 4000)^(1/3), or the
# smallest box that the lattice start fits, whichever is larger. The grown scenes of
# benchmarks/memory.sh and benchmarks/scaling.sh. Prints the box edge.
#   benchmarks/grow_scene.sh N SCENE_OUT (--output H5 | --no-output)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[ $# -ge 3 ] && [[ "$1" =~ ^[1-9][0-9]*$ ]] ||
  { echo "grow_scene.sh: usage: grow_scene.sh N SCENE_OUT (--output H5 | --no-output)" >&2; exit 2; }
n="$1" out="$2"
case "$3" in
  --output) [ $# -eq 4 ] || { echo "grow_scene.sh: --output takes a file" >&2; exit 2; }
            output=(-e "s|file: shear3d.h5|file: $4|") ;;
  --no-output) output=(-e '/^output:/d') ;;
  *) echo "grow_scene.sh: unknown argument '$3'" >&2; exit 2 ;;
esac
edge="$(awk -v n="$n" 'BEGIN {e = 18 * (n / 4000) ^ (1 / 3); s = 1.1 * int(n ^ (1 / 3) + 0.999999) + 0.01; printf "%.4f", (e > s ? e : s)}')"
sed -e "s/size: \[18, 18, 18\]/size: [$edge, $edge, $edge]/" -e "s/count: 4000/count: $n/" "${output[@]}" \
  "$ROOT/core/scene/embedded/shear3d_le.yaml" >"$out"
grep -q "count: $n\$" "$out" && grep -q "size: \[$edge, $edge, $edge\]" "$out" ||
  { echo "grow_scene.sh: the embedded scene changed; update this script" >&2; exit 2; }
if [ "$3" = --no-output ]; then
  ! grep -q "^output:" "$out" || { echo "grow_scene.sh: the embedded scene changed; update this script" >&2; exit 2; }
else
  grep -q "file: $4" "$out" || { echo "grow_scene.sh: the embedded scene changed; update this script" >&2; exit 2; }
fi
echo "$edge"
