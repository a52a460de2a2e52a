#!/usr/bin/env bash
# Progress of a running in.biaxial job, one line per poll: stage, step, steps/s, p and the
# stress error while consolidating, eps_a, q/p and the ETA to the target while shearing;
# and the job's "fdem: ..." messages as they appear in its log. Reads what the job writes
# (consolidation.csv / shear.csv, or their .part while fix fdem/csv is writing them), as
# the study runner's monitor does: both are `fdem_case progress` (postproc/study).
#
# Usage: scripts/progress.sh RUN_DIR [--pid PID] [--target EPS] [--log LOG] [--every S] [--name NAME]
#
# Stops when PID (the job) ends; without --pid, at Ctrl-C. FDEM_CASE: the fdem_case
# executable (default: build/postproc/study/fdem_case of this checkout).
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
FDEM_CASE=${FDEM_CASE:-$ROOT/build/postproc/study/fdem_case}
[[ -x $FDEM_CASE ]] || { echo "progress.sh: $FDEM_CASE not found (build first: bash scripts/build.sh)" >&2; exit 1; }
exec "$FDEM_CASE" progress "$@"
