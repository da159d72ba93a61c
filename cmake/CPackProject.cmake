# Read by cpack (CPACK_PROJECT_CONFIG_FILE) once the staging folder is known: the package's
# own library folder is where dpkg-shlibdeps finds libgmsh.so.4.13, a library of this package
# and of no other.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS
  "${CPACK_TEMPORARY_DIRECTORY}${CPACK_PACKAGING_INSTALL_PREFIX}/lib")
