#!/usr/bin/env bash
# Wall time of one whole study case, as input_scripts/run_study.sh runs it (pack,
# consolidate, shear to the study's target strain): by default the 2000-grain D3 = 0.12
# case d3_0.12_s1, on 1 rank and on 2 ranks. With AGAINST=DIR (a checkout of another
# commit with its build in DIR/build, e.g. `git worktree add DIR COMMIT` then
# `bash DIR/scripts/build.sh`) every round also runs that checkout's run_study.sh and
# build on the same case, interleaved, and prints the ratio of its time to ours: a change
# measured against the previous build in one invocation. Per rank count: the median of
# REPEAT rounds (default 3) of the elapsed seconds (and of pack, consolidation and shear
# from case.json, which the runner splits by polling every 2 s), and the median over
# the rounds of the paired ratio with its range.
# Usage: bench/bench_case.sh [BUILD_DIR] [CASE] ["RANKS ..."]   (CASE: a name of
#   `run_study.sh --seeds 1 --list`)
#   (defaults: build, d3_0.12_s1, "1 2"); extra run_study.sh options in RUN_OPTS, e.g.
#   RUN_OPTS="--n 400 --target-strain 0.05" for a quick check.
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$(cd "${1:-$ROOT/build}" && pwd) CASE=${2:-d3_0.12_s1} RANKS=${3:-1 2} REPEAT=${REPEAT:-3}
AGAINST=${AGAINST:-}
[[ -z $AGAINST || -x $AGAINST/input_scripts/run_study.sh || -f $AGAINST/input_scripts/run_study.sh ]] ||
  { echo "bench_case.sh: AGAINST=$AGAINST has no input_scripts/run_study.sh" >&2; exit 2; }
WORK=$(mktemp -d /tmp/fdem_bench_case.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
read -r -a opts <<< "${RUN_OPTS:-}"

# run_one SOURCE_ROOT BUILD RANKS TAG: the case in a fresh study folder; prints
# "elapsed pack consolidate shear" (s).
run_one() {
  local src=$1 build=$2 ranks=$3 dir=$WORK/$4
  mkdir -p "$dir/empty_results" "$dir/empty_docs"
  local t0 t1 restore=(--docs "$dir/empty_docs")
  # Nothing committed is restored: an empty folder where the checkout's runner looks for
  # finished cases (--results since results/ was split from docs/).
  grep -q -- '--results DIR' <(bash "$src/input_scripts/run_study.sh" --help 2>&1) &&
    restore+=(--results "$dir/empty_results")
  t0=$(date +%s.%N)
  bash "$src/input_scripts/run_study.sh" --study "$dir/study" --build "$build" --seeds 1 --case "$CASE" \
    --ranks "$ranks" --retry-ranks 0 "${restore[@]}" \
    --dump-every 0 --poll 2 "${opts[@]}" > "$dir/run.log" 2>&1 ||
    { echo "bench_case.sh: the case failed ($4); the end of its log:" >&2; tail -5 "$dir/run.log" >&2; exit 1; }
  t1=$(date +%s.%N)
  local json=$dir/study/$CASE/case.json
  stage() { sed -n "s/.*\"$1\": {\"wall_s\": *\([0-9.eE+-]*\).*/\1/p" "$json" | head -1; }
  echo "$(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.1f", b - a}') $(stage pack) $(stage consolidate) $(stage shear)"
  rm -rf "$dir"
}
median() { sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : 0.5 * (a[NR / 2] + a[NR / 2 + 1])}'; }

echo "case $CASE${RUN_OPTS:+ ($RUN_OPTS)}, median of $REPEAT rounds${AGAINST:+, against $AGAINST}"
for r in $RANKS; do
  for k in $(seq "$REPEAT"); do
    run_one "$ROOT" "$BUILD" "$r" "ours.$r.$k" >> "$WORK/ours.$r"
    [[ -n $AGAINST ]] && run_one "$AGAINST" "$AGAINST/build" "$r" "base.$r.$k" >> "$WORK/base.$r"
  done
  col() { cut -d' ' -f"$1" "$2" | median; }
  printf '%d rank(s): %s s elapsed (pack %s, consolidation %s, shear %s)\n' "$r" "$(col 1 "$WORK/ours.$r")" \
    "$(col 2 "$WORK/ours.$r")" "$(col 3 "$WORK/ours.$r")" "$(col 4 "$WORK/ours.$r")"
  if [[ -n $AGAINST ]]; then
    printf '  against: %s s elapsed (pack %s, consolidation %s, shear %s)\n' "$(col 1 "$WORK/base.$r")" \
      "$(col 2 "$WORK/base.$r")" "$(col 3 "$WORK/base.$r")" "$(col 4 "$WORK/base.$r")"
    paste -d' ' "$WORK/ours.$r" "$WORK/base.$r" | awk '{print $5 / $1}' > "$WORK/ratio.$r"
    printf '  theirs / ours: %.3f (range %.3f – %.3f)\n' "$(median < "$WORK/ratio.$r")" \
      "$(sort -g "$WORK/ratio.$r" | head -1)" "$(sort -g "$WORK/ratio.$r" | tail -1)"
  fi
done
