#!/usr/bin/env bash
# The wall time of a study's ensemble after a speed-up of the solver, projected from the
# stage times its cases recorded (CASE/case.json: pack, consolidate, shear) and from
# speed-up ratios measured on one machine against the build that ran them
# (bench/bench_plugin.sh with AGAINST=old driver: old loop time / new loop time, 1 rank).
# Clumps (D3 > 0) and discs (D3 = 0) have their own ratios, per stage. A rate case
# (role rate) shears its reference's consolidated state in a fresh run of
# input_scripts/run_study.sh, so its consolidation counts 0 (the committed cases may have
# consolidated anew, after a restore). The elapsed time is that of run_study.sh's order
# (the rate cases last) on JOBS cases at a time, each case to the first free job.
# Prints, per case and in total, the recorded and the projected seconds.
# Usage: bench/study_time_projection.sh STUDY_DATA CLUMP_CONS CLUMP_SHEAR DISC_CONS DISC_SHEAR [JOBS]
#   e.g. bench/study_time_projection.sh results/study_2000 1.387 1.421 1.094 1.239 2
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
set -euo pipefail
[[ $# -ge 5 ]] || { sed -n 2,13p "$0"; exit 2; }
DATA=$1 CC=$2 CS=$3 DC=$4 DS=$5 JOBS=${6:-2}
stage_s() { sed -n "s/.*\"$2\": {\"wall_s\": \([0-9.eE+-]*\).*/\1/p" "$1" | head -1; }
field() { sed -n "s/.*\"$2\": \"\{0,1\}\([^,\"]*\)\"\{0,1\},.*/\1/p" "$1" | head -1; }
rows=()
for json in "$DATA"/*/case.json; do
  name=$(basename "$(dirname "$json")")
  d3=$(field "$json" d3) role=$(field "$json" role)
  rows+=("$name $d3 $role $(stage_s "$json" pack) $(stage_s "$json" consolidate) $(stage_s "$json" shear)")
done
[[ ${#rows[@]} -gt 0 ]] || { echo "study_time_projection.sh: no case.json under $DATA" >&2; exit 1; }
# Non-rate cases first, then the rate cases, as run_study.sh orders them.
ordered=$(mktemp)
trap 'rm -f "$ordered"' EXIT
printf '%s\n' "${rows[@]}" | awk '$3 != "rate"' > "$ordered"
printf '%s\n' "${rows[@]}" | awk '$3 == "rate"' >> "$ordered"
awk -v cc="$CC" -v cs="$CS" -v dc="$DC" -v ds="$DS" -v jobs="$JOBS" '
  { clumps = ($2 + 0 > 0)
    rc = clumps ? cc : dc; rs = clumps ? cs : ds
    old = $4 + $5 + $6
    cons = ($3 == "rate") ? 0 : $5 / rc
    new = $4 + cons + $6 / rs
    printf "%-20s %-5s %-5s recorded %8.1f s   projected %8.1f s\n", $1, $2, $3, old, new
    sum_old += old; sum_new += new
    # the case goes to the job that is free first
    k = 1; for (j = 2; j <= jobs; ++j) if (busy[j] < busy[k]) k = j
    busy[k] += new
    k = 1; for (j = 2; j <= jobs; ++j) if (busy_old[j] < busy_old[k]) k = j
    busy_old[k] += old }
  END { span = 0; span_old = 0
        for (j = 1; j <= jobs; ++j) { if (busy[j] > span) span = busy[j]; if (busy_old[j] > span_old) span_old = busy_old[j] }
        printf "all %d cases: recorded %.0f s, projected %.0f s of solver time (%.2fx)\n", NR, sum_old, sum_new, sum_old / sum_new
        printf "elapsed on %d jobs in run_study.sh order: recorded cases %.0f s = %.2f h, projected %.0f s = %.2f h\n",
               jobs, span_old, span_old / 3600, span, span / 3600 }' "$ordered"
echo "ratios: clumps consolidation $CC, shear $CS; discs consolidation $DC, shear $DS (old / new loop time)"
