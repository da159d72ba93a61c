// quadflow - the subdivision's post-pass (Mesh.QuadflowSubdivide): the split
// model smoothed surface by surface, the surfaces the split made worse or left
// poor meshed again at the fine size from their split curves, the better mesh
// kept
// SPDX-License-Identifier: GPL-2.0-or-later

#include "quadflowSplitRepair.h"

#include <algorithm>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "GFace.h"
#include "GModel.h"
#include "GmshMessage.h"
#include "OS.h"
#include "meshGFace.h"
#include "quadflowGmsh.h"
#include "quadflowOptions.h"
#include "quadflowParity.h"
#include "quadflowRun.h"
#include "quadflowSmoothing.h"
#include "quadflowSubdivision.h"
#include "quadflowSurfaceMesh.h"
#include "quadflowTopology.h"
#include "quadflow/method_choice.h"
#include "quadflow/quad_valence.h"
#include "quadflow/triangle_removal.h"

namespace {

  // The quality of each quadflow surface with elements, before the split
  std::map<GFace *, quadflow::CandidateQuality> coarseQualities(GModel *m)
  {
    std::map<GFace *, quadflow::CandidateQuality> coarse;
    for(GFace *gf : m->getFaces())
      if(quadflowMeshesSurface(gf) && gf->getNumMeshElements())
        coarse[gf] = quadflowMeasureFace(gf);
    return coarse;
  }

  // Whether the split left invalid a surface that was valid before it
  bool brokeValidSurface(const quadflow::CandidateQuality &coarse,
                         const quadflow::CandidateQuality &split)
  {
    return split.min_sicn <= 0. && coarse.min_sicn > 0.;
  }

  // The interior irregular vertices of the mesh gf holds (taken out and put
  // back as it was)
  int interiorIrregular(GFace *gf)
  {
    QuadflowNodePool pool;
    const QuadflowSurfaceMesh m = quadflowTakeMesh(gf, pool);
    const int irregular = quadflow::interior_valences(m.mesh).irregular();
    quadflowCommitMesh(gf, m, pool);
    return irregular;
  }

  // A split surface that may be meshed again: its split mesh held aside
  struct SplitSurface {
    GFace *gf = nullptr;
    quadflow::CandidateQuality coarse;
    quadflow::StructuredQuality split; // with its interior irregular vertices
    quadflow::SplitRemesh reason = quadflow::SplitRemesh::none;
    bool comparable = true; // its fine mesh, as remesh_comparable says
    QuadflowNodePool pool;
    QuadflowSurfaceMesh held;
  };

  // Why a split surface meshed again keeps its split mesh or the new one,
  // at verbosity 99
  void debugRemeshed(const SplitSurface &w,
                     const quadflow::StructuredQuality &remeshed, bool replaces)
  {
    const quadflow::CandidateQuality &a = w.split.quality,
                                     &b = remeshed.quality;
    Msg::Debug(
      "Quadflow: surface %d (split %s): split mesh %d quads %d "
      "triangles, SICN min %g mean %g, %d irregular; meshed again %d "
      "quads %d triangles, SICN min %g mean %g, %d irregular%s: %s "
      "kept",
      w.gf->tag(), w.reason == quadflow::SplitRemesh::poor ? "poor" : "damaged",
      a.quads, a.triangles, a.min_sicn, quadflowMeanSICN(a), w.split.irregular,
      b.quads, b.triangles, b.min_sicn, quadflowMeanSICN(b), remeshed.irregular,
      w.comparable ? "" : " (too fine to compare, not finished)",
      replaces ? "the new mesh" : "the split mesh");
  }

  // What remeshWorseSurfaces did
  struct Remeshed {
    std::vector<int> tried, kept; // surfaces meshed again, and kept so
    int unmended = 0; // a surface the split made invalid, still so; 0: none
    int irregularChange = 0; // interior irregular vertices more (or fewer)
    std::size_t poorLeftSplit = 0; // poor surfaces not tried
    std::size_t tooFine = 0; // tried, but not remesh_comparable
  };

