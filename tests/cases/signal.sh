#!/bin/bash
# SIGTERM during a run writes the current time, exits 0, and the run continues from it.
. "$(dirname "$0")/caseFunctions" "$1" "$2" signal
"$SRC/tutorials/flapWaveTank/makeCase" 0.25 -resolution 10 -periods 100 -o "$WORK/case" > /dev/null
cd "$WORK/case"
blockParticles > log.blockParticles
sphWaveFoam > log.sphWaveFoam 2>&1 &
pid=$!
# Wait for the run to be stepping.
for _ in $(seq 1 100); do grep -q "^Step" log.sphWaveFoam && break; sleep 0.1; done
sleep 1
kill -TERM $pid
rc=0; wait $pid || rc=$?
[ $rc -eq 0 ] || { cat log.sphWaveFoam; fail "exit code $rc after SIGTERM"; }
grep -q "Signal 15: wrote time" log.sphWaveFoam || fail "no 'wrote time' message"
latest=$(ls -d [0-9]* | sort -g | tail -n 1)
[ "$latest" != 0 ] || fail "no time written"
[ -f "$latest/particles.vtp" ] && [ -f "$latest/uniform/time" ] || fail "time $latest incomplete"
grep -q "file=\"$latest/particles.vtp\"" case.pvd || fail ".pvd does not list $latest"
ls -d *.tmp* 2>/dev/null && fail "a temporary folder was left"
setEntry system/controlDict endTime "$(awk -v t="$latest" 'BEGIN{print t + 0.001}')"
sphWaveFoam > log.sphWaveFoam.2 2>&1 || fail "continuing after the signal"
grep -q "Restart at time $latest" log.sphWaveFoam.2 || fail "did not continue from $latest"
echo OK
