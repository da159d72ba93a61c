# Added by Gmsh's own CMakeLists.txt (see patches/0007-quadflow-registration-*.patch) with
# add_subdirectory(${QUADFLOW_DIR}/src/gmsh ...): compiles quadflow's core and its Gmsh adapter
# into Gmsh's library and executable.

set(QUADFLOW_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)
get_filename_component(QUADFLOW_ROOT ${QUADFLOW_ROOT} ABSOLUTE)
include(${QUADFLOW_ROOT}/cmake/QuadflowSources.cmake)

set(ADAPTER_SRC quadflowGmsh.cpp quadflowSurface.cpp quadflowSurfaceMesh.cpp
  quadflowOptions.cpp quadflowParity.cpp quadflowThinBands.cpp quadflowTopology.cpp quadflowSubdivision.cpp quadflowSplitRepair.cpp quadflowSmoothing.cpp quadflowPatterns.cpp quadflowPatternsPeriodic.cpp
  quadflowPatternsRound.cpp quadflowPatternPrediction.cpp quadflowUserSettings.cpp
  quadflowVersion.cpp)
file(GLOB ADAPTER_HDR ${CMAKE_CURRENT_SOURCE_DIR}/*.h)

# Gmsh builds as C++14; quadflow is C++17. The flag is set per source file, in the scope of
# Gmsh's top-level directory, where its targets are defined.
set(QUADFLOW_ALL_SRC)
foreach(f ${ADAPTER_SRC})
  list(APPEND QUADFLOW_ALL_SRC ${CMAKE_CURRENT_SOURCE_DIR}/${f})
endforeach()
foreach(f ${QUADFLOW_CORE_SOURCES})
  list(APPEND QUADFLOW_ALL_SRC ${QUADFLOW_ROOT}/${f})
endforeach()
include(${QUADFLOW_ROOT}/cmake/EmbedPatterns.cmake)
quadflow_embed_patterns(${CMAKE_CURRENT_BINARY_DIR}/quadflow_patterns.cpp)
list(APPEND QUADFLOW_ALL_SRC ${CMAKE_CURRENT_BINARY_DIR}/quadflow_patterns.cpp)
set_source_files_properties(${QUADFLOW_ALL_SRC} DIRECTORY ${CMAKE_SOURCE_DIR}
  PROPERTIES COMPILE_OPTIONS "-std=gnu++17")

# append_gmsh_src() prefixes each file with its first argument
set(ROOTED_SRC)
foreach(f ${QUADFLOW_ALL_SRC} ${ADAPTER_HDR})
  file(RELATIVE_PATH rel / ${f})
  list(APPEND ROOTED_SRC ${rel})
endforeach()
append_gmsh_src("" "${ROOTED_SRC}")

# quadflowVersion.h: the version of quadflow's project() line and the commit, written now so
# that it exists, and again at every build (the target below runs first: a deferred call, as
# Gmsh defines its library targets after this file)
file(STRINGS ${QUADFLOW_ROOT}/CMakeLists.txt project_line REGEX "^project\\(quadflow VERSION")
string(REGEX REPLACE ".*VERSION ([0-9.]+).*" "\\1" QUADFLOW_VERSION "${project_line}")
set(version_args -DQUADFLOW_ROOT=${QUADFLOW_ROOT} -DQUADFLOW_VERSION=${QUADFLOW_VERSION}
  -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/quadflowVersion.h
  -P ${QUADFLOW_ROOT}/cmake/QuadflowVersion.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${version_args})
add_custom_target(quadflow_version COMMAND ${CMAKE_COMMAND} ${version_args}
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/quadflowVersion.h
  COMMENT "Quadflow: version ${QUADFLOW_VERSION}, commit from git describe")
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/quadflowVersion.cpp
  DIRECTORY ${CMAKE_SOURCE_DIR} PROPERTIES INCLUDE_DIRECTORIES ${CMAKE_CURRENT_BINARY_DIR})
function(quadflow_version_first)
  foreach(t lib shared gmsh)
    if(TARGET ${t})
      add_dependencies(${t} quadflow_version)
    endif()
  endforeach()
endfunction()
cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR} CALL quadflow_version_first)

# gmsh.py next to libgmsh.so in the build tree, so that `import gmsh` works from there
configure_file(${CMAKE_SOURCE_DIR}/api/gmsh.py ${CMAKE_BINARY_DIR}/gmsh.py COPYONLY)

# A small program that reads back the GUI's 2D algorithm list (needs FLTK and the private API)
if(HAVE_FLTK AND ENABLE_PRIVATE_API AND ENABLE_BUILD_DYNAMIC)
  add_executable(quadflow_gui_check ${QUADFLOW_ROOT}/tests/gmsh/gui_check.cpp)
  target_link_libraries(quadflow_gui_check shared)
  file(GLOB GMSH_SRC_DIRS LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/src/*)
  target_include_directories(quadflow_gui_check PRIVATE ${GMSH_SRC_DIRS}
    ${CMAKE_SOURCE_DIR}/api ${CMAKE_BINARY_DIR}/src/common)
  set_target_properties(quadflow_gui_check PROPERTIES RUNTIME_OUTPUT_DIRECTORY
    ${CMAKE_BINARY_DIR})
endif()

# The C++ example of README.md, built against libgmsh like any user program
if(ENABLE_BUILD_DYNAMIC)
  add_executable(quadflow_example_mesh_step ${QUADFLOW_ROOT}/examples/mesh_step.cpp)
  target_link_libraries(quadflow_example_mesh_step shared)
  target_include_directories(quadflow_example_mesh_step PRIVATE ${CMAKE_SOURCE_DIR}/api)
  set_target_properties(quadflow_example_mesh_step PROPERTIES RUNTIME_OUTPUT_DIRECTORY
    ${CMAKE_BINARY_DIR})
endif()
