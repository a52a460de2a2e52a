#!/usr/bin/env bash
# bench/speed_accuracy_chart.sh on the committed dt_safety sweep (three failed cases): the
# failures are listed above the plot, one label each, none overlapping another or the
# title, and the key is under the plot (the failure line once ran across the key, and the
# key was cut at the image's right edge). Reads the gnuplot program the script keeps with
# CHART_GP. Environment: FDEM_SOURCE_DIR, FDEM_BUILD_DIR.
set -euo pipefail
W=$(mktemp -d "${TMPDIR:-/tmp}/fdem_chart.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "test_speed_accuracy_chart: $*" >&2; exit 1; }
CHART_GP=$W/chart.gp bash "$FDEM_SOURCE_DIR/bench/speed_accuracy_chart.sh" \
  "$FDEM_SOURCE_DIR/results/speed_accuracy/dt_safety.csv" 0.05 0.2 "$W/chart.png" 0.15 "$FDEM_BUILD_DIR" > /dev/null
[[ -s $W/chart.png && -s $W/chart.gp ]] || fail "no chart"
grep -q '^set key outside below' "$W/chart.gp" || fail "the key is not under the plot"
top=$(sed -n 's/^set tmargin at screen \([0-9.]*\)$/\1/p' "$W/chart.gp")
[[ -n $top ]] || fail "no top margin"
# The red labels: the failures (three in this sweep) and their heading.
awk -v top="$top" '
  /^set label .*textcolor rgb "red"/ {
    n++; y = $0; sub(/.* at screen 0.5, screen /, "", y); sub(/ .*/, "", y)
    if (y + 0 <= top + 0.01) { print "failure label inside the plot: " $0; bad = 1 }
    for (i = 1; i < n; ++i) if (ys[i] - y < 0.02 && y - ys[i] < 0.02) { print "labels overlap: " $0; bad = 1 }
    ys[n] = y
  }
  /^set label 1 / { t = $0; sub(/.* at screen 0.5, screen /, "", t); sub(/ .*/, "", t); title = t }
  END {
    if (n != 4) { print n " red labels, expected 4 (heading + 3 failures)"; bad = 1 }
    for (i = 1; i <= n; ++i) if (title - ys[i] < 0.02) { print "a failure label meets the title"; bad = 1 }
    exit bad
  }' "$W/chart.gp" || fail "layout of the failures"
! grep -q 'at graph' "$W/chart.gp" || fail "a label placed inside the plot area"
echo "test_speed_accuracy_chart: ok"
