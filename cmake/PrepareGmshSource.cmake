# Puts a patched Gmsh 4.13.1 source tree at QUADFLOW_GMSH_SOURCE_DIR, at configure time.
#
# Where the source comes from:
#   GMSH_SOURCE empty     Debian's source package gmsh 4.13.1+ds1, fetched with apt-get source
#                         by cmake/fetch-gmsh-source.sh and checked against its SHA-256
#   GMSH_SOURCE=<dir>     a Gmsh 4.13.1 source tree (copied; the original is not modified)
#   GMSH_SOURCE=<tarball> a Gmsh 4.13.1 source tarball (.tar.xz, .tgz, ...)
#
# The tree is extracted once. The series patches/NNNN-*.patch is then applied in order; when the
# series changes, the old one is reversed (last patch first) and the new one applied, so that
# only the files they touch are rebuilt.

file(GLOB QUADFLOW_GMSH_PATCHES ${CMAKE_SOURCE_DIR}/patches/[0-9][0-9][0-9][0-9]-*.patch)
list(SORT QUADFLOW_GMSH_PATCHES)
set(QUADFLOW_GMSH_SOURCE_DIR ${CMAKE_BINARY_DIR}/gmsh-4.13.1)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${QUADFLOW_GMSH_PATCHES}
  ${CMAKE_SOURCE_DIR}/patches)

function(quadflow_fail what)
  message(FATAL_ERROR "quadflow: ${what}\n"
    "  To build against a Gmsh 4.13.1 source you already have, configure with\n"
    "    cmake -DGMSH_SOURCE=/path/to/gmsh-4.13.1-tree-or-tarball ...\n"
    "  To fetch Debian's source package, apt must reach a Debian archive (see README.md).")
endfunction()

function(quadflow_extract_tarball tarball)
  set(tmp ${CMAKE_BINARY_DIR}/gmsh-extract)
  file(REMOVE_RECURSE ${tmp})
  file(MAKE_DIRECTORY ${tmp})
  message(STATUS "quadflow: extracting ${tarball}")
  file(ARCHIVE_EXTRACT INPUT ${tarball} DESTINATION ${tmp})
  file(GLOB top LIST_DIRECTORIES true ${tmp}/*)
  list(LENGTH top n)
  if(NOT n EQUAL 1 OR NOT IS_DIRECTORY ${top})
    quadflow_fail("${tarball} does not hold a single top-level source folder")
  endif()
  file(RENAME ${top} ${QUADFLOW_GMSH_SOURCE_DIR})
  file(REMOVE_RECURSE ${tmp})
endfunction()

# 1. The pristine tree
if(GMSH_SOURCE)
  get_filename_component(origin ${GMSH_SOURCE} ABSOLUTE)
  if(NOT EXISTS ${origin})
    quadflow_fail("GMSH_SOURCE=${GMSH_SOURCE} does not exist")
  endif()
else()
  set(origin "debian:gmsh_4.13.1+ds1.orig.tar.xz")
endif()
set(origin_stamp ${QUADFLOW_GMSH_SOURCE_DIR}/.quadflow-origin)
set(have_tree FALSE)
if(EXISTS ${origin_stamp})
  file(READ ${origin_stamp} old_origin)
  if(old_origin STREQUAL origin)
    set(have_tree TRUE)
  endif()
endif()

if(NOT have_tree)
  file(REMOVE_RECURSE ${QUADFLOW_GMSH_SOURCE_DIR})
  if(NOT GMSH_SOURCE)
    execute_process(
      COMMAND bash ${CMAKE_SOURCE_DIR}/cmake/fetch-gmsh-source.sh ${CMAKE_BINARY_DIR}/gmsh-download
      OUTPUT_VARIABLE tarball OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      quadflow_fail("could not fetch Debian's source package gmsh 4.13.1+ds1 (see above)")
    endif()
    quadflow_extract_tarball(${tarball})
  elseif(IS_DIRECTORY ${origin})
    message(STATUS "quadflow: copying the Gmsh source tree ${origin}")
    file(COPY ${origin}/ DESTINATION ${QUADFLOW_GMSH_SOURCE_DIR} PATTERN .git EXCLUDE)
  else()
    quadflow_extract_tarball(${origin})
  endif()
  file(READ ${QUADFLOW_GMSH_SOURCE_DIR}/CMakeLists.txt gmsh_cmake)
  if(NOT gmsh_cmake MATCHES "set\\(GMSH_MINOR_VERSION 13\\)" OR
     NOT gmsh_cmake MATCHES "set\\(GMSH_PATCH_VERSION 1\\)")
    quadflow_fail("${origin} is not the source of Gmsh 4.13.1")
  endif()
  file(WRITE ${origin_stamp} "${origin}")
  file(REMOVE ${QUADFLOW_GMSH_SOURCE_DIR}/.quadflow-applied.patch)
  file(REMOVE_RECURSE ${QUADFLOW_GMSH_SOURCE_DIR}/.quadflow-applied)
endif()

# 2. The patch series
find_program(PATCH_PROGRAM patch)
if(NOT PATCH_PROGRAM)
  quadflow_fail("the program 'patch' is needed (apt-get install patch)")
endif()
if(NOT QUADFLOW_GMSH_PATCHES)
  quadflow_fail("no patch in ${CMAKE_SOURCE_DIR}/patches")
endif()

# what a series is, to compare: each patch's name and text
function(quadflow_series_text out)
  set(text "")
  foreach(p ${ARGN})
    get_filename_component(name ${p} NAME)
    file(READ ${p} body)
    string(APPEND text "${name}\n${body}")
  endforeach()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

function(quadflow_patch direction patch)
  execute_process(COMMAND ${PATCH_PROGRAM} ${direction} -p1 -s -i ${patch}
    WORKING_DIRECTORY ${QUADFLOW_GMSH_SOURCE_DIR} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    file(REMOVE ${origin_stamp})
    get_filename_component(name ${patch} NAME)
    quadflow_fail("${name} does not apply to ${origin} (${direction}); the tree will be "
      "extracted anew at the next configure")
  endif()
endfunction()

set(applied_dir ${QUADFLOW_GMSH_SOURCE_DIR}/.quadflow-applied)
file(GLOB applied ${applied_dir}/*.patch)
list(SORT applied)
quadflow_series_text(old_series ${applied})
quadflow_series_text(new_series ${QUADFLOW_GMSH_PATCHES})
if(NOT old_series STREQUAL new_series)
  # a tree from before the series held one patch
  if(EXISTS ${QUADFLOW_GMSH_SOURCE_DIR}/.quadflow-applied.patch)
    quadflow_patch(-R ${QUADFLOW_GMSH_SOURCE_DIR}/.quadflow-applied.patch)
    file(REMOVE ${QUADFLOW_GMSH_SOURCE_DIR}/.quadflow-applied.patch)
  endif()
  if(applied)
    message(STATUS "quadflow: reversing the previously applied Gmsh patches")
    list(REVERSE applied)
    foreach(p ${applied})
      quadflow_patch(-R ${p})
    endforeach()
  endif()
  file(REMOVE_RECURSE ${applied_dir})
  file(MAKE_DIRECTORY ${applied_dir})
  foreach(p ${QUADFLOW_GMSH_PATCHES})
    get_filename_component(name ${p} NAME)
    message(STATUS "quadflow: applying patches/${name}")
    quadflow_patch(-N ${p})
    file(COPY_FILE ${p} ${applied_dir}/${name})
  endforeach()
endif()
