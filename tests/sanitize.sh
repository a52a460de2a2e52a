#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer build of everything, the LIGGGHTS plugin
# too (its own objects: Debian's libliggghts and Open MPI are not instrumented), then the
# test suite without the plugin, verification and long tests, a subset of the plugin's
# LIGGGHTS runs (the error paths and a short shear), and the fuzz harness briefly,
# failing on any sanitizer report (docs/reliability.md, "Sanitizer build").
#
#   tests/sanitize.sh [BUILD_DIR]       (default: build-asan)
#
# Environment: JOBS (build and ctest parallelism, default nproc), FUZZ_SECONDS (fuzz
# harness time, default 90; 0 skips it), SANITIZE_PLUGIN (1; 0: without the plugin, whose
# LIGGGHTS-free maths, test_plugin_math, is then built from its sources in tests/plugin).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build-asan}
JOBS=${JOBS:-$(nproc)}
FUZZ_SECONDS=${FUZZ_SECONDS:-90}
SANITIZE_PLUGIN=${SANITIZE_PLUGIN:-1}
PLUGIN=$([[ $SANITIZE_PLUGIN == 1 ]] && echo ON || echo OFF)
t0=$(date +%s)
# -O1: ASan's recommended level; asserts stay on (no -DNDEBUG).
mkdir -p "$BUILD"
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DFDEM_SANITIZE=ON -DFDEM_BUILD_PLUGIN=$PLUGIN > "$BUILD/cmake.log" 2>&1 || { cat "$BUILD/cmake.log"; exit 1; }
# Reports go to files: a report in a child process (a CLI test runs fourier_gen or
# fdem_reduce and may only look at its exit status) is found as well as one in a test.
# Test discovery at build time runs the test binaries, so this covers the build too.
REPORTS=$(cd "$BUILD" && pwd)/sanitizer_reports
rm -rf "$REPORTS"
mkdir -p "$REPORTS"
# Leaks are looked for (ASan's default on Linux), but not in liggghts_fdem: LIGGGHTS and
# Open MPI keep memory to the end of the process, so the sanitized driver sets
# detect_leaks=0 itself (__asan_default_options, liggghts_plugin/liggghts_interposed.cpp),
# which a detect_leaks here would override.
export ASAN_OPTIONS="max_allocation_size_mb=4096:log_path=$REPORTS/asan"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:log_path=$REPORTS/ubsan"
cmake --build "$BUILD" -j"$JOBS"
t1=$(date +%s)
# The CPU-time bound of PackingValidation.TwoThousandFiveHundredGrainsInWellUnderASecond
# is for an optimised build, not for one several times slower by design.
status=0
ctest --test-dir "$BUILD" --output-on-failure -j"$JOBS" -LE "plugin|verification|long|fuzz" \
  -E '^PackingValidation\.TwoThousandFiveHundredGrainsInWellUnderASecond$' || status=1
t_plugin=$(date +%s)
if [[ $PLUGIN == ON ]]; then
  # The plugin's LIGGGHTS runs under the sanitizers: every error path of the project's
  # styles and of the driver (refusals before the first step, errors of one rank, the
  # message after an error), the packing insertion on 1 and 2 ranks, and a short shear
  # writing and reading back restart files on 1 and 2 ranks; about 2 min here.
  ctest --test-dir "$BUILD" --output-on-failure -L plugin -R "^(PluginSettings\.(UnknownRepeatedAndPackingVarsAreRefusedBeforeAnythingRuns|ErrorsReachTheLogWithoutAScreen|AnErrorMessageIsNotFollowedByFreedBytes|BadSettingRefusedBeforeTheFirstStep)|PluginFailures\.(ErrorOnOneRankIsPrintedBeforeTheAbort|TimeStepAboveTheCriticalStepStops)|PluginInsert\.(MalformedFileNamesFileAndLine|RefusesAPackingThatCheckRejects|ExactPositionsOnTwoRanks)|PluginRestart\.EveryShearRestartReadsBack)\$" || status=1
fi
if [[ -n $(ls -A "$REPORTS") ]]; then
  echo "sanitize.sh: sanitizer reports ($REPORTS):" >&2
  for f in "$REPORTS"/*; do echo "== $f" >&2; head -40 "$f" >&2; done
  status=1
fi
t2=$(date +%s)
if (( FUZZ_SECONDS > 0 )); then
  # On stderr again, where the harness looks for them.
  ASAN_OPTIONS=detect_leaks=1:max_allocation_size_mb=4096 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    FUZZ_OUT=$BUILD/fuzz_failures FUZZ_TIMEOUT=30 bash tests/fuzz/run.sh "$FUZZ_SECONDS" "$BUILD" || status=1
fi
t3=$(date +%s)
echo "sanitize.sh: build $((t1 - t0)) s, tests $((t_plugin - t1)) s, plugin runs $((t2 - t_plugin)) s, fuzz $((t3 - t2)) s: $([[ $status == 0 ]] && echo clean || echo FAILED)"
exit $status
