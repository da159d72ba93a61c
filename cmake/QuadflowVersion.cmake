# Writes quadflowVersion.h: quadflow's version and the commit it was built from, so that
# `gmsh -info` says which build is on the PATH. Run at every build (cmake -P), it rewrites
# the header only when the text changes, so a build without new commits recompiles nothing.
#
#   cmake -DQUADFLOW_ROOT=<source> -DQUADFLOW_VERSION=<x.y.z> -DOUTPUT=<header> -P this file

find_program(QUADFLOW_GIT git)
set(commit "unknown")
if(QUADFLOW_GIT AND EXISTS ${QUADFLOW_ROOT}/.git)
  # the build folder lives in the work tree and is ignored by .gitignore, so "dirty" means
  # a tracked file differs from the commit
  execute_process(COMMAND ${QUADFLOW_GIT} describe --always --dirty --abbrev=12
                  WORKING_DIRECTORY ${QUADFLOW_ROOT} OUTPUT_VARIABLE described
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
  if(rc EQUAL 0 AND described)
    set(commit ${described})
  endif()
endif()

set(text "// written by cmake/QuadflowVersion.cmake at build time\n"
         "#define QUADFLOW_VERSION \"${QUADFLOW_VERSION}\"\n"
         "#define QUADFLOW_COMMIT \"${commit}\"\n")
string(CONCAT text ${text})
include(${CMAKE_CURRENT_LIST_DIR}/WriteIfChanged.cmake)
quadflow_write_if_changed(${OUTPUT} "${text}")
