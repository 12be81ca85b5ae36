#!/bin/bash
# Every scheme switch does what it says, on the flap tank at lambda/10 after 30 steps
# (compareRuns.py compares the particles of two runs by id):
# (a) "off" is the scheme without it: the default preset with its continuity correction and
#     every absent correction written out gives the same particles bit for bit; a correction built
#     with a coefficient that makes it a no-op (ozbulut epsilon 0; bonetLok sparing every
#     particle, fullSupportFraction 2) gives the particles of `type none`.
# (b) a switch that is on changes the flow beyond round-off (the fluid's largest pressure difference at
#     least 1e-9 rho0 g d, 4 orders above round-off) but within what 30 small steps allow (below 0.5 rho0 g d, positions
#     within 0.1 dx), against the paper preset with everything on.
# (c) the mass rule has its consequence: numberDensity masses (the paper's, m_i = rho_i /
#     sum_j W_ij) make the surface row heavier than the interior by a truncated support's
#     factor (at least 1.1), constant masses keep it within 1 % (the hydrostatic rho dx^2).
. "$(dirname "$0")/caseFunctions" "$1" "$2" switches
compare() { "$PY" "$SRC/tests/cases/compareRuns.py" "$@"; }
base() {   # base NAME PRESET: the case, 30 steps, particles written at the end
    "$SRC/tutorials/flapWaveTank/makeCase" 0.25 -resolution 10 -periods 1 -preset "$2" -o "$WORK/$1" > /dev/null
    ( cd "$WORK/$1" && sed -i 's/^writeControl .*/writeControl    timeStep;/; s/^writeInterval .*/writeInterval   30;/; s/^endTime .*/endTime 0.012;/' system/controlDict \
      && blockParticles > log.blockParticles ) || fail "blockParticles for $1"
}
run() {    # run NAME BASE "sphSchemes entry" ...: a copy of BASE with these entries; prints its particles
    local name=$1 from=$2; shift 2
    rm -rf "$WORK/$name"; cp -r "$WORK/$from" "$WORK/$name"
    local e
    for e in "$@"; do
        sed -i "/^${e%% *}[[:space:]]/d" "$WORK/$name/system/sphSchemes"
        printf '%s\n' "$e" >> "$WORK/$name/system/sphSchemes"
    done
    ( cd "$WORK/$name" && sphWaveFoam > log.sphWaveFoam 2>&1 ) || fail "$name: sphWaveFoam (see $WORK/$name/log.sphWaveFoam)"
    local last; last=$(cd "$WORK/$name" && ls -d [0-9]* | sort -g | tail -n 1)
    [ "$last" != 0 ] || fail "$name: no time written after 30 steps"
    echo "$WORK/$name/$last/particles.vtp"
}
base defaultCase default
base paperCase paper

# (a)
def=$(run default defaultCase)
explicit=$(run defaultExplicitNone defaultCase "kernelGradientCorrection { type bonetLok; apply continuity; meanPeriods 0.25; }" "densityFilter { type none; }" \
           "freeSurfaceVelocityCorrection { type none; }" "shifting { type none; }")
echo "default preset, absent corrections written as type none:"
compare "$def" "$explicit" identical || fail "writing out 'type none' changed the default preset's result"
for pair in "freeSurfaceVelocityCorrection { type ozbulut; epsilon 0; }|freeSurfaceVelocityCorrection { type none; }" \
            "kernelGradientCorrection { type bonetLok; fullSupportFraction 2; }|kernelGradientCorrection { type none; }" \
            "kernelGradientCorrection { type bonetLok; apply continuity; fullSupportFraction 2; }|kernelGradientCorrection { type none; }" \
            "kernelGradientCorrection { type bonetLok; apply continuity; meanTime 0.4; fullSupportFraction 2; }|kernelGradientCorrection { type none; }"; do
    on=$(run noOpOn paperCase "${pair%%|*}"); off=$(run noOpOff paperCase "${pair##*|}")
    echo "paper preset, '${pair%%|*}' against '${pair##*|}':"
    compare "$on" "$off" identical || fail "'${pair%%|*}' is not the same as '${pair##*|}'"
done

# (b)
ref=$(run paper paperCase)
for off in "kernelGradientCorrection { type none; }" "densityFilter { type none; }" \
           "freeSurfaceVelocityCorrection { type none; }" "shifting { type none; }" \
           "viscosity { type none; }" "viscosity { type laminarWallArtificial; alpha 0.1; }" \
           "massRule constant;" "wallTreatment { type adami; }" \
           "kernel wendlandC2;" "densityDiffusion { type fourtakas; }" \
           "kernelGradientCorrection { type bonetLok; pressureGradient split; }" \
           "kernelGradientCorrection { type bonetLok; supportMeasure moments; fullSupportFraction 0.9; blendFraction 0.1; }" \
           "kernelGradientCorrection { type bonetLok; apply continuity; }" \
           "kernelGradientCorrection { type bonetLok; apply continuity; meanPeriods 0.25; }" \
           "wallTreatment { type dynamic; clampDensity yes; bodies { type mdbc; clampDensity yes; } }"; do
    other=$(run "$(echo "$off" | tr -cd 'a-zA-Z')" paperCase "$off")
    echo "paper preset with '$off':"
    compare "$ref" "$other" differ 1e-9 0.5 0.1 || fail "'$off' does not change the flow as a switch should"
done

# (c)
echo "mass rule numberDensity (the paper's):"
compare "$ref" "$ref" massRatio 1.1 10 || fail "numberDensity masses do not weigh the surface row more"
echo "mass rule constant:"
compare "$ref" "$WORK/massRuleconstant/$(basename "$(dirname "$ref")")/particles.vtp" massRatio 0.99 1.01 \
    || fail "constant masses are not uniform"
echo OK
