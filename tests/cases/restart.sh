#!/bin/bash
# A run stopped at a write time and continued with startFrom latestTime gives, for the
# same thread count, particles bit-identical to a run that never stopped.
. "$(dirname "$0")/caseFunctions" "$1" "$2" restart
"$SRC/tutorials/flapWaveTank/makeCase" 0.25 -resolution 10 -periods 1 -preset paper -o "$WORK/straight" > /dev/null
cd "$WORK/straight"
# The flap and all of the paper's corrections are in play; 2 writes of 60 steps each.
setEntry system/controlDict endTime 0.02
setEntry system/controlDict writeInterval 0.01
blockParticles > log.blockParticles
stopAndContinue "$WORK/straight" "$WORK/stopped"

# The default preset: its continuity correction's running mean is a particle's state, written
# with every time and read back (without it the restarted run starts the mean from 0 and
# differs). An averaging time of a few steps makes the mean matter within the 0.02 s.
"$SRC/tutorials/flapWaveTank/makeCase" 0.25 -resolution 10 -periods 1 -o "$WORK/straightDefault" > /dev/null
cd "$WORK/straightDefault"
setEntry system/controlDict endTime 0.02
setEntry system/controlDict writeInterval 0.01
echo 'kernelGradientCorrection { type bonetLok; apply continuity; meanTime 0.002; }' >> system/sphSchemes
blockParticles > log.blockParticles
checkMean() { grep -q continuityCorrectionMean 0.01/particles.vtp || fail "0.01/particles.vtp holds no continuityCorrectionMean"; }
stopAndContinue "$WORK/straightDefault" "$WORK/stoppedDefault" checkMean
echo OK
