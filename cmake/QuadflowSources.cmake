# The core's translation units, relative to the quadflow root: std and Eigen only, no Gmsh.
# Shared by the standalone core build and by the Gmsh build (src/gmsh/CMakeLists.txt).
set(QUADFLOW_CORE_SOURCES
  src/core/gf2_system.cpp
  src/core/mesh_statistics.cpp
  src/core/method_choice.cpp
  src/core/parity_solver.cpp
  src/core/parity_groups.cpp
  src/core/element_quality.cpp
  src/core/mesh_orientation.cpp
  src/core/triangle_removal.cpp
  src/core/winslow_smoother.cpp
  src/core/surface_smoother.cpp
  src/core/quality_polisher.cpp
  src/core/surface_finish.cpp
  src/core/pattern.cpp
  src/core/pattern_catalogue.cpp
  src/core/chord_quantizer.cpp
  src/core/pattern_mesh.cpp
  src/core/ring_layout.cpp
  src/core/cube_sphere.cpp
  src/core/cone_layout.cpp
  src/core/surface_shape.cpp
  src/core/quad_valence.cpp
  src/core/thin_band.cpp
)
