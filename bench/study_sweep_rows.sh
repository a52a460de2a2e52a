#!/usr/bin/env bash
# The main cases of a study folder (input_scripts/run_study.sh) as rows of a
# speed-accuracy sweep CSV (docs/speed_accuracy.md), so that two ensembles run with two
# settings of one knob are compared by postproc/sweep/fdem_sweep at the study's size:
# paired by D3 and seed, against the seed scatter of 2000-grain samples.
# Usage: bench/study_sweep_rows.sh STUDY_DIR KNOB VALUE [BUILD_DIR [ROLE]] > rows.csv
#   ROLE: the cases read, main (default) or rate (the slower cases, d3_*_slow4_s*).
#   (header first; STUDY_DIR may be a study folder or results/study_2000: shear.csv is read
#   from CASE/run/ or CASE/). Metrics: fdem_metrics --residual-fraction 0.5, i.e. the
#   post-peak mean over the second half of the shear; cost: the shear stage of case.json.
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
[[ $# -ge 3 ]] || { sed -n 2,9p "$0" >&2; exit 2; }
STUDY=$1 KNOB=$2 VALUE=$3 BUILD=${4:-$ROOT/build} ROLE=${5:-main}
METRICS=$BUILD/postproc/fdem_metrics
[[ -x $METRICS ]] || { echo "study_sweep_rows.sh: $METRICS not found (build first)" >&2; exit 1; }
[[ -d $STUDY ]] || { echo "study_sweep_rows.sh: no study folder $STUDY" >&2; exit 1; }

# The value of a key of case.json, in the runner's one-line-per-group layout.
json_value() { grep -o "\"$2\": [^,}]*" "$1" | head -1 | sed 's/^[^:]*: *//; s/"//g'; }

echo "knob,value,d3,seed,n_grains,ranks,steps,wall_s,peak_qp,post_peak_qp,max_contraction,final_eps_v,mb_plateau,peak_ac,status"
for dir in "$STUDY"/*/; do
  dir=${dir%/}
  json=$dir/case.json
  [[ -f $json && $(json_value "$json" status) == done && $(json_value "$json" role) == "$ROLE" ]] || continue
  csv=$dir/run/shear.csv
  [[ -f $csv ]] || csv=$dir/shear.csv
  [[ -f $csv ]] || { echo "study_sweep_rows.sh: $dir has no shear.csv" >&2; exit 1; }
  shear=$(grep -o '"shear": {[^}]*}' "$json")
  wall=$(sed 's/.*"wall_s": \([^,]*\),.*/\1/' <<< "$shear")
  steps=$(sed 's/.*"steps": \([0-9]*\).*/\1/' <<< "$shear")
  metrics=$("$METRICS" --residual-fraction 0.5 --no-header \
    --columns peak_qp,post_peak_qp,max_contraction,final_eps_v,mb_plateau,peak_ac "$csv")
  echo "$KNOB,$VALUE,$(json_value "$json" d3),$(json_value "$json" seed),$(json_value "$json" n_grains),$(json_value "$json" ranks),$steps,$wall,$metrics,ok"
done
