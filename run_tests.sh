#!/usr/bin/env bash
# Runs the whole FourierDEM test suite (CTest + GoogleTest), building first if needed.
set -euo pipefail
cd "$(dirname "$0")"
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)" "$@"
