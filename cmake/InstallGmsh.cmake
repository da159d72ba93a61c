# Run by `cmake --install <build>` (and by cpack): installs quadflow's Gmsh as Gmsh's own
# install does (its `cmake --install` of <build>/gmsh-build, under this install's prefix and
# DESTDIR), then gmsh.py where the prefix's Python finds it, and quadflow's own documents.
# Set by cmake/Install.cmake before this runs: QUADFLOW_GMSH_BINARY_DIR, QUADFLOW_PYTHON,
# QUADFLOW_SOURCE_DIR, QUADFLOW_PYTHON_DIR (empty: chosen by cmake/python_site_dir.py).

set(prefix ${CMAKE_INSTALL_PREFIX})
set(root "$ENV{DESTDIR}") # file(INSTALL) adds it by itself
if(NOT EXISTS ${QUADFLOW_GMSH_BINARY_DIR}/gmsh)
  message(FATAL_ERROR "Quadflow: ${QUADFLOW_GMSH_BINARY_DIR}/gmsh is not built; run "
                      "`cmake --build` on this build folder first")
endif()

set(strip "")
if(CMAKE_INSTALL_DO_STRIP)
  set(strip --strip)
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --install ${QUADFLOW_GMSH_BINARY_DIR}
                        --prefix ${prefix} ${strip}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "Quadflow: Gmsh's install into ${root}${prefix} failed (${rc})")
endif()

# gmsh.py: Gmsh puts it next to libgmsh.so (<prefix>/lib), where no Python looks; a copy goes
# into the prefix's site folder, with its dist-info so that pip lists it. It finds the library
# from there as <prefix>/lib/libgmsh.so.4.13 (its second parent folder), before any other.
set(searched 1)
if(QUADFLOW_PYTHON_DIR)
  set(site_dir ${QUADFLOW_PYTHON_DIR})
else()
  execute_process(COMMAND ${QUADFLOW_PYTHON} ${QUADFLOW_SOURCE_DIR}/cmake/python_site_dir.py
                          ${prefix}
                  OUTPUT_VARIABLE answer OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR NOT answer MATCHES "^[^ ]+ [01]$")
    message(FATAL_ERROR "Quadflow: ${QUADFLOW_PYTHON} could not say where Python modules "
                        "go under ${prefix}; set QUADFLOW_PYTHON_DIR")
  endif()
  string(REPLACE " " ";" answer "${answer}")
  list(GET answer 0 relative)
  list(GET answer 1 searched)
  set(site_dir ${prefix}/${relative})
endif()
file(STRINGS ${QUADFLOW_GMSH_BINARY_DIR}/METADATA version_line REGEX "^Version: ")
string(REPLACE "Version: " "" python_version "${version_line}")
file(INSTALL ${QUADFLOW_GMSH_BINARY_DIR}/gmsh.py DESTINATION ${site_dir})
file(INSTALL ${QUADFLOW_GMSH_BINARY_DIR}/METADATA
     DESTINATION ${site_dir}/gmsh-${python_version}.dist-info)
if(NOT searched)
  message(STATUS "Quadflow: ${QUADFLOW_PYTHON} does not search ${site_dir}: `import gmsh` "
                 "needs PYTHONPATH=${site_dir} there (a Python of the prefix, such as "
                 "Debian's /usr/bin/python3 for /usr and /usr/local, searches it), or "
                 "install again with -DQUADFLOW_PYTHON_DIR=<a folder that Python searches>")
endif()

# quadflow's own documents, next to Gmsh's
set(doc ${prefix}/share/doc/quadflow-gmsh)
file(INSTALL ${QUADFLOW_SOURCE_DIR}/README.md ${QUADFLOW_SOURCE_DIR}/LICENSE
     ${QUADFLOW_SOURCE_DIR}/cmake/debian/copyright DESTINATION ${doc})
