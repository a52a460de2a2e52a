#!/usr/bin/env bash
# Fuzz harness for every reader of hostile input (docs/reliability.md, "Fuzz harness").
#
#   tests/fuzz/run.sh SECONDS [BUILD_DIR]      (BUILD_DIR default: build)
#
# Seeds made by the tools themselves (a contour of `fourier_gen shape`, its spectrum from
# `analyze --spectrum-out`, a `pack --n 20` folder; images and micromechanics dumps from
# tests/fuzz/fdem_fuzz seeds; a grain dump of the pack folder, `fdem_fuzz grain-dump`; the
# defaults of input_scripts/in.fdem_defaults as -var lines; a case.json of `fdem_case
# write-case-json`) are mutated by `fdem_fuzz mutate` and fed to
#
#   spectrum         fourier_gen shape --spectrum F
#   contour_cluster  fourier_gen cluster --in F
#   contour_analyze  fourier_gen analyze --in F
#   packing          fourier_gen check DIR        (one of its files mutated)
#   dumps            fdem_reduce DIR -o OUT --per-grain   (one of the pair mutated)
#   pgm, png         fourier_gen analyze --image F
#   pgm_ascii        fourier_gen analyze --image F  (ASCII PGM, P2, of 16 bits)
#   restate          fourier_gen restate PACK F --out OUT  (the grain dump mutated)
#   metrics          fdem_metrics F                (a shear.csv)
#   settings         fdem_fuzz settings F in.fdem_defaults  (the solver's -var options
#                    through fdem/check_settings' checks, liggghts_plugin/run_settings.h)
#   case_json        fdem_case same-case DIR ...   (the runner's case.json)
#   restart_seal     fdem_fuzz restart-seal DIR/shear.1000.restart  (the file or its seal
#                    .sum mutated: the check of fdem/check_restart, restart_seal.h)
#
# Restart files themselves are read by LIGGGHTS's read_restart (a binary format of its own,
# no reader of the project's), which the seal check guards, and the project's records in
# them are read inside a LIGGGHTS run only. The runner's options are command-line words,
# read by fdem_case run-study (run_options.h, tested in postproc/test_study_run_options.cpp
# and test_study_runner.cpp), not a file.
#
# each under `timeout`. A failure is a crash (exit >= 128, e.g. SIGSEGV or an uncaught
# exception's abort), a sanitizer report (ASan/UBSan/LSan, with a sanitized build), a
# hang (the timeout), memory exhaustion (an allocation beyond FUZZ_MEM_MB), or exit 0 on an input the reader must refuse — decided only where
# that is certain: an empty file, or a value of a data line replaced by nan/inf in a file
# whose every value is read (spectrum, contour, packing CSVs and template library, dumps,
# grain dump of restate, shear curve, -var lines).
# Inputs under tests/fuzz/regressions/READER/ (ones that once failed) run first, unmutated.
#
# SECONDS is shared evenly by the readers. Case K of READER mutates with the seed
# "FUZZ_SEED:READER:K", so a run is a prefix of the same sequence for the same FUZZ_SEED;
# FUZZ_CASES=N runs exactly N cases per reader instead (same inputs on every machine).
#
# Environment: FUZZ_SEED (1), FUZZ_CASES (time-bound), FUZZ_TIMEOUT (per case, 10 s),
# FUZZ_MEM_MB (per case, 4096),
# FUZZ_READERS (all, space-separated), FUZZ_OUT (failing inputs; BUILD_DIR/fuzz_failures).
# Exit status 1 if any case failed; each failure is kept in FUZZ_OUT/READER/caseK/ with
# the input, the command (cmd.txt), what happened (fuzz_case.txt) and the tool's output;
# FUZZ_OUT/cases.tsv lists every case (exit status, mutations, first line of stderr).
set -uo pipefail

SECS=${1:?usage: tests/fuzz/run.sh SECONDS [BUILD_DIR]}
[[ $SECS =~ ^[0-9]+$ ]] || { echo "run.sh: SECONDS must be a whole number, got '$SECS'" >&2; exit 2; }
HERE=$(cd "$(dirname "$0")" && pwd)
BUILD=$(cd "${2:-build}" 2>/dev/null && pwd) || { echo "run.sh: no build folder '${2:-build}'" >&2; exit 2; }
GEN=$BUILD/fourier_gen/fourier_gen
REDUCE=$BUILD/postproc/fdem_reduce
METRICS=$BUILD/postproc/fdem_metrics
CASE=$BUILD/postproc/study/fdem_case
MUT=$BUILD/tests/fuzz/fdem_fuzz
DEFAULTS=$HERE/../../input_scripts/in.fdem_defaults
for exe in "$GEN" "$REDUCE" "$METRICS" "$CASE" "$MUT"; do
  [[ -x $exe ]] || { echo "run.sh: $exe is not built (cmake --build $BUILD)" >&2; exit 2; }
