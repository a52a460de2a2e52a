#!/usr/bin/env bash
# One chart of a knob's sweep (bench/speed_accuracy.sh): for each value and D3, the error
# of peak q/p and post-peak q/p against the reference value (paired by seed; fdem_sweep),
# with the seed scatter (standard deviation) as error bars, against the cost (wall
# seconds of the shear per unit axial strain, seed mean). Values whose cases failed are
# marked along the top with their status.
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
failed=""
[[ -f $TMP/failed.txt ]] && failed=$(sort -u "$TMP/failed.txt" | tr '\n' ';' | sed 's/;$//')
gnuplot <<GNUPLOT
set terminal pngcairo size 1000,650 font ",11" noenhanced
set output "$PNG.tmp"
set title "$knob: error against the reference ($REF), seed scatter as bars"
set xlabel "cost: wall seconds of the shear per unit axial strain (1 rank)"
set ylabel "value minus the reference of the same seed"
set logscale x
set grid
set key outside right top
$( [[ -n $failed ]] && printf 'set label 1 "failed: %s" at graph 0.01, graph 0.97 font ",9" textcolor rgb "red"' "$failed" )
plot $(IFS=,; echo "${plots[*]}")
GNUPLOT
mv "$PNG.tmp" "$PNG"
echo "chart: $PNG"
