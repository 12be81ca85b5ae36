#!/bin/bash
# Steep waves, short: the tutorial steepWaves (lambda = 0.5 m, H/lambda = 0.12, waveBreaking
# on) at its dx = lambda/20 for 4 periods instead of 25. Asserts (checkSteepWaves.py): no
# blow-up, the fluid particles of the start kept and their densities in the weakly compressible
# band, no fluid particle outside the tank at any written time, and a waveBreaking table
# that is complete and agrees with the log. Then the same case with a celerity far below the
# crests' speed must report breaking (the criterion is not dead code).
. "$(dirname "$0")/caseFunctions" "$1" "$2" steepWaves
export SWF_BUILD_DIR="$BIN"
rc=0; "$SRC/tutorials/steepWaves/Allrun" -periods 4 -case "$WORK/steep" > "$WORK/log.Allrun" 2>&1 || rc=$?
tail -n 8 "$WORK/log.Allrun"
"$PY" "$SRC/tests/cases/checkSteepWaves.py" "$WORK/steep" $rc "$WORK/log.Allrun"

# The criterion has teeth: the same case, 2 periods, with waveBreaking told a celerity of
# 0.1 m/s (the crests' water moves at 0.2-0.5 m/s here): the log must say that the waves broke,
# at the first time of the table where u/c > 1.
cp -r "$WORK/steep" "$WORK/slow"
cd "$WORK/slow"
rm -rf [1-9]* 0.[0-9]* log.* postProcessing *.pvd
sed -i 's|^\(        type            waveBreaking;\)|\1\n        celerity        0.1;|' system/controlDict
grep -q "celerity        0.1;" system/controlDict || fail "could not set the celerity"
setEntry system/controlDict endTime 1.13181
rc=0; sphWaveFoam > log.sphWaveFoam 2>&1 || rc=$?
grep "^waveBreaking:" log.sphWaveFoam || true
"$PY" "$SRC/tests/cases/checkSteepWaves.py" "$WORK/slow" $rc - broke
