#!/usr/bin/env bash
# scripts/progress.sh (fdem_case progress) against a stand-in job (no MPI, no LIGGGHTS): a loop that writes
# consolidation.csv.part / shear.csv.part rows the way fix fdem/csv does (renamed at the
# end of each stage) and "fdem: ..." log lines. Expects the consolidation line, the shear
# lines with eps_a / target, steps/s and an ETA, the log messages, and an exit when the job ends.
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
W=$(mktemp -d "${TMPDIR:-/tmp}/fdem_progress.XXXXXX")
trap 'rm -rf "$W"' EXIT
mkdir -p "$W/run"
(
  echo "fdem: settings checked" >> "$W/run.log"
  echo "step,time,eps_a,eps_v,sxx,syy,sxy,p,q,stress_error,unbalanced_ratio,n_contacts" > "$W/run/consolidation.csv.part"
  for s in 100 200 300; do
    echo "$s,0.001,0,0,9e5,9e5,0,9.1e5,0,0.09,0.01,400" >> "$W/run/consolidation.csv.part"; sleep 0.4
  done
  # The stage ends once the monitor has reported it (a loaded machine may poll late).
  for _ in $(seq 300); do grep -q ' consolidate ' "$W/out.txt" 2> /dev/null && break; sleep 0.1; done
  mv "$W/run/consolidation.csv.part" "$W/run/consolidation.csv"
  echo "fdem: consolidated: p = 1e6 Pa" >> "$W/run.log"
  echo "step,time,eps_a,eps_v,sxx,syy,sxy,p,q,q_over_p" > "$W/run/shear.csv.part"
  for k in 1 2 3 4 5 6; do
    echo "$((300 + 1000 * k)),0.01,0.00$k,0,1e6,1.5e6,0,1.2e6,2.5e5,0.2$k" >> "$W/run/shear.csv.part"; sleep 0.5
  done
  mv "$W/run/shear.csv.part" "$W/run/shear.csv"
) &
job=$!
timeout 60 bash "$HERE/../../scripts/progress.sh" "$W/run" --pid "$job" --target 0.01 --log "$W/run.log" \
  --every 1 --name stand-in > "$W/out.txt" 2>&1
wait "$job"
cat "$W/out.txt"
fail() { echo "test_progress: $*" >&2; exit 1; }
grep -q '^\[stand-in\] fdem: settings checked$' "$W/out.txt" || fail "no log message"
grep -q '^\[stand-in\] fdem: consolidated' "$W/out.txt" || fail "no consolidated message"
grep -Eq '^\[stand-in\] consolidate +step +[0-9]+ .*steps/s  p 9.1e\+05 Pa  stress error 0.09' "$W/out.txt" ||
  fail "no consolidation line"
grep -Eq 'shear +step +[0-9]+ +[1-9][0-9]* steps/s  eps_a 0.00[1-6]0 / 0.010  q/p 0.2[1-6]0  ETA [0-9]+h[0-9]{2}m' "$W/out.txt" ||
  fail "no shear line with steps/s and ETA"
grep -q 'eps_a 0.0060 / 0.010' "$W/out.txt" || fail "the last row (after the rename) is not reported"
