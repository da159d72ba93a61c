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

namespace {

  // The smoother (and the polish, when asked) on a copy of m, the frozen
  // corners repaired at or below sine
  QuadflowFinished smoothCopy(GFace *gf, const QuadflowSurfaceMesh &m,
                              double sine, QuadflowNodePool &pool)
  {
    quadflow::SurfaceFinishOptions options;
    options.smooth = true;
    options.polish = quadflowSettings().polish;
    options.time_budget = quadflowSettings().timeBudget;
    options.repair_sine = sine;
    return quadflowFinish(gf, m, options, pool);
  }

  quadflow::StructuredQuality structured(const QuadflowSurfaceMesh &m)
  {
    return {quadflowMeasure(m),
            quadflow::interior_valences(m.mesh).irregular()};
  }

} // namespace

QuadflowPendingSmoothing quadflowSmoothPending(GFace *gf, double lighterSine)
{
  QuadflowPendingSmoothing p;
  p.gf = gf;
  p.pool = std::make_unique<QuadflowNodePool>();
  p.given = quadflowTakeMesh(gf, *p.pool);
  p.before = quadflowMeasure(p.given);
  p.repaired = smoothCopy(gf, p.given, quadflow::kRepairCornerSine, *p.pool);
  if(lighterSine <= 0. || !p.repaired.report.error.empty() ||
     p.repaired.report.removal.corners_repaired == 0)
    return p;
  QuadflowFinished light = smoothCopy(gf, p.given, lighterSine, *p.pool);
  if(!light.report.error.empty()) return p;
  p.repairedQuality = structured(p.repaired.mesh);
  p.lighterQuality = structured(light.mesh);
  p.lighter = std::move(light);
  return p;
}

quadflow::CandidateQuality quadflowCommitSmoothing(QuadflowPendingSmoothing &p,
                                                   bool useLighter,
                                                   QuadflowSmoothed &total)
{
  GFace *gf = p.gf;
  QuadflowSurfaceMesh &m = p.given;
  const quadflow::CandidateQuality &before = p.before;
  total.irregularBefore += quadflow::interior_valences(m.mesh).irregular();
  quadflow::CandidateQuality after = before;
  const bool lighter = useLighter && p.lighter;
  QuadflowFinished &f = lighter ? *p.lighter : p.repaired;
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
    if(lighter) {
      total.lighterKept++;
      total.cornersLeft += p.repaired.report.removal.corners_repaired -
                           f.report.removal.corners_repaired;
    }
  }
  else {
    quadflowListRemovedLast(f, m);
    total.kept++;
  }
  total.irregularAfter += quadflow::interior_valences(m.mesh).irregular();
  quadflowCommitMesh(gf, m, *p.pool);
  total.minBefore = std::min(total.minBefore, before.min_sicn);
  total.minAfter = std::min(total.minAfter, after.min_sicn);
  total.sumBefore += before.sum_sicn;
  total.sumAfter += after.sum_sicn;
  total.elements += gf->getNumMeshElements();
  return after;
}

quadflow::CandidateQuality quadflowSmoothSurface(GFace *gf,
                                                 QuadflowSmoothed &total)
{
  QuadflowPendingSmoothing p = quadflowSmoothPending(gf, 0.);
  return quadflowCommitSmoothing(p, false, total);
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
