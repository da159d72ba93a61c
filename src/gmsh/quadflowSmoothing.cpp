// quadflow - the Winslow smoother and the polish on meshes already made: Gmsh's
// optimizer (optimize("QuadflowWinslow")) and the subdivision's split meshes
// SPDX-License-Identifier: GPL-2.0-or-later

#include "quadflowSmoothing.h"

#include <algorithm>

#include "GFace.h"
#include "GModel.h"
#include "GmshMessage.h"
#include "OS.h"
#include "quadflowGmsh.h"
#include "quadflowOptions.h"
#include "quadflowSurfaceMesh.h"
#include "quadflow/quad_valence.h"

// The smoother (and the polish, when asked) on one surface's mesh, kept
// only when keep_smoothing says so; the quality of the mesh it leaves
quadflow::CandidateQuality quadflowSmoothSurface(GFace *gf,
                                                 QuadflowSmoothed &total)
{
  QuadflowNodePool pool;
  QuadflowSurfaceMesh m = quadflowTakeMesh(gf, pool);
  const quadflow::CandidateQuality before = quadflowMeasure(m);
  total.irregularBefore += quadflow::interior_valences(m.mesh).irregular();
  quadflow::CandidateQuality after = before;
  quadflow::SurfaceFinishOptions options;
  options.smooth = true;
  options.polish = quadflowSettings().polish;
  options.time_budget = quadflowSettings().timeBudget;
  QuadflowFinished f = quadflowFinish(gf, m, options, pool);
  const quadflow::CandidateQuality smoothed =
    f.report.error.empty() ? quadflowMeasure(f.mesh) : before;
  if(!f.report.error.empty())
    Msg::Warning("Quadflow: surface %d not smoothed (%s)", gf->tag(),
                 f.report.error.c_str());
  else if(quadflow::keep_smoothing(before, smoothed)) {
    after = smoothed;
    m = std::move(f.mesh);
    total.smoothed++;
    total.patches += f.report.smoothing.patches;
    total.polished += f.report.polish.nodes_moved;
    total.cornersRepaired += f.report.removal.corners_repaired;
  }
  else {
    quadflowListRemovedLast(f, m);
    total.kept++;
  }
  total.irregularAfter += quadflow::interior_valences(m.mesh).irregular();
  quadflowCommitMesh(gf, m, pool);
  total.minBefore = std::min(total.minBefore, before.min_sicn);
  total.minAfter = std::min(total.minAfter, after.min_sicn);
  total.sumBefore += before.sum_sicn;
  total.sumAfter += after.sum_sicn;
  total.elements += gf->getNumMeshElements();
  return after;
}

void quadflowOptimizeMesh(GModel *m)
{
  const double start = TimeOfDay();
  QuadflowSmoothed t;
  for(GFace *gf : m->getFaces()) {
    if(gf->getNumMeshElements() == 0 || !gf->polygons.empty()) continue;
    quadflowSmoothSurface(gf, t);
  }
  Msg::Info("Quadflow: Winslow smoothing: %d surfaces smoothed (%d patches, "
            "%d nodes polished), %d left as they were; SICN min %.4g -> %.4g, "
            "mean %.4g -> %.4g (%.3g s)",
            t.smoothed, t.patches, t.polished, t.kept, t.minBefore, t.minAfter,
            t.elements ? t.sumBefore / t.elements : 0.,
            t.elements ? t.sumAfter / t.elements : 0., TimeOfDay() - start);
}
