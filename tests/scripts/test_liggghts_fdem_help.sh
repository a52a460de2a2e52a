#!/usr/bin/env bash
# liggghts_fdem -h: LIGGGHTS's own help followed by the project's styles, every style that a
# header of liggghts_plugin/ declares (FixStyle, ComputeStyle, PairStyle, CommandStyle)
# listed under its kind; exit 0 and no log.liggghts (or any file) in the working folder.
# liggghts_fdem --version: the project's line, then LIGGGHTS's version.
# Environment: LIGGGHTS_FDEM, FDEM_SOURCE_DIR.
set -euo pipefail
W=$(mktemp -d "${TMPDIR:-/tmp}/fdem_help.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "test_liggghts_fdem_help: $*" >&2; exit 1; }
mkdir "$W/cwd"
cd "$W/cwd"
rc=0
"$LIGGGHTS_FDEM" -h > "$W/help.txt" 2>&1 || rc=$?
[[ $rc -eq 0 ]] || { tail -5 "$W/help.txt"; fail "-h exited $rc"; }
[[ -z $(ls -A .) ]] || fail "-h wrote $(ls -A .)"
grep -q '^Command line options:' "$W/help.txt" || fail "no LIGGGHTS help"
grep -q '^\* Fix styles$' "$W/help.txt" || fail "no LIGGGHTS fix styles"
declared=0
while read -r kind key; do
  declared=$((declared + 1))
  case $kind in
    FixStyle) title="Fix styles" ;; ComputeStyle) title="Compute styles" ;;
    PairStyle) title="Pair styles" ;; CommandStyle) title="Command styles" ;;
  esac
  # The names of the section "* TITLE (FourierDEM):" up to the next section.
  awk -v t="* $title (FourierDEM):" '$0 == t {on = 1; next} /^\* / {on = 0} on' "$W/help.txt" |
    tr -s ' ' '\n' | grep -qx "$key" || fail "-h does not list $kind $key"
done < <(sed -n 's/^\(FixStyle\|ComputeStyle\|PairStyle\|CommandStyle\)(\([^,]*\),.*/\1 \2/p' \
           "$FDEM_SOURCE_DIR"/liggghts_plugin/*.h)
[[ $declared -ge 19 ]] || fail "only $declared styles declared in liggghts_plugin/*.h"
rc=0
"$LIGGGHTS_FDEM" --version > "$W/version.txt" || rc=$?
[[ $rc -eq 0 ]] || fail "--version exited $rc"
sed -n 2p "$W/version.txt" | grep -q '^LIGGGHTS (Version LIGGGHTS-PUBLIC 3\.8\.0' ||
  { cat "$W/version.txt"; fail "--version does not name LIGGGHTS 3.8.0"; }
[[ -z $(ls -A .) ]] || fail "--version wrote $(ls -A .)"
echo "test_liggghts_fdem_help: ok ($declared styles)"
