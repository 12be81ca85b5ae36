# The bad-input catalogue, sourced by badInput.sh: one function bad_<name> per ctest test
# (tests/badInput/CMakeLists.txt lists them from this file). Each prepares a copy of the
# base case, makes one change, runs one application and states what must come out.
# shellcheck shell=bash

CD=system/controlDict
BP=system/blockParticlesDict
WP=constant/waveProperties
TP=constant/transportProperties

# -- system/controlDict ---------------------------------------------------------------

bad_controlDictUnknownKeyword() {
    prepare; edit $CD 's/^writeInterval /writeIntervall /'
    run sphWaveFoam; expectError
    expectWhere $CD writeIntervall; expectIn "did you mean 'writeInterval'"
}
bad_controlDictOpenFoamKeyword() {
    prepare; edit $CD 's/^timePrecision .*/&\ndeltaT 0.001;/'
    run sphWaveFoam; expectError
    expectWhere $CD deltaT; expectIn "OpenFOAM's deltaT is not used" "timeStep { CFL"
}
bad_endTimeNegative() {
    prepare; edit $CD 's/^endTime .*/endTime -1;/'
    run sphWaveFoam; expectError
    expectWhere $CD endTime; expectIn "must be after startTime 0, found -1"
}
bad_endTimeAtStartTime() {
    prepare; edit $CD 's/^startFrom .*/startFrom startTime;/' 's/^endTime .*/endTime 0;/'
    run sphWaveFoam; expectError
    expectWhere $CD endTime; expectIn "nothing would run"
}
# At or after endTime on a restart there is nothing to do: exit 0, as OpenFOAM, but say so.
bad_endTimeBelowRestart() {
    prepare ran; edit $CD 's/^endTime .*/endTime 0.001;/'
    run sphWaveFoam; expectStatus 0
    expectIn "the latest time 0.002" "is at or after endTime 0.001" "system/controlDict:19" "nothing to do"
}
bad_endTimeAtRestart() {
    prepare ran
    run sphWaveFoam; expectStatus 0
    expectIn "the latest time 0.002" "system/controlDict:19): nothing to do; raise endTime"
}
bad_startTimeWithoutFolder() {
    prepare; edit $CD 's/^startFrom .*/startFrom startTime;/' 's/^startTime .*/startTime 0.5;/'
    run sphWaveFoam; expectError
    expectWhere $CD startTime; expectIn "no time folder 0.5"
}
bad_startFromUnknownWord() {
    prepare; edit $CD 's/^startFrom .*/startFrom lastTime;/'
    run sphWaveFoam; expectError
    expectWhere $CD startFrom; expectIn "latestTime"
}
bad_stopAtUnknownWord() {
    prepare; edit $CD 's/^stopAt .*/stopAt writeNow;/'
    run sphWaveFoam; expectError
    expectWhere $CD stopAt; expectIn "endTime"
}
bad_writeIntervalZero() {
    prepare; edit $CD 's/^writeInterval .*/writeInterval 0;/'
    run sphWaveFoam; expectError
    expectWhere $CD writeInterval; expectIn "must be positive"
}
bad_writeIntervalStepsNotWhole() {
    prepare; edit $CD 's/^writeControl .*/writeControl timeStep;/' 's/^writeInterval .*/writeInterval 2.5;/'
    run sphWaveFoam; expectError
    expectWhere $CD writeInterval; expectIn "whole number"
}
bad_writeControlUnknownWord() {
    prepare; edit $CD 's/^writeControl .*/writeControl clockTime;/'
    run sphWaveFoam; expectError
    expectWhere $CD writeControl; expectIn "adjustableRunTime" "timeStep"
}
bad_timePrecisionZero() {
    prepare; edit $CD 's/^timePrecision .*/timePrecision 0;/'
    run sphWaveFoam; expectError
    expectWhere $CD timePrecision; expectIn "between 1 and 17"
}
bad_maxDeltaTNegative() {
    prepare; edit $CD 's/^timePrecision .*/&\nmaxDeltaT -1;/'
    run sphWaveFoam; expectError
    expectWhere $CD maxDeltaT; expectIn "must be positive"
}
# timePrecision 1 cannot tell 0.01 from 0.012: raised, with a warning; one time per folder.
bad_timePrecisionTooSmall() {
    prepare
    edit $CD 's/^startFrom .*/startFrom startTime;/' 's/^endTime .*/endTime 0.02;/' \
        's/^writeInterval .*/writeInterval 0.002;/' 's/^timePrecision .*/timePrecision 1;/'
    run sphWaveFoam; expectStatus 0; allowChanges
    expectIn "system/controlDict:22: timePrecision 1 cannot name the write times apart" "using timePrecision 2"
    checkOneTimePerFolder 11
}
# writeControl timeStep: the write times are not known in advance; raised at the write.
# (8 steps of the default's dt = 0.4 h / c0 = 8e-4 s at rest.)
bad_timePrecisionTooSmallTimeStep() {
    prepare
    edit $CD 's/^startFrom .*/startFrom startTime;/' 's/^endTime .*/endTime 0.0064;/' \
        's/^writeControl .*/writeControl timeStep;/' 's/^writeInterval .*/writeInterval 1;/' \
        's/^timePrecision .*/timePrecision 1;/'
    run sphWaveFoam; expectStatus 0; allowChanges
    expectIn "system/controlDict:22: timePrecision 1 cannot name the write time" "using timePrecision 2"
    checkOneTimePerFolder 9
}
# N time folders (0 included), each holding the time its name says (to half a write interval).
checkOneTimePerFolder() {
    local n; n=$(cd "$CASE" && ls -d [0-9]* | grep -c -v -E '\.(tmp|old)')
    [ "$n" -eq "$1" ] || fail "$n time folders, expected $1: $(cd "$CASE" && ls -d [0-9]* | tr '\n' ' ')"
    local d v
    for d in $(cd "$CASE" && ls -d [0-9]* | grep -v '^0$'); do
        v=$(sed -n 's/^value[[:space:]]*\([^;]*\);/\1/p' "$CASE/$d/uniform/time")
        awk -v n="$d" -v v="$v" 'BEGIN { exit !(n - v < 5e-4 && v - n < 5e-4) }' ||
            fail "folder $d holds time $v"
    done
}

