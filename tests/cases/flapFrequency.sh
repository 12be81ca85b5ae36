#!/bin/bash
# The default tutorial (lambda = 0.25 m, 15 periods, its default resolution) against linear
# theory computed by checkFlapWaves.py from the case's dictionaries: the frequency at the
# gauge (x = 2 lambda, in waveEnergy's window) within 1 % of the dispersion relation's, the
# flap's angle amplitude (fitted to its particles) within 1 % of linear flap theory for the
# target H, and H at the gauge within 0.55 .. 1.10 of the target.
# It fails on a broken wavemaker (scratch copies at lambda/15): the doubled stroke of
# strokeConvention paper gave theta0 = 3.40 deg against 1.70, H = 0.42 of the target (the
# wave breaks) and f -6.6 %; a flap with theta0 = 0 in the code gave no wave for waveEnergy
# and theta0 = 0.
. "$(dirname "$0")/caseFunctions" "$1" "$2" flapFrequency
"$SRC/tutorials/flapWaveTank/makeCase" 0.25 -o "$WORK/case" > /dev/null
cd "$WORK/case"
blockParticles > log.blockParticles
sphWaveFoam > log.sphWaveFoam 2>&1 || { tail log.sphWaveFoam; fail "sphWaveFoam"; }
waveEnergy -noPlots > log.waveEnergy 2>&1 || { tail log.waveEnergy; fail "waveEnergy"; }
table=$(ls postProcessing/waveEnergy/*/table1.csv | tail -n 1)
"$PY" "$SRC/tests/cases/checkFlapWaves.py" . "$table"
