# libFuzzer harnesses (clang only): added by the root CMakeLists when FRETTING_BUILD_FUZZ=ON
# (preset `fuzz`). Built with libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer; every
# sanitizer finding aborts (-fno-sanitize-recover=all). Run by .ci/robustness from copies of the
# seed corpus tests/fuzz/corpus (docs/robustness.md, "Fuzzing"):
#   fuzz_public_api  the closed-form core in float, double and long double;
#   fuzz_public_api_fast  the same harness without the fatigue entries (cycle_fatigue and
#                    contact_cycle, its slowest, which the full target covers), long double for
#                    one input in eight, built -O2 without sanitizers: the many executions;
#   fuzz_gsl_routes  the numerical routes of fretting::gsl (slow per call: a time-boxed run).
# The wider reference of long double is IEEE binary128 (GCC's libquadmath, found next to the
# GCC installation clang uses).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FRETTING_BUILD_FUZZ needs clang++ (libFuzzer): "
                      "configure with -DCMAKE_CXX_COMPILER=clang++ (preset fuzz)")
endif()

file(GLOB FRETTING_GCC_DIRS /usr/lib/gcc/*/* /usr/lib64/gcc/*/* /usr/local/lib/gcc/*/*)
find_library(FRETTING_QUADMATH_LIBRARY NAMES quadmath libquadmath.so.0 HINTS ${FRETTING_GCC_DIRS})
if(NOT FRETTING_QUADMATH_LIBRARY)
  message(FATAL_ERROR "FRETTING_BUILD_FUZZ needs libquadmath (shipped with GCC) for the long "
                      "double reference")
endif()

set(FRETTING_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
                        -fno-omit-frame-pointer)

add_executable(fuzz_public_api fuzz_public_api.cpp)
target_link_libraries(fuzz_public_api PRIVATE fretting::fretting ${FRETTING_QUADMATH_LIBRARY})
target_compile_options(fuzz_public_api PRIVATE ${FRETTING_FUZZ_FLAGS})
target_link_options(fuzz_public_api PRIVATE ${FRETTING_FUZZ_FLAGS})
fretting_strict_warnings(fuzz_public_api)

# Without sanitizers (ASan cost 1.4x of the rate, UBSan 1.25x): memory errors and undefined
# behaviour are the full target's, the clang ASan + UBSan test build's and valgrind's job; this
# target checks the invariants at volume.
set(FRETTING_FUZZ_FAST_FLAGS -fsanitize=fuzzer)
add_executable(fuzz_public_api_fast fuzz_public_api.cpp)
target_link_libraries(fuzz_public_api_fast PRIVATE fretting::fretting ${FRETTING_QUADMATH_LIBRARY})
target_compile_definitions(fuzz_public_api_fast PRIVATE FRETTING_FUZZ_FAST)
target_compile_options(fuzz_public_api_fast PRIVATE ${FRETTING_FUZZ_FAST_FLAGS} -O2)
target_link_options(fuzz_public_api_fast PRIVATE ${FRETTING_FUZZ_FAST_FLAGS})
fretting_strict_warnings(fuzz_public_api_fast)

if(TARGET fretting::gsl)
  add_executable(fuzz_gsl_routes fuzz_gsl_routes.cpp)
  target_link_libraries(fuzz_gsl_routes PRIVATE fretting::gsl ${FRETTING_QUADMATH_LIBRARY})
  target_compile_options(fuzz_gsl_routes PRIVATE ${FRETTING_FUZZ_FLAGS})
  target_link_options(fuzz_gsl_routes PRIVATE ${FRETTING_FUZZ_FLAGS})
  fretting_strict_warnings(fuzz_gsl_routes)
endif()
