#!/usr/bin/env bash
# One command on a fresh Debian bookworm machine: install the Debian packages, build
# everything into ./build, and run the main job on a small default case.
set -euo pipefail
cd "$(dirname "$0")"
bash scripts/install_deps.sh
bash scripts/build.sh
bash scripts/demo.sh "$@"
