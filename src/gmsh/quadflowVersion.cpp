// quadflow - the version and commit of this build, for gmsh -info
// SPDX-License-Identifier: GPL-2.0-or-later

#include "quadflowHooks.h"

// written at every build by cmake/QuadflowVersion.cmake: QUADFLOW_VERSION,
// QUADFLOW_COMMIT
#include "quadflowVersion.h"

const char *QuadflowBuildVersion()
{
  return QUADFLOW_VERSION " (commit " QUADFLOW_COMMIT ")";
}
