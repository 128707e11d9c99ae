# Tests of the command-line tool fretting-calc: run the built executable, check stdout, stderr
# and the exit status. Added from the root CMakeLists when examples and tests are both on.
if(NOT TARGET fretting-calc)
  message(STATUS "fretting: fretting-calc is not built, its tests are skipped")
  return()
endif()

# Imported targets are local to the directory that found them: tests/ and examples/ are
# siblings of this directory, so find what the test needs again.
find_package(Catch2 REQUIRED)
include(Catch)
find_package(nlohmann_json 3.2 CONFIG REQUIRED)

# Catch2 main: v3 ships one; for v2 tests/CMakeLists.txt builds fretting_catch_main (a global
# target; the variable FRETTING_CATCH_MAIN set there is not visible here).
if(TARGET Catch2::Catch2WithMain)
  set(fretting_cli_main Catch2::Catch2WithMain)
elseif(TARGET fretting_catch_main)
  set(fretting_cli_main fretting_catch_main)
else()
  add_library(fretting_cli_catch_main STATIC ${PROJECT_SOURCE_DIR}/tests/support/catch_main.cpp)
  target_link_libraries(fretting_cli_catch_main PUBLIC Catch2::Catch2)
  set(fretting_cli_main fretting_cli_catch_main)
endif()

add_executable(cli_test_cli test_cli.cpp)
target_include_directories(cli_test_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(cli_test_cli PRIVATE ${fretting_cli_main} fretting::fretting
                                           nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test_cli PRIVATE
                           FRETTING_CALC_PATH="$<TARGET_FILE:fretting-calc>")
add_dependencies(cli_test_cli fretting-calc)
fretting_strict_warnings(cli_test_cli)
catch_discover_tests(cli_test_cli TEST_PREFIX "cli/test_cli: " PROPERTIES LABELS cli
                     DISCOVERY_TIMEOUT 60)
