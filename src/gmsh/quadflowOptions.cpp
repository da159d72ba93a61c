// quadflow - its Gmsh options
// SPDX-License-Identifier: GPL-2.0-or-later

#include "quadflowOptions.h"
#include <cctype>
#include <cstdlib>

#include "Context.h"
#include "GmshDefines.h"
#include "GmshMessage.h"
#include "Options.h"

static QuadflowSettings &settings()
{
  static QuadflowSettings s;
  return s;
}

const QuadflowSettings &quadflowSettings() { return settings(); }

// An on/off option: set from any non-zero value, read as 1 or 0
static double boolOption(bool &field, int action, double val)
{
  if(action & GMSH_SET) field = val != 0.;
  return field ? 1. : 0.;
}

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

double opt_mesh_quadflow_all_quad(int num, int action, double val)
{
  return boolOption(settings().allQuad, action, val);
}

double opt_mesh_quadflow_smoothing(int num, int action, double val)
{
  return boolOption(settings().smoothing, action, val);
}

double opt_mesh_quadflow_polish(int num, int action, double val)
{
  return boolOption(settings().polish, action, val);
}

double opt_mesh_quadflow_patterns(int num, int action, double val)
{
  return boolOption(settings().patterns, action, val);
}

double opt_mesh_quadflow_pattern_quality(int num, int action, double val)
{
  if(action & GMSH_SET) settings().patternQuality = val;
  return settings().patternQuality;
}

double opt_mesh_quadflow_topology(int num, int action, double val)
{
  return boolOption(settings().topology, action, val);
}

double opt_mesh_quadflow_subdivide(int num, int action, double val)
{
  return boolOption(settings().subdivide, action, val);
}

double opt_mesh_quadflow_topology_mean_loss(int num, int action, double val)
{
  if(action & GMSH_SET) {
    if(val < 0. || val > 1.)
      Msg::Error(
        "Mesh.QuadflowTopologyMeanLoss must be between 0 and 1 (got %g)", val);
    else
      settings().topologyMeanLoss = val;
  }
  return settings().topologyMeanLoss;
}

double opt_mesh_quadflow_unmeshed_error(int num, int action, double val)
{
  return boolOption(settings().unmeshedError, action, val);
}

namespace {

  // A number of seconds (0: no limit), refused with an error when negative
  double secondsOption(double &value, const char *name, int action, double val)
  {
    if(action & GMSH_SET) {
      if(val < 0.)
        Msg::Error("Mesh.%s must be >= 0 (got %g)", name, val);
      else
        value = val;
    }
    return value;
  }

} // namespace

double opt_mesh_quadflow_time_budget(int num, int action, double val)
{
  return secondsOption(settings().timeBudget, "QuadflowTimeBudget", action,
                       val);
}

double opt_mesh_quadflow_model_time_budget(int num, int action, double val)
{
  return secondsOption(settings().modelTimeBudget, "QuadflowModelTimeBudget",
                       action, val);
}

namespace {

  struct AlgorithmName {
    const char *name;
    int value;
  };

  // The 2D names of -algo (CommandLine.cpp), the canonical one of each value
  // first
  const AlgorithmName algorithmNames[] = {
    {"meshadapt", ALGO_2D_MESHADAPT},
    {"iso", ALGO_2D_MESHADAPT},
    {"auto", ALGO_2D_AUTO},
    {"initial2d", ALGO_2D_INITIAL_ONLY},
    {"del2d", ALGO_2D_DELAUNAY},
    {"delaunay2d", ALGO_2D_DELAUNAY},
    {"tri", ALGO_2D_DELAUNAY},
    {"front2d", ALGO_2D_FRONTAL},
    {"frontaldelaunay2d", ALGO_2D_FRONTAL},
    {"frontal", ALGO_2D_FRONTAL},
    {"bamg", ALGO_2D_BAMG},
    {"delquad", ALGO_2D_FRONTAL_QUAD},
    {"delaunayfrontalforquads", ALGO_2D_FRONTAL_QUAD},
    {"pack", ALGO_2D_PACK_PRLGRMS},
    {"packingofparallelograms", ALGO_2D_PACK_PRLGRMS},
    {"quadqs", ALGO_2D_QUAD_QUASI_STRUCT},
    {"quadquasistructured", ALGO_2D_QUAD_QUASI_STRUCT},
    {"quadflow", ALGO_2D_QUADFLOW},
  };

  std::string lower(const std::string &s)
  {
    std::string out(s);
    for(char &c : out) c = (char)std::tolower((unsigned char)c);
    return out;
  }

  std::string canonicalNames()
  {
    std::string list;
    int last = -1;
    for(const AlgorithmName &a : algorithmNames) {
      if(a.value == last) continue;
      last = a.value;
      list += (list.empty() ? "" : ", ") + std::string(a.name);
    }
    return list;
  }

} // namespace

int quadflowAlgorithm2DFromName(const std::string &name)
{
  const std::string key = lower(name);
  for(const AlgorithmName &a : algorithmNames)
    if(key == a.name) return a.value;
  // a number given as a string: one of the values above, or 10 (deprecated)
  char *end = nullptr;
  const long v = std::strtol(name.c_str(), &end, 10);
  if(!name.empty() && end && *end == '\0') {
    if(v == ALGO_2D_PACK_PRLGRMS_CSTR) return (int)v;
    for(const AlgorithmName &a : algorithmNames)
      if(a.value == v) return (int)v;
  }
  return -1;
}

std::string opt_mesh_algo2d_name(int num, int action, const std::string &val)
{
  if((action & GMSH_SET) && !((action & GMSH_SET_DEFAULT) && val.empty())) {
    const int value = quadflowAlgorithm2DFromName(val);
    if(value < 0)
      Msg::Error(
        "Unknown 2D mesh algorithm '%s' for Mesh.Algorithm: valid names "
        "are %s (or their numbers)",
        val.c_str(), canonicalNames().c_str());
    else
      opt_mesh_algo2d(num, action & ~GMSH_SET_DEFAULT, value);
  }
  const int current = CTX::instance()->mesh.algo2d;
  for(const AlgorithmName &a : algorithmNames)
    if(a.value == current) return a.name;
  return std::to_string(current);
}
