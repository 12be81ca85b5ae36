#!/bin/bash
# Every correction is a real switch: with it off, the particles after 30 steps differ
# from the run with everything on (the paper preset).
. "$(dirname "$0")/caseFunctions" "$1" "$2" switches
"$SRC/tutorials/flapWaveTank/makeCase" 0.25 -resolution 10 -periods 1 -preset paper -o "$WORK/base" > /dev/null
cd "$WORK/base"
sed -i 's/^writeControl .*/writeControl    timeStep;/; s/^writeInterval .*/writeInterval   30;/; s/^endTime .*/endTime 0.012;/' system/controlDict
blockParticles > log.blockParticles
run() {   # run NAME "extra sphSchemes lines"
    rm -rf "$WORK/$1"; cp -r "$WORK/base" "$WORK/$1"
    local key=${2%% *}
    ( cd "$WORK/$1" && { [ -z "$key" ] || sed -i "/^$key[[:space:]]/d" system/sphSchemes; } \
      && printf '%s\n' "$2" >> system/sphSchemes && sphWaveFoam > log.sphWaveFoam 2>&1 ) || fail "$1"
    local last; last=$(cd "$WORK/$1" && ls -d [0-9]* | sort -g | tail -n 1)
    [ "$last" != 0 ] && echo "$WORK/$1/$last/particles.vtp"
}
ref=$(run paper "")
[ -n "$ref" ] || fail "no time written after 30 steps"
for off in "kernelGradientCorrection { type none; }" "densityFilter { type none; }" \
           "freeSurfaceVelocityCorrection { type none; }" "shifting { type none; }" \
           "viscosity { type none; }" "massRule constant;" "wallTreatment { type adami; }" \
           "kernel wendlandC2;" "densityDiffusion { type fourtakas; }"; do
    name=$(echo "$off" | tr -cd 'a-zA-Z')
    other=$(run "$name" "$off")
    cmp -s "$ref" "$other" && fail "'$off' does not change the result"
    echo "changes the result: $off"
done
echo OK
