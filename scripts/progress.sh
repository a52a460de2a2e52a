#!/usr/bin/env bash
# Progress of a running in.biaxial job, one line per poll: stage, step, steps/s, eps_a
# and, in the shear, the ETA to target_strain; the job's "fdem: ..." messages as they
# appear in its log. Reads what the job writes (consolidation.csv / shear.csv, or their
# .part while fix fdem/csv is writing them), as input_scripts/run_study.sh does.
#
#   scripts/progress.sh RUN_DIR [--pid PID] [--target EPS] [--log LOG] [--every S] [--name NAME]
#
# Stops when PID (the job) ends; without --pid, at Ctrl-C.
set -uo pipefail
usage() { echo "usage: scripts/progress.sh RUN_DIR [--pid PID] [--target EPS] [--log LOG] [--every S] [--name NAME]" >&2; exit 2; }
[[ $# -ge 1 ]] || usage
RUN=$1; shift
PID="" TARGET=0.05 LOG="" EVERY=5 NAME=run
while [[ $# -gt 0 ]]; do
  case $1 in
    --pid) PID=${2:?}; shift 2 ;;
    --target) TARGET=${2:?}; shift 2 ;;
    --log) LOG=${2:?}; shift 2 ;;
    --every) EVERY=${2:?}; shift 2 ;;
    --name) NAME=${2:?}; shift 2 ;;
    *) usage ;;
  esac
done

live() { if [[ -s $1 ]]; then echo "$1"; elif [[ -s $1.part ]]; then echo "$1.part"; fi; }
# Last data row of a CSV: the named columns' values, space-separated ("" if no row yet).
last_row() {  # file col...
  local f=$1; shift
  [[ -n $f && -s $f ]] || return 0
  awk -F, -v want="$*" '
    NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
    /^#/ || NF == 0 { next }
    { last = $0 }
    END {
      if (last == "") exit
      split(last, v, ","); n = split(want, w, " "); out = ""
      for (k = 1; k <= n; k++) out = out (k > 1 ? " " : "") (w[k] in col ? v[col[w[k]]] : "")
      print out }' "$f"
}
alive() { [[ -z $PID ]] || kill -0 "$PID" 2>/dev/null; }
now() { date +%s.%N; }

t0=$(now) t_prev=$t0 step_prev="" stage_prev="" eps_prev="" t_eps_prev=$t0 log_lines=0
report() {
  local t stage step eps extra row
  t=$(now)
  # New "fdem: ..." lines of the log (settings checked, time step, consolidated, ...).
  if [[ -n $LOG && -s $LOG ]]; then
    local n; n=$(wc -l < "$LOG")
    if (( n > log_lines )); then
      sed -n "$((log_lines + 1)),${n}p" "$LOG" | grep '^fdem: ' | sed "s/^/[$NAME] /"
      log_lines=$n
    fi
  fi
  row=$(last_row "$(live "$RUN/shear.csv")" step eps_a q_over_p)
  if [[ -n $row ]]; then
    stage=shear
    read -r step eps extra <<< "$row"
  else
    row=$(last_row "$(live "$RUN/consolidation.csv")" step p stress_error)
    [[ -n $row ]] || return 0
    stage=consolidate
    read -r step eps extra <<< "$row"
  fi
  [[ $stage != "$stage_prev" ]] && eps_prev=""  # steps count on across the stages
  awk -v n="$NAME" -v s="$stage" -v st="$step" -v sp="$step_prev" -v e="$eps" -v x="$extra" \
      -v ep="$eps_prev" -v t="$t" -v tp="$t_prev" -v tep="$t_eps_prev" -v target="$TARGET" -v t0="$t0" 'BEGIN {
    rate = (sp != "" && t > tp) ? sprintf("%6.0f", (st - sp) / (t - tp)) : "     -"
    msg = sprintf("[%s] %5.0fs %-11s step %8d  %s steps/s", n, t - t0, s, st, rate)
    if (s == "consolidate") {
      msg = msg sprintf("  p %.4g Pa  stress error %.3g (until equilibrium)", e, x)
    } else {
      msg = msg sprintf("  eps_a %.4f / %s  q/p %.3f", e, target, x)
      if (ep != "" && e > ep && t > tep) {
        eta = (target - e) / ((e - ep) / (t - tep)); if (eta < 0) eta = 0
        msg = msg sprintf("  ETA %dm%02ds", eta / 60, eta % 60)
      }
    }
    print msg }'
  t_prev=$t step_prev=$step
  if [[ $stage == shear && $eps != "${eps_prev:-}" ]]; then
    t_eps_prev=$t eps_prev=$eps
  fi
  stage_prev=$stage
}

while alive; do
  report
  # Sleep in short slices so that the end of the job is seen within a second.
  for (( i = 0; i < EVERY * 4; i++ )); do alive || break; sleep 0.25; done
done
report
exit 0
