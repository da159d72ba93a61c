// quadflow - its Gmsh options
// SPDX-License-Identifier: GPL-2.0-or-later

#include "quadflowOptions.h"
#include "GmshMessage.h"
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

double opt_mesh_quadflow_parity(int num, int action, double val)
{
  if(action & GMSH_SET) {
    const int method = (int)val;
    if(method < 0 || method > 3)
      Msg::Error("Mesh.QuadflowParity must be 0, 1, 2 or 3 (got %g)", val);
    else
      settings().parity = method;
  }
  return settings().parity;
}