  // The surfaces whose split mesh is damaged or poor (split_remesh_reason)
  // meshed again one by one at the model's size from their split curves, as
  // Mesh2D meshes a surface (its chain, then cavity remeshing, which a fine
  // mesh remesh_comparable rejects skips); the curves stay, so the neighbours
  // keep their split meshes. The new mesh is kept where remesh_replaces_split
  // says, the split one put back elsewhere; a surface valid before the split
  // that neither mends is unmended (the model is then thrown away).
  Remeshed
  remeshWorseSurfaces(GModel *m,
                      std::vector<std::unique_ptr<SplitSurface>> &worse,
                      QuadflowRun &run)
  {
    Remeshed r;
    // the surfaces' hook reports to the current run: one of their own (a run
    // left by an exception ends at the next quadflowBeforeMesh2D)
    auto own =
      std::make_unique<QuadflowRun>(quadflowSettings().modelTimeBudget);
    own->parity.method = QUADFLOW_PARITY_NONE;
    own->keptCurves.keep();
    quadflowReplaceRun(std::move(own));
    for(auto &w : worse) {
      r.tried.push_back(w->gf->tag());
      w->held = quadflowTakeMesh(w->gf, w->pool);
      meshGFace mesher;
      mesher(w->gf, false);
    }
    const std::unique_ptr<QuadflowRun> alone = quadflowReplaceRun(nullptr);
    alone->keptCurves.release();
    // a fine mesh too fine to compare goes no further (no cavity remeshing)
    for(auto &w : worse) {
      w->comparable = quadflow::remesh_comparable(
        w->split.quality.elements(), quadflowMeasureFace(w->gf).elements(),
        w->reason);
      if(w->comparable) continue;
      alone->reports.erase(w->gf->tag());
      r.tooFine++;
    }
    if(quadflowSettings().topology)
      quadflowImproveTopology(m, alone->reports, alone->budget);
    for(auto &w : worse) {
      const int tag = w->gf->tag();
      const quadflow::StructuredQuality remeshed{quadflowMeasureFace(w->gf),
                                                 interiorIrregular(w->gf)};
      const bool replaces = w->comparable && quadflow::remesh_replaces_split(
                                               w->split, remeshed, w->reason);
      debugRemeshed(*w, remeshed, replaces);
      if(replaces) {
        // its method, time and triangles now the new mesh's; the stage counts
        // of irregular vertices stay the coarse mesh's, as the stage line
        // tells the coarse stages, then the count after the subdivision
        quadflow::SurfaceMeshReport &report = run.reports[tag];
        const quadflow::SurfaceMeshReport coarseReport = report;
        report = alone->reports[tag];
        report.irregular_made = coarseReport.irregular_made;
        report.irregular_finished = coarseReport.irregular_finished;
        r.irregularChange += remeshed.irregular - w->split.irregular;
        r.kept.push_back(tag);
        continue;
      }
      if(brokeValidSurface(w->coarse, w->split.quality)) {
        r.unmended = tag;
        return r;
      }
      deMeshGFace dem;
      dem(w->gf);
      quadflowCommitMesh(w->gf, w->held, w->pool);
    }
    return r;
  }

  // The poor split surfaces that select_poor_remeshes leaves out, out of
  // worse (their split meshes stay); returns how many
  std::size_t
  dropPoorBeyondShare(std::vector<std::unique_ptr<SplitSurface>> &worse,
                      int modelQuads)
  {
    std::vector<quadflow::CandidateQuality> poor;
    for(const auto &w : worse)
      if(w->reason == quadflow::SplitRemesh::poor)
        poor.push_back(w->split.quality);
    const std::vector<char> taken =
      quadflow::select_poor_remeshes(poor, modelQuads);
    std::size_t k = 0, dropped = 0;
    std::vector<std::unique_ptr<SplitSurface>> kept;
    for(auto &w : worse) {
      if(w->reason == quadflow::SplitRemesh::poor && !taken[k++]) {
        dropped++;
        continue;
      }
      kept.push_back(std::move(w));
    }
    worse = std::move(kept);
    return dropped;
  }

