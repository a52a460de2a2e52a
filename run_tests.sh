#!/usr/bin/env bash
# Runs the whole FourierDEM test suite (CTest + GoogleTest), building first if needed.
# Usage: ./run_tests.sh [CTEST_OPTIONS...]   (e.g. -R Pattern, -L plugin)
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
set -euo pipefail
cd "$(dirname "$0")"
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)" "$@"
