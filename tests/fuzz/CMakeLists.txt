# libFuzzer harness of the public API (clang only): added by the root CMakeLists when
# FRETTING_BUILD_FUZZ=ON (preset `fuzz`). Built with libFuzzer, AddressSanitizer and
# UndefinedBehaviorSanitizer; every sanitizer finding aborts (-fno-sanitize-recover=all).
# Run by .ci/robustness from a copy of the seed corpus tests/fuzz/corpus.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FRETTING_BUILD_FUZZ needs clang++ (libFuzzer): "
                      "configure with -DCMAKE_CXX_COMPILER=clang++ (preset fuzz)")
endif()

set(FRETTING_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
                        -fno-omit-frame-pointer)
add_executable(fuzz_public_api fuzz_public_api.cpp)
target_link_libraries(fuzz_public_api PRIVATE fretting::fretting)
target_compile_options(fuzz_public_api PRIVATE ${FRETTING_FUZZ_FLAGS})
target_link_options(fuzz_public_api PRIVATE ${FRETTING_FUZZ_FLAGS})
fretting_strict_warnings(fuzz_public_api)
