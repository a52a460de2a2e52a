#!/usr/bin/env bash
# The FourierDEM study in one command (docs/study_howto.md): for each case generate the
# packing, consolidate and shear it (input_scripts/in.biaxial under mpirun), then write
# docs/study.md with fdem_study_report. `--help` lists the options, `--list` the cases.
#
# The runner is `fdem_case run-study` (postproc/study/study_runner.h, case_attempt.h,
# case_restore.h; its options: run_options.h): this script finds it in the build tree
# (--build DIR, default build/) and hands it the source tree and the options.
# Environment: FDEM_CASE replaces fdem_case; FDEM_LIGGGHTS, FDEM_FOURIER_GEN,
# FDEM_STUDY_REPORT, FDEM_GROUP_REPORT the solver, the generator and the reports;
# FDEM_MPIRUN replaces mpirun, FDEM_NO_MPI=1 runs the solver without it.
#
# Layout of the study folder, one subfolder per case:
#   NAME/packing/    fourier_gen pack output
#   NAME/run/        OUT_DIR of in.biaxial (consolidation.csv, shear.csv, restarts, ...)
#   NAME/resume<k>/  OUT_DIR of in.biaxial_resume for attempt k (after an interruption)
#   NAME/case.json   parameters, stage wall times and steps (read by the report and bench)
#   NAME/timing.env  the same timings while running;  NAME/DONE  written last, atomically
#   NAME/liggghts.log.attempt<k>, NAME/attempts.log
# Resumable: a case with DONE is skipped; an unfinished one continues from its newest
# restart file (shear.<step>.restart, else consolidated.restart) with in.biaxial_resume
# into NAME/resume<k>/; when it finishes, NAME/run/shear.csv becomes the whole curve
# (the first attempt's file is kept as NAME/run/shear.attempt1.csv). A run interrupted
# before any restart file is moved to NAME/run.interrupted<k>/ and started again; an
# unfinished packing is regenerated from scratch. A finished case is published to
# RESULTS/NAME/ (to be committed); on a machine whose study folder lacks it, it
# is restored from there rather than run again, so a study continues from a checkout
# and `--report-only` rebuilds the report from the committed cases alone.
set -euo pipefail

ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$ROOT/build
args=("$@")
for ((k = 0; k + 1 < ${#args[@]}; k++)); do [[ ${args[k]} != --build ]] || BUILD=${args[k+1]}; done
CASE_TOOL=${FDEM_CASE:-$BUILD/postproc/study/fdem_case}
if [[ ! -x $CASE_TOOL ]]; then
  # Without a build: the usage, and where the options are.
  case " $* " in *" --help "* | *" -h "*)
    echo "Usage: input_scripts/run_study.sh [options]   (build first to list them: bash scripts/build.sh)"; exit 0 ;;
  esac
  echo "run_study.sh: $CASE_TOOL not found or not executable (build first: bash scripts/build.sh, or --build DIR)" >&2
  exit 2
fi
exec "$CASE_TOOL" run-study "$ROOT" "$@"
