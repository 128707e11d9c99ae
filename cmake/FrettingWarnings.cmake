# Strict warning set used for everything the project compiles itself (tests, examples, bench).
# The headers must compile cleanly under it: they are compiled inside other people's projects.
set(FRETTING_STRICT_WARNINGS
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wdouble-promotion
  -Wold-style-cast -Wcast-qual -Wnon-virtual-dtor -Woverloaded-virtual -Wnull-dereference
  -Wformat=2 -Wundef)

function(fretting_strict_warnings target)
  target_compile_options(${target} PRIVATE ${FRETTING_STRICT_WARNINGS})
  if(FRETTING_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# Test and example sources include third-party headers (Catch2, CLI11, nlohmann-json, Boost)
# that are not held to the strict set: mark their include directories as system headers.
