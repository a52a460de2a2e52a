#!/usr/bin/env bash
# Installs FourierDEM's build and run dependencies from Debian's packages.
# --no-install-recommends matters: libliggghts3 recommends paraview, whose
# python3-paraview conflicts with libvtk9-dev.
# Usage: scripts/install_deps.sh   (as root, or with sudo)
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
set -euo pipefail
PKGS=(liggghts libliggghts-dev openmpi-bin libopenmpi-dev libeigen3-dev libcgal-dev
      libvtk9-dev libgtest-dev cmake g++ make libcli11-dev nlohmann-json3-dev libfmt-dev
      libbenchmark-dev gnuplot-nox)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""; [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
