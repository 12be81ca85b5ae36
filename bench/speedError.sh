#!/bin/bash
#------------------------------------------------------------------------------
# Speed against error: the flap tank (lambda = 0.25 m) at several resolutions and
# scheme choices. For each run: wall time, particle-steps per second, and the errors
# waveEnergy reports (frequency, wave height against the target, energy, decay).
#
#   bench/speedError.sh [-periods P] [-o DIR] [RUN ...]
#
#   RUN   name:resolution:"sphSchemes lines"   (default: the study below: the default
#         preset at five resolutions, then one choice changed at a time at lambda/25,
#         the blended gradient correction at lambda/40, and the former sound speed
#         40 x celerity at lambda/25)
# Writes DIR/speedError.csv, DIR/speedError.md and DIR/speedError.png (error against
# wall time, one point per run, the Pareto front marked).
#------------------------------------------------------------------------------
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"; root="$here/.."
periods=12; out="${SWF_BENCH_DIR:-/tmp/swfBench}/speedError"; runs=()
while [ $# -gt 0 ]; do
    case "$1" in
        -periods) periods="$2"; shift 2 ;;
        -o) out="$2"; shift 2 ;;
        *) runs+=("$1"); shift ;;
    esac
done
if [ ${#runs[@]} -eq 0 ]; then
    runs=(
        "default-R20:20:"
        "default-R25:25:"
        "default-R30:30:"
        "default-R40:40:"
        "default-R50:50:"
        "paper-R25:25:preset paper;"
        "laminar-R25:25:viscosity { type laminar; }"
        "predictorCorrector-R25:25:timeIntegration { type predictorCorrector; }"
        "clampDensity-R25:25:wallTreatment { type dynamic; clampDensity yes; }"
        "fourtakas-R25:25:densityDiffusion { type fourtakas; delta 0.1; }"
        "quintic-R25:25:kernel quintic; smoothingLengthRatio 1.33;"
        "gradientCorrection-R25:25:kernelGradientCorrection { type bonetLok; pressureGradient split; supportMeasure moments; fullSupportFraction 0.9; blendFraction 0.1; }"
        "gradientCorrection-R40:40:kernelGradientCorrection { type bonetLok; pressureGradient split; supportMeasure moments; fullSupportFraction 0.9; blendFraction 0.1; }"
        "c0celerity40-R25:25:soundSpeed { reference waveCelerity; coefficient 40; }"
    )
fi
bin="${SWF_BUILD_DIR:-$root/build}/bin"
mkdir -p "$out"
csv="$out/speedError.csv"
echo "run,resolution,particles,steps,wallSeconds,particleStepsPerSecond,fError,heightError,energyError,decay" > "$csv"
for spec in "${runs[@]}"; do
    IFS=: read -r name res schemes <<< "$spec"
    case="$out/$name"
    "$root/tutorials/flapWaveTank/makeCase" 0.25 -resolution "$res" -periods "$periods" -o "$case" > /dev/null
    (
        cd "$case"
        if [ -n "$schemes" ]; then
            for key in $(printf '%s\n' "$schemes" | grep -o '^[a-zA-Z]*\|; *[a-zA-Z]* *{' | tr -d ';{ '); do
                sed -i "/^$key[[:space:]]/d" system/sphSchemes
            done
            printf '%s\n' "$schemes" >> system/sphSchemes
        fi
        "$bin/blockParticles" > log.blockParticles
        start=$(date +%s.%N)
        "$bin/sphWaveFoam" > log.sphWaveFoam 2>&1 || echo "  $name: sphWaveFoam failed (see $case/log.sphWaveFoam)"
        end=$(date +%s.%N)
        "$bin/waveEnergy" -noPlots > log.waveEnergy 2>&1 || echo "  $name: waveEnergy failed"
        table=$(ls -d postProcessing/waveEnergy/*/table1.csv 2>/dev/null | tail -n 1 || true)
        val() { [ -n "$table" ] && awk -F, -v q="$1" '$1 ~ q { print $4; exit }' "$table" || echo ""; }
        decay=$(ls -d postProcessing/waveEnergy/*/decay.csv 2>/dev/null | tail -n 1 || true)
        dec=$([ -n "$decay" ] && awk -F, 'NR > 1 { last = $4 } END { print last }' "$decay" || echo "")
        n=$(awk '/^Particles/ { print $2; exit }' log.sphWaveFoam)
        steps=$(awk '/^End:/ { print $2 }' log.sphWaveFoam)
        wall=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.1f", b - a }')
        rate=$(awk -v n="$n" -v s="$steps" -v w="$wall" 'BEGIN { if (w > 0) printf "%.4g", n * s / w }')
        hErr=$(val '^waveHeight_m')
        # Energy error of rho g H^2/8 with the measured H against the target: (1 + e)^2 - 1.
        eErr=$([ -n "$hErr" ] && awk -v e="$hErr" 'BEGIN { printf "%.4g", 100 * ((1 + e / 100)^2 - 1) }' || echo "")
        echo "$name,$res,$n,$steps,$wall,$rate,$(val '^frequency_Hz'),$hErr,$eErr,$dec" >> "$csv"
        echo "$name: $(tail -n 1 "$csv")"
    )
done
/usr/bin/python3 "$here/plotSpeedError.py" "$csv" "$out"
