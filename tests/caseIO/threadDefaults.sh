#!/bin/bash
# The applications' thread and wait-policy setup (src/caseIO/threading.H), checked on
# blockParticles, whose banner comes before it stops on a case without a dictionary.
# What the OpenMP runtime itself read is taken from OMP_DISPLAY_ENV=verbose (printed by
# libgomp at load, once per start): the passive default must reach the runtime
# (GOMP_SPINCOUNT '0'), the user's variables must win, and the restart must happen once.
#
#   threadDefaults.sh BINDIR
set -uo pipefail
bin="$1"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
mkdir -p "$work/case with space"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# run NAME [VAR=VALUE ...] -- [ARGS ...]: blockParticles with only these OpenMP variables.
run() {
    local name="$1"; shift
    local vars=()
    while [ "$1" != "--" ]; do vars+=("$1"); shift; done; shift
    env -u OMP_NUM_THREADS -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT -u SWF_THREAD_DEFAULTS \
        OMP_DISPLAY_ENV=verbose "${vars[@]}" "$bin/blockParticles" -case "$work/case with space" "$@" \
        > "$work/$name.out" 2> "$work/$name.err"
    echo $? > "$work/$name.rc"
}
starts() { grep -c "OPENMP DISPLAY ENVIRONMENT BEGIN" "$work/$1.err"; }
# The spin count the runtime read at its last start.
spin() { grep "GOMP_SPINCOUNT = " "$work/$1.err" | tail -1 | sed "s/.*= '\(.*\)'/\1/"; }
banner() { grep "^nThreads : " "$work/$1.out"; }
expectBanner() { banner "$1" | grep -qF -- "$2" || fail "$1: banner '$(banner "$1")' lacks '$2'"; }
expectSpin() { [ "$(spin "$1")" = "$2" ] || fail "$1: the runtime read GOMP_SPINCOUNT '$(spin "$1")', expected '$2'"; }
expectStarts() { [ "$(starts "$1")" = "$2" ] || fail "$1: the runtime started $(starts "$1") times, expected $2"; }

# Nothing set, two threads: restarted once with the passive policy, which the runtime read.
run default OMP_NUM_THREADS=2 --
expectStarts default 2
expectSpin default 0
expectBanner default "nThreads : 2 (OMP_NUM_THREADS), wait policy passive (default of blockParticles; set OMP_WAIT_POLICY to change)"
grep -qF "Case   : $work/case with space" "$work/default.out" || fail "default: the restart lost the arguments: $(grep '^Case' "$work/default.out")"
[ "$(grep -c '^nThreads' "$work/default.out")" = 1 ] || fail "default: the banner was printed $(grep -c '^nThreads' "$work/default.out") times"
grep -qE "cannot (open|find)" "$work/default.err" || fail "default: blockParticles did not go on to read the case after the restart"

# The user's policy wins: no restart, the runtime keeps it, the banner names it.
run active OMP_NUM_THREADS=2 OMP_WAIT_POLICY=active --
expectStarts active 1
expectSpin active 30000000000
expectBanner active "wait policy active (OMP_WAIT_POLICY)"
run spin OMP_NUM_THREADS=2 GOMP_SPINCOUNT=5000 --
expectStarts spin 1
expectSpin spin 5000
expectBanner spin "wait policy spin count 5000 (GOMP_SPINCOUNT)"

# An empty OMP_WAIT_POLICY counts as unset.
run empty OMP_NUM_THREADS=2 OMP_WAIT_POLICY= --
expectStarts empty 2
expectSpin empty 0

# The marker of a restart stops a second one, even without the variable it names.
run marker OMP_NUM_THREADS=2 SWF_THREAD_DEFAULTS=OMP_WAIT_POLICY=passive --
expectStarts marker 1
expectSpin marker 300000
expectBanner marker "wait policy: the OpenMP runtime's default"

# -threads wins over OMP_NUM_THREADS; one thread needs no restart.
run one OMP_NUM_THREADS=2 -- -threads 1
expectStarts one 1
expectBanner one "nThreads : 1 (-threads), no wait policy needed on one thread"
run three OMP_NUM_THREADS=2 -- -threads 3
expectStarts three 2
expectSpin three 0
expectBanner three "nThreads : 3 (-threads), wait policy passive"

# A bad -threads stops before any start of the run.
run zero -- -threads 0
[ "$(cat "$work/zero.rc")" = 1 ] || fail "zero: -threads 0 exited $(cat "$work/zero.rc"), expected 1"
grep -q "threads needs a positive number of threads, not 0" "$work/zero.err" || fail "zero: message: $(cat "$work/zero.err")"
run word -- -threads two
[ "$(cat "$work/word.rc")" = 1 ] || fail "word: -threads two exited $(cat "$work/word.rc"), expected 1"
grep -q "threads" "$work/word.err" || fail "word: message: $(cat "$work/word.err")"

# -help documents -threads beside OMP_NUM_THREADS and the wait policy.
"$bin/blockParticles" -help > "$work/help.out"
grep -q "^  -threads <N> .*OMP_NUM_THREADS.*OMP_WAIT_POLICY" "$work/help.out" || fail "help: $(grep threads "$work/help.out")"

[ "$failures" = 0 ] && echo "threadDefaults: all checks passed"
exit $((failures > 0))
