#!/bin/bash
# Still water stays still: the hydrostatic tank for 2 s (the tutorial runs 20 s) with its scheme.
# Bottom pressure within 2 % of rho g (d - z), largest speed below 1 % of sqrt(g d),
# no particle through a wall, the fluid ids of the start at every time, the pressure fit
# rho g (d_eff - z) with the right weight and level, and the volume sum m/rho kept (checkHydrostatic.py).
. "$(dirname "$0")/caseFunctions" "$1" "$2" hydrostaticTank
cp -r "$SRC/tutorials/hydrostaticTank/"{system,constant} "$WORK/"
cd "$WORK"
setEntry system/controlDict endTime 2
setEntry system/controlDict writeInterval 0.5
blockParticles > log.blockParticles
sphWaveFoam > log.sphWaveFoam 2>&1 || { tail log.sphWaveFoam; fail "sphWaveFoam"; }
"$PY" "$SRC/tests/cases/checkHydrostatic.py" . 0.5 2 0.5
