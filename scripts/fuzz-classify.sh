# Sourced by scripts/fuzz.sh (and its test, tests/scripts/fuzz_classify_test.sh): classify.
# Each artifact is run again alone. One that then passes came from the machine's load, not the
# input (a child stalled past -timeout); it is kept apart and not counted. A crash whose first
# frame past the sanitizers, libFuzzer, libc and the C++ library lies in libhdf5 or LibTorch is
# that library's own (corrupt metadata it parses): carrot cannot fix it, docs/fuzzing.md lists
# what was seen. An uncaught exception is always carrot's (it should have become a status).
# Every stage of the pipeline below reads its whole input: under pipefail, a stage that quits
# early (head -1, grep -q) can kill the one before it with SIGPIPE, and the pipeline then fails
# whatever the frame was (it counted a quarter of LibTorch's crashes as carrot's).
classify() {  # harness artifact [limit flags...] -> carrot | third-party | unreproduced
  local report first
  if report=$(timeout 300 "$1" "${@:3}" "$2" 2>&1); then
    echo unreproduced
    return
  fi
  first=$(grep -E '^ +#[0-9]+ ' <<<"$report" \
    | grep -vE ' in (__sanitizer|__interceptor|__asan|__ubsan|fuzzer::|malloc|calloc|realloc|posix_memalign|operator new|operator delete|free|std::|__gnu_cxx::)|libc\.so|/libc-|nptl/|stdlib/|signal/|sysdeps/' \
    | sed -n 1p || true)
  if grep -q "terminate called" <<<"$report"; then
    echo carrot
  elif grep -qE 'lib(hdf5|torch|c10)[^ /]*\.so' <<<"$first"; then
    echo third-party
  else
    echo carrot
  fi
}
