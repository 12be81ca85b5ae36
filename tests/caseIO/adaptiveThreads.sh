#!/bin/bash
# sphWaveFoam's thread count adapted to the machine's load (src/caseIO/adaptiveThreads.H),
# on a small flap tank: the log says so when the user fixed no thread count and not
# when -threads or OMP_NUM_THREADS fixed it, and the gauges of a run whose thread count
# changed are those of a run on a fixed count (every loop writes only its own particle).
#
#   adaptiveThreads.sh SOURCE_DIR BINDIR
set -uo pipefail
src="$1"; bin="$2"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

"$src/tutorials/flapWaveTank/makeCase" 0.25 -resolution 12 -periods 3 -o "$work/tank" > /dev/null || { echo "FAIL: makeCase"; exit 1; }
(cd "$work/tank" && "$bin/blockParticles" > log.blockParticles 2>&1) || { echo "FAIL: blockParticles"; exit 1; }
sed -i "s/^writeInterval .*/writeInterval 1e9;/" "$work/tank/system/controlDict"

# run NAME [VAR=VALUE ...] -- [ARGS ...]: the tank from its start, only these OpenMP variables.
run() {
    local name="$1"; shift
    local vars=()
    while [ "$1" != "--" ]; do vars+=("$1"); shift; done; shift
    rm -rf "$work/$name"; cp -r "$work/tank" "$work/$name"
    env -u OMP_NUM_THREADS -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT -u SWF_THREAD_DEFAULTS "${vars[@]}" \
        "$bin/sphWaveFoam" -case "$work/$name" "$@" > "$work/$name/log.sphWaveFoam" 2>&1 \
        || fail "$name: sphWaveFoam exited $?: $(tail -3 "$work/$name/log.sphWaveFoam")"
}
adapts() { grep -q "^Threads: adapted to the machine's load, 1 to " "$work/$1/log.sphWaveFoam"; }
gauges() { echo "$work/$1/postProcessing/gauges/0/surfaceElevation.dat"; }

run free --
run env OMP_NUM_THREADS=2 --
run option -- -threads 2

if [ "$(nproc)" -ge 2 ]; then
    adapts free || fail "free: no adaptation announced: $(grep '^nThreads\|^Threads' "$work/free/log.sphWaveFoam")"
    grep -q "^Threads: adaptive, from $(nproc): .* probes, [0-9]* changes$" "$work/free/log.sphWaveFoam" \
        || fail "free: no summary at the end: $(tail -2 "$work/free/log.sphWaveFoam")"
    probes=$(sed -n 's/^Threads: adaptive, .* \([0-9]*\) probes, .*/\1/p' "$work/free/log.sphWaveFoam")
    [ "${probes:-0}" -ge 1 ] || fail "free: no probe in a run of $(grep -c . "$(gauges free)") gauge samples"
else
    adapts free && fail "free: adaptation announced on one core"
fi
adapts env && fail "env: OMP_NUM_THREADS=2 was adapted"
adapts option && fail "option: -threads 2 was adapted"

# The same waves, whatever the thread count did.
for name in free env option; do [ -s "$(gauges $name)" ] || fail "$name: no gauge record"; done
cmp -s "$(gauges free)" "$(gauges env)" || fail "free and env (2 threads) gauges differ: $(diff "$(gauges free)" "$(gauges env)" | head -4)"
cmp -s "$(gauges env)" "$(gauges option)" || fail "env and option gauges differ"

[ "$failures" = 0 ] && echo "adaptiveThreads: all checks passed"
exit $((failures > 0))
