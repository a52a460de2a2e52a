#!/usr/bin/env bash
# One chart of a knob's sweep (bench/speed_accuracy.sh): for each value and D3, the error
# of peak q/p and post-peak q/p against the reference value (paired by seed; fdem_sweep),
# with the seed scatter (standard deviation) as error bars, against the cost (wall
# seconds of the shear per unit axial strain, seed mean). The failed cases are listed
# under the title, one line each (value: status, D3), outside the plot and its key.
# Usage: bench/speed_accuracy_chart.sh KNOB.csv REFERENCE_VALUE DEFAULT_VALUE OUT.png [STRAIN] [BUILD]
# (STRAIN: the axial strain of the cases, default 0.15; BUILD: the build folder)
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
CSV=$1 REF=$2 DEFAULT=$3 PNG=$4 STRAIN=${5:-0.15} BUILD=${6:-$ROOT/build}
TMP=$(mktemp -d); trap 'rm -rf "$TMP"' EXIT
"$BUILD/postproc/sweep/fdem_sweep" "$CSV" --reference "$REF" --default "$DEFAULT" --strain "$STRAIN" \
  --no-knee --chart-data "$TMP" > /dev/null
knob=$(basename "$CSV" .csv)
plots=()
for f in "$TMP"/d3_*.dat; do
  [[ -e $f ]] || continue
  d3=$(basename "$f" .dat); d3=${d3#d3_}
  plots+=("'$f' using 1:2:3 with yerrorlines title 'peak q/p, D3 = $d3'"
          "'$f' using 1:4:5 with yerrorlines dashtype 2 title 'post-peak q/p, D3 = $d3'"
          "'$f' using 1:2:6 with labels offset 1,0.6 font ',8' notitle")
done
[[ ${#plots[@]} -gt 0 ]] || { echo "speed_accuracy_chart: no finished values with a reference in $CSV" >&2; exit 1; }
# The failed cases, one line each under the title, above the plot, away from its key.
failures=()
[[ -f $TMP/failed.txt ]] && mapfile -t failures < <(sort -u "$TMP/failed.txt")
n=${#failures[@]}
H=$((650 + 18 * n + (n > 0 ? 18 : 0)))
{
  # pixel rows from the top, as fractions of the image height
  at() { awk -v px="$1" -v h="$H" 'BEGIN { printf "%.4f", 1 - px / h }'; }
  echo "set label 1 \"$knob: error against the reference ($REF), seed scatter as bars\" at screen 0.5, screen $(at 22) center"
  if ((n > 0)); then
    echo "set label 2 \"failed cases (value: status, D3):\" at screen 0.5, screen $(at 46) center font \",9\" textcolor rgb \"red\""
    for k in "${!failures[@]}"; do
      echo "set label $((k + 3)) \"${failures[k]}\" at screen 0.5, screen $(at $((64 + 18 * k))) center font \",9\" textcolor rgb \"red\""
    done
  fi
  echo "set tmargin at screen $(at $((40 + (n > 0 ? 18 * (n + 1) : 0))))"
} > "$TMP/labels.gp"
cat > "$TMP/chart.gp" <<GNUPLOT
set terminal pngcairo size 1000,$H font ",11" noenhanced
set output "$PNG.tmp"
set xlabel "cost: wall seconds of the shear per unit axial strain (1 rank)"
set ylabel "value minus the reference of the same seed"
set logscale x
set grid
# The key under the plot, two entries a row: nothing of it is cut at the image's edge.
set key outside below center maxrows 2 width 2
$(cat "$TMP/labels.gp")
plot $(IFS=,; echo "${plots[*]}")
GNUPLOT
# CHART_GP=FILE keeps the gnuplot program (tests/scripts/test_speed_accuracy_chart.sh).
[[ -z ${CHART_GP:-} ]] || cp "$TMP/chart.gp" "$CHART_GP"
gnuplot "$TMP/chart.gp"
mv "$PNG.tmp" "$PNG"
echo "chart: $PNG"
