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
cp -r "$WORK/straight" "$WORK/stopped"
sphWaveFoam > log.sphWaveFoam 2>&1 || fail "straight run"
cd "$WORK/stopped"
setEntry system/controlDict endTime 0.01
sphWaveFoam > log.sphWaveFoam.1 2>&1 || fail "first half"
[ -d 0.01 ] || fail "no time 0.01 written"
setEntry system/controlDict endTime 0.02
sphWaveFoam > log.sphWaveFoam.2 2>&1 || fail "second half"
grep -q "Restart at time 0.01" log.sphWaveFoam.2 || fail "the second run did not restart from 0.01"
cmp "$WORK/straight/0.02/particles.vtp" "$WORK/stopped/0.02/particles.vtp" || fail "restarted run differs from the straight run"
# The comparison has teeth: the two halves' end states differ from each other.
cmp -s "$WORK/stopped/0.01/particles.vtp" "$WORK/stopped/0.02/particles.vtp" && fail "nothing moved"
echo OK
