#!/usr/bin/env bash
# One knob's setting against another at the study's size: two study folders of the same
# cases (input_scripts/run_study.sh, e.g. the committed ensemble results/study_2000 and a
# rerun with --var KNOB VALUE), paired by D3 and seed, through postproc/sweep/fdem_sweep.
# The margin at each D3 is half the smallest difference of that D3 to another that the
# committed ensembles resolve (bench/margin_studies.bash); only the D3 values both
# folders hold are compared. Writes OUT.csv (sweep rows, bench/study_sweep_rows.sh) and
# the table with the verdict, OUT.md or TABLE if set (the committed ones are
# docs/speed_accuracy/*.md), and prints the table.
# Usage: [TABLE=FILE.md] [COST=steps] bench/study_knob_compare.sh KNOB REF_VALUE REF_DIR VALUE DIR OUT [BUILD]
#   REF_DIR: one folder, or several joined by ':' (the reference's seeds in more than one).
#   e.g. TABLE=docs/speed_accuracy/dt_safety_2000.md COST=steps bench/study_knob_compare.sh dt_safety 0.2 \
#          results/study_2000:results/speed_accuracy/reference_2000 0.3 results/speed_accuracy/dt_safety_2000 \
#          results/speed_accuracy/dt_safety_2000
# VALUE_ROLE=rate compares DIR's rate cases (d3_*_slow4_s*) with REF_DIR's main cases of
# the same D3 and seed (e.g. KNOB rate_factor, values 1 and 0.25). The cost is each case's
# shear wall time; COST=steps takes its steps instead, for a knob that changes only the
# steps (dt_safety, the rate) when the folders ran at different times or on different
# machines, whose wall times differ by more than the knob's effect.
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
[[ $# -ge 6 ]] || { sed -n 2,19p "$0" >&2; exit 2; }
KNOB=$1 REF_VALUE=$2 REF_DIR=$3 VALUE=$4 DIR=$5 OUT=$6 BUILD=${7:-$ROOT/build}
TABLE=${TABLE:-$OUT.md}
ROWS=$ROOT/bench/study_sweep_rows.sh
source "$ROOT/bench/margin_studies.bash"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
bash "$ROWS" "$DIR" "$KNOB" "$VALUE" "$BUILD" "${VALUE_ROLE:-main}" > "$tmp/value.csv"
# The reference's cases (from every folder of REF_DIR, e.g. seeds 1-4 in one folder and
# 5-14 in another) of the D3 values the other folder has.
IFS=: read -r -a ref_dirs <<< "$REF_DIR"
for k in "${!ref_dirs[@]}"; do
  bash "$ROWS" "${ref_dirs[k]}" "$KNOB" "$REF_VALUE" "$BUILD" | { (( k == 0 )) && cat || tail -n +2; }
done | awk -F, 'NR == FNR { if (FNR > 1) d3[$3] = 1; next } FNR == 1 || ($3 in d3)' "$tmp/value.csv" - > "$tmp/ref.csv"
{ cat "$tmp/ref.csv"; tail -n +2 "$tmp/value.csv"; } > "$OUT.csv.tmp" && mv "$OUT.csv.tmp" "$OUT.csv"
# The axial strain of the shear (for the cost per unit strain): the cases' target.
first=$(ls "$DIR"/*/case.json | head -1)
strain=$(grep -o '"target_strain": [^,]*' "$first" | sed 's/.*: //')
"$BUILD/postproc/sweep/fdem_sweep" "$OUT.csv" --reference "$REF_VALUE" --default "$REF_VALUE" \
  --strain "$strain" --margin-from "${MARGIN_STUDIES[@]}" --cost "${COST:-wall}" > "$TABLE.tmp"
mv "$TABLE.tmp" "$TABLE"
cat "$TABLE"
