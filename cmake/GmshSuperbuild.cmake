# Builds Gmsh 4.13.1 with quadflow compiled in, as an external project in <build>/gmsh-build:
# the `gmsh` executable (FLTK GUI, OpenCASCADE), libgmsh.so and gmsh.py next to it.
include(ExternalProject)
include(${CMAKE_CURRENT_LIST_DIR}/PrepareGmshSource.cmake)

set(QUADFLOW_GMSH_BINARY_DIR ${CMAKE_BINARY_DIR}/gmsh-build)
set(QUADFLOW_GMSH_EXECUTABLE ${QUADFLOW_GMSH_BINARY_DIR}/gmsh)

set(gmsh_launcher "")
if(QUADFLOW_COMPILER_LAUNCHER)
  set(gmsh_launcher -DCMAKE_C_COMPILER_LAUNCHER=${QUADFLOW_COMPILER_LAUNCHER}
                    -DCMAKE_CXX_COMPILER_LAUNCHER=${QUADFLOW_COMPILER_LAUNCHER})
endif()

# Debian names ANN's library libann, where Gmsh looks for libANN
find_library(QUADFLOW_ANN_LIB NAMES ANN ann)
set(gmsh_ann "")
if(QUADFLOW_ANN_LIB)
  set(gmsh_ann -DANN_LIB=${QUADFLOW_ANN_LIB})
endif()

ExternalProject_Add(gmsh
  SOURCE_DIR ${QUADFLOW_GMSH_SOURCE_DIR}
  BINARY_DIR ${QUADFLOW_GMSH_BINARY_DIR}
  CMAKE_GENERATOR Ninja
  CMAKE_ARGS
    -DCMAKE_BUILD_TYPE=Release
    ${gmsh_launcher}
    -DQUADFLOW_DIR=${CMAKE_SOURCE_DIR}
    -DENABLE_QUADFLOW=ON
    # this "+ds1" tree ships no Eigen, ALGLIB, ANN, gmm, METIS, voro++: Debian's are used
    -DENABLE_SYSTEM_CONTRIB=ON
    ${gmsh_ann}
    -DENABLE_FLTK=ON
    -DENABLE_OCC=ON
    -DENABLE_OCC_CAF=ON
    -DENABLE_OPENMP=ON
    # libgmsh.so, the gmsh executable linked to it, and the symbols the GUI test reads
    -DENABLE_BUILD_SHARED=ON
    -DENABLE_BUILD_DYNAMIC=ON
    -DENABLE_PRIVATE_API=ON
    -DENABLE_TESTS=OFF
    -DENABLE_MED=OFF
    -DENABLE_CGNS=OFF
    # `gmsh --version` says 4.13.1+quadflow<version> (a release: no Gmsh git hash appended,
    # which would be quadflow's commit at configure time); `gmsh -info` names the commit
    -DGMSH_RELEASE=ON
    -DGMSH_EXTRA_VERSION=+quadflow${PROJECT_VERSION}
    # installed as <prefix>/lib (not Debian's multiarch folder), where gmsh.py looks for
    # libgmsh.so first and where the executable's RPATH ($ORIGIN/../lib) points, so that an
    # install under any prefix finds its own library, never another Gmsh's
    -DCMAKE_INSTALL_LIBDIR=lib
    -DCMAKE_INSTALL_DOCDIR=share/doc/quadflow-gmsh
  INSTALL_COMMAND ""
  BUILD_ALWAYS ON
  USES_TERMINAL_CONFIGURE ON
  USES_TERMINAL_BUILD ON
  BUILD_BYPRODUCTS ${QUADFLOW_GMSH_EXECUTABLE}
)

# Without these, cross fields, PoP, Blossom or the untangler compile to stubs that only log
# errors at run time: stop the build instead.
ExternalProject_Add_Step(gmsh check_configuration
  COMMAND ${CMAKE_COMMAND} -DCONFIG_HEADER=${QUADFLOW_GMSH_BINARY_DIR}/src/common/GmshConfig.h
          -P ${CMAKE_CURRENT_LIST_DIR}/CheckGmshConfig.cmake
  DEPENDEES configure
  DEPENDERS build
  ALWAYS ON
)
