#!/bin/bash
#------------------------------------------------------------------------------
# The decomposition's communication on 1, 2, 4 ... ranks, alternated: each round runs
# every rank count once, so a slow spell of the machine hits them all. One CSV line
# per run (columns: benchHaloExchange.C), to compare with docs/parallel.md's model.
#
#   bench/mpi/haloExchange.sh [-ranks "1 2 4"] [-rounds 3] [-- benchHaloExchange options]
#
# More ranks than cores run oversubscribed: the halo sizes and bytes are those of a
# real run, the times are not (ranks then share cores and wait for each other's slices).
#------------------------------------------------------------------------------
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
ranks="1 2 4"; rounds=3
while [ $# -gt 0 ]; do
    case "$1" in
        -ranks) ranks="$2"; shift 2 ;; -rounds) rounds="$2"; shift 2 ;;
        --) shift; break ;;
        *) echo "unknown option $1" >&2; exit 1 ;;
    esac
done
bin="${SWF_BUILD_DIR:-$here/../../build}/bin/benchHaloExchange"
[ -x "$bin" ] || { echo "no $bin: build with MPI installed (target benchHaloExchange)" >&2; exit 1; }
flags=()
mpirun --version 2>/dev/null | grep -q "Open MPI" && flags=(--allow-run-as-root --oversubscribe)
header=yes
for round in $(seq "$rounds"); do
    for np in $ranks; do
        OMP_NUM_THREADS=1 mpirun "${flags[@]}" -np "$np" "$bin" "$@" | if [ $header = yes ]; then cat; else tail -n 1; fi
        header=no
    done
done
