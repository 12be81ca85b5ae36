#!/bin/bash
# The mdbc wall treatment (mdbcWall.H) on whole cases:
# (a) still water: the hydrostatic tank for 2 s with mdbc meets checkHydrostatic.py's
#     tolerances, those the dynamic wall meets (case_hydrostaticTank): largest speed below
#     1 % of sqrt(g d), bottom pressure within 2 %, no particle through a wall, ...; with
#     the predictor-corrector and Fourtakas' diffusion (largest speed 0.0196 m/s): with the
#     default preset's symplectic scheme and delta-SPH the mdbc wall gives 0.0231 m/s at 2 s,
#     above the bound (docs/validation.md, mDBC walls), which is one reason it is not the
#     default wall;
# (b) the flap tank at lambda/10 with mdbc, stopped at a write and continued, gives the
#     particles of the run that never stopped, bit for bit: the ghost offsets travel with
#     the written time (its ghostOffset, read on restart in place of 0/'s, which is removed).
. "$(dirname "$0")/caseFunctions" "$1" "$2" mdbc
mdbcEntry='wallTreatment { type mdbc; clampDensity no; slip noSlip; }'

# (a)
mkdir -p "$WORK/still"
cp -r "$SRC/tutorials/hydrostaticTank/"{system,constant} "$WORK/still/"
cd "$WORK/still"
setEntry system/controlDict endTime 2
setEntry system/controlDict writeInterval 0.5
echo "$mdbcEntry" >> system/sphSchemes
printf '%s\n' 'timeIntegration { type predictorCorrector; }' 'densityDiffusion { type fourtakas; }' >> system/sphSchemes
blockParticles > log.blockParticles
[ -f 0/ghostOffset ] || fail "blockParticles wrote no 0/ghostOffset"
sphWaveFoam > log.sphWaveFoam 2>&1 || { tail log.sphWaveFoam; fail "sphWaveFoam (still water)"; }
grep -q "wallTreatment *mdbc" log.sphWaveFoam || fail "the log does not show the mdbc wall treatment"
"$PY" "$SRC/tests/cases/checkHydrostatic.py" . 0.5 2 0.5

# (b)
"$SRC/tutorials/flapWaveTank/makeCase" 0.25 -resolution 10 -periods 1 -o "$WORK/straight" > /dev/null
cd "$WORK/straight"
setEntry system/controlDict endTime 0.02
setEntry system/controlDict writeInterval 0.01
echo "$mdbcEntry" >> system/sphSchemes
blockParticles > log.blockParticles
# Between the halves: the offsets travel with the written time, and 0/'s are removed so
# that the restart must read them from 0.01.
offsetsWritten() {
    [ -f 0.01/ghostOffset ] || fail "no 0.01/ghostOffset written with the time"
    # The written offsets are blockParticles' (by id, at the reference pose): the same numbers.
    diff <(grep -v location 0/ghostOffset) <(grep -v location 0.01/ghostOffset) > /dev/null ||
        fail "0.01/ghostOffset differs from 0/ghostOffset"
    rm 0/ghostOffset
}
stopAndContinue "$WORK/straight" "$WORK/stopped" offsetsWritten
# Without any ghost offsets the run stops at once and names the file.
rm -rf "$WORK/none" && cp -r "$WORK/straight" "$WORK/none" && cd "$WORK/none" && rm -rf 0.01 0.02 0/ghostOffset
if sphWaveFoam > log.sphWaveFoam 2>&1; then fail "ran without 0/ghostOffset"; fi
grep -q "0/ghostOffset" log.sphWaveFoam || { cat log.sphWaveFoam; fail "the error does not name 0/ghostOffset"; }
echo OK
