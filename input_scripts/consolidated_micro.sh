#!/usr/bin/env bash
# The micromechanics of the consolidated sample of study cases run before shear.csv had
# the bond-order columns (psi6_local, psi6_global; docs/method.md, section 15): each case
# is restarted from NAME/run/consolidated.restart for a strain of 1e-5 (a few steps) and
# the first row of that shear.csv, the consolidated state as fix fdem/csv writes it at the
# start of shear, is kept as NAME/consolidated_micro.csv (header + one row). The study
# report reads psi6 from there when the case's shear.csv has no psi6 column.
#
# Usage: input_scripts/consolidated_micro.sh [--build DIR] CASE_DIR...
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$ROOT/build
if [[ ${1:-} == --build ]]; then BUILD=$2; shift 2; fi
[[ $# -ge 1 ]] || { echo "usage: input_scripts/consolidated_micro.sh [--build DIR] CASE_DIR..." >&2; exit 2; }
SOLVER=$BUILD/liggghts_plugin/liggghts_fdem
CASE_TOOL=$BUILD/postproc/study/fdem_case
for exe in "$SOLVER" "$CASE_TOOL"; do [[ -x $exe ]] || { echo "consolidated_micro.sh: $exe not found (build first)" >&2; exit 1; }; done
for dir in "$@"; do
  restart=$dir/run/consolidated.restart
  [[ -f $restart ]] || { echo "consolidated_micro.sh: $restart not found" >&2; exit 1; }
  # consolidated.restart holds no time step: the step the case's first attempt printed.
  dt=$("$CASE_TOOL" time-step "$dir/liggghts.log.attempt1")
  work=$(mktemp -d "${TMPDIR:-/tmp}/fdem_consolidated.XXXXXX")
  (cd "$ROOT" && "$SOLVER" -in input_scripts/in.biaxial_resume -var resume "$restart" -var dt "$dt" \
     -var packing "$dir/packing" \
     -var out "$work/run" -var target_strain 1e-5 -var restart_every 100000000 \
     -log "$work/log" -screen none > /dev/null) ||
    { echo "consolidated_micro.sh: the restart of $dir failed (log: $work/log)" >&2; exit 1; }
  head -2 "$work/run/shear.csv" > "$dir/consolidated_micro.csv.tmp"
  mv "$dir/consolidated_micro.csv.tmp" "$dir/consolidated_micro.csv"
  rm -rf "$work"
  echo "$dir/consolidated_micro.csv"
done