done
SEED=${FUZZ_SEED:-1}
CASES=${FUZZ_CASES:-}
TMO=${FUZZ_TIMEOUT:-10}
READERS=(${FUZZ_READERS:-spectrum contour_cluster contour_analyze packing dumps pgm pgm_ascii png restate metrics settings case_json restart_seal})
OUT=${FUZZ_OUT:-$BUILD/fuzz_failures}
MEM_MB=${FUZZ_MEM_MB:-4096}
# Sanitized builds: report, then exit non-zero; the report is what is looked for. The
# inputs are below 1 MB, so an allocation of more than MEM_MB is a reader sizing memory
# from a number in the file: ASan reports it (max_allocation_size_mb); other builds run
# under `ulimit -v`, and "std::bad_alloc" / a length error in the message is a failure.
SANITIZED=0
# (Not `ldd | grep -q`: with pipefail, ldd killed by SIGPIPE when grep stops early made
# the pipeline fail, and every case of a sanitized build ran under ulimit -v: no shadow memory.)
[[ $(ldd "$GEN" 2>/dev/null) == *libasan* ]] && SANITIZED=1
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0:max_allocation_size_mb=$MEM_MB}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
SAN_PATTERN='ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:|SUMMARY: (Address|UndefinedBehavior|Leak)Sanitizer'
MEM_PATTERN='bad_alloc|vector::reserve|vector::_M_|larger than max_size|basic_string::_M_create|length_error'

