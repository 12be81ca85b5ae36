#!/bin/bash
#------------------------------------------------------------------------------
# sphWaveFoam on all cores with and without another process keeping one core busy:
# the OpenMP wait policy's benchmark. For each repeat, the machine as it is ("as is")
# and then with a single-threaded busy loop that this script starts and stops by PID
# ("one core busy"); in each situation the configurations in turn (runs alternate,
# so a drift of the background load spreads over all of them):
#   1 thread            OMP_NUM_THREADS=1
#   N, runtime default  GOMP_SPINCOUNT=300000 (libgomp's own default: spin ~ms, then sleep)
#   N, spin 10000       GOMP_SPINCOUNT=10000 (a short spin, ~0.1 ms)
#   N, spin 1000        GOMP_SPINCOUNT=1000 (~10 us)
#   N, applications     OMP_NUM_THREADS=N: the applications' wait policy (OMP_WAIT_POLICY=passive)
#   applications' default  no variable: sphWaveFoam's thread count adapted to the load
# with N = nproc. Prints the median ms per step of each, its range and the run count.
#
#   bench/busyCore.sh CASE STEPS REPEATS [-pin CORE] [-config "NAME|VAR=VALUE ..."]...
#
#   CASE     a case made by tutorials/flapWaveTank/makeCase (copied, never changed),
#            e.g. tutorials/flapWaveTank/makeCase 0.25 -o /tmp/flap && bench/busyCore.sh /tmp/flap 300 5
#   STEPS    time steps per run (the end time is set from the first step's dt)
#   REPEATS  runs of each configuration in each situation (medians: at least 5)
#   -pin     run the busy loop on this core only (default: wherever the scheduler puts it)
#   -config  a configuration of one's own instead of the four above (repeatable), e.g.
#            -config "dynamic|OMP_NUM_THREADS=2 OMP_SCHEDULE=dynamic,64"; SWF_BIN=DIR in
#            it runs DIR/sphWaveFoam instead (another build, in the same alternation):
#            -config "old, 2|SWF_BIN=/path/old/build/bin OMP_NUM_THREADS=2"
# Executables from $SWF_BUILD_DIR/bin (default build/bin); work in $SWF_BENCH_DIR
# (default /tmp/swfBench).
#------------------------------------------------------------------------------
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"; root="$here/.."
[ $# -ge 3 ] || { sed -n 3,25p "$0"; exit 1; }
source="$(cd "$1" && pwd)"; steps="$2"; repeats="$3"; shift 3
pin=""; configs=()
while [ $# -gt 0 ]; do
    case "$1" in
        -pin) pin="$2"; shift 2 ;;
        -config) configs+=("$2"); shift 2 ;;
        *) echo "busyCore.sh: unknown option $1" >&2; exit 1 ;;
    esac
done
bin="${SWF_BUILD_DIR:-$root/build}/bin"
[ -x "$bin/sphWaveFoam" ] || { echo "busyCore.sh: no $bin/sphWaveFoam (build first, or set SWF_BUILD_DIR)" >&2; exit 1; }
work="${SWF_BENCH_DIR:-/tmp/swfBench}/busyCore"
n=$(nproc)
# A user's own OpenMP settings would override every configuration below.
unset OMP_NUM_THREADS OMP_WAIT_POLICY GOMP_SPINCOUNT SWF_THREAD_DEFAULTS OMP_PROC_BIND OMP_PLACES

busyPid=""
stopBusy() { if [ -n "$busyPid" ]; then kill "$busyPid" 2>/dev/null || true; wait "$busyPid" 2>/dev/null || true; busyPid=""; fi; }
trap stopBusy EXIT
trap 'stopBusy; exit 130' INT TERM
startBusy() {
    if [ -n "$pin" ]; then taskset -c "$pin" bash -c 'while :; do :; done' &
    else bash -c 'while :; do :; done' &
    fi
    busyPid=$!
    sleep 0.5   # let the scheduler place it
}