# -- function objects of controlDict ----------------------------------------------------

bad_gaugeOutsideTheTank() {
    prepare; edit $CD 's/^\( *x  *\)(0.5 0.5625);/\1(0.5 3);/'
    run sphWaveFoam; expectError
    expectWhere $CD x; expectIn "gauge 1 at x = 3 m does not stand over the water; valid: "
}
bad_gaugeLineOutsideTheTank() {
    prepare; edit $CD 's/line            { start 0.25;/line            { start -0.5;/'
    run sphWaveFoam; expectError
    expectWhere $CD start '^ *line '; expectIn "x = -0.5 m does not stand over the water"
}
bad_gaugeLineNoPoints() {
    prepare; edit $CD 's/nPoints 7;/nPoints 0;/'
    run sphWaveFoam; expectError
    expectWhere $CD nPoints '^ *line '; expectIn "between 1 and 10000"
}
bad_sampleIntervalNegative() {
    prepare; edit $CD 's/^\( *sampleInterval  *\)[^;]*;/\1-0.01;/'
    run sphWaveFoam; expectError
    expectWhere $CD sampleInterval; expectIn "must be 0 (every time step) or a positive interval"
}
bad_sampleIntervalBelowTheStep() {
    prepare; edit $CD 's/^\( *sampleInterval  *\)[^;]*;/\11e-9;/'
    run sphWaveFoam; expectError
    expectWhere $CD sampleInterval; expectIn "far below the time step" "valid: 0 (every step) or at least"
}
bad_gaugeUnknownKeyword() {
    prepare; edit $CD 's/^\( *\)sampleInterval /\1sampleIntervall /'
    run sphWaveFoam; expectError
    expectWhere $CD sampleIntervall; expectIn "did you mean 'sampleInterval'"
}
bad_gaugeStillWaterLevelOutsideTheTank() {
    prepare; edit $CD 's/^\( *sampleInterval .*\)/\1\n        stillWaterLevel 5;/'
    run sphWaveFoam; expectError
    expectWhere $CD stillWaterLevel; expectIn "lies outside the tank; valid: "
}
bad_functionObjectUnknownType() {
    prepare; edit $CD 's/type            waveGauges;/type            waveGauge;/'
    run sphWaveFoam; expectError
    expectWhere $CD type '^ *type  *waveGauge;'; expectIn "waveGauges" "surgeFront" "waveBreaking"
}
bad_functionObjectNotADictionary() {
    prepare; edit $CD 's/^    gauges$/    probes 1;\n    gauges/'
    run sphWaveFoam; expectError
    expectWhere $CD probes; expectIn "a function object is a dictionary"
}
# After the gauges: a bad entry stops the run before any function object writes.
bad_surgeFrontTooManyParticles() {
    prepare; edit $CD '/^functions/,/^}/ s/^}$/    front { type surgeFront; minParticles 20; }\n}/'
    run sphWaveFoam; expectError
    expectWhere $CD minParticles '^ *front '; expectIn "between 1 and 13"
}
bad_surgeFrontBottomOutsideTheTank() {
    prepare; edit $CD 's/^    gauges$/    front { type surgeFront; bottom -3; }\n    gauges/'
    run sphWaveFoam; expectError
    expectWhere $CD bottom '^ *front '; expectIn "lies outside the tank"
}
bad_waveBreakingBeyondTheWater() {
    prepare; edit $CD 's/^    gauges$/    breaking { type waveBreaking; xMin 100; }\n    gauges/'
    run sphWaveFoam; expectError
    expectWhere $CD xMin '^ *breaking '; expectIn "lies beyond the water"
}
bad_waveBreakingNegativeCrestHeight() {
    prepare; edit $CD 's/^    gauges$/    breaking { type waveBreaking; crestHeight -0.1; }\n    gauges/'
    run sphWaveFoam; expectError
    expectWhere $CD crestHeight '^ *breaking '; expectIn "must be at least 0"
}

