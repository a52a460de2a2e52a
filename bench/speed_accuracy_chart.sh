#!/usr/bin/env bash
# One chart of a knob's sweep (bench/speed_accuracy.sh): for each value and D3, the error
# of the seed-mean peak q/p and post-peak q/p against the reference value's seed mean,
# with the seed scatter (standard deviation) as error bars, against the cost (wall
# seconds of the shear per unit axial strain, seed mean). Values whose cases failed are
# marked along the top with their status.
#   bench/speed_accuracy_chart.sh KNOB.csv REFERENCE_VALUE OUT.png [STRAIN]
# (STRAIN: the axial strain of the cases, default 0.15)
set -euo pipefail
CSV=$1 REF=$2 PNG=$3 STRAIN=${4:-0.15}
TMP=$(mktemp -d); trap 'rm -rf "$TMP"' EXIT
# Per (value, d3): n, mean and sd of peak and post-peak q/p over ok rows, mean cost.
awk -F, -v ref="$REF" -v dir="$TMP" -v strain="$STRAIN" '
  NR == 1 { next }
  {
    k = $2 SUBSEP $3; key[k] = 1; val[k] = $2; d3[k] = $3
    if ($15 != "ok") { fail[k] = $15; next }
    n[k]++; p[k] += $9; pp[k] += $9 * $9; r[k] += $10; rr[k] += $10 * $10
    cost[k] += $8 / strain
  }
  END {
    for (k in key) {
      if (n[k] > 0) {
        mp[k] = p[k] / n[k]; mr[k] = r[k] / n[k]
        sp[k] = n[k] > 1 ? sqrt((pp[k] - n[k] * mp[k] ^ 2) / (n[k] - 1)) : 0
        sr[k] = n[k] > 1 ? sqrt((rr[k] - n[k] * mr[k] ^ 2) / (n[k] - 1)) : 0
      }
      if (val[k] == ref && n[k] > 0) { refp[d3[k]] = mp[k]; refr[d3[k]] = mr[k] }
    }
    for (k in key) {
      f = dir "/d3_" d3[k] ".dat"
      if (n[k] > 0 && (d3[k] in refp))
        printf "%g %g %g %g %g %s\n", cost[k] / n[k], mp[k] - refp[d3[k]], sp[k],
               mr[k] - refr[d3[k]], sr[k], val[k] >> f
      if (k in fail) printf "%s: %s (d3 %s)\n", val[k], fail[k], d3[k] >> (dir "/failed.txt")
    }
  }' "$CSV"
knob=$(awk -F, 'NR == 2 { print $1 }' "$CSV")
plots=()
for f in "$TMP"/d3_*.dat; do
  [[ -e $f ]] || continue
  sort -g -o "$f" "$f"
  d3=$(basename "$f" .dat); d3=${d3#d3_}
  plots+=("'$f' using 1:2:3 with yerrorlines title 'peak q/p, D3 = $d3'"
          "'$f' using 1:4:5 with yerrorlines dashtype 2 title 'post-peak q/p, D3 = $d3'"
          "'$f' using 1:2:6 with labels offset 1,0.6 font ',8' notitle")
done
[[ ${#plots[@]} -gt 0 ]] || { echo "speed_accuracy_chart: no finished values with a reference in $CSV" >&2; exit 1; }
failed=""
[[ -f $TMP/failed.txt ]] && failed=$(sort -u "$TMP/failed.txt" | tr '\n' ';' | sed 's/;$//')
gnuplot <<EOF
set terminal pngcairo size 1000,650 font ",11" noenhanced
set output "$PNG.tmp"
set title "$knob: error against the reference ($REF), seed scatter as bars"
set xlabel "cost: wall seconds of the shear per unit axial strain (1 rank)"
set ylabel "seed-mean value minus reference"
set logscale x
set grid
set key outside right top
$( [[ -n $failed ]] && printf 'set label 1 "failed: %s" at graph 0.01, graph 0.97 font ",9" textcolor rgb "red"' "$failed" )
plot $(IFS=,; echo "${plots[*]}")
EOF
mv "$PNG.tmp" "$PNG"
echo "chart: $PNG"
