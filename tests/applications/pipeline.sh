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
f=$(err frequency_Hz); e=$(err energy_J_m2); k=$(err energyKinetic_J_m2)
[ -n "$f" ] && [ -n "$e" ] && [ -n "$k" ] || fail "missing frequency or energy error in $file"
awk -v f="$f" 'BEGIN { exit !(f < 0.1) }' || fail "frequency error $f % >= 0.1 %"
awk -v e="$e" 'BEGIN { exit !(e < 3) }' || fail "energy error $e % >= 3 %"
# 2 x kinetic: the same lattice error (equipartition holds for each half, testParticleEnergy.C).
awk -v e="$k" 'BEGIN { exit !(e < 3) }' || fail "2 x kinetic energy error $k % >= 3 %"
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
