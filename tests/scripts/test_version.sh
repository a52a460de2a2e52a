#!/usr/bin/env bash
# --version of every executable: exit 0, "NAME (FourierDEM) VERSION[, git DESCRIBE]" with the
# project version and git describe CMake configured, nothing written to the working folder.
# Arguments: VERSION GIT_DESCRIBE (may be empty) EXE...
set -euo pipefail
VERSION=$1 DESCRIBE=$2
shift 2
W=$(mktemp -d "${TMPDIR:-/tmp}/fdem_version.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "test_version: $*" >&2; exit 1; }
want_suffix=""
[[ -n $DESCRIBE ]] && want_suffix=", git $DESCRIBE"
cd "$W"
for exe in "$@"; do
  name=$(basename "$exe")
  rc=0
  out=$("$exe" --version 2>&1) || rc=$?
  [[ $rc -eq 0 ]] || fail "$name --version exited $rc: $out"
  first=$(head -1 <<< "$out")
  [[ $first == "$name (FourierDEM) $VERSION$want_suffix" ]] ||
    fail "$name --version: '$first', expected '$name (FourierDEM) $VERSION$want_suffix'"
  [[ -z $(ls -A "$W") ]] || fail "$name --version wrote $(ls -A "$W")"
done
echo "test_version: ok ($# executables)"