# -- constant/ ----------------------------------------------------------------------------

bad_gravityZero() {
    prepare; edit constant/g 's/^value .*/value           (0 0 0);/'
    run sphWaveFoam; expectError
    expectWhere constant/g value; expectIn "gravity must point down the z axis" "found (0 0 0)"
}
bad_gravityUpwards() {
    prepare; edit constant/g 's/^value .*/value           (0 0 9.81);/'
    run sphWaveFoam; expectError
    expectWhere constant/g value; expectIn "z component < 0"
}
bad_gravityAcrossTheTank() {
    prepare; edit constant/g 's/^value .*/value           (0 -9.81 0);/'
    run sphWaveFoam; expectError
    expectWhere constant/g value; expectIn "y component must be 0"
}
bad_gravityDimensions() {
    prepare; edit constant/g 's/^dimensions .*/dimensions      [0 1 -1 0 0 0 0];/'
    run sphWaveFoam; expectError
    expectWhere constant/g dimensions; expectIn "[0 1 -2 0 0 0 0]"
}
bad_gravityNotAVector() {
    prepare; edit constant/g 's/^value .*/value           (0 -9.81);/'
    run sphWaveFoam; expectError
    expectWhere constant/g value
}
bad_gravityMissing() {
    prepare; rm "$CASE/constant/g"
    run sphWaveFoam; expectError
    expectIn "constant/g"
}
bad_transportUnknownKeyword() {
    prepare; edit $TP 's/^rho0 /rho /'
    run sphWaveFoam; expectError
    expectWhere $TP rho; expectIn "did you mean 'rho0'"
}
bad_densityNegative() {
    prepare; edit $TP 's/^rho0 .*/rho0    -1000;/'
    run sphWaveFoam; expectError
    expectWhere $TP rho0; expectIn "must be positive"
}
bad_viscosityNegative() {
    prepare; edit $TP 's/^nu .*/nu      -1e-06;/'
    run sphWaveFoam; expectError
    expectWhere $TP nu; expectIn "must not be negative"
}
# The particles fill 0.25 m; waterDepth 0.5 m would start the wrong hydrostatic state.
bad_waterDepthDisagreesWithTheParticles() {
    prepare; edit $WP 's/^\( *waterDepth  *\)0.25;/\10.5;/'
    run sphWaveFoam; expectError
    expectWhere $WP waterDepth; expectIn "0.5 m, but the fluid particles" "fill the tank to z = 0.25 m"
}
# 0.26 m is 15.6 dx: off by more than dx/10.
bad_waterDepthNotTheFilledLevel() {
    prepare; edit $WP 's/^\( *waterDepth  *\)0.25;/\10.26;/'
    run sphWaveFoam; expectError
    expectWhere $WP waterDepth; expectIn "to z = 0.25 m" "dx/10"
}
bad_wavemakerUnknownKeyword() {
    prepare; edit $WP 's/^\( *\)strokeConvention /\1strokeConventon /'
    run sphWaveFoam; expectError
    expectWhere $WP strokeConventon; expectIn "did you mean 'strokeConvention'"
}
bad_sphSchemesUnknownKeyword() {
    prepare; edit system/sphSchemes 's/^freeSurface /freeSurfce /'
    run sphWaveFoam; expectError
    expectWhere system/sphSchemes freeSurfce; expectIn "did you mean 'freeSurface'"
}

