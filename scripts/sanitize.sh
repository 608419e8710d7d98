#!/usr/bin/env bash
# Builds seatsim with gcc's AddressSanitizer and UndefinedBehaviorSanitizer in build-asan/
# (RelWithDebInfo at -O1) and runs the ctest suite under them (less the label validation_figures,
# below); any sanitizer report fails the
# test that made it. docs/robustness.md ("Sanitizers") says what is checked and how long it takes.
#
#   scripts/sanitize.sh [CTEST_ARGS...]     e.g. scripts/sanitize.sh -L 'deck|testdata'
#
# SANITIZE_JOBS (default 2) sets the build and ctest parallelism; the build runs under nice.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
jobs=${SANITIZE_JOBS:-2}

flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
launcher=()
if command -v ccache > /dev/null; then
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(dirname "$root")}
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi

start=$SECONDS
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=g++ "${launcher[@]}" \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" \
  -DSEATSIM_BUILD_BENCH=OFF > build-asan.log 2>&1 || { cat build-asan.log; exit 1; }
nice -n 10 cmake --build build-asan -j"$jobs" >> build-asan.log 2>&1 || { tail -50 build-asan.log; exit 1; }
echo "seatsim: sanitized build took $((SECONDS - start)) s (CPU time of this script and its children so far:)"
times

# Every report is fatal (halt_on_error, abort_on_error turn it into a failing exit status).
# detect_leaks stays on; the few leaks that are not ours are listed, with the reason, in
# scripts/lsan-suppressions.txt.
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1:check_initialization_order=1:detect_stack_use_after_return=0"
export UBSAN_OPTIONS="halt_on_error=1:abort_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$root/scripts/lsan-suppressions.txt:print_suppressions=0"

start=$SECONDS
status=0
# Less the label validation_figures (the committed tables of docs/validation.md against fresh runs,
# which the Release stage of .ci/run checks): under the sanitizers its runs give the Release
# build's figures byte for byte, the samples label runs the samples themselves sanitized, and it
# would add about 5 min of CPU (docs/validation.md, "How the tables are made").
(cd build-asan && ctest --output-on-failure -j"$jobs" --timeout 1800 -LE validation_figures "$@") || status=$?
echo "seatsim: sanitized suite took $((SECONDS - start)) s (CPU time, build and suite:)"
times
exit $status
