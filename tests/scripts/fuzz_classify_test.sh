#!/usr/bin/env bash
# scripts/fuzz-classify.sh sorts each fuzzing artifact from the report of a re-run. Fake harnesses
# print reports shaped like AddressSanitizer's; each is classified under the same shell options
# as scripts/fuzz.sh. The LibTorch report has the full 255 frames and is classified 100 times:
# the pipeline once lost a quarter of them to SIGPIPE (pipefail) and called them carrot's.
set -euo pipefail
cd "$(dirname "$0")/../.."
source scripts/fuzz-classify.sh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

# frames FIRST_LIBRARY_FRAME...: the sanitizer's and libFuzzer's frames, then the given ones,
# then 250 LibTorch frames of a recursion, then main.
report() {
  echo "==1==ERROR: AddressSanitizer: SEGV on unknown address 0x000000000018 (pc 0x7f T0)"
  echo "    #0 0x55 in __sanitizer_print_stack_trace (/x/fuzz_checkpoint+0x1) (BuildId: 1)"
  echo "    #1 0x55 in fuzzer::PrintStackTrace() (/x/fuzz_checkpoint+0x2) (BuildId: 1)"
  local n=2 frame
  for frame in "$@"; do
    echo "    #$n 0x7f $frame"
    n=$((n + 1))
  done
  for ((i = 0; i < 250; i++)); do
    echo "    #$n 0x7f in torch::jit::ScriptTypeParser::parseTypeFromExpr(torch::jit::Expr const&) const (/lib/x86_64-linux-gnu/libtorch_cpu.so.1.13+0x3c3696c) (BuildId: feae)"
    n=$((n + 1))
  done
  echo "    #$n 0x55 in main (/x/fuzz_checkpoint+0x9) (BuildId: 1)"
  echo "SUMMARY: AddressSanitizer: SEGV"
}

fake() {  # name body -> $work/name, a shell script running body
  printf '#!/bin/sh\n%s\n' "$2" >"$work/$1"
  chmod +x "$work/$1"
}

harness() {  # name exit-status [frames...] -> a fake harness printing that report, exiting with that status
  local name=$1 status=$2
  shift 2
  report "$@" >"$work/$name.report"
  fake "$name" "cat '$work/$name.report' >&2; exit $status"
}

expect() {  # label wanted harness [times]
  local label=$1 wanted=$2 binary=$3 times=${4:-1} got last i wrong=0
  for ((i = 0; i < times; i++)); do
    got=$(classify "$binary" "$work/input" -timeout=25)
    [[ $got == "$wanted" ]] || { wrong=$((wrong + 1)); last=$got; }
  done
  if ((wrong > 0)); then
    echo "FAIL $label: $wrong of $times classified $last, wanted $wanted"
    failures=$((failures + 1))
  else
    echo "ok   $label: $wanted ($times times)"
  fi
}

touch "$work/input"
harness torch 1 "(/lib/x86_64-linux-gnu/libtorch_cpu.so.1.13+0x3bd872b) (BuildId: feae)"
expect "LibTorch's SEGV, 255 frames" third-party "$work/torch" 100
harness hdf5 1 "in malloc (/x/fuzz_demonstrations+0x3)" "in H5O__msg_decode (/lib/x86_64-linux-gnu/libhdf5_serial.so.103+0x1)"
expect "libhdf5's crash past malloc" third-party "$work/hdf5"
harness torchfree 1 "in operator delete(void*, unsigned long) (/x/fuzz_checkpoint+0x5)" \
  "(/lib/x86_64-linux-gnu/libtorch_cpu.so.1.13+0x3fc9e4f) (BuildId: feae)"
expect "LibTorch's bad free, past operator delete" third-party "$work/torchfree"
harness carrot 1 "in std::vector<float>::at(unsigned long) (/x/fuzz_checkpoint+0x4)" \
  "in carrot::learn::LoadCheckpoint(std::string const&) /src/carrot/learn/checkpoint.cc:40:3"
expect "carrot's frame before LibTorch's" carrot "$work/carrot"
fake uncaught "echo 'terminate called after throwing an instance of c10::Error' >&2; cat '$work/torch.report' >&2; exit 1"
expect "an uncaught exception through LibTorch" carrot "$work/uncaught"
fake noframes "echo '==1== ERROR: libFuzzer: timeout after 25 seconds' >&2; exit 1"
expect "a report without frames" carrot "$work/noframes"
fake passes "exit 0"
expect "an input that passes when run again" unreproduced "$work/passes"

if ((failures > 0)); then
  echo "$failures case(s) failed"
  exit 1
fi
echo "all cases passed"
