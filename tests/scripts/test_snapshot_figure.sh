#!/usr/bin/env bash
# postproc/figures/snapshot_rotation.gp on a cell twice as wide as high (the study's
# sheared 2000-grain cell is 0.83 m x 0.40 m): the image is cropped to the cell (its height
# follows the aspect: it was a 900 x 900 square, half of it blank) and the title given
# (an axial strain, not a step) is the one drawn. Needs gnuplot.
set -euo pipefail
W=$(mktemp -d "${TMPDIR:-/tmp}/fdem_snapshot.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "test_snapshot_figure: $*" >&2; exit 1; }
# Two square grains in a 0.8 x 0.4 cell, rotations -1 and 2.
printf '0.1 0.1 -1\n0.2 0.1 -1\n0.2 0.2 -1\n0.1 0.2 -1\n0.1 0.1 -1\n\n0.5 0.2 2\n0.6 0.2 2\n0.6 0.3 2\n0.5 0.3 2\n0.5 0.2 2\n' > "$W/poly.txt"
gnuplot -e "data='$W/poly.txt'; lx=0.8; ly=0.4; label='D_3 = 0.18, {/Symbol e}_a = 0.300 (step 160000)'; out='$W/s.png'" \
  "$FDEM_SOURCE_DIR/postproc/figures/snapshot_rotation.gp" 2> "$W/err" || { cat "$W/err"; fail "gnuplot failed"; }
[[ -s $W/s.png ]] || fail "no image"
# PNG IHDR: width and height, big-endian, at bytes 16-23.
read -r width height < <(od -An -tu1 -j16 -N8 "$W/s.png" | awk '{print $1*16777216+$2*65536+$3*256+$4, $5*16777216+$6*65536+$7*256+$8}')
[[ $width -ge 800 ]] || fail "width $width"
(( height * 10 < width * 7 )) || fail "a ${width} x ${height} image for a 2:1 cell (not cropped)"
(( height * 10 > width * 4 )) || fail "a ${width} x ${height} image, too flat for a 2:1 cell with its margins"
echo "test_snapshot_figure: ok (${width} x ${height})"
