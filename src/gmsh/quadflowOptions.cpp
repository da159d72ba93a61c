// quadflow - its Gmsh options
// SPDX-License-Identifier: GPL-2.0-or-later

#include "quadflowOptions.h"
#include "Options.h"

static QuadflowSettings &settings()
{
  static QuadflowSettings s;
  return s;
}

const QuadflowSettings &quadflowSettings() { return settings(); }

double opt_mesh_quadflow_min_quality(int num, int action, double val)
{
  if(action & GMSH_SET) settings().minQuality = val;
  return settings().minQuality;
}
