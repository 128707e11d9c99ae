# Examples, the paper reproduction and (later) the fretting-calc tool.
function(fretting_add_example name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  fretting_strict_warnings(${name})
endfunction()

fretting_add_example(material_constants fretting::fretting)

# `cmake --build --preset paper` builds target `paper`, which runs the paper-reproduction
# programs; their results land in ${PROJECT_BINARY_DIR}/results.
set(FRETTING_RESULTS_DIR ${PROJECT_BINARY_DIR}/results)
add_custom_target(paper
  COMMAND ${CMAKE_COMMAND} -E make_directory ${FRETTING_RESULTS_DIR}
  COMMAND material_constants
  COMMAND ${CMAKE_COMMAND} -E echo "fretting: paper results are in ${FRETTING_RESULTS_DIR}"
  WORKING_DIRECTORY ${FRETTING_RESULTS_DIR}
  USES_TERMINAL
  VERBATIM)
add_dependencies(paper material_constants)
