#!/usr/bin/env bash
# The test suite built with AddressSanitizer and UndefinedBehaviorSanitizer (GCC) into
# build-asan/, then run under them. Any report from carrot's code fails the test that made it.
# Leave out the slowest training test (listed in SLOW below, with why); Python tests are not
# built here (the extension would need libasan preloaded into Debian's python3), nor the
# viewer's browser tests (they test the page in Chromium; `carrot view` itself runs in cli_test).
# Usage: bash scripts/run-sanitizers.sh   (after scripts/install-deps.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
FLAGS="-O1 -g1 -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined"
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=None -DCARROT_BUILD_PYTHON=OFF -DCARROT_BUILD_BENCH=OFF -DCARROT_BUILD_VIEWER=OFF \
  -DCMAKE_CXX_FLAGS="$FLAGS" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
cmake --build build-asan -j "$(nproc)"

SUPPRESSIONS="$PWD/scripts/sanitizers"
# LeakSanitizer needs ptrace; where a container forbids it, say so and run without leak checks.
LEAKS=1
probe=$(ASAN_OPTIONS=detect_leaks=1 build-asan/tests/lip_test --gtest_filter=-* 2>&1 || true)
if grep -q "LeakSanitizer has encountered a fatal error" <<<"$probe"; then
  echo "carrot: LeakSanitizer cannot run on this machine (no ptrace); running without leak checks" >&2
  LEAKS=0
fi
export ASAN_OPTIONS="detect_leaks=$LEAKS:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=0"
export LSAN_OPTIONS="suppressions=$SUPPRESSIONS/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$SUPPRESSIONS/ubsan.supp"
# Training.AShortSeededTrainingBeatsTheUntrainedPolicy: 100 tiny training episodes, 150 s in the
# normal build and many times that under ASan; the same code paths run in the shorter training,
# resume and update-equality tests.
SLOW="^Training\.AShortSeededTrainingBeatsTheUntrainedPolicy$"
ctest --test-dir build-asan --output-on-failure -j "$(nproc)" -E "$SLOW"
