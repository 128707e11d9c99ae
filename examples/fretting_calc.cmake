# fretting-calc: the command-line tool (examples/fretting_calc.cpp, docs/cli.md).
# Included from examples/CMakeLists.txt. Needs CLI11 and nlohmann-json (Debian: libcli11-dev,
# nlohmann-json3-dev); without them the tool is skipped with a warning (and so are its tests).
find_package(CLI11 CONFIG QUIET)
find_package(nlohmann_json 3.2 CONFIG QUIET)
if(NOT CLI11_FOUND OR NOT nlohmann_json_FOUND)
  message(WARNING "fretting: CLI11 or nlohmann_json not found (Debian: libcli11-dev "
                  "nlohmann-json3-dev): fretting-calc is not built")
  return()
endif()

add_executable(fretting-calc ${CMAKE_CURRENT_LIST_DIR}/fretting_calc.cpp)
# The imported targets bring their include directories in as system headers: the strict
# warning set applies to fretting-calc and the fretting headers only.
target_link_libraries(fretting-calc PRIVATE fretting::fretting CLI11::CLI11
                                            nlohmann_json::nlohmann_json)
fretting_strict_warnings(fretting-calc)

if(FRETTING_INSTALL)
  install(TARGETS fretting-calc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
