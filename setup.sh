#!/usr/bin/env bash
# One command on a fresh Debian bookworm machine: install the Debian packages, build
# everything into ./build, and run the main job on a small default case.
# Usage: ./setup.sh [OUT_DIR]   (OUT_DIR: scripts/demo.sh's, default out/demo)
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
set -euo pipefail
cd "$(dirname "$0")"
bash scripts/install_deps.sh
bash scripts/build.sh
bash scripts/demo.sh "$@"
