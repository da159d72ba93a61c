# Benchmarks of the core (compare.py drives the Gmsh build separately)
add_executable(parity_bench parity_bench.cpp)
target_link_libraries(parity_bench PRIVATE quadflow_core)
