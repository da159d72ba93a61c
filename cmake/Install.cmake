# `cmake --install <build> [--prefix P]`: quadflow's Gmsh installed as Gmsh installs itself
# (cmake/InstallGmsh.cmake), and `cmake --build <build> --target deb`: the same files under
# /usr as a Debian package (CPack's DEB generator), quadflow-gmsh_<gmsh>+quadflow<v>_<arch>.deb.

find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(QUADFLOW_PYTHON_DIR "" CACHE PATH
  "Folder for gmsh.py; empty: the site folder of ${Python3_EXECUTABLE} under the prefix")

install(CODE "
  set(QUADFLOW_GMSH_BINARY_DIR \"${QUADFLOW_GMSH_BINARY_DIR}\")
  set(QUADFLOW_PYTHON \"${Python3_EXECUTABLE}\")
  set(QUADFLOW_SOURCE_DIR \"${CMAKE_SOURCE_DIR}\")
  set(QUADFLOW_PYTHON_DIR \"${QUADFLOW_PYTHON_DIR}\")
")
install(SCRIPT ${CMAKE_CURRENT_LIST_DIR}/InstallGmsh.cmake)

# The package's maintainer: whoever builds it (git's user), as Debian's own tools take it
execute_process(COMMAND git config user.name OUTPUT_VARIABLE git_name
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
execute_process(COMMAND git config user.email OUTPUT_VARIABLE git_email
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
set(maintainer "quadflow developers <quadflow@localhost>")
if(git_name AND git_email)
  set(maintainer "${git_name} <${git_email}>")
endif()
set(QUADFLOW_DEB_MAINTAINER "${maintainer}" CACHE STRING
  "The Debian package's Maintainer field (default: git's user.name and user.email)")

set(QUADFLOW_GMSH_VERSION 4.13.1)
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME quadflow-gmsh)
set(CPACK_PACKAGE_VERSION ${QUADFLOW_GMSH_VERSION}+quadflow${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "${QUADFLOW_DEB_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "Gmsh ${QUADFLOW_GMSH_VERSION} with the quadflow quad surface mesher")
# Debian's limit: 80 characters a line
set(CPACK_PACKAGE_DESCRIPTION [=[
Gmsh, the three-dimensional finite element mesh generator, built from
Debian's source package with quadflow compiled in: 2D algorithm 13, named
quadflow, meshes the surfaces of CAD models (STEP, BREP, IGES) with valid
quadrilaterals only. The package holds the gmsh program with its GUI, the
shared library with its C and C++ headers and the Python module, in place of
Debian's gmsh, libgmsh and python3-gmsh.]=])
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_INSTALL_PREFIX /usr)
# the install script reads the final prefix (/usr) and writes under DESTDIR
set(CPACK_SET_DESTDIR ON)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://gmsh.info")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS python3)
# It ships /usr/bin/gmsh, libgmsh.so.4.13, gmsh.h and gmsh.py, as Debian's packages do: one
# or the other, never both, so that neither shadows the other unseen
set(debian_gmsh gmsh libgmsh4.11 libgmsh4.13 libgmsh-dev python3-gmsh)
string(REPLACE ";" ", " debian_gmsh_list "${debian_gmsh}")
set(CPACK_DEBIAN_PACKAGE_CONFLICTS "${debian_gmsh_list}")
set(CPACK_DEBIAN_PACKAGE_REPLACES "${debian_gmsh_list}")
set(CPACK_DEBIAN_PACKAGE_PROVIDES
  "gmsh (= ${QUADFLOW_GMSH_VERSION}), libgmsh4.13 (= ${QUADFLOW_GMSH_VERSION}), libgmsh-dev (= ${QUADFLOW_GMSH_VERSION}), python3-gmsh (= ${QUADFLOW_GMSH_VERSION})")
# libgmsh.so.4.13 in the shlibs file, so that a package built against it depends on this one;
# the ldconfig trigger Debian's policy asks for (CPack also adds its own ldconfig calls)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${CMAKE_CURRENT_LIST_DIR}/debian/triggers)
set(CPACK_PRE_BUILD_SCRIPTS ${CMAKE_CURRENT_LIST_DIR}/DebianLayout.cmake)
set(CPACK_QUADFLOW_SOURCE_DIR ${CMAKE_SOURCE_DIR}) # for DebianLayout.cmake
# dpkg-shlibdeps finds libgmsh.so.4.13, which gmsh needs, in the package being made
set(CPACK_PROJECT_CONFIG_FILE ${CMAKE_CURRENT_LIST_DIR}/CPackProject.cmake)
set(CPACK_OUTPUT_FILE_PREFIX ${CMAKE_BINARY_DIR}/package)
include(CPack)

add_custom_target(deb
  COMMAND ${CMAKE_CPACK_COMMAND} --config ${CMAKE_BINARY_DIR}/CPackConfig.cmake
  DEPENDS gmsh
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
  COMMENT "Quadflow: the Debian package, in ${CMAKE_BINARY_DIR}/package"
  USES_TERMINAL)
