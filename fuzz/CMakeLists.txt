# libFuzzer harnesses of carrot's file loaders (docs/fuzzing.md). Configure with clang and the
# libraries built with -fsanitize=fuzzer-no-link,address,undefined (scripts/fuzz.sh does); each
# harness links libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "CARROT_BUILD_FUZZERS needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

function(carrot_fuzzer name)
  add_executable(fuzz_${name} fuzz_${name}.cc)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

carrot_fuzzer(scenario carrot_world)
carrot_fuzzer(walker_config carrot_walker_config)
carrot_fuzzer(demonstrations carrot_dataset ${HDF5_LIBRARIES})
target_include_directories(fuzz_demonstrations PRIVATE ${HDF5_INCLUDE_DIRS})
carrot_fuzzer(run_json carrot_metrics)
carrot_fuzzer(policy carrot_learn)
carrot_fuzzer(checkpoint carrot_train_common)
# LibTorch's headers need c10::IValue complete first under clang (src/CMakeLists.txt).
target_compile_options(fuzz_policy PRIVATE ${CARROT_TORCH_CLANG_FIX})
target_compile_options(fuzz_checkpoint PRIVATE ${CARROT_TORCH_CLANG_FIX})