WORK=$(mktemp -d "${TMPDIR:-/tmp}/fdem_fuzz.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
mkdir -p "$OUT"
printf 'reader\tcase\texit\texpected\tmutations\tfirst line of stderr\n' > "$OUT/cases.tsv"
# Earlier failures of the readers run now are replaced (only folders this script made).
for r in "${READERS[@]}"; do
  for d in "$OUT/$r"/case* "$OUT/$r"/reg-*; do
    [[ -f $d/fuzz_case.txt ]] && rm -rf "$d"
  done
done

# ---- seeds, each checked to be accepted by its reader
S=$WORK/seeds
mkdir -p "$S"
seed_step() { "$@" > "$WORK/seed.log" 2>&1 || { echo "run.sh: seed step failed: $*" >&2; cat "$WORK/seed.log" >&2; exit 2; }; }
seed_step "$MUT" seeds "$S"
seed_step "$GEN" shape --d3 0.12 --seed 7 --r0 0.0065 --out "$S/grain.csv"
seed_step "$GEN" analyze --in "$S/grain.csv" --spectrum-out "$S/spectrum.txt"
seed_step "$GEN" pack --n 20 --d3 0.12 --seed 1 --out "$S/pack"
seed_step "$MUT" grain-dump "$S/pack" "$S/grains.0.csv"
# Every numeric setting and the choices, as the -var lines the solver could get (not
# packing and out, folder names, which are not checked: every value of the seed is).
awk '$1 == "variable" && $3 == "index" && $2 != "packing" && $2 != "out" { print $2, $4 }' "$DEFAULTS" > "$S/settings.txt"
mkdir -p "$S/case"
seed_step "$CASE" write-case-json "$S/case" --name d3_0.12 --d3 0.12 --seed 1 --role main --reference - \
  --n-grains 20 --ranks 2 --strain-rate 1 --rate-factor 1 --target-strain 0.3 --inertial-target 6.7e-4 \
  --status done --dt-safety 0.2
date -u +%FT%TZ > "$S/case/DONE"

PACK_FILES=(packing.json grains.csv circles.csv contours.csv template_library.txt)
DUMP_FILES=(contacts.100.csv grains.100.csv)
SEAL_FILES=(shear.1000.restart shear.1000.restart.sum)
pick() {  # pick SEED N: a number 0..N-1 from the seed string (POSIX cksum)
  local sum
  sum=$(printf '%s' "$1" | cksum)
  echo $(( ${sum%% *} % $2 ))
}

# prepare READER CASE_DIR SEED_STRING [GIVEN_INPUT]: sets INPUT (file or folder), CMD
# (array), EXPECT and OPS. SEED_STRING "unmutated" copies the seed; GIVEN_INPUT is used as is.
prepare() {
  local reader=$1 dir=$2 seed=$3 given=${4:-} src mode=text oracle=--oracle f=
  EXPECT=any OPS=none
  case $reader in
    spectrum) src=$S/spectrum.txt ;;
    contour_cluster|contour_analyze) src=$S/grain.csv ;;
    pgm) src=$S/grains.pgm; mode=pgm; oracle= ;;
    pgm_ascii) src=$S/grains_ascii.pgm; mode=pgm; oracle= ;;
    png) src=$S/grains.png; mode=png; oracle= ;;
    packing) src=$S/pack; f=${PACK_FILES[$(pick "$seed" ${#PACK_FILES[@]})]} ;;
    dumps) src=$S/dumps; f=${DUMP_FILES[$(pick "$seed" ${#DUMP_FILES[@]})]} ;;
    restate) src=$S/grains.0.csv ;;
    metrics) src=$S/shear.csv ;;
    settings) src=$S/settings.txt ;;
    case_json) src=$S/case; f=case.json ;;  # JSON: no oracle
    restart_seal) src=$S/restart; f=${SEAL_FILES[$(pick "$seed" ${#SEAL_FILES[@]})]} ;;
  esac
  INPUT=$dir/$(basename "$src")
  if [[ -n $given ]]; then
    cp -r "$given" "$INPUT"
    OPS="regression input $(basename "$given")"
  elif [[ $seed == unmutated ]]; then
    cp -r "$src" "$INPUT"
  elif [[ -n $f ]]; then  # a folder: one of its files mutated
    cp -r "$src" "$INPUT"
    [[ $f == packing.json || $f == case.json ]] && oracle=  # JSON: numbers inside strings are not values
    OPS=$("$MUT" mutate "$INPUT/$f" "$INPUT/$f.new" "$seed" $oracle) || return 1
    mv "$INPUT/$f.new" "$INPUT/$f"
    OPS="$f: $OPS"
  else
    OPS=$("$MUT" mutate "$src" "$INPUT" "$seed" --mode $mode $oracle) || return 1
  fi
  [[ $OPS == *expect=refuse ]] && EXPECT=refuse
  OPS=${OPS% expect=*}
  # An empty -var list is a command line without -var: nothing to refuse.
  [[ $reader == settings && ${OPS##*,} == empty ]] && EXPECT=any
  case $reader in
    spectrum) CMD=("$GEN" shape --spectrum "$INPUT" --out "$dir/out.csv") ;;
    contour_cluster) CMD=("$GEN" cluster --in "$INPUT" --out "$dir/circles.csv") ;;
    contour_analyze) CMD=("$GEN" analyze --in "$INPUT" --out "$dir/spectrum.csv") ;;
    packing) CMD=("$GEN" check "$INPUT") ;;
    dumps) CMD=("$REDUCE" "$INPUT" -o "$dir/reduced" --per-grain) ;;
    pgm|pgm_ascii|png) CMD=("$GEN" analyze --image "$INPUT" --out "$dir/spectrum.csv") ;;
    restate) CMD=("$GEN" restate "$S/pack" "$INPUT" --out "$dir/restated") ;;
    metrics) CMD=("$METRICS" "$INPUT") ;;
    settings) CMD=("$MUT" settings "$INPUT" "$DEFAULTS") ;;
    case_json) CMD=("$CASE" same-case "$INPUT" --d3 0.12 --seed 1 --n-grains 20 --target-strain 0.3
                    --rate-factor 1 --strain-rate 1 --dt-safety 0.2) ;;
    restart_seal) CMD=("$MUT" restart-seal "$INPUT/shear.1000.restart") ;;
  esac
}

