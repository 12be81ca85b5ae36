#!/bin/bash
# A short flap run at coarse resolution: the gauge's wave frequency matches the flap's
# within 1 % (the dispersion relation's f for lambda = 0.25 m is 2.499 Hz).
. "$(dirname "$0")/caseFunctions" "$1" "$2" flapFrequency
"$SRC/tutorials/flapWaveTank/makeCase" 0.25 -resolution 20 -periods 8 -o "$WORK/case" > /dev/null
cd "$WORK/case"
blockParticles > log.blockParticles
sphWaveFoam > log.sphWaveFoam 2>&1 || { tail log.sphWaveFoam; fail "sphWaveFoam"; }
# Column 3 is the gauge at x = lambda, which the waves reach first (after about 3 periods).
"$PY" "$SRC/tests/cases/checkFrequency.py" postProcessing/gauges/0/surfaceElevation.dat 0.400154 3 3
