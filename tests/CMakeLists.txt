# quadflow's tests: the core's Catch2 tests, then end-to-end runs of the Gmsh build.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_executable(test_core
  core/main.cpp
  core/test_gf2_system.cpp
  core/test_mesh_statistics.cpp
  core/test_parity_solver.cpp
)
target_link_libraries(test_core PRIVATE quadflow_core Catch2::Catch2)
catch_discover_tests(test_core TEST_PREFIX "core: ")

if(QUADFLOW_BUILD_GMSH)
  add_subdirectory(gmsh)
endif()
