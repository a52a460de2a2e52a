#!/usr/bin/env bash
# The FourierDEM study in one command (docs/study_howto.md): for each case generate the
# packing, consolidate and shear it (input_scripts/in.biaxial under mpirun), then write
# docs/study.md with fdem_study_report.
#
# Cases (default list; `--list` prints it): d3_<D3> for each --d3 value (seed 1, default
# rate), d3_<S>_seed2 (the same D3 with seed 2: sample scatter) and d3_<R>_slow4 (the
# consolidated sample of d3_<R> sheared 4× slower: rate sensitivity; the same packing
# consolidated anew when d3_<R> has no consolidated.restart, e.g. restored elsewhere).
# Ensemble (`--seeds N`): d3_<D3>_s<k> for seeds k = 1..N at every D3 (seed-major: all
# D3 of seed 1, then seed 2, ...), then d3_<R>_slow4_s<k> (the sample of d3_<R>_s<k>,
# 4× slower) for the same seeds; no separate scatter case (the seeds are the scatter).
# Case list (`--cases FILE`, input_scripts/studies/*.json, docs/study_howto.md "Case
# lists"): the grains, seeds, strain and cases come from FILE instead, each case with its
# own D3, extra fourier_gen pack options and in.biaxial settings; input_scripts/studies/
# paper.json is the paper's ensemble (the same list as --seeds 4).
#
# Layout of the study folder, one subfolder per case:
#   NAME/packing/    fourier_gen pack output
#   NAME/run/        OUT_DIR of in.biaxial (consolidation.csv, shear.csv, restarts, ...)
#   NAME/resume<k>/  OUT_DIR of in.biaxial_resume for attempt k (after an interruption)
#   NAME/case.json   parameters, stage wall times and steps (read by the report and bench)
#   NAME/timing.env  the same timings while running;  NAME/DONE  written last, atomically
# Every file of a case is read and written by fdem_case (postproc/study/fdem_case.cpp);
# this script runs fourier_gen, the solver (mpirun), fdem_case and the report.
#   NAME/liggghts.log.attempt<k>, NAME/attempts.log
# Resumable: a case with DONE is skipped; an unfinished one continues from its newest
# restart file (shear.<step>.restart, else consolidated.restart) with in.biaxial_resume
# into NAME/resume<k>/; when it finishes, NAME/run/shear.csv becomes the whole curve
# (the first attempt's file is kept as NAME/run/shear.attempt1.csv). A run interrupted
# before any restart file is moved to NAME/run.interrupted<k>/ and started again; an
# unfinished packing is regenerated from scratch. A finished case is published to
# RESULTS/NAME/ (to be committed); on a machine whose study folder lacks it, it
# is restored from there rather than run again (restore_case), so a study continues from
# a checkout and `--report-only` rebuilds the report from the committed cases alone.
set -euo pipefail

ROOT=$(cd "$(dirname "$0")/.." && pwd)
STUDY=out/study
BUILD=$ROOT/build
DOCS=$ROOT/docs
RESULTS=$ROOT/results/study_2000
D3_LIST="0 0.02 0.06 0.12 0.18"
N_GRAINS=2000
SEED=1
SEEDS=""          # --seeds N: ensemble of seeds SEED..SEED+N-1 at every D3 (empty: one seed)
TARGET=0.30
# Default rate from the inertial number I = rate · d · sqrt(rho / p). Quasi-static needs
# I <= 1e-3 (rate 1.49 /s). I = 6.7e-4 gives 1.0 /s: on a 200-grain D3 = 0.12 sample
# the shear servo (in.fdem_defaults: gain 30, PI, max 5 /s) held sigma_xx at 1 MPa
# within 1-2 % (7.7 % at worst, in slip events) to eps_a = 0.15, and the measured
# inertial number stayed below 6e-4. The d3_*_slow4 case checks the rate sensitivity.
INERTIAL=6.7e-4
DIAMETER=0.013     # mean grain diameter d (m)
DENSITY=2650       # rho (kg/m^3)
PRESSURE=1e6       # confining p (Pa)
RATE=""            # explicit strain rate (1/s) overrides the inertial-number choice
RANKS=2
RETRY_RANKS=1      # ranks of the one retry of a case whose solver failed (0: no retry)
JOBS=1
SCATTER_D3=0.12
RATE_D3=0.12
WITH_SCATTER=1
WITH_RATE=1
ONLY_CASE=""
REPORT=1
REPORT_ONLY=0
RESTORE_ONLY=0
LIST_ONLY=0
POLL=10
DUMP_EVERY=20000   # per-grain/contact dumps (snapshot, ParaView series); 0: none
EXTRA_VARS=()
CASES_FILE=""
STUDY_NAME=paper
LIST_OPTS=()      # options a case list defines itself (refused with --cases)
LIGGGHTS=${FDEM_LIGGGHTS:-}   # override the solver (tests use a stand-in)
FOURIER_GEN=${FDEM_FOURIER_GEN:-}
REPORT_EXE=${FDEM_STUDY_REPORT:-}
GROUP_REPORT_EXE=${FDEM_GROUP_REPORT:-}
CASE_TOOL=${FDEM_CASE:-}
MPIRUN=${FDEM_MPIRUN:-mpirun}

