#!/bin/bash
#------------------------------------------------------------------------------
# pipeline.sh BIN CASE
#   probeWaves -case C -stdout | waveEnergy -case C -
# must give the same table1.csv as
#   probeWaves -case C; waveEnergy -case C postProcessing/probeWaves/<t>/surfaceElevation.dat
# CASE is the linear-wave case of PipelineCase.writesALinearWaveCase (the fixture):
# also checks, end to end, the frequency (< 0.1 %) and the particles' energy against
# rho g H^2/8 (< 3 %: the lattice at lambda/dx = 20 is 1.6 % low, see testParticleEnergy.C),
# and, when matplotlib is there, that the plots are made.
#------------------------------------------------------------------------------
set -euo pipefail
bin="$1"; case="$2"
window="0 10"      # clipped to the record: its 3 whole periods (the ramp is none)
fail() { echo "pipeline.sh: FAIL: $*" >&2; exit 1; }

rm -rf "$case/postProcessing"
"$bin/probeWaves" -case "$case" -stdout 2> "$case/log.probeWaves.stdout" \
    | "$bin/waveEnergy" -case "$case" - -window "$window" -noPlots > "$case/log.waveEnergy.stdin"
piped="$case/postProcessing/waveEnergy/0/table1.csv"
[ -f "$piped" ] || fail "no $piped"
cp "$piped" "$case/table1.piped.csv"

rm -rf "$case/postProcessing"
"$bin/probeWaves" -case "$case" > "$case/log.probeWaves"
t=$(ls "$case/postProcessing/probeWaves")
[ "$t" = "0" ] || fail "probeWaves wrote postProcessing/probeWaves/$t, expected 0"
"$bin/waveEnergy" -case "$case" "$case/postProcessing/probeWaves/$t/surfaceElevation.dat" -window "$window" \
    > "$case/log.waveEnergy"
file="$case/postProcessing/waveEnergy/$t/table1.csv"
cmp "$case/table1.piped.csv" "$file" || { diff "$case/table1.piped.csv" "$file" >&2; fail "the tables differ"; }
echo "pipeline.sh: identical tables:"; cat "$file"

err() { awk -F, -v q="$1" '$1 == q { print ($4 < 0 ? -$4 : $4) }' "$file"; }
f=$(err frequency_Hz); k=$(err energyKinetic_J_m2)
[ -n "$f" ] && [ -n "$k" ] || fail "missing frequency or energy error in $file"
awk -v f="$f" 'BEGIN { exit !(f < 0.1) }' || fail "frequency error $f % >= 0.1 %"
# 2 x kinetic: the lattice error of the exact Airy particles (testParticleEnergy.C).
awk -v e="$k" 'BEGIN { exit !(e < 3) }' || fail "2 x kinetic energy error $k % >= 3 %"
# E_SPH = kinetic + rho g <eta^2>/2 at the gauge: for this sinusoid <eta^2> = H^2/8 with the
# gauge's zero-crossing H, so E_SPH = (2 x kinetic)/2 + (rho g H^2/8 of the measured H)/2
# within 1 % (the gauge reads H 7 % low here, H = 0.4 dx: it is the gauge's H that counts).
val() { awk -F, -v q="$1" -v c="$2" '$1 == q { print $c }' "$file"; }
E=$(val energy_J_m2 3); K2=$(val energyKinetic_J_m2 3); Em=$(val energyMeasuredH_J_m2 2)
awk -v E="$E" -v K="$K2" -v M="$Em" 'BEGIN { r = E / (K / 2 + M / 2) - 1; exit !(E != "" && r < 0.01 && r > -0.01) }' \
    || fail "E_SPH = $E J/m^2 is not kinetic + rho g <eta^2>/2 ($K2/2 + $Em/2)"
grep -qiw nan "$file" "$case/log.waveEnergy" && fail "NaN printed"

if /usr/bin/python3 -c 'import matplotlib' 2>/dev/null; then
    for p in elevation spectrum profile; do
        [ -s "$case/postProcessing/waveEnergy/$t/$p.png" ] || fail "no $p.png"
    done
    grep -q "Plot   .*profile.png" "$case/log.waveEnergy" || fail "the plot paths are not printed"
else
    echo "pipeline.sh: matplotlib missing, plots not checked"
fi
echo "pipeline.sh: OK"
