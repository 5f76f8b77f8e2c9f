# Writes OUT (a one-line header) with the source tree's git hash, "-dirty" when tracked files
# differ from HEAD; rewritten only when the line changes, so an unchanged tree rebuilds
# nothing. Run at every build (add_custom_target in libsrc/core): a configure-time hash goes
# stale with the next commit, and provenance must name the code that ran.
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${SRC}
  OUTPUT_VARIABLE hash OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT hash)
  set(hash "unknown")
else()
  execute_process(COMMAND git diff --quiet HEAD -- WORKING_DIRECTORY ${SRC} RESULT_VARIABLE dirty ERROR_QUIET)
  if(NOT dirty EQUAL 0)
    set(hash "${hash}-dirty")
  endif()
endif()
set(line "#define PACKFOAM_GIT_HASH \"${hash}\"\n")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT "${old}" STREQUAL "${line}")
  file(WRITE ${OUT} "${line}")
endif()