usage() {
  cat <<EOF
Usage: input_scripts/run_study.sh [options]
  --study DIR          study folder (default $STUDY)
  --build DIR          build tree with the executables (default $BUILD)
  --docs DIR           where study.md and figures/ go (default $DOCS)
  --results DIR        where the finished cases (DIR/NAME/) and study_summary.csv go (default $RESULTS)
  --cases FILE         run the case list FILE (input_scripts/studies/*.json): grains, seeds,
                       strain and every case's D3, pack options and settings come from it
  --d3 "LIST"          D3 values of the main series (default "$D3_LIST")
  --n N                grains per packing (default $N_GRAINS)
  --seed S             seed of the main series (default $SEED)
  --seeds N            ensemble: seeds S..S+N-1 at every D3 and for the rate case, cases
                       d3_<D3>_s<k>, d3_<R>_slow4_s<k> (no --scatter-d3 case)
  --target-strain E    axial strain to reach (default $TARGET)
  --inertial I         inertial number the default rate is chosen for (default $INERTIAL)
  --diameter D --density RHO --pressure P   inputs of that choice (default $DIAMETER $DENSITY $PRESSURE)
  --strain-rate R      explicit strain rate (1/s), overrides --inertial
  --ranks N            MPI ranks per case (default $RANKS)
  --retry-ranks N      retry a failed case once from its newest restart on N ranks (default $RETRY_RANKS; 0: off)
  --jobs N             cases run at the same time (default $JOBS)
  --scatter-d3 X | --no-scatter     second-seed case (default D3 = $SCATTER_D3)
  --rate-d3 X | --no-rate           4x slower case (default D3 = $RATE_D3)
  --case NAME          run only this case (cluster array jobs), no report
  --case-index K       run only case number K of --list (e.g. \$SLURM_ARRAY_TASK_ID)
  --list               print the case names and exit
  --var NAME VALUE     extra in.biaxial variable (repeatable), e.g. --var output_every 500
  --dump-every N       micromechanics dumps every N steps, 0 = none (default $DUMP_EVERY)
  --poll S             progress interval in seconds (default $POLL)
  --no-report | --report-only   (a case list's report: DOCS/<study>.md, figures in DOCS/figures/<study>/)
  --restore-only       restore the committed cases (RESULTS) into the study folder, run nothing
EOF
}

die() { echo "run_study.sh: $*" >&2; exit 2; }

while [[ $# -gt 0 ]]; do
  # Every option but the switches takes a value (--var two): a missing one is refused,
  # not read from past the end of the line.
  case $1 in
    --no-scatter|--no-rate|--list|--no-report|--report-only|--restore-only|-h|--help) ;;
    --var) [[ $# -ge 3 && $2 != --* && $3 != --* ]] || die "--var needs a NAME and a VALUE (--var NAME VALUE)" ;;
    --*) [[ $# -ge 2 && $2 != --* ]] || die "option $1 needs a value" ;;
  esac
  case $1 in
    --d3|--n|--seed|--seeds|--target-strain|--scatter-d3|--no-scatter|--rate-d3|--no-rate) LIST_OPTS+=("$1") ;;
  esac
  case $1 in
    --cases) CASES_FILE=$2; shift 2 ;;
    --study) STUDY=$2; shift 2 ;;
    --build) BUILD=$2; shift 2 ;;
    --docs) DOCS=$2; shift 2 ;;
    --results) RESULTS=$2; shift 2 ;;
    --d3) D3_LIST=$2; shift 2 ;;
    --n) N_GRAINS=$2; shift 2 ;;
    --seed) SEED=$2; shift 2 ;;
    --seeds) SEEDS=$2; shift 2 ;;
    --target-strain) TARGET=$2; shift 2 ;;
    --inertial) INERTIAL=$2; shift 2 ;;
    --diameter) DIAMETER=$2; shift 2 ;;
    --density) DENSITY=$2; shift 2 ;;
    --pressure) PRESSURE=$2; shift 2 ;;
    --strain-rate) RATE=$2; shift 2 ;;
    --ranks) RANKS=$2; shift 2 ;;
    --retry-ranks) RETRY_RANKS=$2; shift 2 ;;
    --jobs) JOBS=$2; shift 2 ;;
    --scatter-d3) SCATTER_D3=$2; shift 2 ;;
    --no-scatter) WITH_SCATTER=0; shift ;;
    --rate-d3) RATE_D3=$2; shift 2 ;;
    --no-rate) WITH_RATE=0; shift ;;
    --case) ONLY_CASE=$2; REPORT=0; shift 2 ;;
    --case-index) ONLY_CASE="#$2"; REPORT=0; shift 2 ;;
    --list) LIST_ONLY=1; shift ;;
    --var) EXTRA_VARS+=(-var "$2" "$3"); shift 3 ;;
    --poll) POLL=$2; shift 2 ;;
    --dump-every) DUMP_EVERY=$2; shift 2 ;;
    --no-report) REPORT=0; shift ;;
    --report-only) REPORT_ONLY=1; shift ;;
    --restore-only) RESTORE_ONLY=1; shift ;;
    -h|--help) usage; exit 0 ;;
    *) usage >&2; die "unknown option '$1'" ;;
  esac
done

CASE_TOOL=${CASE_TOOL:-$BUILD/postproc/study/fdem_case}
if [[ -n $CASES_FILE ]]; then
  [[ ${#LIST_OPTS[@]} -eq 0 ]] || die "${LIST_OPTS[0]}: the case list $CASES_FILE defines the cases, grains, seeds and strain"
  [[ -x $CASE_TOOL ]] || die "$CASE_TOOL not found or not executable (build first: bash scripts/build.sh, or --build DIR)"
  settings=$("$CASE_TOOL" study-settings "$CASES_FILE" 2>&1) || die "${settings#fdem_case study-settings: }"
  while IFS='=' read -r key value; do
    case $key in
      STUDY_NAME) STUDY_NAME=$value ;; N_GRAINS) N_GRAINS=$value ;; SEED) SEED=$value ;;
      SEEDS) SEEDS=$value ;; TARGET) TARGET=$value ;;
    esac
  done <<< "$settings"
fi
[[ $SEED =~ ^[0-9]+$ ]] || die "--seed must be a non-negative integer, not '$SEED'"
# Each numeric option refused naming option and value (--jobs 0 ran nothing; --poll 0
# killed the progress monitor while the study went on).
whole() { [[ $2 =~ ^[0-9]+$ ]] && (( 10#$2 >= $3 )) || die "$1 must be an integer >= $3, not '$2'"; }
whole --n "$N_GRAINS" 1
whole --ranks "$RANKS" 1
whole --retry-ranks "$RETRY_RANKS" 0
whole --jobs "$JOBS" 1
whole --dump-every "$DUMP_EVERY" 0
[[ $ONLY_CASE != "#"* ]] || whole --case-index "${ONLY_CASE#\#}" 0
positive() {
  awk -v x="$2" 'BEGIN { exit !(x ~ /^[+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?$/ && x + 0 > 0) }' ||
    die "$1 must be a positive number, not '$2'"
}
positive --poll "$POLL"
positive --target-strain "$TARGET"
positive --inertial "$INERTIAL"
positive --diameter "$DIAMETER"
positive --density "$DENSITY"
positive --pressure "$PRESSURE"
[[ -z $RATE ]] || positive --strain-rate "$RATE"
# --var: a setting of in.fdem_defaults, given once, and not one this script sets itself
# (the solver would see it twice and refuse it; fdem/check_settings).
declare -A VAR_GIVEN=()
for ((k = 0; k < ${#EXTRA_VARS[@]}; k += 3)); do
  name=${EXTRA_VARS[k+1]} value=${EXTRA_VARS[k+2]}
  case $name in
    target_strain) die "--var target_strain $value: give --target-strain" ;;
    strain_rate) die "--var strain_rate $value: give --strain-rate (or --inertial)" ;;
    dump_every) die "--var dump_every $value: give --dump-every" ;;
    scripts|packing|out|resume) die "--var $name $value: set by run_study.sh for each case" ;;
  esac
  awk -v n="$name" '$1 == "variable" && $2 == n && $3 == "index" { found = 1 } END { exit !found }' \
    "$ROOT/input_scripts/in.fdem_defaults" ||
    die "--var $name $value: not a setting of input_scripts/in.fdem_defaults"
  [[ -z ${VAR_GIVEN[$name]+x} ]] || die "--var $name given twice ('${VAR_GIVEN[$name]}', '$value')"
  VAR_GIVEN[$name]=$value
done
if [[ -n $SEEDS ]] && ! [[ $SEEDS =~ ^[0-9]+$ && $SEEDS -ge 1 ]]; then
  die "--seeds must be a positive integer, not '$SEEDS'"
fi

LIGGGHTS=${LIGGGHTS:-$BUILD/liggghts_plugin/liggghts_fdem}
FOURIER_GEN=${FOURIER_GEN:-$BUILD/fourier_gen/fourier_gen}
REPORT_EXE=${REPORT_EXE:-$BUILD/postproc/study/fdem_study_report}
GROUP_REPORT_EXE=${GROUP_REPORT_EXE:-$BUILD/postproc/study/fdem_group_report}
INPUT=$ROOT/input_scripts/in.biaxial

# Default rate from I = rate · d · sqrt(rho/p), at the study's pressure; a case of a case
# list at another pressure (its setting `pressure`) gets the rate of the same I there.
RATE_GIVEN=${RATE:+1}
rate_at() {  # pressure
  awk -v I="$INERTIAL" -v d="$DIAMETER" -v r="$DENSITY" -v p="$1" 'BEGIN { printf "%.6g", I / (d * sqrt(r / p)) }'
}
[[ -n $RATE ]] || RATE=$(rate_at "$PRESSURE")

# One line per case: NAME D3 SEED ROLE REFERENCE RATE_FACTOR PACK VARS (PACK: extra pack
# options joined by commas, VARS: NAME=VALUE settings joined by commas, "-" for none),
# from the case list or the paper's list of the options (postproc/study/paper_case_list.h).
case_list() {
  [[ -x $CASE_TOOL ]] || die "$CASE_TOOL not found or not executable (build first: bash scripts/build.sh, or --build DIR)"
  if [[ -n $CASES_FILE ]]; then "$CASE_TOOL" expand-cases "$CASES_FILE"; return; fi
  local opts=(--d3 "$D3_LIST" --seed "$SEED" --scatter-d3 "$SCATTER_D3" --rate-d3 "$RATE_D3")
  [[ -z $SEEDS ]] || opts+=(--seeds "$SEEDS")
  [[ $WITH_SCATTER == 1 ]] || opts+=(--no-scatter)
  [[ $WITH_RATE == 1 ]] || opts+=(--no-rate)
  "$CASE_TOOL" paper-cases "${opts[@]}"
}

if [[ $LIST_ONLY == 1 ]]; then
  list=$(case_list) || die "the case list $CASES_FILE cannot be read (see above)"
  awk '{ print NR - 1, $1 }' <<< "$list"; exit 0
fi

now() { date +%s.%N; }
# Atomic small-file write: content on stdin.
write_atomically() { local tmp="$1.tmp$$"; cat > "$tmp"; mv -f "$tmp" "$1"; }

# Everything that reads or writes the case's data is fdem_case (postproc/study/
# fdem_case.cpp, tested in tests/postproc/test_study_case_tool.cpp): merging the shear
# curves of a case's attempts, case.json, the stage wall times and steps (NAME/timing.env),
# the progress lines, the time step of a log, the restart file to resume from, whether an
# old case is the same run. This script only runs the programs.
fdem_case() { "$CASE_TOOL" "$@"; }

# The words of a case line's PACK or VARS column ("-": none), space separated.
words_of() { [[ $1 == - ]] || echo "${1//,/ }"; }
# The value of setting $2 in a VARS column $1, if it has one.
var_of() { local kv; for kv in $(words_of "$1"); do [[ ${kv%%=*} == "$2" ]] && echo "${kv#*=}"; done; return 0; }
# The solver's -var options of a VARS column, into the array SOLVER_VARS.
solver_vars() { local kv; SOLVER_VARS=(); for kv in $(words_of "$1"); do SOLVER_VARS+=(-var "${kv%%=*}" "${kv#*=}"); done; }

# The strain rate of a case: the study's rate (or that of the study's inertial number at
# the case's own pressure) times the case's factor.
case_rate() {  # factor [VARS]
  local base=$RATE p; p=$(var_of "${2:--}" pressure)
  [[ -n $p && -z $RATE_GIVEN ]] && base=$(rate_at "$p")
  awk -v r="$base" -v f="$1" 'BEGIN { printf "%.6g", r * f }'
}

# A setting the solver runs with: --var NAME (given once), else in.fdem_defaults'.
setting_of_run() {  # name
  local k
  for ((k = 0; k + 2 < ${#EXTRA_VARS[@]}; k += 3)); do
    [[ ${EXTRA_VARS[k+1]} == "$1" ]] && { echo "${EXTRA_VARS[k+2]}"; return 0; }
  done
  awk -v n="$1" '$1 == "variable" && $2 == n { print $4; exit }' "$ROOT/input_scripts/in.fdem_defaults"
}
# The time step factor: a case of another factor is another run (same-case).
DT_SAFETY=$(setting_of_run dt_safety)
[[ -n $DT_SAFETY ]] || die "no dt_safety in --var or input_scripts/in.fdem_defaults"

write_case_json() {  # dir name d3 seed role reference rate_factor status pack vars
  fdem_case write-case-json "$1" --name "$2" --d3 "$3" --seed "$4" --role "$5" --reference "$6" \
    --n-grains "$N_GRAINS" --ranks "$RANKS" --strain-rate "$(case_rate "$7" "${10}")" --rate-factor "$7" \
    --target-strain "$TARGET" --inertial-target "$INERTIAL" --status "$8" --dt-safety "$DT_SAFETY" \
    --pack "$(words_of "$9")" --vars "$(words_of "${10}")"
}

# fourier_gen pack of a case: its D3 and seed, then its own options.
pack_case() {  # d3 seed pack out log
  # shellcheck disable=SC2046  # the options are words by construction (study_spec.h)
  "$FOURIER_GEN" pack --n "$N_GRAINS" --d3 "$1" --seed "$2" $(words_of "$3") --out "$4" > "$5" 2>&1
}

mpirun_cmd() {
  # FDEM_NO_MPI=1 runs the solver directly, FDEM_MPIRUN replaces mpirun (the runner's
  # tests use stand-ins).
  if [[ ${FDEM_NO_MPI:-0} == 1 ]]; then MPI=(); return 0; fi
  MPI=("$MPIRUN" -np "$RANKS")
  [[ $(id -u) -eq 0 ]] && MPI+=(--allow-run-as-root)
  [[ $RANKS -gt $(nproc) ]] && MPI+=(--oversubscribe)
  # OpenMPI binds rank 0 of every mpirun to core 0: the cases of --jobs 2 --ranks 1 would
  # share one core and leave the other idle (bench/bench_job_binding.sh measures it).
  [[ $JOBS -gt 1 ]] && MPI+=(--bind-to none)
  return 0
}

run_case() {  # name d3 seed role reference rate_factor pack vars [folder of the reference]
  local name=$1 d3=$2 seed=$3 role=$4 ref=$5 factor=$6 pack=$7 vars=$8 ref_dir=${9:+$STUDY/$9}
  local dir=$STUDY/$name attempts
  # DONE is written after the curve; a DONE without it (the curve lost or never copied)
  # is not a finished case.
  if [[ -f $dir/DONE && -s $dir/run/shear.csv ]]; then echo "[$name] finished earlier: skipped"; return 0; fi
  if [[ -f $dir/DONE ]]; then
    echo "[$name] DONE but no curve ($dir/run/shear.csv): not finished, running it" >&2
    rm -f "$dir/DONE"
  fi
  mkdir -p "$dir"
  attempts=$(fdem_case stage-times new-attempt "$dir") || return 1
  write_case_json "$dir" "$name" "$d3" "$seed" "$role" "$ref" "$factor" running "$pack" "$vars" || return 1

  # The rate case shears the very same packing as its reference case.
  local pack_seed=$seed
  if [[ ! -f $dir/packing/packing.json ]]; then
    echo "[$name] pack: n=$N_GRAINS d3=$d3 seed=$pack_seed $(words_of "$pack")"
    rm -rf "$dir/packing.partial"
    local t0; t0=$(now)
    pack_case "$d3" "$pack_seed" "$pack" "$dir/packing.partial" "$dir/pack.log" ||
      { echo "[$name] fourier_gen pack failed, see $dir/pack.log" >&2; return 1; }
    mv "$dir/packing.partial" "$dir/packing"
    fdem_case stage-times pack "$dir" --since "$t0" || return 1
  fi

  local out=$dir/run input=$INPUT resume=() restart
  # The newest restart file that is the one its run completed (its seal FILE.sum records
  # its size and SHA-256; docs/fix_fdem_restart.md, "Integrity"); a FILE.tmp of a run
  # killed while writing it is removed, a damaged file set aside (postproc/study/
  # resume_point.h).
  restart=$(fdem_case resume-point "$dir" --name "$name") || return 1
  if [[ -n $restart ]]; then
    out=$dir/resume$attempts
    rm -rf "$out"
    input=$ROOT/input_scripts/in.biaxial_resume
    # The time step and the simulation time come from fix fdem/biaxial's record in the
    # restart file (in.biaxial_resume).
    resume=(-var resume "$restart")
    echo "[$name] resuming from $restart into $out"
  elif [[ -d $out ]]; then
    # Interrupted before the first restart file: nothing to resume from, start again.
    mv "$out" "$dir/run.interrupted$attempts"
    echo "[$name] no restart file yet: starting again (earlier run kept in $dir/run.interrupted$attempts)"
  fi
  # A rate case shears the consolidated state of its reference (the same sample; on 1 rank
  # its own consolidation would repeat the reference's bit for bit), when there is one;
  # the reference's consolidation.csv becomes its own when it finishes.
  if [[ -z $restart && $role == rate && -n $ref_dir && -f $ref_dir/run/consolidated.restart ]]; then
    input=$ROOT/input_scripts/in.biaxial_resume
    resume=(-var resume "$ref_dir/run/consolidated.restart")
    cp "$ref_dir/run/consolidation.csv" "$dir/consolidation_of_reference.csv"
    echo "[$name] shearing the consolidated state of $9 ($ref_dir/run/consolidated.restart)"
  fi
  mkdir -p "$out"
  local rate; rate=$(case_rate "$factor" "$vars")
  solver_vars "$vars"
  echo "[$name] biaxial: strain rate $rate 1/s, target eps_a $TARGET, $RANKS ranks"
  echo "$(date -u +%FT%TZ) attempt $attempts ${resume[*]}" >> "$dir/attempts.log"
  mpirun_cmd
  fdem_case stage-times solver-start "$dir" || return 1
  "${MPI[@]}" "$LIGGGHTS" -in "$input" -var scripts "$ROOT/input_scripts" \
    -var packing "$dir/packing" -var out "$out" -var target_strain "$TARGET" \
    -var strain_rate "$rate" -var dump_every "$DUMP_EVERY" "${resume[@]}" "${EXTRA_VARS[@]}" "${SOLVER_VARS[@]}" \
    -log "$dir/liggghts.log.attempt$attempts" -screen "$dir/screen.attempt$attempts" \
    > "$dir/mpirun.log.attempt$attempts" 2>&1 &
  local pid=$!
  # Progress lines every --poll seconds; the time between them goes to the stage the run is in.
  # (Not through the fdem_case function: $! must be the monitor itself, which kill stops.)
  "$CASE_TOOL" monitor "$dir" --run "$out" --name "$name" --pid "$pid" --poll "$POLL" --target "$TARGET" &
  local mon=$!
  trap 'kill -TERM $pid $mon 2>/dev/null; wait $pid 2>/dev/null; exit 130' INT TERM
  local rc=0
  wait "$pid" || rc=$?
  # The monitor ends with the solver (exit 0) or is stopped here (143); anything else is
  # a monitor that failed: the case's stage times and progress lines are not right.
  local mrc=0
  kill "$mon" 2>/dev/null || true; wait "$mon" 2>/dev/null || mrc=$?
  trap - INT TERM
  # The monitor split the attempt between the stages at poll resolution; make the two
  # add up to the attempt's wall time.
  fdem_case stage-times solver-end "$dir" --run "$out" || return 1
  if [[ $rc -ne 0 ]]; then
    fdem_case solver-failed "$dir" --name "$name" --attempt "$attempts" --exit "$rc"
    return 1
  fi
  if [[ $mrc -ne 0 && $mrc -ne 143 ]]; then
    echo "[$name] the progress monitor (fdem_case monitor --poll $POLL) failed (exit $mrc): not counted as finished" >&2
    return 1
  fi
  # After a resumed run NAME/run/shear.csv becomes the whole curve (the first attempt's
  # file is kept as NAME/run/shear.attempt1.csv).
  fdem_case merge-attempts "$dir" || return 1
  fdem_case stage-times count-steps "$dir" || return 1
  # After the count: the reference's consolidation is not this case's work.
  if [[ -f $dir/consolidation_of_reference.csv && ! -f $dir/run/consolidation.csv ]]; then
    cp "$dir/consolidation_of_reference.csv" "$dir/run/consolidation.csv.tmp" &&
      mv "$dir/run/consolidation.csv.tmp" "$dir/run/consolidation.csv"
  fi
  local eps
  # A cyclic loading ends after its last cycle, near eps_a 0 (docs/loading_paths.md).
  if [[ $(var_of "$vars" loading) == cyclic ]]; then
    [[ -s $dir/run/cycles.csv ]] || { echo "[$name] the cyclic loading ended without run/cycles.csv: not finished" >&2; return 1; }
    eps="$(($(wc -l < "$dir/run/cycles.csv") - 1)) cycles"
  elif ! eps=$(fdem_case check-target "$dir" --target "$TARGET"); then
    echo "[$name] solver stopped at eps_a=${eps:-none} < $TARGET: not finished" >&2
    return 1
  fi
  write_case_json "$dir" "$name" "$d3" "$seed" "$role" "$ref" "$factor" done "$pack" "$vars" || return 1
  date -u +%FT%TZ | write_atomically "$dir/DONE"
  # The small results (curves, parameters, timings) go to RESULTS/NAME/, to be committed
  # as the case ends; the packing is reproducible from packing.json (same seed).
  fdem_case publish "$dir" --to "$RESULTS/$name" || return 1
  echo "[$name] done: eps_a=$eps, $(fdem_case stage-times summary "$dir")"
}

# A finished case that the study folder lacks but RESULTS holds (a fresh checkout,
# another machine, the next cluster allocation) is restored from there instead of run
# again: its curves, case.json, DONE and attempts.log (when they were published; and
# consolidated_micro.csv, the consolidated state's row of a case run before shear.csv had
# psi6, results/study_2000_run1), and the
# packing regenerated from its seed, which must reproduce the committed packing.json. A
# committed case of other parameters (grains, strain, rate) is not this study's: left alone.
restore_case() {  # folder d3 seed rate_factor pack vars
  local name=$1 src=$RESULTS/$1 dir=$STUDY/$1 tmp=$STUDY/.$1.restoring
  [[ ! -e $dir && -f $src/case.json && -f $src/shear.csv ]] || return 0
  rm -rf "$tmp"
  fdem_case copy-committed "$src" --into "$tmp" || return 1
  local rc=0
  fdem_case same-case "$tmp" --d3 "$2" --seed "$3" --n-grains "$N_GRAINS" --target-strain "$TARGET" \
    --rate-factor "$4" --strain-rate "$(case_rate "$4" "$6")" --dt-safety "$DT_SAFETY" \
    --pack "$(words_of "$5")" --vars "$(words_of "$6")" || rc=$?
  # 1: another case (not restored); 2: a case.json that cannot be read (said on stderr).
  if [[ $rc -ne 0 ]]; then rm -rf "$tmp"; [[ $rc -eq 1 ]] && return 0; return 1; fi
  echo "[$name] restoring the finished case from $src (packing regenerated: n=$N_GRAINS d3=$2 seed=$3)"
  pack_case "$2" "$3" "$5" "$tmp/packing" "$tmp/pack.log" ||
    { echo "[$name] fourier_gen pack failed, see $tmp/pack.log" >&2; return 1; }
  fdem_case same-packing "$src/packing.json" "$tmp/packing/packing.json" || {
    echo "[$name] not restored: the packing regenerated from seed $3 is not the one the committed case sheared (the generator changed?); run the case again after removing $src" >&2
    rm -rf "$tmp"; return 1
  }
  mv "$tmp" "$dir"
}

restore_committed_cases() {
  local c name d3 seed role ref factor pack vars
  for c in "${CASES[@]}"; do
    read -r name d3 seed role ref factor pack vars <<< "$c"
    restore_case "$name" "$d3" "$seed" "$factor" "$pack" "$vars" || return 1
  done
}

# The rate case reuses its reference's packing (copied before it starts).
prepare_rate_packing() {  # name reference
  local dir=$STUDY/$1 src=$STUDY/$2/packing
  [[ -f $dir/packing/packing.json || ! -f $src/packing.json ]] && return 0
  mkdir -p "$dir"; rm -rf "$dir/packing.partial"
  cp -r "$src" "$dir/packing.partial" && mv "$dir/packing.partial" "$dir/packing"
}

make_report() {
  # A case list other than the paper's: its own report (fdem_group_report), DOCS/NAME.md.
  if [[ -n $CASES_FILE && $STUDY_NAME != paper ]]; then
    [[ -x $GROUP_REPORT_EXE ]] || die "$GROUP_REPORT_EXE not found (build first: bash scripts/build.sh, or --build DIR)"
    echo "[report] $GROUP_REPORT_EXE $STUDY"
    "$GROUP_REPORT_EXE" "$STUDY" --cases "$CASES_FILE" --markdown "$DOCS/$STUDY_NAME.md" \
      --figures "$DOCS/figures/$STUDY_NAME" --summary "$RESULTS/study_summary.csv" --kn "$(setting_of_run kn)"
    return
  fi
  [[ -x $REPORT_EXE ]] || die "$REPORT_EXE not found (build first: bash scripts/build.sh, or --build DIR)"
  mkdir -p "$DOCS/figures"
  if [[ ! -f $DOCS/figures/fig2_grains.png && -x $FOURIER_GEN ]]; then
    echo "[report] Figure 2 (fourier_gen figure)"
    if "$FOURIER_GEN" figure --out-dir "$STUDY/figure2" > "$STUDY/figure2.log" 2>&1; then
      cp "$STUDY/figure2/figure2.png" "$DOCS/figures/.fig2_grains.tmp.png" &&
        mv "$DOCS/figures/.fig2_grains.tmp.png" "$DOCS/figures/fig2_grains.png"
    else
      echo "[report] fourier_gen figure failed, see $STUDY/figure2.log" >&2
    fi
  fi
  echo "[report] $REPORT_EXE $STUDY"
  "$REPORT_EXE" "$STUDY" --markdown "$DOCS/study.md" --figures "$DOCS/figures" \
    --summary "$RESULTS/study_summary.csv"
}

mkdir -p "$STUDY"
CASE_LINES=$(case_list) || die "the case list $CASES_FILE cannot be read (see above)"
mapfile -t CASES <<< "$CASE_LINES"
# A case's settings are settings of in.fdem_defaults that no --var gives too (the solver
# would see them twice and refuse them).
for c in "${CASES[@]}"; do
  read -r nm _ _ _ _ _ _ vars <<< "$c"
  for kv in $(words_of "$vars"); do
    awk -v n="${kv%%=*}" '$1 == "variable" && $2 == n && $3 == "index" { found = 1 } END { exit !found }' \
      "$ROOT/input_scripts/in.fdem_defaults" ||
      die "case $nm of $CASES_FILE: setting ${kv%%=*}: not a setting of input_scripts/in.fdem_defaults"
    [[ -z ${VAR_GIVEN[${kv%%=*}]+x} ]] || die "--var ${kv%%=*}: case $nm of $CASES_FILE sets it itself"
  done
done
if [[ -n $ONLY_CASE ]]; then
  sel=()
  for i in "${!CASES[@]}"; do
    read -r nm _ <<< "${CASES[$i]}"
    [[ $ONLY_CASE == "#$i" || $ONLY_CASE == "$nm" ]] && sel+=("${CASES[$i]}")
  done
  [[ ${#sel[@]} -eq 1 ]] || die "no case '$ONLY_CASE' (see --list)"
  CASES=("${sel[@]}")
fi
for exe in "$FOURIER_GEN" "$CASE_TOOL"; do
  [[ -x $exe ]] || die "$exe not found or not executable (build first: bash scripts/build.sh, or --build DIR)"
done
restore_committed_cases || die "a committed case could not be restored (see above)"
[[ $RESTORE_ONLY == 1 ]] && exit 0
[[ $REPORT_ONLY == 1 ]] && { make_report; exit 0; }
[[ -f $INPUT ]] || die "$INPUT not found"
[[ -x $LIGGGHTS ]] || die "$LIGGGHTS not found or not executable (build first: bash scripts/build.sh, or --build DIR)"
echo "study $STUDY: ${#CASES[@]} cases${SEEDS:+ (seeds $SEED..$((SEED + ${SEEDS:-1} - 1)) per $([[ -n $CASES_FILE ]] && echo case || echo D3))}, n=$N_GRAINS, eps_a=$TARGET, rate $RATE 1/s (I=$INERTIAL at d=$DIAMETER m, p=$PRESSURE Pa), $RANKS ranks x $JOBS jobs"

failed=0
run_one() {  # case line [pid of the job that runs its reference case]
  local name d3 seed role ref factor pack vars ref_folder=""
  read -r name d3 seed role ref factor pack vars <<< "$1"
  if [[ $role == rate ]]; then
    ref_folder=$ref
    # With --jobs > 1 the reference may still be consolidating: wait for its consolidated
    # state (or its end).
    if [[ -n ${2:-} ]]; then
      while kill -0 "$2" 2>/dev/null && [[ ! -f $STUDY/$ref_folder/run/consolidated.restart ]]; do
        sleep 0.2
      done
    fi
    prepare_rate_packing "$name" "$ref_folder"
  fi
  run_case "$name" "$d3" "$seed" "$role" "$ref" "$factor" "$pack" "$vars" "$ref_folder" && return 0
  # A multisphere body can be lost in LIGGGHTS's body exchange between ranks
  # (docs/known_issues.md): continue such a case from its newest restart on fewer ranks.
  [[ $RETRY_RANKS -gt 0 && $RETRY_RANKS -lt $RANKS ]] || return 1
  echo "[$name] retrying from its newest restart on $RETRY_RANKS rank(s), see docs/known_issues.md" >&2
  RANKS=$RETRY_RANKS run_case "$name" "$d3" "$seed" "$role" "$ref" "$factor" "$pack" "$vars" "$ref_folder"
}
# Rate cases wait for their reference's consolidated state, so they go last.
ordered=()
for c in "${CASES[@]}"; do [[ $c == *" rate "* ]] || ordered+=("$c"); done
for c in "${CASES[@]}"; do [[ $c == *" rate "* ]] && ordered+=("$c"); done
running=0
declare -A CASE_PID=()  # --jobs > 1: the background job of each case started
for c in "${ordered[@]}"; do
  if [[ $JOBS -le 1 ]]; then
    run_one "$c" || failed=$((failed + 1))
  else
    while [[ $running -ge $JOBS ]]; do wait -n || failed=$((failed + 1)); running=$((running - 1)); done
    read -r nm _ _ role ref _ <<< "$c"
    ref_pid=""
    [[ $role == rate ]] && ref_pid=${CASE_PID[$ref]:-}
    run_one "$c" "$ref_pid" &
    CASE_PID[$nm]=$!
    running=$((running + 1))
  fi
done
while [[ $running -gt 0 ]]; do wait -n || failed=$((failed + 1)); running=$((running - 1)); done

[[ $REPORT == 1 ]] && make_report
[[ $failed -eq 0 ]] || { echo "run_study.sh: $failed case(s) failed or unfinished; rerun to resume" >&2; exit 1; }
