#!/bin/bash
# Dam break against experiment: the tutorial's Koshizuka & Oka (1996) / Martin & Moyce (1952)
# n^2 = 2 column at its default dx = L/20 (800 fluid particles, seconds), with the tutorial's
# method, until the front has reached the right wall and run up it (t = 0.3 s, T = 3.5).
# Asserts (checkDamBreak.py): (a) the surge front within the experiments' band (see there),
# (b) no fluid particle outside the box at any written time, (c) no blow-up: exit code 0,
# the end time written, finite fields, speeds below twice the Ritter front speed, particles kept;
# (d) densities within the weakly compressible band and the volume kept.
. "$(dirname "$0")/caseFunctions" "$1" "$2" damBreak
cp -r "$SRC/tutorials/damBreak/"{system,constant} "$WORK/"
cd "$WORK"
setEntry system/controlDict writeInterval 0.02
blockParticles > log.blockParticles
rc=0; sphWaveFoam > log.sphWaveFoam 2>&1 || rc=$?
[ $rc -eq 0 ] || tail -n 5 log.sphWaveFoam
"$PY" "$SRC/tests/cases/checkDamBreak.py" . "$SRC/tutorials/damBreak/experiments" 0.3 $rc
