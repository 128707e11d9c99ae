# API documentation with Doxygen (optional; not a CI dependency).
#
# When Doxygen is found, adds the target `docs` (not part of ALL):
#   cmake --build <build-dir> --target docs
# which runs doxygen over include/ with docs/*.md as extra pages (docs/api.md is the main
# page) and writes HTML to ${PROJECT_BINARY_DIR}/docs/html. Without Doxygen: nothing.
#
# Included from the root CMakeLists.txt: include(cmake/FrettingDocs.cmake)

find_package(Doxygen QUIET)

function(fretting_add_docs)
  if(NOT DOXYGEN_FOUND)
    return()
  endif()
  if(TARGET docs)
    message(STATUS "fretting: a target `docs` exists already; the Doxygen target is not added")
    return()
  endif()

  file(GLOB _fretting_doc_pages CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/docs/*.md")

  # The DOXYGEN_* variables are local to this function.
  set(DOXYGEN_PROJECT_NAME "fretting")
  set(DOXYGEN_PROJECT_NUMBER "${PROJECT_VERSION}")
  set(DOXYGEN_PROJECT_BRIEF "Exact solutions for worn flat fretting contacts (Faanes 1996)")
  set(DOXYGEN_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/docs")
  set(DOXYGEN_FILE_PATTERNS "*.hpp" "*.md")
  set(DOXYGEN_EXTENSION_MAPPING "hpp=C++")
  set(DOXYGEN_RECURSIVE YES)
  set(DOXYGEN_FULL_PATH_NAMES YES)
  set(DOXYGEN_STRIP_FROM_PATH "${PROJECT_SOURCE_DIR}")
  set(DOXYGEN_STRIP_FROM_INC_PATH "${PROJECT_SOURCE_DIR}/include")
  set(DOXYGEN_USE_MDFILE_AS_MAINPAGE "${PROJECT_SOURCE_DIR}/docs/api.md")
  set(DOXYGEN_IMAGE_PATH "${PROJECT_SOURCE_DIR}/docs/figures")
  set(DOXYGEN_MARKDOWN_SUPPORT YES)
  set(DOXYGEN_AUTOLINK_SUPPORT YES)
  set(DOXYGEN_EXTRACT_ALL YES)
  set(DOXYGEN_EXTRACT_STATIC YES)
  set(DOXYGEN_EXTRACT_PRIVATE NO)
  # Implementation details are not part of the API.
  set(DOXYGEN_EXCLUDE_SYMBOLS "detail" "*::detail" "*::detail::*")
  set(DOXYGEN_HIDE_UNDOC_CLASSES NO)
  set(DOXYGEN_SORT_MEMBER_DOCS NO)
  set(DOXYGEN_SOURCE_BROWSER YES)
  set(DOXYGEN_GENERATE_HTML YES)
  set(DOXYGEN_GENERATE_LATEX NO)
  set(DOXYGEN_GENERATE_TREEVIEW YES)
  set(DOXYGEN_QUIET YES)
  set(DOXYGEN_WARN_IF_UNDOCUMENTED NO)

  doxygen_add_docs(docs
    "${PROJECT_SOURCE_DIR}/include"
    ${_fretting_doc_pages}
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
    COMMENT "Building the API documentation with Doxygen into ${PROJECT_BINARY_DIR}/docs")
endfunction()

fretting_add_docs()
