#!/bin/bash
# The bad-input catalogue: one case of catalogue.sh per ctest test.
#
#   badInput.sh SOURCE_DIR BINARY_DIR setup       make the base case once (a ctest fixture)
#   badInput.sh SOURCE_DIR BINARY_DIR NAME        run case NAME of catalogue.sh on a copy of it
#
# The base case is tutorials/flapWaveTank/makeCase 0.25 -resolution 15 -periods 3 with
# blockParticles run once; "ran" is the same after 4 steps of sphWaveFoam (times 0.001,
# 0.002), for restarts. Each case copies one of them, makes one change, runs an
# application, and asserts its exit status and message (the file, line and keyword where
# a dictionary is at fault). Unless a case says `allowChanges`, the case folder must be
# byte for byte what it was before the run (checksums of every file, and every name).
set -euo pipefail
SRC="$1"; BIN="$2"; NAME="$3"
export PATH="$BIN/bin:$PATH"
export OMP_NUM_THREADS=1
PY=/usr/bin/python3
HERE="$SRC/tests/badInput"
ROOT="$BIN/tests/badInputCases"   # not tests/badInput: that is CMake's own folder

fail() { echo "FAIL ($NAME): $*" >&2; [ -f "${LOG:-/dev/null}" ] && sed 's/^/    | /' "$LOG" >&2; exit 1; }

if [ "$NAME" = setup ]; then
    rm -rf "$ROOT"; mkdir -p "$ROOT/base"
    "$SRC/tutorials/flapWaveTank/makeCase" 0.25 -resolution 15 -periods 3 -o "$ROOT/base/case" > /dev/null
    (cd "$ROOT/base/case" && blockParticles > "$ROOT/base/log.blockParticles" 2>&1) ||
        { cat "$ROOT/base/log.blockParticles"; exit 1; }
    mkdir -p "$ROOT/ran"; cp -r "$ROOT/base/case" "$ROOT/ran/case"
    (cd "$ROOT/ran/case" &&
        sed -i -e 's/^endTime .*/endTime 0.002;/' -e 's/^writeInterval .*/writeInterval 0.001;/' system/controlDict &&
        sphWaveFoam > "$ROOT/ran/log.sphWaveFoam" 2>&1) || { cat "$ROOT/ran/log.sphWaveFoam"; exit 1; }
    [ -f "$ROOT/ran/case/0.002/uniform/time" ] || { echo "setup: no time 0.002"; exit 1; }
    echo "setup: $ROOT/base/case and $ROOT/ran/case"
    exit 0
fi

WORK="$ROOT/$NAME"
CASE="$WORK/case"
LOG="$WORK/log"
rm -rf "$WORK"; mkdir -p "$WORK"
[ -d "$ROOT/base/case" ] || fail "no base case: run the badInput_setup test first"

# -- Helpers for catalogue.sh ------------------------------------------------------
# prepare [base|ran]: copy the base case (default) or the one that ran 4 steps.
prepare() { cp -r "$ROOT/${1:-base}/case" "$CASE"; }
CHANGES_ALLOWED=""
allowChanges() { CHANGES_ALLOWED=1; }       # the run is meant to write (a valid input)

# edit FILE SED-EXPR...: change a file of the case; the change must take effect.
edit() {
    local f="$CASE/$1"; shift
    local before; before=$(sha256sum "$f")
    local e; for e in "$@"; do sed -i -e "$e" "$f"; done
    [ "$(sha256sum "$f")" != "$before" ] || fail "edit of $f did nothing: $*"
}
# lineOf FILE ERE: the line of the first match in a file of the case.
lineOf() {
    local n; n=$(grep -n -E -m1 "$2" "$CASE/$1" | cut -d: -f1)
    [ -n "$n" ] || fail "no line matching '$2' in $1"
    echo "$n"
}

snapshot() {
    (cd "$CASE" && find . -printf '%y %m %p\n' | LC_ALL=C sort &&
        find . -type f -print0 | LC_ALL=C sort -z | xargs -0 sha256sum)
}
SNAPPED=""
# run APP ARGS...: in the case folder, stdout and stderr to the log; sets RC.
run() {
    [ -n "$SNAPPED" ] || { snapshot > "$WORK/before"; SNAPPED=1; }
    RC=0
    (cd "$CASE" && timeout 60 "$@") > "$LOG" 2>&1 || RC=$?
}
expectStatus() { [ "$RC" -eq "$1" ] || fail "exit status $RC, expected $1"; }
# Exit status 1 and a one-line message "--> app: ..." (no abort, no core).
expectError() {
    expectStatus 1
    grep -q -E '^--> [A-Za-z]+: ' "$LOG" || fail "no '--> app: message' line"
    ! grep -q -E 'terminate called|Aborted|core dumped|Segmentation' "$LOG" || fail "the application aborted"
}
# expectIn TEXT...: each text appears in the output.
expectIn() { local t; for t in "$@"; do grep -q -F -- "$t" "$LOG" || fail "expected '$t' in the output"; done; }
# expectWhere FILE KEYWORD [ERE]: one message line names FILE:LINE: and the keyword (as
# 'KEYWORD', or "KEYWORD '<value>'" for a word out of a list), LINE the first line of
# FILE matching ERE (default: the keyword at the start of a line).
expectWhere() {
    local file="$1" key="$2" re="${3:-^[[:space:]]*$2([[:space:]]|\$)}"
    local line; line=$(lineOf "$file" "$re")
    grep -F -- "$file:$line:" "$LOG" | grep -q -E -- "'$key'|[[:space:]]$key '" ||
        fail "expected a message naming $file:$line: and '$key'"
}

# shellcheck source=catalogue.sh
. "$HERE/catalogue.sh"
declare -F "bad_$NAME" > /dev/null || fail "no case bad_$NAME in catalogue.sh"

"bad_$NAME"

if [ -z "$CHANGES_ALLOWED" ] && [ -n "$SNAPPED" ]; then
    snapshot > "$WORK/after"
    diff "$WORK/before" "$WORK/after" > "$WORK/changes" || { cat "$WORK/changes" >&2; fail "the case folder changed"; }
fi
echo "OK $NAME"
