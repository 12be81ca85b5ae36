#!/bin/bash
# ctest's entry to a fuzz target: runFuzz.sh SOURCE_DIR FUZZ_BUILD_DIR TARGET [RUNS]
# Builds tests/fuzz with clang++ into FUZZ_BUILD_DIR when needed, then runs TARGET for
# RUNS inputs (default 6000 for the dictionary, 1500 for the particle reader) from the
# seed corpus: the tutorials' dictionaries, or a small .vtp the target writes itself.
# Fails on any crash, sanitizer report or leak; exit 77 (skipped) without clang/libFuzzer.
set -euo pipefail
src=$1 build=$2 target=$3
case $target in
    fuzzDictionary) runs=${4:-6000} ;;
    *) runs=${4:-1500} ;;
esac

skip() { echo "runFuzz: skipped: $*"; exit 77; }
# Debian's clang-14 installs clang++-14; the clang package adds the plain name.
cxx=$(command -v clang++ || command -v clang++-14 || true)
[ -n "$cxx" ] || skip "clang++ not found (etc/installDependencies --test installs clang-14 and libclang-rt-14-dev)"
mkdir -p "$build"
probe=$build/probe
echo 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }' > "$probe.C"
"$cxx" -fsanitize=fuzzer,address,undefined "$probe.C" -o "$probe" > "$probe.log" 2>&1 ||
    skip "$cxx cannot link -fsanitize=fuzzer,address,undefined (install libclang-rt-14-dev): $(head -c 300 "$probe.log")"

# Configure and build once; later runs only rebuild what changed.
if ! { cmake -S "$src/tests/fuzz" -B "$build" -DCMAKE_CXX_COMPILER="$cxx" &&
       cmake --build "$build" -j "${SWF_JOBS:-$(nproc)}"; } > "$build/build.log" 2>&1; then
    cat "$build/build.log"
    echo "runFuzz: building the fuzz targets failed" >&2
    exit 1
fi

work=$(mktemp -d "$build/corpus.$target.XXXXXX")
trap 'rm -rf "$work"' EXIT
seeds=()
if [ "$target" = fuzzDictionary ]; then
    for d in "$src"/tutorials/*/system "$src"/tutorials/*/constant "$src"/tutorials/flapWaveTank/template; do
        [ -d "$d" ] && seeds+=("$d")
    done
else
    mkdir -p "$work/seeds"
    SWF_FUZZ_WRITE_SEEDS="$work/seeds" "$build/$target"
    seeds+=("$work/seeds")
fi
mkdir -p "$work/new" "$build/artifacts"
cd "$work"
# Crashing inputs are kept in FUZZ_BUILD_DIR/artifacts; rerun one with `TARGET FILE`.
# libFuzzer's own failure code is 77, ctest's "skipped": use 1. VTK 9.1 leaks a few
# objects on some damaged files (lsan.supp); those are VTK's, not ours to fix.
export LSAN_OPTIONS="suppressions=$src/tests/fuzz/lsan.supp:print_suppressions=0"
set +e
"$build/$target" -runs="$runs" -seed=1 -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 -error_exitcode=1 \
    -artifact_prefix="$build/artifacts/" "$work/new" "${seeds[@]}" > "$work/log" 2>&1
rc=$?
set -e
grep -vE '^(#[0-9]|"|###### |.NEW_FUNC)' "$work/log" | tail -30
exit $rc
