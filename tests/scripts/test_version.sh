#!/usr/bin/env bash
# --version of every executable: exit 0, "NAME (FourierDEM) VERSION[, git DESCRIBE]" with the
# project version CMake configured (and a git describe when the build has one), nothing
# written to the working folder.
# Arguments: VERSION GIT_DESCRIBE (may be empty) EXE...
set -euo pipefail
VERSION=$1 DESCRIBE=$2
shift 2
W=$(mktemp -d "${TMPDIR:-/tmp}/fdem_version.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "test_version: $*" >&2; exit 1; }
cd "$W"
for exe in "$@"; do
  name=$(basename "$exe")
  rc=0
  out=$("$exe" --version 2>&1) || rc=$?
  [[ $rc -eq 0 ]] || fail "$name --version exited $rc: $out"
  first=$(head -1 <<< "$out")
  # The describe of the configure the executable was built after (a reconfigure changes it
  # before every executable is rebuilt): present when the build has one, of its form.
  if [[ -n $DESCRIBE ]]; then
    [[ $first =~ ^"$name (FourierDEM) $VERSION, git "[0-9A-Za-z._+-]+$ ]] ||
      fail "$name --version: '$first', expected '$name (FourierDEM) $VERSION, git DESCRIBE' (configured: $DESCRIBE)"
  else
    [[ $first == "$name (FourierDEM) $VERSION" ]] || fail "$name --version: '$first', expected '$name (FourierDEM) $VERSION'"
  fi
  [[ -z $(ls -A "$W") ]] || fail "$name --version wrote $(ls -A "$W")"
done
echo "test_version: ok ($# executables)"