# run_case READER NAME SEED_STRING [REGRESSION_INPUT]: one case; counts and keeps failures.
declare -A N_CASES N_REFUSED N_ACCEPTED N_FAIL
FAILURES=()
run_case() {
  local reader=$1 name=$2 seed=$3 given=${4:-} dir=$WORK/case rc why=
  rm -rf "$dir"
  mkdir -p "$dir"
  prepare "$reader" "$dir" "$seed" "$given" || { echo "run.sh: fdem_fuzz mutate failed ($seed)" >&2; exit 2; }
  (
    (( SANITIZED )) || ulimit -v $(( MEM_MB * 1024 ))
    exec timeout -k 2 "$TMO" "${CMD[@]}" > "$dir/stdout" 2> "$dir/stderr" < /dev/null
  )
  rc=$?
  N_CASES[$reader]=$(( ${N_CASES[$reader]:-0} + 1 ))
  if grep -aEq "$SAN_PATTERN" "$dir/stderr"; then why="sanitizer report (exit $rc)"
  elif (( rc == 124 || rc == 137 )); then why="hang: no exit within ${TMO} s"
  elif (( rc >= 128 )); then why="crash: exit $rc (signal $(( rc - 128 )))"
  elif grep -aEq "$MEM_PATTERN" "$dir/stderr"; then why="memory exhausted by a small input (exit $rc)"
  elif (( rc == 0 )) && [[ $EXPECT == refuse ]]; then why="accepted an input it must refuse (exit 0)"
  fi
  printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$reader" "$name" "$rc" "$EXPECT" "$OPS" \
    "$(grep -a -m1 -v '^$' "$dir/stderr" | cut -c1-200 | tr -c '[:print:]' '?')" >> "$OUT/cases.tsv"
  if (( rc == 0 )); then N_ACCEPTED[$reader]=$(( ${N_ACCEPTED[$reader]:-0} + 1 ))
  else N_REFUSED[$reader]=$(( ${N_REFUSED[$reader]:-0} + 1 )); fi
  [[ -z $why ]] && return 0
  N_FAIL[$reader]=$(( ${N_FAIL[$reader]:-0} + 1 ))
  local keep=$OUT/$reader/$name
  rm -rf "$keep"
  mkdir -p "$keep"
  cp -r "$INPUT" "$dir/stdout" "$dir/stderr" "$keep/"
  local saved=$keep/$(basename "$INPUT") cmd=() a
  for a in "${CMD[@]}"; do cmd+=("${a//"$dir"/"$keep"}"); done
  printf '%q ' "${cmd[@]}" > "$keep/cmd.txt"
  echo >> "$keep/cmd.txt"
  printf 'reader: %s\ncase: %s\nseed: %s\nmutations: %s\nexpected: %s\nresult: %s\ninput: %s\n' \
    "$reader" "$name" "$seed" "$OPS" "$EXPECT" "$why" "$saved" > "$keep/fuzz_case.txt"
  FAILURES+=("$reader/$name: $why [$OPS] -> $keep")
  echo "FAIL $reader/$name: $why [$OPS]" >&2
}

now_ms() { local t=${EPOCHREALTIME/./}; echo $(( t / 1000 )); }
START=$(now_ms)
BUDGET_MS=$(( SECS * 1000 / ${#READERS[@]} ))
for i in "${!READERS[@]}"; do
  reader=${READERS[$i]}
  N_CASES[$reader]=0
  # The unmutated seed must pass: it is what the cases are judged against.
  rm -rf "$WORK/case0" && mkdir -p "$WORK/case0" && prepare "$reader" "$WORK/case0" unmutated &&
    timeout -k 2 "$TMO" "${CMD[@]}" > "$WORK/case0.log" 2>&1 < /dev/null ||
    { echo "run.sh: the unmutated $reader seed is refused: ${CMD[*]}" >&2; cat "$WORK/case0.log" >&2; exit 2; }
  for given in "$HERE/regressions/$reader"/*; do
    [[ -e $given ]] && run_case "$reader" "reg-$(basename "$given")" regression "$given"
  done
  deadline=$(( START + (i + 1) * BUDGET_MS ))
  for (( k = 1; ; k++ )); do
    if [[ -n $CASES ]]; then (( k > CASES )) && break
    else (( $(now_ms) >= deadline )) && break; fi
    run_case "$reader" "case$k" "$SEED:$reader:$k"
  done
done

total=0 fails=0
echo "fuzz: FUZZ_SEED=$SEED, $(( ($(now_ms) - START) / 1000 )) s, build $BUILD"
printf '  %-16s %7s %8s %9s %9s\n' reader cases refused accepted failures
for reader in "${READERS[@]}"; do
  printf '  %-16s %7d %8d %9d %9d\n' "$reader" "${N_CASES[$reader]:-0}" "${N_REFUSED[$reader]:-0}" \
    "${N_ACCEPTED[$reader]:-0}" "${N_FAIL[$reader]:-0}"
  total=$(( total + ${N_CASES[$reader]:-0} )); fails=$(( fails + ${N_FAIL[$reader]:-0} ))
done
echo "  $total cases, $fails failures"
if (( fails > 0 )); then
  printf '  %s\n' "${FAILURES[@]}"
  echo "  failing inputs (with cmd.txt to rerun): $OUT"
  exit 1
fi
exit 0
