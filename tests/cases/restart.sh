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
echo OK
