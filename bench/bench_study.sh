#!/usr/bin/env bash
# Wall time of a study (input_scripts/run_study.sh), total and per case, broken down by
# stage (pack, consolidate, shear) from each case's case.json, with steps and shear
# steps/s, and the study's elapsed time from the first case's start to the last case's
# finish (attempts.log, DONE): the report's "Wall time" table (fdem_study_report --timing).
# Usage: bench/bench_study.sh [STUDY_DIR] [BUILD_DIR]   (default out/study, build)
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
STUDY=${1:-out/study}
REPORT=${2:-$ROOT/build}/postproc/study/fdem_study_report
[[ -x $REPORT ]] || { echo "bench_study.sh: $REPORT not found (build first)" >&2; exit 1; }
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'), nproc $(nproc)"
"$REPORT" "$STUDY" --timing
