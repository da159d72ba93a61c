# Run by cpack after the install into its staging folder, before the package is made
# (CPACK_PRE_BUILD_SCRIPTS): what Debian's policy asks of a package's files and that Gmsh's
# own install does not do. The manual page compressed (gzip -9n, no time stamp, so that the
# same files give the same package), and a changelog for this native package.

set(stage ${CPACK_TEMPORARY_INSTALL_DIRECTORY}${CPACK_PACKAGING_INSTALL_PREFIX})
if(NOT IS_DIRECTORY ${stage}/share/man/man1)
  message(FATAL_ERROR "Quadflow: no manual page folder under ${stage}")
endif()

find_program(GZIP gzip REQUIRED)
file(GLOB pages ${stage}/share/man/man1/*.1)
foreach(page ${pages})
  execute_process(COMMAND ${GZIP} -9nf ${page} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "Quadflow: gzip ${page} failed")
  endif()
endforeach()

# the changelog's date is the commit's, so that a package made again from one commit is the same
execute_process(COMMAND git log -1 --format=%aD WORKING_DIRECTORY ${CPACK_QUADFLOW_SOURCE_DIR}
                OUTPUT_VARIABLE date OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
execute_process(COMMAND git describe --always --dirty --abbrev=12
                WORKING_DIRECTORY ${CPACK_QUADFLOW_SOURCE_DIR}
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT date)
  string(TIMESTAMP date "%a, %d %b %Y %H:%M:%S +0000" UTC)
  set(commit "unknown")
endif()
set(doc ${stage}/share/doc/${CPACK_PACKAGE_NAME})
file(WRITE ${doc}/changelog
  "${CPACK_PACKAGE_NAME} (${CPACK_PACKAGE_VERSION}) unstable; urgency=medium\n\n"
  "  * Gmsh 4.13.1 (Debian's 4.13.1+ds1 source) with quadflow compiled in,\n"
  "    commit ${commit}.\n\n"
  " -- ${CPACK_PACKAGE_CONTACT}  ${date}\n")
execute_process(COMMAND ${GZIP} -9nf ${doc}/changelog RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "Quadflow: gzip ${doc}/changelog failed")
endif()
