// quadflow - the surfaces whose mesh the user's settings decide
// SPDX-License-Identifier: GPL-2.0-or-later

#include "quadflowUserSettings.h"

#include "ExtrudeParams.h"
#include "GFace.h"
#include "GModel.h"
#include "GmshDefines.h"
#include "GmshMessage.h"
#include "quadflowOptions.h"
#include "quadflowParity.h"

namespace {

  const char *const kTransfinite = "transfinite";
  const char *const kExtruded = "extruded";
  const char *const kDiscrete = "discrete, no parametrization";

  std::string tagList(const std::vector<GFace *> &faces)
  {
    std::string list;
    for(GFace *gf : faces)
      list += (list.empty() ? "" : ", ") + std::to_string(gf->tag());
    return list;
  }

  // why a surface's triangles are the user's choice; "" when they are not.
  // A boundary that stays odd: the parity pass changes every curve it may, so
  // the others are fixed by the user's settings (an extrusion's source, a
  // transfinite or discrete curve, ...)
  std::string settingsReason(const quadflow::SurfaceMeshReport &r, GModel *m)
  {
    if(!quadflowSettings().allQuad) return "Mesh.QuadflowAllQuad = 0";
    if(r.method == kTransfinite || r.method == kExtruded ||
       r.method == kDiscrete)
      return r.method;
    GFace *gf = m->getFaceByTag(r.tag);
    if(gf && quadflowBoundarySegments(gf) % 2)
      return quadflowSettings().parity == QUADFLOW_PARITY_NONE ?
               "an odd boundary, Mesh.QuadflowParity = 0" :
               "an odd boundary whose curves the settings fix";
    return "";
  }

} // namespace

bool quadflowMeshesSurface(GFace *gf)
{
  return gf->getMeshingAlgo() == ALGO_2D_QUADFLOW &&
         gf->meshAttributes.method != MESH_NONE;
}

QuadflowRecombinedTransfinite::QuadflowRecombinedTransfinite(GModel *m)
{
  if(!quadflowSettings().allQuad) return;
  for(GFace *gf : m->getFaces())
    if(quadflowMeshesSurface(gf) &&
       gf->meshAttributes.method == MESH_TRANSFINITE &&
       !gf->meshAttributes.recombine) {
      gf->meshAttributes.recombine = 1;
      _faces.push_back(gf);
    }
  if(!_faces.empty())
    Msg::Info("Quadflow: %d transfinite surfaces made of quads, as Recombine "
              "Surface would (Mesh.QuadflowAllQuad = 0 keeps their "
              "triangles): %s",
              (int)_faces.size(), tagList(_faces).c_str());
}

QuadflowRecombinedTransfinite::~QuadflowRecombinedTransfinite()
{
  for(GFace *gf : _faces) gf->meshAttributes.recombine = 0;
}

std::vector<GFace *> quadflowDiscreteSurfaces(GModel *m, bool warn)
{
  std::vector<GFace *> faces;
  for(GFace *gf : m->getFaces())
    if(quadflowMeshesSurface(gf) && gf->isFullyDiscrete()) faces.push_back(gf);
  if(warn && !faces.empty())
    Msg::Warning("Quadflow: surface%s %s %s discrete with no parametrization: "
                 "kept as read (triangles); to mesh with quads, give them one "
                 "with ClassifySurfaces and CreateGeometry, as Gmsh's "
                 "tutorials/t13.geo does",
                 faces.size() > 1 ? "s" : "", tagList(faces).c_str(),
                 faces.size() > 1 ? "are" : "is");
  return faces;
}

std::string quadflowMethodOutsideDispatcher(GFace *gf)
{
  if(gf->getMeshMaster() != gf) return "copy of its periodic master";
  if(gf->meshAttributes.method == MESH_TRANSFINITE) return kTransfinite;
  if(gf->meshAttributes.extrude) return kExtruded;
  if(gf->isFullyDiscrete()) return kDiscrete;
  if(!gf->compound.empty()) return "part of a compound";
  return "not meshed";
}

void quadflowPrintKeptTriangles(
  GModel *m, const std::vector<quadflow::SurfaceMeshReport> &reports)
{
  // asked only of the surfaces that kept triangles
  const quadflow::KeptTriangles kept = quadflow::describe_kept_triangles(
    reports,
    [m](const quadflow::SurfaceMeshReport &r) { return settingsReason(r, m); });
  if(kept.surfaces)
    Msg::Info("Quadflow: %d surface%s keep%s triangles as the user's settings "
              "ask: %s",
              kept.surfaces, kept.surfaces > 1 ? "s" : "",
              kept.surfaces > 1 ? "" : "s", kept.text.c_str());
  // the others, where quadflow failed to make quads only: one warning each
  for(const quadflow::SurfaceMeshReport &r : reports) {
    if(r.triangles == 0 || !settingsReason(r, m).empty()) continue;
    Msg::Warning("Quadflow: surface %d keeps %d triangle%s: %s", r.tag,
                 r.triangles, r.triangles > 1 ? "s" : "",
                 r.triangles_kept.empty() ?
                   ("its mesh (" + r.method + ")").c_str() :
                   r.triangles_kept.c_str());
  }
}
