# cmake -DCONFIG_HEADER=<gmsh-build>/src/common/GmshConfig.h -P CheckGmshConfig.cmake
# Fails unless Gmsh was configured with every module quadflow relies on.
set(required QUADFLOW MESH OCC OCC_CAF FLTK POST PLUGINS PARSER EIGEN ALGLIB ANN GMM METIS
    BLOSSOM DOMHEX QUADMESHINGTOOLS WINSLOWUNTANGLER SOLVER)
file(READ ${CONFIG_HEADER} config)
set(missing "")
foreach(m ${required})
  if(NOT config MATCHES "#define HAVE_${m}\n")
    list(APPEND missing ${m})
  endif()
endforeach()
if(missing)
  message(FATAL_ERROR "quadflow: Gmsh was configured without: ${missing}\n"
    "  Install the Debian packages listed in scripts/install-deps.sh and configure again.")
endif()
message(STATUS "quadflow: Gmsh has every module quadflow needs")
