#!/usr/bin/env bash
# Fuzzes the case reader and the C81 reader: scripts/fuzz.sh [SECONDS [TARGET...]] (default 60 s
# per target, targets case_reader c81_reader; FUZZ_RUNS=N stops a target after N executions if
# that comes first).
# Builds the libFuzzer targets of fuzz/ with clang, ASan and UBSan into build-fuzz/, seeds them
# (fuzz/seeds.sh) and runs each for SECONDS, one at a time. The corpora grow in
# build-fuzz/corpus/ from run to run. Fails on any finding: a crash, a sanitizer report, an
# exception other than InputError, an input slower than 10 s, a leak, or more than 2 GB of
# memory (256 MB in one allocation); the input is left in build-fuzz/findings/<target>/.
# A finding becomes a fixture in tests/data/bad once the reader is fixed (README, developers).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
targets=(case_reader c81_reader)
[ $# -gt 1 ] && targets=("${@:2}")
runs=${FUZZ_RUNS:--1}
build=build-fuzz
command -v clang++ > /dev/null || { echo "fuzz.sh needs clang: apt-get install clang"; exit 1; }
CC=clang CXX=clang++ cmake -S . -B $build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCOLIBRI_FUZZ=ON \
  -DCOLIBRI_TESTS=OFF -DCOLIBRI_BENCH=OFF -DCOLIBRI_WERROR=OFF \
  > $build-configure.log 2>&1 || { cat $build-configure.log; exit 1; }
cmake --build $build -j2 --target "${targets[@]/#/fuzz_}"
bash fuzz/seeds.sh $build/seeds
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp
# The case reader's target writes each input to a file: on tmpfs when there is one.
[ -z "${TMPDIR:-}" ] && [ -d /dev/shm ] && [ -w /dev/shm ] && export TMPDIR=/dev/shm
failed=()
for target in "${targets[@]}"; do
  mkdir -p $build/corpus/$target $build/findings/$target
  dict=()
  [ -f $build/seeds/$target.dict ] && dict=(-dict=$build/seeds/$target.dict)
  echo "fuzz_$target: ${seconds} s"
  if nice $build/fuzz/fuzz_$target "${dict[@]}" -max_total_time="$seconds" -runs="$runs" \
      -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=256 -print_final_stats=1 \
      -artifact_prefix=$build/findings/$target/ $build/corpus/$target $build/seeds/$target \
      > $build/fuzz_$target.log 2>&1; then
    grep -E '^stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)' \
      $build/fuzz_$target.log || true
  else
    tail -n 60 $build/fuzz_$target.log
    failed+=("$target")
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzzing found problems in: ${failed[*]} (inputs in $build/findings/)"
  exit 1
fi
echo "fuzzing: no findings"
