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
for target in scene obj; do
  # New inputs go to a scratch folder; the committed corpus stays as it is.
  scratch=build-fuzz/corpus-$target
  mkdir -p "$scratch"
  build-fuzz/tests/fuzz/fuzz_$target -max_total_time="$fuzz_seconds" -max_len=65536 -timeout=10 \
    -artifact_prefix=build-fuzz/crash-$target- "$scratch" tests/fuzz/corpus/$target
done
echo "all tests passed"
