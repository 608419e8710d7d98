#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ with clang (-fsanitize=fuzzer,address,undefined) in
# build-fuzz/ and runs each for SECONDS (default 60), one after the other.
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]      TARGET: deck csv isomme iso18571 (default: all)
#
# Each run starts from the committed seeds fuzz/corpus/<target>/ plus what earlier runs found
# (build-fuzz/corpus/<target>/, where new inputs go; the committed seeds are never written).
# At the end of each run it prints executions per second and the corpus size. A crash, a leak,
# a timeout (FUZZ_TIMEOUT s per input, default 25) or running out of memory (FUZZ_RSS_MB,
# default 2048) is a finding: the input is kept in build-fuzz/artifacts/<target>/, its path is
# printed, and the script exits 1 after the remaining targets have run.
# FUZZ_JOBS sets the build parallelism (default 2); FUZZ_ARGS adds libFuzzer flags.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
seconds=${1:-60}
shift || true
targets=("$@")
((${#targets[@]})) || targets=(deck csv isomme iso18571)

launcher=()
if command -v ccache > /dev/null; then
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(dirname "$root")}
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ "${launcher[@]}" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" -DSEATSIM_FUZZ=ON \
  -DSEATSIM_BUILD_TESTS=OFF -DSEATSIM_BUILD_BENCH=OFF -DSEATSIM_WITH_OSMESA=OFF > build-fuzz.log 2>&1 \
  || { cat build-fuzz.log; exit 1; }
build_targets=()
for t in "${targets[@]}"; do build_targets+=(--target "fuzz_$t"); done
nice -n 10 cmake --build build-fuzz -j"${FUZZ_JOBS:-2}" "${build_targets[@]}" >> build-fuzz.log 2>&1 \
  || { tail -50 build-fuzz.log; exit 1; }

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
failed=0
for t in "${targets[@]}"; do
  corpus=build-fuzz/corpus/$t
  artifacts=build-fuzz/artifacts/$t
  log=build-fuzz/fuzz-$t.log
  mkdir -p "$corpus" "$artifacts"
  echo "seatsim: fuzzing $t for $seconds s (log $log)"
  status=0
  # shellcheck disable=SC2086  # FUZZ_ARGS is a list of flags
  nice -n 10 "build-fuzz/fuzz/fuzz_$t" -max_total_time="$seconds" -print_final_stats=1 \
    -timeout="${FUZZ_TIMEOUT:-25}" -rss_limit_mb="${FUZZ_RSS_MB:-2048}" -max_len=65536 \
    -artifact_prefix="$artifacts/" ${FUZZ_ARGS:-} "$corpus" "fuzz/corpus/$t" > "$log" 2>&1 || status=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  corp=$(grep -o 'corp: [0-9]*/[0-9]*[a-zA-Z]*' "$log" | tail -1 | cut -d' ' -f2)
  echo "seatsim: $t: ${execs:-?} executions, ${rate:-?} exec/s, corpus ${corp:-?} (files/size)"
  if ((status != 0)); then
    failed=1
    input=$(sed -n 's/.*Test unit written to \(.*\)$/\1/p' "$log" | tail -1)
    grep -E '^(==[0-9]+==ERROR|SUMMARY|.*runtime error)' "$log" | head -5 || true
    echo "seatsim: $t: FINDING (exit $status); input kept in ${input:-$artifacts/}" >&2
  fi
done
exit $failed
