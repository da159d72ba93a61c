# Compiles through ccache when it is installed. CCACHE_BASEDIR is the source root, so that the
# absolute paths of a clone (and of the Gmsh tree extracted into its build folder) become
# relative ones: a fresh clone built in <clone>/build hits the cache an earlier clone filled.
find_program(CCACHE_PROGRAM ccache)
set(QUADFLOW_COMPILER_LAUNCHER "")
if(CCACHE_PROGRAM)
  set(QUADFLOW_COMPILER_LAUNCHER ${CMAKE_BINARY_DIR}/ccache-launcher)
  file(WRITE ${QUADFLOW_COMPILER_LAUNCHER}
"#!/bin/sh
# written by cmake/Ccache.cmake
CCACHE_BASEDIR='${CMAKE_SOURCE_DIR}'
CCACHE_NOHASHDIR=true
CCACHE_SLOPPINESS=include_file_mtime,include_file_ctime
export CCACHE_BASEDIR CCACHE_NOHASHDIR CCACHE_SLOPPINESS
exec '${CCACHE_PROGRAM}' \"$@\"
")
  file(CHMOD ${QUADFLOW_COMPILER_LAUNCHER} PERMISSIONS OWNER_READ OWNER_WRITE
    OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  set(CMAKE_C_COMPILER_LAUNCHER ${QUADFLOW_COMPILER_LAUNCHER})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${QUADFLOW_COMPILER_LAUNCHER})
  message(STATUS "quadflow: compiling through ccache (CCACHE_BASEDIR=${CMAKE_SOURCE_DIR})")
else()
  message(STATUS "quadflow: ccache not found, compiling without a cache")
endif()
