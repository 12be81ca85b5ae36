#!/bin/bash
# The default tutorial (lambda = 0.25 m, dx = lambda/25, 15 periods): the wave frequency
# at the gauge (x = 2 lambda), in the window waveEnergy chooses after the ramp and the
# wave front and before the beach reflection returns, matches the flap's within 1 %.
. "$(dirname "$0")/caseFunctions" "$1" "$2" flapFrequency
"$SRC/tutorials/flapWaveTank/makeCase" 0.25 -o "$WORK/case" > /dev/null
cd "$WORK/case"
blockParticles > log.blockParticles
sphWaveFoam > log.sphWaveFoam 2>&1 || { tail log.sphWaveFoam; fail "sphWaveFoam"; }
waveEnergy -noPlots > log.waveEnergy 2>&1 || { tail log.waveEnergy; fail "waveEnergy"; }
table=$(ls postProcessing/waveEnergy/*/table1.csv | tail -n 1)
err=$(awk -F, '$1 ~ /^frequency/ { print $4 }' "$table")
echo "frequency error $err %"
awk -v e="$err" 'BEGIN { exit !(e != "" && e + 0 > -1 && e + 0 < 1) }' || fail "frequency off by more than 1 % ($err %)"
# The gauge saw a wave at all (a still tank would also match no frequency).
H=$(awk -F, '$1 ~ /^waveHeight_m/ { print $3 }' "$table")
awk -v h="$H" 'BEGIN { exit !(h > 0.002) }' || fail "no wave at the gauge (H = $H m)"
echo OK
