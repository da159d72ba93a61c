// quadflow - a model meshed at twice the size, then every quad split into four
// SPDX-License-Identifier: GPL-2.0-or-later

#include "quadflowSubdivision.h"

#include "Context.h"
#include "ExtrudeParams.h"
#include "Field.h"
#include "GEdge.h"
#include "GFace.h"
#include "GModel.h"
#include "GmshDefines.h"
#include "GmshMessage.h"
#include "OS.h"
#include "meshRefine.h"
#include "quadflowGmsh.h"
#include "quadflowOptions.h"
#include "quadflowUserSettings.h"

namespace {

  // The sizes of the current GenerateMesh were doubled: Mesh.MeshSizeFactor
  // as it was before
  struct CoarseMesh {
    bool pending = false;
    double lcFactor = 1.;
    bool splitFailed = false; // the split left an invalid element
    bool meshingAgain = false; // the model is being meshed again without it
  };
  CoarseMesh coarse;

  bool extruded(const GEntity *ge, const ExtrudeParams *e)
  {
    return ge && e && e->mesh.ExtrudeMesh;
  }

  std::string whyNotSurface(GFace *gf)
  {
    const std::string name = "surface " + std::to_string(gf->tag());
    if(!quadflowMeshesSurface(gf)) return name + " has another algorithm";
    if(gf->meshAttributes.method == MESH_TRANSFINITE)
      return name + " is transfinite";
    if(extruded(gf, gf->meshAttributes.extrude)) return name + " is extruded";
    if(gf->compound.size() || gf->compoundSurface)
      return name + " is part of a compound";
    if(gf->geomType() == GEntity::DiscreteSurface && !gf->haveParametrization())
      return name + " is discrete";
    return "";
  }

  std::size_t quadCount(GModel *m)
  {
    std::size_t quads = 0;
    for(GFace *gf : m->getFaces()) quads += gf->quadrangles.size();
    return quads;
  }

} // namespace

std::string quadflowWhyNotSubdivided(GModel *m)
{
  int surfaces = 0;
  for(GFace *gf : m->getFaces()) {
    if(gf->meshAttributes.method == MESH_NONE) continue;
    const std::string why = whyNotSurface(gf);
    if(!why.empty()) return why;
    surfaces++;
  }
  if(!surfaces) return "no surface to mesh";
  for(GEdge *ge : m->getEdges()) {
    const std::string name = "curve " + std::to_string(ge->tag());
    if(ge->meshAttributes.method == MESH_TRANSFINITE)
      return name + " is transfinite";
    if(extruded(ge, ge->meshAttributes.extrude)) return name + " is extruded";
  }
  return "";
}

QuadflowCoarseScope::QuadflowCoarseScope(GModel *m, int ask)
{
  if(!quadflowSettings().subdivide || !quadflowIsActive(m) || ask < 2 ||
     coarse.meshingAgain)
    return;
  if(m->getMeshStatus(false) >= 1) {
    Msg::Info("Quadflow: the curves are meshed already: no subdivision "
              "(Mesh.QuadflowSubdivide needs them meshed with the surfaces)");
    return;
  }
  const std::string why = quadflowWhyNotSubdivided(m);
  if(!why.empty()) {
    Msg::Warning("Quadflow: Mesh.QuadflowSubdivide not applied: %s",
                 why.c_str());
    return;
  }
  coarse.pending = _started = true;
  coarse.splitFailed = false;
  _backgroundField = m->getFields()->getBackgroundField();
  coarse.lcFactor = CTX::instance()->mesh.lcFactor;
  CTX::instance()->mesh.lcFactor *= kQuadflowSplitFactor;
  Msg::Info("Quadflow: curves and surfaces meshed at %g times the size, every "
            "quad split into four at the end (Mesh.QuadflowSubdivide)",
            kQuadflowSplitFactor);
}

QuadflowCoarseScope::~QuadflowCoarseScope()
{
  if(_started) quadflowEndCoarseMesh();
  if(_meshingAgain) coarse.meshingAgain = false;
}

bool QuadflowCoarseScope::meshAgainWithoutSplit(GModel *m)
{
  if(!_started || !coarse.splitFailed) return false;
  coarse.splitFailed = false;
  coarse.meshingAgain = _meshingAgain = true;
  // the guiding field made for the coarse sizes goes with the mesh: the
  // background field is the user's again, and the next run builds its own
  m->getFields()->setBackgroundFieldId(_backgroundField);
  m->deleteMesh();
  return true;
}

void quadflowSplitFailed() { coarse.splitFailed = true; }

bool quadflowEndCoarseMesh()
{
  if(!coarse.pending) return false;
  CTX::instance()->mesh.lcFactor = coarse.lcFactor;
  coarse.pending = false;
  return true;
}

QuadflowSubdivided quadflowSubdivide(GModel *m)
{
  QuadflowSubdivided s;
  const double start = TimeOfDay();
  s.quadsBefore = quadCount(m);
  RefineMesh(m, CTX::instance()->mesh.secondOrderLinear, true, false);
  s.quadsAfter = quadCount(m);
  s.seconds = TimeOfDay() - start;
  return s;
}