# -- the case as a whole ------------------------------------------------------------------

# Run by a user who may not write there (root does not see permissions: drop to nobody).
bad_readOnlyCase() {
    prepare
    if [ "$(id -u)" -eq 0 ]; then
        chmod -R a+rX "$CASE"; chmod a+x "$WORK"
        run setpriv --reuid=65534 --regid=65534 --clear-groups sphWaveFoam
    else
        chmod -R a-w "$CASE"
        run sphWaveFoam
        chmod -R u+w "$CASE"
    fi
    expectError
    expectIn "cannot write in '" "Permission denied" "run it as a user who may write there"
}
bad_particlesTruncated() {
    prepare; truncate -s 2000 "$CASE/0/particles.vtp"
    run sphWaveFoam; expectError
    expectIn "0/particles.vtp"
}
bad_unknownOption() {
    prepare
    run sphWaveFoam -lateTime; expectStatus 1
    expectIn "unknown option '-lateTime'"
}

# -- system/blockParticlesDict ---------------------------------------------------------------

bad_blockParticlesTinyDx() {
    prepare; edit $BP 's/^dx .*/dx      1e-05;/'
    local t0=$SECONDS
    run blockParticles; expectError
    [ $((SECONDS - t0)) -le 5 ] || fail "not refused at once"
    expectWhere $BP dx; expectIn "particles (water" "bytes" "MemAvailable in /proc/meminfo" "-allowLargeCase" "Nothing was written"
}
bad_blockParticlesMillionLayers() {
    prepare; edit $BP 's/^\( *layers *\)4;\( *\/\/.*\)*$/\11000000;/'
    run blockParticles; expectError
    expectWhere $BP layers; expectIn "1000000 layers" "bytes" "MemAvailable"
}
bad_fluidBelowTheFloor() {
    prepare; edit $BP 's/points  ((0 0) (5 0) (7.5 1) (0 1));/points  ((0 -1.96) (5 -1.96) (5 0) (7.5 1) (0 1));/'
    run blockParticles; expectError
    expectWhere $BP points; expectIn "region 'water' reaches outside the walls" "behind 'tank'"
}
bad_fluidOutsideTheTank() {
    prepare; edit $BP 's/points  ((0 0) (5 0) (7.5 1) (0 1));/points  ((12 0) (14 0) (14 1) (12 1));/'
    run blockParticles; expectError
    expectWhere $BP water '^ *water$'; expectIn "lies outside every wall and body"
}
bad_regionUnknownType() {
    prepare; edit $BP 's/type    fluidPolygon;/type    fluidPolygn;/'
    run blockParticles; expectError
    expectWhere $BP type '^ *type  *fluidPolygn'; expectIn "fluidPolygon"
}
bad_regionUnknownKeyword() {
    prepare; edit $BP 's/^\( *\)outline     ((0 0)/\1outlin     ((0 0)/'
    run blockParticles; expectError
    expectWhere $BP outlin; expectIn "did you mean 'outline'"
}
bad_blockParticlesDxNegative() {
    prepare; edit $BP 's/^dx .*/dx      -0.1;/'
    run blockParticles; expectError
    expectWhere $BP dx; expectIn "must be positive"
}
bad_blockParticlesScaleZero() {
    prepare; edit $BP 's/^scale .*/scale   0;/'
    run blockParticles; expectError
    expectWhere $BP scale; expectIn "must be positive"
}
bad_blockParticlesUnknownKeyword() {
    prepare; edit $BP 's/^dx /dxx /'
    run blockParticles; expectError
    expectWhere $BP dxx; expectIn "did you mean 'dx'"
}
# dx = lambda/14.3 does not divide the depth: dx is adjusted so that the fluid fills to the
# region's top, blockParticles says so, and the solver accepts waterDepth = that top.
bad_depthNotAWholeNumberOfDx() {
    prepare; edit $BP 's/^dx .*/dx      0.07;/'
    run blockParticles; expectStatus 0; allowChanges
    expectIn "using dx = 0.0178571 m (14 rows)" "filled to z = 0.25 m" "Still-water level z = 0.25 m"
    edit $CD 's/^endTime .*/endTime 0.0005;/'
    run sphWaveFoam; expectStatus 0
}