  // The split model smoothed, and the surfaces to mesh again
  struct SplitSmoothing {
    QuadflowSmoothed t; // what the smoother did
    std::vector<std::unique_ptr<SplitSurface>> worse;
    int unmendable = 0; // a periodic surface the split broke; 0: none
    std::size_t poorLeftSplit = 0; // poor surfaces select_poor_remeshes left
    // surfaces whose frozen corners the smoothing repaired, with more
    // irregular vertices, or kept (by tag; the reports say nothing more)
    std::map<int, quadflow::SurfaceMeshReport> repaired;
  };

  // A split surface smoothed: its quality and interior irregular vertices
  struct SmoothedSurface {
    GFace *gf = nullptr;
    quadflow::StructuredQuality q;
    // what it is judged by (split_remesh_reason): its quality, or where it
    // kept frozen corners the split made, the quality of their repair
    quadflow::CandidateQuality judged;
  };

  // A pending smoothing committed: the surface's entry of all (at its
  // position in the model), listed in s.repaired where its frozen corners'
  // repairs made more irregular vertices than the split had (a quad split into
  // five costs four of valence 3 and one of 5: i03o_m3 at 1.7% of the
  // diagonal, 213 -> 348 on 27 repaired elements), or where it kept the
  // corners instead: cavity remeshing of the split mesh takes away more than
  // the repairs made (918_pump: 140 -> 109 on the 4 surfaces it repaired)
  void commitSmoothing(QuadflowPendingSmoothing &p, bool useLighter,
                       SplitSmoothing &s, SmoothedSurface &entry)
  {
    QuadflowSmoothed &t = s.t;
    const int irregularBefore = t.irregularAfter;
    const int splitIrregular = t.irregularBefore;
    const int lighterBefore = t.lighterKept;
    const quadflow::CandidateQuality q =
      quadflowCommitSmoothing(p, useLighter, t);
    const int irregular = t.irregularAfter - irregularBefore;
    const bool lighter = t.lighterKept > lighterBefore;
    entry = {p.gf, {q, irregular}, lighter ? p.repairedQuality.quality : q};
    if(lighter || irregular > t.irregularBefore - splitIrregular)
      s.repaired[p.gf->tag()] = {};
  }

  // The lowest minimum SICN the split surfaces are expected to end with: a
  // surface the split damaged (split_remesh_reason) at its coarse mesh's, as
  // the fine mesh made again in its place is judged against that, the others
  // at their own (a poor one stays unless a fine mesh is better); 1 with no
  // surface (a damaged one whose coarse mesh was invalid counts for none). A
  // surface at or above it does not lower the model's minimum
  // (keep_lighter_repair).
  double
  expectedFloor(const std::vector<SmoothedSurface> &all,
                const std::map<GFace *, quadflow::CandidateQuality> &coarse)
  {
    double floor = 1.;
    for(const SmoothedSurface &w : all) {
      const auto c = coarse.find(w.gf);
      if(!w.gf || c == coarse.end()) continue;
      const bool damaged = quadflow::split_remesh_reason(c->second, w.judged) ==
                           quadflow::SplitRemesh::damaged;
      // an invalid coarse mesh says nothing of what the fine one will reach
      if(damaged && c->second.min_sicn <= 0.) continue;
      floor = std::min(floor, damaged ? c->second.min_sicn : w.judged.min_sicn);
    }
    return floor;
  }

