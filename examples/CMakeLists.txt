# Examples, the paper reproduction and the fretting-calc tool.
function(fretting_add_example name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  fretting_strict_warnings(${name})
endfunction()

fretting_add_example(material_constants fretting::fretting)
# The ten-line programs of the README and docs/stick_zone.md: built (so they keep compiling) and
# run as tests.
fretting_add_example(quickstart fretting::fretting)
fretting_add_example(stick_zone_example fretting::fretting)
if(FRETTING_BUILD_TESTS)
  add_test(NAME examples/quickstart COMMAND quickstart)
  add_test(NAME examples/stick_zone_example COMMAND stick_zone_example)
  add_test(NAME examples/material_constants COMMAND material_constants)
endif()

# ---------------------------------------------------------------------------------------------
# Paper reproduction (Faanes 1996): `cmake --workflow --preset paper`, or
# `cmake --build build/paper --target paper`. Target `paper` builds and runs the programs below,
# which write CSV and Markdown into ${PROJECT_BINARY_DIR}/results, then renders every figure with
# gnuplot (SVG and PNG). Program and script of each result:
#   paper_table1        table1.csv, table1.md        Table 1 (library value, printed value, difference)
#   paper_fig3          fig3.csv, fig3_ends.csv      Fig. 3: eccentricity vs stick-zone size
#   paper_fig4          fig4.csv                     Fig. 4: tangential force coefficient vs b/a
#   paper_fig5          fig5.csv                     Fig. 5: normalised slip amplitude (eqn 20)
#   paper_fig6          fig6.csv, fig6_stick.csv     Fig. 6: shear traction and slip along the contact
#   paper_text_numbers  text_numbers.md              the numbers quoted in the text
#   paper_fig7          (Section 4, when present)    Fig. 7: stress intensity factors
set(FRETTING_RESULTS_DIR ${PROJECT_BINARY_DIR}/results)
set(FRETTING_PLOTS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/plots)

set(fretting_paper_programs
  paper_table1 paper_fig3 paper_fig4 paper_fig5 paper_fig6 paper_text_numbers)
set(fretting_paper_figures fig3 fig4 fig5 fig6)
foreach(program IN LISTS fretting_paper_programs)
  fretting_add_example(${program} fretting::fretting)
endforeach()

# Section 4 (Fig. 7).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/paper_fig7.cpp)
  if(TARGET fretting::gsl)
    fretting_add_example(paper_fig7 fretting::fretting fretting::gsl)
  else()
    fretting_add_example(paper_fig7 fretting::fretting)
  endif()
  list(APPEND fretting_paper_programs paper_fig7)
endif()
if(EXISTS ${FRETTING_PLOTS_DIR}/fig7.gp)
  list(APPEND fretting_paper_figures fig7)
endif()

set(fretting_paper_commands
  COMMAND ${CMAKE_COMMAND} -E make_directory ${FRETTING_RESULTS_DIR}
  COMMAND material_constants)
foreach(program IN LISTS fretting_paper_programs)
  list(APPEND fretting_paper_commands COMMAND ${program} ${FRETTING_RESULTS_DIR})
endforeach()

# gnuplot renders the figures (Debian/Ubuntu package gnuplot-nox: terminals svg and pngcairo).
# Without it the programs still run, then the target fails and says what to install.
find_program(GNUPLOT gnuplot DOC "gnuplot, renders the paper's figures (package gnuplot-nox)")
if(GNUPLOT)
  foreach(figure IN LISTS fretting_paper_figures)
    list(APPEND fretting_paper_commands
      COMMAND ${GNUPLOT} -e "resultsdir='${FRETTING_RESULTS_DIR}'" ${FRETTING_PLOTS_DIR}/${figure}.gp)
  endforeach()
  set(fretting_paper_done
    COMMAND ${CMAKE_COMMAND} -E echo "fretting: paper results (CSV, Markdown, SVG, PNG) are in ${FRETTING_RESULTS_DIR}"
    COMMAND ${CMAKE_COMMAND} -E echo "fretting: start with ${FRETTING_RESULTS_DIR}/table1.md and ${FRETTING_RESULTS_DIR}/text_numbers.md")
else()
  message(STATUS "fretting: gnuplot not found; target `paper` will fail after writing the CSV files "
                 "(install gnuplot-nox, e.g. sudo apt-get install gnuplot-nox, then re-run cmake)")
  set(fretting_paper_done
    COMMAND ${CMAKE_COMMAND} -E echo "fretting: the CSV and Markdown results are in ${FRETTING_RESULTS_DIR}"
    COMMAND ${CMAKE_COMMAND} -E echo "fretting: ERROR: gnuplot not found, so the figures were not rendered. Install gnuplot-nox (Debian/Ubuntu: sudo apt-get install gnuplot-nox) and run: cmake --workflow --preset paper"
    COMMAND ${CMAKE_COMMAND} -E false)
endif()

add_custom_target(paper
  ${fretting_paper_commands}
  ${fretting_paper_done}
  WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
  COMMENT "fretting: reproducing Faanes (1996): Table 1, Figs 3-6, the text's numbers"
  USES_TERMINAL
  VERBATIM)
add_dependencies(paper material_constants ${fretting_paper_programs})

# Opt-in: copy the rendered SVGs into docs/figures/ (the committed copies shown in the docs).
set(fretting_paper_svgs)
foreach(figure IN LISTS fretting_paper_figures)
  list(APPEND fretting_paper_svgs ${FRETTING_RESULTS_DIR}/${figure}.svg)
endforeach()
add_custom_target(paper_update_docs_figures
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${fretting_paper_svgs} ${PROJECT_SOURCE_DIR}/docs/figures/
  COMMENT "fretting: copying the paper's SVG figures to docs/figures/"
  VERBATIM)
add_dependencies(paper_update_docs_figures paper)
include(${CMAKE_CURRENT_SOURCE_DIR}/fretting_calc.cmake)
