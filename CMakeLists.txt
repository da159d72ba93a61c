# quadflow: a quadrilateral surface meshing pipeline compiled into Gmsh 4.13.1
# SPDX-License-Identifier: GPL-2.0-or-later
cmake_minimum_required(VERSION 3.18...3.25)
project(quadflow VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(QUADFLOW_BUILD_GMSH "Build Gmsh 4.13.1 with quadflow compiled in" ON)
option(QUADFLOW_BUILD_TESTS "Build quadflow's tests" ON)
option(QUADFLOW_SANITIZE "Build the core and its tests with AddressSanitizer and UBSan" OFF)
option(QUADFLOW_FUZZ "Build the core's libFuzzer targets (fuzz/; needs clang)" OFF)
if(QUADFLOW_SANITIZE OR QUADFLOW_FUZZ)
  # every translation unit, so that Catch2 and Eigen code inlined into the tests is checked too
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
set(GMSH_SOURCE "" CACHE PATH
  "Gmsh 4.13.1 source tree or tarball; empty: Debian's source package, fetched with apt-get")

include(cmake/Ccache.cmake)
include(cmake/QuadflowSources.cmake)

# The core: plain C++17 (std and Eigen), no Gmsh. Built here for its tests; the Gmsh build
# compiles the same sources into Gmsh's library.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(cmake/EmbedPatterns.cmake)
quadflow_embed_patterns(${CMAKE_CURRENT_BINARY_DIR}/quadflow_patterns.cpp)
add_library(quadflow_core STATIC ${QUADFLOW_CORE_SOURCES}
  ${CMAKE_CURRENT_BINARY_DIR}/quadflow_patterns.cpp)
target_include_directories(quadflow_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(quadflow_core PUBLIC Eigen3::Eigen)
target_compile_options(quadflow_core PRIVATE -Wall -Wextra)

add_subdirectory(benchmarks)
if(QUADFLOW_FUZZ)
  add_subdirectory(fuzz)
endif()

if(QUADFLOW_BUILD_GMSH)
  include(cmake/GmshSuperbuild.cmake)
  include(cmake/Install.cmake)
endif()

if(QUADFLOW_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