  // Every split surface smoothed (commitSmoothing). Where the smoothing
  // repaired frozen corners, it is made again repairing only those the split
  // did not make (a sine at most corner_sine_after_split(kRepairCornerSine,
  // 2)), and once the others are committed, that mesh is kept where
  // keep_lighter_repair says so against expectedFloor (the surfaces held
  // counted by their repaired mesh); it is judged by the repaired one's
  // quality. Not on a periodic pair: a master and its copy could take
  // different meshes.
  std::vector<SmoothedSurface>
  smoothAll(GModel *m, SplitSmoothing &s,
            const std::map<GFace *, quadflow::CandidateQuality> &coarse)
  {
    const double lighterSine = quadflow::corner_sine_after_split(
      quadflow::kRepairCornerSine, kQuadflowSplitFactor);
    const std::set<GFace *> periodic = quadflowPeriodicSurfaces(m);
    std::vector<SmoothedSurface> all;
    std::vector<std::pair<std::size_t, QuadflowPendingSmoothing>> held;
    for(GFace *gf : m->getFaces()) {
      if(!quadflowMeshesSurface(gf) || !gf->getNumMeshElements()) continue;
      all.emplace_back();
      const bool lighter = coarse.count(gf) && !periodic.count(gf);
      QuadflowPendingSmoothing p =
        quadflowSmoothPending(gf, lighter ? lighterSine : 0.);
      if(p.lighter) {
        all.back() = {gf, {p.repairedQuality}, p.repairedQuality.quality};
        held.emplace_back(all.size() - 1, std::move(p));
        continue;
      }
      commitSmoothing(p, false, s, all.back());
    }
    const double floor = expectedFloor(all, coarse);
    for(auto &h : held) {
      QuadflowPendingSmoothing &p = h.second;
      const bool useLighter = quadflow::keep_lighter_repair(
        p.repairedQuality, p.lighterQuality, floor);
      commitSmoothing(p, useLighter, s, all[h.first]);
    }
    return all;
  }

  // The split surfaces smoothed (smoothAll), then those that
  // split_remesh_reason names, the poor ones as select_poor_remeshes chooses
  // them. Those of a periodic pair are not (meshed again alone, one would no
  // longer be its master's copy, or its copies' master): the first one the
  // split made invalid, valid before, is unmendable.
  SplitSmoothing smoothSplitSurfaces(
    GModel *m, const std::map<GFace *, quadflow::CandidateQuality> &coarse)
  {
    const std::set<GFace *> periodic = quadflowPeriodicSurfaces(m);
    SplitSmoothing s;
    std::vector<std::unique_ptr<SplitSurface>> &worse = s.worse;
    int modelQuads = 0;
    for(const SmoothedSurface &w : smoothAll(m, s, coarse)) {
      GFace *gf = w.gf;
      const quadflow::CandidateQuality &smoothed = w.q.quality;
      modelQuads += smoothed.quads;
      const auto before = coarse.find(gf);
      if(before == coarse.end()) continue;
      const quadflow::SplitRemesh reason =
        quadflow::split_remesh_reason(before->second, w.judged);
      if(reason == quadflow::SplitRemesh::none) continue;
      if(periodic.count(gf)) {
        if(brokeValidSurface(before->second, smoothed) && !s.unmendable)
          s.unmendable = gf->tag();
        continue;
      }
      worse.push_back(std::make_unique<SplitSurface>());
      worse.back()->gf = gf;
      worse.back()->coarse = before->second;
      worse.back()->split = w.q;
      worse.back()->reason = reason;
    }
    s.poorLeftSplit = dropPoorBeyondShare(worse, modelQuads);
    return s;
  }

  void printRemeshed(const Remeshed &r, double seconds)
  {
    if(r.unmended) {
      Msg::Warning("Quadflow: the subdivision left an invalid element on "
                   "surface %d, valid before it, and meshing it again from the "
                   "split curves did not mend it (or it is one of a periodic "
                   "pair): the model is meshed again without the subdivision "
                   "(Mesh.QuadflowSubdivide)",
                   r.unmended);
      return;
    }
    if(r.tried.empty()) return;
    const std::string tried = quadflow::describe_tag_ranges(r.tried);
    Msg::Info(
      "Quadflow: subdivision: %zu surfaces the split made worse or left "
      "below SICN %g (%s) meshed again at the model's size from the "
      "split curves, %zu of them kept so (%s), the others split; %zu more "
      "below SICN %g left split, beyond %g of the quads; %zu meshed more "
      "than %g times finer, not compared (%.3g s)",
      r.tried.size(), quadflow::kTopologyFairSICN, tried.c_str(), r.kept.size(),
      r.kept.empty() ? "none" : quadflow::describe_tag_ranges(r.kept).c_str(),
      r.poorLeftSplit, quadflow::kTopologyFairSICN,
      quadflow::kPoorRemeshQuadShare, r.tooFine,
      quadflow::kPoorRemeshElementRatio, seconds);
  }

