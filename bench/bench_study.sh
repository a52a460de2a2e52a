#!/usr/bin/env bash
# Wall time of a study (input_scripts/run_study.sh), total and per case, broken down by
# stage (pack, consolidate, shear) from each case's case.json, with steps and steps/s.
# Usage: bench/bench_study.sh [STUDY_DIR]   (default out/study)
set -euo pipefail
STUDY=${1:-out/study}
shopt -s nullglob
files=("$STUDY"/*/case.json)
[[ ${#files[@]} -gt 0 ]] || { echo "bench_study.sh: no case.json under $STUDY" >&2; exit 1; }
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'), nproc $(nproc)"
# case.json (written by run_study.sh) is parsed as text: the value after "key": inside
# the object that follows "stage":.
awk '
  function val(doc, key,   v) {
    if (!match(doc, "\"" key "\": *(\"[^\"]*\"|[-0-9.eE+]+)")) return ""
    v = substr(doc, RSTART, RLENGTH); sub(/^[^:]*: */, "", v); gsub(/"/, "", v); return v
  }
  function stage(doc, name, key,   i) {
    i = index(doc, "\"" name "\":"); if (i == 0) return 0
    return val(substr(doc, i + length(name) + 3), key) + 0
  }
  function finish(   c, t) {
    if (doc == "") return
    c = val(doc, "name"); names[++n] = c; status[c] = val(doc, "status"); ranks[c] = val(doc, "ranks")
    pack[c] = stage(doc, "pack", "wall_s")
    cons[c] = stage(doc, "consolidate", "wall_s"); csteps[c] = stage(doc, "consolidate", "steps")
    shear[c] = stage(doc, "shear", "wall_s"); ssteps[c] = stage(doc, "shear", "steps")
    doc = ""
  }
  FNR == 1 { finish() }
  { doc = doc $0 " " }
  END {
    finish()
    printf "%-18s %8s %5s %9s %10s %12s %10s %12s %9s %10s\n", "case", "status", "ranks",
           "pack_s", "consol_s", "consol_steps", "shear_s", "shear_steps", "steps/s", "total_s"
    for (i = 1; i <= n; i++) {
      c = names[i]; t = pack[c] + cons[c] + shear[c]; tot += t
      tp += pack[c]; tc += cons[c]; ts += shear[c]
      printf "%-18s %8s %5s %9.1f %10.1f %12d %10.1f %12d %9.0f %10.1f\n", c, status[c],
             ranks[c], pack[c], cons[c], csteps[c], shear[c], ssteps[c],
             (shear[c] > 0 ? ssteps[c] / shear[c] : 0), t
    }
    printf "%-18s %8s %5s %9.1f %10.1f %12s %10.1f %12s %9s %10.1f\n", "total", "", "",
           tp, tc, "", ts, "", "", tot
    printf "total study wall time: %.1f s (%.2f h) over %d cases (sum of the cases; with --jobs > 1 the elapsed time is shorter)\n",
           tot, tot / 3600, n
  }' "${files[@]}"
