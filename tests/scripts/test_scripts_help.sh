#!/usr/bin/env bash
# Every shell script of the project (scripts/, input_scripts/, bench/, bench/peers/*/, the
# top-level ones) run with --help and with -h: exit 0, a usage text on stdout, and no
# side effect. scripts/demo.sh --help once ran `mkdir --help` and `rm -rf --help/packing`,
# scripts/build.sh --help started a build. Each script runs from a copy of the source tree
# (its scripts and input files only, no build folder), in an empty working folder, with
# stand-ins for the commands a script could start (cmake, mpirun, apt-get, ...) that record
# the call and fail: the copy and the working folder must be the same before and after,
# and no stand-in called.
# Environment: FDEM_SOURCE_DIR.
set -euo pipefail
W=$(mktemp -d "${TMPDIR:-/tmp}/fdem_help.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "test_scripts_help: $*" >&2; status=1; }
SRC=$FDEM_SOURCE_DIR
T=$W/tree
mkdir -p "$T" "$W/stubs" "$W/cwd"
cd "$SRC"
scripts=()
for f in scripts/*.sh input_scripts/*.sh bench/*.sh bench/peers/*/*.sh ./*.sh; do
  [[ -f $f ]] && scripts+=("${f#./}")
done
# The scripts, the input scripts and bench inputs next to them, the tree's layout.
for f in "${scripts[@]}" input_scripts/in.* bench/in.* bench/peers/*/*.py; do
  [[ -f $f ]] || continue
  mkdir -p "$T/$(dirname "$f")"
  cp -p "$f" "$T/$f"
done
for cmd in cmake ctest make mpirun mpiexec apt-get sudo dpkg-query gnuplot perf yade taskset python3; do
  printf '#!/bin/sh\necho "%s $*" >> "%s/called"\nexit 1\n' "$cmd" "$W" > "$W/stubs/$cmd"
  chmod +x "$W/stubs/$cmd"
done
snapshot() { (cd "$T" && find . -printf '%p %s %T@\n' | sort; cd "$W/cwd" && find . | sort); }
status=0
for s in "${scripts[@]}"; do
  for flag in --help -h; do
    before=$(snapshot)
    rm -f "$W/called"
    rc=0
    (cd "$W/cwd" && PATH="$W/stubs:$PATH" timeout 20 bash "$T/$s" "$flag" > "$W/out" 2> "$W/err" < /dev/null) || rc=$?
    [[ $rc -eq 0 ]] || { fail "$s $flag: exit $rc ($(head -c 300 "$W/err"))"; continue; }
    grep -qi 'usage' "$W/out" || fail "$s $flag: no usage text on stdout"
    [[ ! -f $W/called ]] || fail "$s $flag: ran $(head -1 "$W/called")"
    after=$(snapshot)
    [[ $before == "$after" ]] || fail "$s $flag: changed files: $(diff <(echo "$before") <(echo "$after") | head -5 | tr '\n' ' ')"
  done
done
# An unknown option is refused (exit 2) before anything happens, not taken for a folder.
for args in "scripts/demo.sh -x" "scripts/build.sh extra"; do
  before=$(snapshot)
  rm -f "$W/called"
  rc=0
  (cd "$W/cwd" && PATH="$W/stubs:$PATH" timeout 20 bash "$T"/$args > /dev/null 2> "$W/err" < /dev/null) || rc=$?
  [[ $rc -eq 2 ]] || fail "$args: exit $rc, expected 2 ($(head -c 300 "$W/err"))"
  [[ ! -f $W/called ]] || fail "$args: ran $(head -1 "$W/called")"
  [[ $before == "$(snapshot)" ]] || fail "$args: changed files"
done
[[ ${#scripts[@]} -ge 20 ]] || fail "only ${#scripts[@]} scripts found under $SRC"
[[ $status -eq 0 ]] && echo "test_scripts_help: ok (${#scripts[@]} scripts)"
exit $status
