#!/bin/sh
# Every test: the suite on the default build, the mutation harness on it (every break of the lighting
# contract in tools/mutation_test.py must fail a test), the suite again under AddressSanitizer and
# UndefinedBehaviorSanitizer, and each libFuzzer target for a bounded time (FUZZ_SECONDS, 60).
set -eu
cd "$(dirname "$0")/.."
fuzz_seconds=${FUZZ_SECONDS:-60}

cmake --preset default && cmake --build --preset default && ctest --preset default
tools/mutation_test.py build
cmake --preset asan && cmake --build --preset asan && ctest --preset asan
cmake --preset fuzz && cmake --build --preset fuzz
# fuzz TARGET: runs one target from its seeds; its exit status goes to build-fuzz/fuzz-TARGET.rc.
fuzz() {
  # New inputs go to a scratch folder; the committed corpus stays as it is.
  mkdir -p "build-fuzz/corpus-$1"
  rc=0
  build-fuzz/tests/fuzz/fuzz_$1 -max_total_time="$fuzz_seconds" -max_len=65536 -timeout=10 \
    -artifact_prefix="build-fuzz/crash-$1-" "build-fuzz/corpus-$1" "tests/fuzz/corpus/$1" >"build-fuzz/fuzz-$1.log" 2>&1 || rc=$?
  echo $rc >"build-fuzz/fuzz-$1.rc"
}
rm -f build-fuzz/fuzz-*.rc
# Each target is one process on one core: two run side by side, so each still has a core to itself.
fuzz scene & fuzz obj & wait
fuzz prepare
for target in scene obj prepare; do
  log=build-fuzz/fuzz-$target.log
  if [ "$(cat "build-fuzz/fuzz-$target.rc")" != 0 ]; then
    tail -n 40 "$log"; echo "fuzz_$target failed: $log"; exit 1
  fi
  # A target that sees only its harness's coverage loads a few dozen counters: its libraries were
  # built without -fsanitize=fuzzer-no-link, and the fuzzing has gone blind.
  counters=$(sed -n 's/.*Loaded 1 modules *(\([0-9]*\) inline 8-bit counters).*/\1/p' "$log" | head -n 1)
  floor=$(awk -v t="$target" '$1 == t { print $2 }' tests/fuzz/counter_floors)
  if [ "${counters:-0}" -lt "$floor" ]; then
    echo "fuzz_$target: ${counters:-no} inline 8-bit counters, fewer than its floor of $floor (tests/fuzz/counter_floors): is its code instrumented?"
    exit 1
  fi
  echo "fuzz_$target: $counters counters (floor $floor); $(grep -E '^#[0-9]+' "$log" | tail -n 1)"
done
echo "all tests passed"
