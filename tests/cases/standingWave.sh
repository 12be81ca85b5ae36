#!/bin/bash
# A standing wave rings at the dispersion relation's frequency and loses amplitude, not gains
# it: the tutorial's tank (four wavelengths, kd = pi, A = 5 mm) at lambda/40, the default
# tutorial's resolution, for 10 periods; f within 1 % of omega^2 = g k tanh kd at every
# gauge, the damping per period between 0 (a scheme that feeds the wave fails) and 4 %
# (the default, with the continuity equation's gradient correction, measures 2.2-2.7 % here
# on 2026-12-25; without it, `kernelGradientCorrection { type none; }`, 5.3-5.7 %, which
# fails). At lambda/25 the corrected scheme rings 1.2 % slow (f 0.988; 0.9985 at lambda/40,
# 1.0007 at lambda/50: docs/validation.md), outside the 1 %: the test runs where the
# tutorials do.
. "$(dirname "$0")/caseFunctions" "$1" "$2" standingWave
cp -r "$SRC/tutorials/standingWave/"{system,constant} "$WORK/"
cd "$WORK"
setEntry system/blockParticlesDict dx 0.00625
wave="-amplitude 0.005 -waveLength 0.25"
blockParticles > log.blockParticles
"$PY" "$SRC/tutorials/standingWave/setStandingWave.py" . $wave > log.setStandingWave || fail "setStandingWave"
sphWaveFoam > log.sphWaveFoam 2>&1 || { tail log.sphWaveFoam; fail "sphWaveFoam"; }
"$PY" "$SRC/tutorials/standingWave/standingWave.py" . $wave -check 0.01 0 0.04
# The energy budget closes: what the wave loses leaves the tank's mechanical energy (the
# density diffusion dissipates it: the default measures a ratio of 1.31 here on 2026-12-25),
# and the total never grows. A scheme that kept the wave's energy as other motion (the ratio
# falls towards 0), or whose noise takes energy of its own (the continuity correction on the
# whole free surface: 2.4 at lambda/50), or that feeds energy, fails.
"$PY" "$SRC/tutorials/standingWave/energyBudget.py" . -waveLength 0.25 -check 0.8 1.5