# -- probeWaves ------------------------------------------------------------------------------

bad_probeWavesGaugeOutsideTheWater() {
    prepare ran
    run probeWaves -noZero -x "0.5 2.5"; expectError
    expectIn "-x: gauge 1 at x = 2.5 m does not stand over the water; valid:"
}
bad_probeWavesDictGaugeOutsideTheWater() {
    prepare ran
    printf 'x (0.5 -1);\n' > "$CASE/system/probeWavesDict"
    run probeWaves -noZero; expectError
    expectWhere system/probeWavesDict x; expectIn "gauge 1 at x = -1 m"
}
bad_probeWavesDictUnknownKeyword() {
    prepare ran
    printf 'x (0.5);\nstillWaterLevl 0.25;\n' > "$CASE/system/probeWavesDict"
    run probeWaves -noZero; expectError
    expectWhere system/probeWavesDict stillWaterLevl; expectIn "did you mean 'stillWaterLevel'"
}
bad_probeWavesStillWaterLevelOutsideTheTank() {
    prepare ran
    run probeWaves -noZero -stillWaterLevel 9; expectError
    expectIn "-stillWaterLevel 9 m lies outside the tank"
}

# -- what a kill leaves ------------------------------------------------------------------------

# A .pvd temporary of a writer killed earlier goes at the next write; a live writer's stays.
bad_staleTemporariesRemoved() {
    prepare ran
    local dead; sleep 0 & dead=$!; wait $dead
    printf 'half a .pvd\n' > "$CASE/case.pvd.tmp.$dead"
    printf 'a live writer\n' > "$CASE/case.pvd.tmp.$$"
    mv "$CASE/0.002" "$CASE/0.002.old.$dead"          # killed between its two renames
    edit $CD 's/^endTime .*/endTime 0.0025;/'
    run sphWaveFoam; expectStatus 0; allowChanges
    expectIn "Restart at time 0.001"
    [ ! -e "$CASE/case.pvd.tmp.$dead" ] || fail "the stale case.pvd.tmp.$dead is still there"
    [ -e "$CASE/case.pvd.tmp.$$" ] || fail "the temporary of a live process was removed"
    [ ! -e "$CASE/0.002.old.$dead" ] && [ -f "$CASE/0.002/particles.vtp" ] || fail "0.002.old.$dead not put back"
    rm "$CASE/case.pvd.tmp.$$"
    $PY "$HERE/checkCase.py" "$CASE" --complete > "$WORK/check" 2>&1 || { cat "$WORK/check"; fail "checkCase"; }
}
# kill -9 at random moments while time folders and the .pvd are written, at least 10 times;
# then every time folder and the .pvd read with VTK's reader, and a restart completes.
bad_killDuringWrites() {
    prepare
    edit $CD 's/^endTime .*/endTime 1;/' 's/^writeControl .*/writeControl timeStep;/' 's/^writeInterval .*/writeInterval 1;/' \
        's/^\( *sampleInterval  *\)[^;]*;/\10;/'
    allowChanges
    (cd "$CASE" && $PY "$HERE/killDuringWrites.py" . 10 40) > "$LOG" 2>&1 || fail "kill loop"
    $PY "$HERE/checkCase.py" "$CASE" >> "$LOG" 2>&1 || fail "a time folder or the .pvd does not read after the kills"
    cat "$LOG"
    local latest; latest=$(cd "$CASE" && ls -d [0-9]* | grep -v -E '\.(tmp|old)' | sort -g | tail -n 1)
    edit $CD "s/^endTime .*/endTime $(awk -v t="$latest" 'BEGIN { print t + 0.002 }');/" 's/^writeInterval .*/writeInterval 2;/'
    run sphWaveFoam; expectStatus 0
    expectIn "Restart at time $latest"
    $PY "$HERE/checkCase.py" "$CASE" --complete || fail "after the restart"
}
