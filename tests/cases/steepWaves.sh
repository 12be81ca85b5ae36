#!/bin/bash
# Steep waves, short: the tutorial steepWaves (lambda = 0.5 m, H/lambda = 0.12, waveBreaking
# on) at its dx = lambda/20 for 4 periods instead of 25. Asserts (checkSteepWaves.py): no
# blow-up, no fluid particle outside the tank at any written time, and a waveBreaking table
# that is complete and agrees with the log.
. "$(dirname "$0")/caseFunctions" "$1" "$2" steepWaves
export SWF_BUILD_DIR="$BIN"
rc=0; "$SRC/tutorials/steepWaves/Allrun" -periods 4 -case "$WORK/steep" > "$WORK/log.Allrun" 2>&1 || rc=$?
tail -n 8 "$WORK/log.Allrun"
"$PY" "$SRC/tests/cases/checkSteepWaves.py" "$WORK/steep" $rc "$WORK/log.Allrun"
