# quadflow's tests: the core's Catch2 tests, then end-to-end runs of the Gmsh build.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_executable(test_core
  core/main.cpp
  core/test_gf2_system.cpp
  core/test_layouts.cpp
  core/test_mesh_statistics.cpp
  core/test_method_choice.cpp
  core/test_parity_solver.cpp
  core/test_parity_groups.cpp
  core/test_patterns.cpp
  core/test_quad_valence.cpp
  core/test_surface_shape.cpp
  core/test_thin_band.cpp
  core/test_quality_polisher.cpp
  core/test_surface_finish.cpp
  core/test_time_budget.cpp
  core/test_triangle_removal.cpp
  core/test_winslow_smoother.cpp
)
target_link_libraries(test_core PRIVATE quadflow_core Catch2::Catch2)
target_compile_definitions(test_core PRIVATE QUADFLOW_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
catch_discover_tests(test_core TEST_PREFIX "core: ")

if(QUADFLOW_BUILD_GMSH)
  add_subdirectory(gmsh)

  # installed as a user would install it, and packaged for Debian (tests/install); both read
  # this build's install rules and write install manifests in it, so never at the same time
  set(model ${QUADFLOW_GMSH_SOURCE_DIR}/benchmarks/step/mambo_s34.step)
  add_test(NAME "install: gmsh on the PATH, import gmsh, the C++ example, from an installed prefix"
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.sh ${CMAKE_BINARY_DIR}
            ${CMAKE_SOURCE_DIR} ${model} ${PROJECT_VERSION})
  add_test(NAME "install: the Debian package's fields and files, extracted and run, lintian"
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/test_deb.sh ${CMAKE_BINARY_DIR} ${model}
            ${PROJECT_VERSION})
  set_tests_properties(
    "install: gmsh on the PATH, import gmsh, the C++ example, from an installed prefix"
    "install: the Debian package's fields and files, extracted and run, lintian"
    PROPERTIES TIMEOUT 900 RESOURCE_LOCK quadflow_install)
endif()

# the build stops with what to do when it cannot get the Gmsh source
add_test(NAME "build: a missing GMSH_SOURCE stops with what to do"
  COMMAND ${CMAKE_COMMAND} -S ${CMAKE_SOURCE_DIR} -B ${CMAKE_CURRENT_BINARY_DIR}/bad-source
          -G Ninja -DGMSH_SOURCE=/nonexistent/gmsh-4.13.1)
set_tests_properties("build: a missing GMSH_SOURCE stops with what to do" PROPERTIES
  PASS_REGULAR_EXPRESSION
  "GMSH_SOURCE=/nonexistent/gmsh-4.13.1 does not exist.*To build against a Gmsh 4.13.1 source")

# the core under AddressSanitizer and UBSan (clang), and its libFuzzer targets for 20 s each
# over fuzz/corpus/ (seeds and the crashes found so far)
add_test(NAME "sanitize: core tests under ASan and UBSan, fuzzing the pattern reader, the parity solver and the chord quantizer"
  COMMAND bash ${CMAKE_SOURCE_DIR}/tests/sanitize.sh ${CMAKE_BINARY_DIR}/sanitize 20)
set_tests_properties("sanitize: core tests under ASan and UBSan, fuzzing the pattern reader, the parity solver and the chord quantizer"
  PROPERTIES TIMEOUT 1800)
