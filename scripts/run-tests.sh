#!/usr/bin/env bash
# Fresh Debian machine -> dependencies, build, the whole test suite (ctest), then the suite again
# built with AddressSanitizer + UndefinedBehaviorSanitizer (scripts/run-sanitizers.sh).
# CARROT_SANITIZERS=0 skips the sanitizer stage (about 25 min on 2 cores) for a quick local run.
# Last, the libFuzzer harnesses of the file loaders run 30 s each (scripts/fuzz.sh, build-fuzz/);
# CARROT_FUZZ=0 skips them.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
if [[ "${CARROT_SANITIZERS:-1}" != "0" ]]; then
  bash scripts/run-sanitizers.sh
fi
if [[ "${CARROT_FUZZ:-1}" != "0" ]]; then
  bash scripts/fuzz.sh 30
fi