# The case: a copy, its particles made once, no function objects, no writes but the last,
# every run from the start time.
rm -rf "$work"; mkdir -p "$work"; cp -r "$source" "$work/case"; cd "$work/case"
rm -rf postProcessing log.* [1-9]* 0.[0-9]*
"$bin/blockParticles" > log.blockParticles
sed -i "s/^startFrom .*/startFrom startTime;/; s/^writeInterval .*/writeInterval 1e9;/; /^functions/,\$d" system/controlDict
# dt from the first step (the time step is fixed by the CFL number and the wave celerity).
sed -i "s/^endTime .*/endTime 1e9;/" system/controlDict
OMP_NUM_THREADS=1 "$bin/sphWaveFoam" > log.calibrate 2>&1 &
calPid=$!
for _ in $(seq 600); do grep -q "^Step " log.calibrate && break; sleep 0.1; done
kill -TERM "$calPid" 2>/dev/null || true; wait "$calPid" || true
dt=$(awk '/^Step / { for (i = 1; i <= NF; ++i) if ($i == "dt") { print $(i + 2); exit } }' log.calibrate)
[ -n "$dt" ] || { echo "busyCore.sh: no time step in log.calibrate:" >&2; tail log.calibrate >&2; exit 1; }
find . -maxdepth 1 -name '[0-9]*' ! -name 0 -exec rm -rf {} +
sed -i "s/^endTime .*/endTime $(awk -v d="$dt" -v n="$steps" 'BEGIN { print d * n * 0.99999 }');/" system/controlDict

[ ${#configs[@]} -gt 0 ] || configs=("1 thread|OMP_NUM_THREADS=1"
         "$n, runtime default|OMP_NUM_THREADS=$n GOMP_SPINCOUNT=300000"
         "$n, spin 10000|OMP_NUM_THREADS=$n GOMP_SPINCOUNT=10000"
         "$n, spin 1000|OMP_NUM_THREADS=$n GOMP_SPINCOUNT=1000"
         "$n, applications|OMP_NUM_THREADS=$n"
         "applications' default (adaptive)|")

echo "busyCore.sh: $(awk '/^Particles/ { print $2; exit }' log.calibrate) particles, $steps steps of dt = $dt s, $repeats repeats," \
     "$n cores ($(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //')), busy loop ${pin:+pinned to core $pin}${pin:-unpinned}"
echo "load before: $(uptime)"
results="$work/results.txt"; : > "$results"
for r in $(seq "$repeats"); do
    for situation in "as is" "one core busy"; do
        [ "$situation" = "as is" ] || startBusy
        for c in "${configs[@]}"; do
            name="${c%%|*}"; vars="${c#*|}"; cbin="$bin"
            for v in $vars; do case "$v" in SWF_BIN=*) cbin="${v#SWF_BIN=}" ;; esac; done
            env $vars "$cbin/sphWaveFoam" > log.sphWaveFoam 2>&1 || { echo "sphWaveFoam failed ($name):" >&2; tail log.sphWaveFoam >&2; exit 1; }
            ms=$(awk '/^End:/ { for (i = 1; i <= NF; ++i) if ($i == "ms") print $(i - 1) }' log.sphWaveFoam)
            [ "$r" -gt 1 ] || grep -m1 "^nThreads" log.sphWaveFoam | sed "s/^/    $situation, $name: /"
            echo "$situation|$name|$ms" >> "$results"
        done
        stopBusy
    done
    echo "repeat $r of $repeats done; load $(cut -d' ' -f1-3 /proc/loadavg)"
done
echo "load after: $(uptime)"
echo
awk -F'|' '
    { key = $1 "|" $2; if (!(key in count)) order[++nKeys] = key; v[key, ++count[key]] = $3 }
    END {
        printf "%-14s %-22s %10s %22s %5s\n", "situation", "threads, wait policy", "median", "range (ms per step)", "runs"
        for (k = 1; k <= nKeys; ++k) {
            key = order[k]; m = count[key]
            for (i = 1; i <= m; ++i) s[i] = v[key, i] + 0
            for (i = 2; i <= m; ++i) { x = s[i]; for (j = i - 1; j >= 1 && s[j] > x; --j) s[j + 1] = s[j]; s[j + 1] = x }
            median = m % 2 ? s[(m + 1) / 2] : (s[m / 2] + s[m / 2 + 1]) / 2
            split(key, part, "|")
            printf "%-14s %-22s %10.3f %10.3f - %-9.3f %5d\n", part[1], part[2], median, s[1], s[m], m
        }
    }' "$results"
echo "(all runs: $results)"
