#!/usr/bin/env bash
# The libFuzzer harnesses of carrot's file loaders (fuzz/, docs/fuzzing.md), built with clang,
# AddressSanitizer and UndefinedBehaviorSanitizer into build-fuzz/, each run for SECONDS on a
# scratch copy of its seed corpus (fuzz/corpus/<target>/ is never grown). Prints per harness
# the executions, executions per second and findings (crash-, timeout-, oom- and leak- files,
# kept in build-fuzz/findings/<target>/); exits 1 when any harness found something in carrot's
# code. Crashes inside libhdf5 or LibTorch are counted apart (third-party/, docs/fuzzing.md),
# and so are artifacts that do not fail when run again (unreproduced/: the machine's load);
# CARROT_FUZZ_STRICT=1 fails on third-party crashes too. A harness with a dictionary (fuzz/dict/<target>.dict:
# the format's keywords) gets it.
# Usage: bash scripts/fuzz.sh [SECONDS] [TARGET...]   (default 30 s and every target)
#   CARROT_FUZZ_JOBS=N builds with N jobs (default: every core).
set -euo pipefail
cd "$(dirname "$0")/.."
BUDGET=${1:-30}
shift || true
TARGETS=("$@")
if ((${#TARGETS[@]} == 0)); then
  TARGETS=(scenario walker_config run_json demonstrations policy checkpoint)
fi

# A build folder configured with another compiler would lose the options below on reconfiguring.
if [[ -f build-fuzz/CMakeCache.txt ]] && ! grep -q '^CMAKE_CXX_COMPILER:[A-Z]*=.*clang++-14$' build-fuzz/CMakeCache.txt; then
  rm -f build-fuzz/CMakeCache.txt
fi
FLAGS="-O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined"
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCARROT_BUILD_FUZZERS=ON -DCARROT_BUILD_TESTS=OFF -DCARROT_BUILD_BENCH=OFF -DCARROT_BUILD_PYTHON=OFF \
  -DCMAKE_CXX_FLAGS="$FLAGS" >/dev/null
cmake --build build-fuzz -j "${CARROT_FUZZ_JOBS:-$(nproc)}" --target "${TARGETS[@]/#/fuzz_}"

# LeakSanitizer needs ptrace; where a container forbids it, run without leak checks (as
# scripts/run-sanitizers.sh does).
LEAKS=1
probe=$(ASAN_OPTIONS=detect_leaks=1 build-fuzz/fuzz/fuzz_"${TARGETS[0]}" -runs=0 2>&1 || true)
if grep -q "LeakSanitizer has encountered a fatal error" <<<"$probe"; then
  echo "carrot: LeakSanitizer cannot run on this machine (no ptrace); fuzzing without leak checks" >&2
  LEAKS=0
fi
# A smaller quarantine and no fill of new blocks: about 1.6 times the executions per second of
# the defaults (use-after-free within the last 32 MB of frees is still caught).
export ASAN_OPTIONS="detect_leaks=$LEAKS:abort_on_error=1:quarantine_size_mb=32:max_malloc_fill_size=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# LibTorch's own leak on a corrupt archive (scripts/sanitizers/lsan-fuzz.supp, with its reason).
export LSAN_OPTIONS="suppressions=$PWD/scripts/sanitizers/lsan-fuzz.supp:print_suppressions=0"
# Reports name files and lines (llvm-14's symbolizer, not on PATH without Debian's llvm package).
if [[ -x /usr/lib/llvm-14/bin/llvm-symbolizer ]]; then export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer; fi

# classify: each artifact run again alone and sorted (scripts/fuzz-classify.sh).
source scripts/fuzz-classify.sh

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
failed=0
rows=()
for target in "${TARGETS[@]}"; do
  binary="build-fuzz/fuzz/fuzz_$target"
  findings="build-fuzz/findings/$target"
  rm -rf "$findings"
  mkdir -p "$findings" "$scratch/$target"
  cp -r "fuzz/corpus/$target/." "$scratch/$target/"
  log="build-fuzz/findings/$target.log"
  dict=()
  if [[ -f "fuzz/dict/$target.dict" ]]; then dict=(-dict="fuzz/dict/$target.dict"); fi
  # The policy seeds include the committed 206 KB policy; mutants of it take twice as long as
  # the tiny-network seed's and reach the same loader code (its weights are data). Capping the
  # input length at 32 KB keeps the tiny seed and the broken ones whole and fuzzes that much faster.
  if [[ $target == policy ]]; then dict+=(-max_len=32768); fi
  # -timeout: seconds one input may take (a hang); -rss_limit_mb: memory of the process, and by
  # default of one allocation (a huge allocation); both are findings. The LibTorch harnesses'
  # inputs are at most 32 KB, yet LibTorch's unpickler reserves whatever length a corrupt record
  # states: up to 2.5 GB it zero-fills it (30 s per input, which held the checkpoint harness at
  # about 150 executions a second). An allocation over 256 MB is their finding instead.
  limits=(-timeout=25 -rss_limit_mb=2560)
  if [[ $target == policy || $target == checkpoint ]]; then limits+=(-malloc_limit_mb=256); fi
  # Fork mode: a crash ends one child, not the run, so one budget finds more than one thing.
  # -use_value_profile guides mutations by the operands of comparisons (it found the run JSON's
  # out-of-range seed).
  "$binary" "$scratch/$target" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
    -max_total_time="$BUDGET" "${limits[@]}" -use_value_profile=1 -detect_leaks="$LEAKS" \
    -artifact_prefix="$findings/" "${dict[@]}" >"$log" 2>&1 || true
  last=$(grep -E '^#[0-9]+: ' "$log" | tail -1 || true)
  executions=$(sed -E 's/^#([0-9]+):.*/\1/' <<<"$last")
  elapsed=$(sed -nE 's/.* time: ([0-9]+)s.*/\1/p' <<<"$last")
  rate=$((${executions:-0} / (${elapsed:-0} > 0 ? elapsed : 1)))
  found=0
  external=0
  flaky=0
  for artifact in "$findings"/crash-* "$findings"/timeout-* "$findings"/oom-* "$findings"/leak-*; do
    [[ -f "$artifact" ]] || continue
    case $(classify "$binary" "$artifact" "${limits[@]}") in
      third-party) mkdir -p "$findings/third-party" && mv "$artifact" "$findings/third-party/" && external=$((external + 1)) ;;
      unreproduced) mkdir -p "$findings/unreproduced" && mv "$artifact" "$findings/unreproduced/" && flaky=$((flaky + 1)) ;;
      *) found=$((found + 1)) ;;
    esac
  done
  if ((found > 0)) || [[ -z "$executions" ]] || { [[ "${CARROT_FUZZ_STRICT:-0}" == 1 ]] && ((external > 0)); }; then
    failed=1
    echo "carrot: fuzz_$target found something; see $log and $findings/" >&2
  fi
  rows+=("$(printf '%-16s %12s %8s %9s %12s %13s' "$target" "${executions:-?}" "$rate" "$found" "$external" "$flaky")")
done

printf '%-16s %12s %8s %9s %12s %13s\n' harness executions exec/s findings third-party unreproduced
printf '%s\n' "${rows[@]}"
exit "$failed"