  // Cavity remeshing, on the split mesh, of the surfaces whose frozen corners
  // the smoothing repaired or kept, and that kept their split mesh: after the
  // surfaces meshed again, so that it changes none of their choices (the pass
  // numbers the nodes again, after which a fine mesh came out otherwise, and a
  // split better in mean beat a fine mesh better in minimum: i01o_m1 at 1.5%,
  // min 0.497 -> 0.407), each surface's floor from its own minimum, without
  // Gmsh's smoothing of the whole surface between rounds (the split mesh is
  // smoothed already, and by quadflow after the pass: QuadflowTopologyPass)
  QuadflowTopologyTotals
  remeshRepaired(GModel *m, std::map<int, quadflow::SurfaceMeshReport> repaired,
                 const Remeshed &r, QuadflowRun &run)
  {
    for(int tag : r.kept) repaired.erase(tag);
    if(r.unmended || !quadflowSettings().topology || repaired.empty())
      return {};
    QuadflowTopologyPass pass;
    pass.ownFloor = true;
    pass.faceSmoothing = false;
    const QuadflowTopologyTotals c =
      quadflowImproveTopology(m, repaired, run.budget, pass);
    if(c.surfaces)
      Msg::Info("Quadflow: subdivision: cavity remeshing on the %d split "
                "surfaces whose frozen corners the smoothing repaired or "
                "kept, %d changed, interior irregular vertices %d -> %d on "
                "them (%.3g s)",
                c.surfaces, c.kept, c.irregularBefore, c.irregularAfter,
                c.seconds);
    return c;
  }

} // namespace

QuadflowSplitOutcome quadflowSubdivideCoarseMesh(GModel *m, QuadflowRun &run)
{
  QuadflowSplitOutcome outcome;
  if(!(outcome.asked = quadflowEndCoarseMesh())) return outcome;
  const std::map<GFace *, quadflow::CandidateQuality> coarse =
    coarseQualities(m);
  const QuadflowSubdivided split = quadflowSubdivide(m);
  const double start = TimeOfDay();
  SplitSmoothing s = smoothSplitSurfaces(m, coarse);
  const QuadflowSmoothed &t = s.t;
  Msg::Info("Quadflow: subdivision: %zu quads split into %zu (%.3g s); "
            "smoothing: %d surfaces smoothed, %d left as they were, SICN "
            "min %.4g -> %.4g, mean %.4g -> %.4g, interior irregular "
            "vertices %d -> %d (%d elements re-split at a frozen corner; %d "
            "surfaces kept %d frozen corners the split made, repairs that "
            "cost more irregular vertices) (%.3g s)",
            split.quadsBefore, split.quadsAfter, split.seconds, t.smoothed,
            t.kept, t.minBefore, t.minAfter,
            t.elements ? t.sumBefore / t.elements : 0.,
            t.elements ? t.sumAfter / t.elements : 0., t.irregularBefore,
            t.irregularAfter, t.cornersRepaired, t.lighterKept, t.cornersLeft,
            TimeOfDay() - start);
  const double remeshStart = TimeOfDay();
  Remeshed r;
  if(s.unmendable)
    r.unmended = s.unmendable;
  else if(!s.worse.empty())
    r = remeshWorseSurfaces(m, s.worse, run);
  r.poorLeftSplit = s.poorLeftSplit;
  printRemeshed(r, TimeOfDay() - remeshStart);
  const QuadflowTopologyTotals c = remeshRepaired(m, s.repaired, r, run);
  outcome.irregular =
    t.irregularAfter + r.irregularChange + c.irregularAfter - c.irregularBefore;
  if(r.unmended) {
    quadflowSplitFailed();
    outcome.failed = true;
  }
  return outcome;
}
