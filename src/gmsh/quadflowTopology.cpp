// quadflow - cavity remeshing of the surfaces' quad meshes (see
// quadflowTopology.h)
// SPDX-License-Identifier: GPL-2.0-or-later

#include "quadflowTopology.h"

#include <algorithm>
#include <cfloat>
#include <exception>
#include <memory>
#include <optional>
#include <set>
#include <unordered_map>
#include <utility>
#include <vector>

#include "GFace.h"
#include "GModel.h"
#include "GmshConfig.h"
#include "GmshMessage.h"
#include "MVertex.h"
#include "OS.h"
#include "SPoint3.h"
#include "meshQuadQuasiStructured.h"
#include "quadflowHooks.h"
#include "quadflowOptions.h"
#include "quadflowParity.h"
#include "quadflowSurfaceMesh.h"
#include "quadflow/method_choice.h"
#include "quadflow/quad_valence.h"
#if defined(HAVE_QUADMESHINGTOOLS)
#include "qmtQuadCavityRemeshing.h"
#endif

namespace {

  // One try of cavity remeshing on a surface: its boldness, and whether no
  // cavity may take the surface to its floor (patch 0012)
  struct CavityTry {
    double boldness;
    bool floored;
  };

  // The tries on a surface, in turn until one is kept: Gmsh's default
  // boldness (Mesh.QuadqsRemeshingBoldness), which removes the most irregular
  // vertices, then 0.33, each as Gmsh runs it; then both again with every
  // cavity kept above the surface's floor, for a surface that a single cavity
  // took below it (the floored try loses the cavities that dip below the
  // floor on the way and that later ones lift: full_sphere's first half keeps
  // 8 irregular vertices unfloored, 55 floored); then 0, no cavity's quality
  // lowered. On the full set at 2% (median irregular vertices per quad over
  // the 79 models matched; the pass's time): 0.66 then 0 (da16ce0), 0.0343,
  // 160 s; 0.66, 0.33, 0 without the floor or selectableAlone, 0.0316, 182 s;
  // 0.66, 0.66 floored, 0.33 floored, 0, 0.0322, 190 s; these (bf4196b),
  // 0.0310, 209 s.
  const CavityTry kTries[] = {
    {0.66, false}, {0.33, false}, {0.66, true}, {0.33, true}, {0., true}};

  // Gmsh's remeshing prints an Info line per surface it smooths (QQS's log
  // has them); quadflow's has one line for the whole pass. While the scope
  // lives, Info lines are not printed, warnings and errors are, and at
  // verbosity 99 (debugging) everything is. The pass runs on one thread, so the
  // global verbosity is not changed under another thread's feet.
  class QuietInfoLines {
  public:
    QuietInfoLines() : _verbosity(Msg::GetVerbosity())
    {
      if(_verbosity < kDebugVerbosity)
        Msg::SetVerbosity(std::min(_verbosity, kWarningsOnly));
    }
    ~QuietInfoLines() { Msg::SetVerbosity(_verbosity); }
    QuietInfoLines(const QuietInfoLines &) = delete;
    QuietInfoLines &operator=(const QuietInfoLines &) = delete;

  private:
    static constexpr int kDebugVerbosity = 99; // Gmsh's -v 99
    static constexpr int kWarningsOnly = 3; // Info lines print from 4 on
    const int _verbosity;
  };

  // One surface's pass: its mesh as the dispatcher left it, and the remeshed
  // copy keep_topology took, if any
  struct SurfaceWork {
    GFace *gf = nullptr;
    QuadflowNodePool pool;
    QuadflowSurfaceMesh mesh;
    quadflow::StructuredQuality before;
    std::optional<QuadflowSurfaceMesh> remeshed;
    quadflow::StructuredQuality after;
    double seconds = 0.;
    bool skipped = false; // not reached before the model's budget ran out
    bool faceSmoothing = true; // QuadflowTopologyPass::faceSmoothing
  };

  // A copy of m whose surface nodes are new Gmsh nodes at the same places
  // (owned by the pool), so that what cavity remeshing deletes is not m's
  QuadflowSurfaceMesh copyWithOwnNodes(GFace *gf, const QuadflowSurfaceMesh &m,
                                       QuadflowNodePool &pool)
  {
    QuadflowSurfaceMesh copy = m;
    std::unordered_map<MVertex *, MVertex *> fresh;
    copy.own.clear();
    for(MVertex *v : m.own) {
      double u = 0., w = 0.;
      v->getParameter(0, u);
      v->getParameter(1, w);
      MVertex *c = new MFaceVertex(v->x(), v->y(), v->z(), gf, u, w);
      pool.own(c);
      fresh[v] = c;
      copy.own.push_back(c);
    }
    for(MVertex *&v : copy.vertices) {
      const auto it = fresh.find(v);
      if(it != fresh.end()) v = it->second;
    }
    quadflowAdoptNewNodes(gf, copy, pool);
    return copy;
  }

  // Every interior node of m onto gf's surface: cavity remeshing places its
  // nodes on a triangulation of the surface (its SurfaceProjector), which left
  // 17 nodes of mambo_s34 at 2% of the diagonal more than 1e-6 of the diagonal
  // away from it
  void projectOntoSurface(GFace *gf, QuadflowSurfaceMesh &m)
  {
    const quadflow::SurfaceGeometry surface = quadflowGeometry(gf, m);
    quadflow::MixedMesh &mesh = m.mesh;
    for(std::size_t i = 0; i < mesh.points.size(); i++) {
      if(mesh.locked[i]) continue;
      Eigen::Vector3d closest;
      Eigen::Vector2d uv;
      if(!surface.project(mesh.points[i], mesh.params[i], closest, uv))
        continue;
      mesh.points[i] = closest;
      mesh.params[i] = uv;
    }
  }

  // Cavity remeshing of a copy of w's mesh with one boldness, no cavity taken
  // to floor or below (patch 0012), gf left without mesh after; failed: the
  // remeshing reported an error. In at most seconds (0: no limit).
  QuadflowSurfaceMesh remeshCopy(SurfaceWork &w, double boldness, double floor,
                                 double seconds, bool &failed)
  {
    GFace *gf = w.gf;
    quadflowCommitMesh(gf, copyWithOwnNodes(gf, w.mesh, w.pool), w.pool);
    std::vector<std::pair<SPoint3, int>> singularities;
    getSingularitiesFromBackgroundField(gf, singularities);
    // in one order whatever the order the guiding field's threads found them
    std::sort(
      singularities.begin(), singularities.end(),
      [](const std::pair<SPoint3, int> &a, const std::pair<SPoint3, int> &b) {
        for(int k = 0; k < 3; k++)
          if(a.first[k] != b.first[k]) return a.first[k] < b.first[k];
        return a.second < b.second;
      });
    const int errors = MsgDemotedErrorCount();
    {
      // an error of the remeshing is a reason to keep the surface's mesh, not
      // gmsh's exit code 1
      const QuadflowDemotedErrors demoted(true);
      const QuietInfoLines quiet;
      optimizeFaceTopologyWithCavityRemeshing(
        gf, singularities, seconds > 0. ? seconds : DBL_MAX, boldness, floor,
        false, w.faceSmoothing);
    }
    failed = MsgDemotedErrorCount() > errors;
    QuadflowSurfaceMesh m = quadflowTakeMesh(gf, w.pool);
    projectOntoSurface(gf, m);
    return m;
  }

  // The smoother and the polish (as the dispatcher runs them on the mesh a
  // surface keeps) on a mesh cavity remeshing made, whose own smoothing is
  // local to each cavity; kept when keep_smoothing says so. In at most
  // seconds (0: no limit).
  void smoothRemeshed(GFace *gf, QuadflowSurfaceMesh &m,
                      quadflow::CandidateQuality &q, QuadflowNodePool &pool,
                      double seconds)
  {
    const QuadflowSettings &settings = quadflowSettings();
    if(!settings.smoothing && !settings.polish) return;
    quadflow::SurfaceFinishOptions options;
    options.smooth = settings.smoothing;
    options.polish = settings.polish;
    options.time_budget = seconds;
    QuadflowFinished f = quadflowFinish(gf, m, options, pool);
    if(!f.report.error.empty()) return;
    const quadflow::CandidateQuality after = quadflowMeasure(f.mesh);
    if(!quadflow::keep_smoothing(q, after)) return;
    m = std::move(f.mesh);
    q = after;
  }

  // The change from w's mesh to one with quality after, as
  // select_topology_changes weighs it
  quadflow::TopologyChange changeOf(const SurfaceWork &w,
                                    const quadflow::StructuredQuality &after)
  {
    const quadflow::CandidateQuality &a = after.quality, &b = w.before.quality;
    return {w.before.irregular - after.irregular, a.sum_sicn - b.sum_sicn,
            a.elements() - b.elements()};
  }

  // Whether select_topology_changes could make this change with no other one:
  // one that alone takes the model's mean SICN below what it allows never is
  bool selectableAlone(const quadflow::TopologyChange &change,
                       const quadflow::CandidateQuality &model)
  {
    return quadflow::select_topology_changes(
      {change}, model.sum_sicn, model.elements(),
      quadflowSettings().topologyMeanLoss)[0];
  }

  // Each try in turn until keep_topology takes the result and the model's
  // mean SICN would allow it alone, within the surface's own
  // Mesh.QuadflowTimeBudget and the model's budget
  void remeshSurface(SurfaceWork &w, const quadflow::CandidateQuality &modelQ,
                     const quadflow::TimeBudget &model)
  {
    const double start = TimeOfDay();
    const quadflow::TimeBudget own(quadflowSettings().timeBudget);
    const double floor =
      quadflow::topology_floor(w.before.quality.min_sicn, modelQ.min_sicn);
    const double minQuality =
      std::max(quadflowSettings().minQuality, quadflow::kDegenerateSICN);
    for(const CavityTry &t : kTries) {
      const double boldness = t.boldness;
      if(own.spent() || model.spent()) break;
      const double t0 = TimeOfDay();
      bool failed = false;
      QuadflowSurfaceMesh m =
        remeshCopy(w, boldness, t.floored ? floor : -DBL_MAX,
                   quadflow::within(own.left(), model.left()), failed);
      if(failed) {
        Msg::Warning("Quadflow: surface %d: cavity remeshing reported errors "
                     "(above, as warnings): its mesh is kept as it was",
                     w.gf->tag());
        break;
      }
      const double remeshed = TimeOfDay() - t0;
      quadflow::CandidateQuality q = quadflowMeasure(m);
      smoothRemeshed(w.gf, m, q, w.pool,
                     quadflow::within(own.left(), model.left()));
      const quadflow::StructuredQuality after{
        q, quadflow::interior_valences(m.mesh).irregular()};
      const bool kept =
        quadflow::keep_topology(w.before, after, floor, minQuality) &&
        selectableAlone(changeOf(w, after), modelQ);
      Msg::Debug(
        "Quadflow: surface %d: cavity remeshing (boldness %g%s) %s (%d "
        "-> %d irregular vertices, SICN min %g -> %g, floor %g, mean "
        "%g -> %g, %.3g s, of which %.3g s remeshing)",
        w.gf->tag(), boldness, t.floored ? ", floored" : "",
        kept ? "taken" : "undone", w.before.irregular, after.irregular,
        w.before.quality.min_sicn, q.min_sicn, floor,
        quadflowMeanSICN(w.before.quality), quadflowMeanSICN(q),
        TimeOfDay() - t0, remeshed);
      // a bolder pass that removed nothing leaves nothing for a more
      // careful one to remove
      if(!kept && after.irregular >= w.before.irregular) break;
      if(!kept) continue;
      w.remeshed = std::move(m);
      w.after = after;
      break;
    }
    w.seconds = TimeOfDay() - start;
  }

  // The surfaces the pass may change: meshed by the dispatcher, all-quad,
  // neither a periodic copy nor the master of one (a copy's mesh is the
  // master's, made before this pass). Whole-face pattern meshes too: a pattern
  // whose sides differ has irregular vertices where its layout puts them, and
  // cavity remeshing moves or merges some (mambo_s34 at 2% of the diagonal: 207
  // irregular vertices without them, 163 with); a grid has none and is skipped.
  std::vector<GFace *>
  surfacesToRemesh(GModel *m,
                   const std::map<int, quadflow::SurfaceMeshReport> &reports)
  {
    const std::set<GFace *> periodic = quadflowPeriodicSurfaces(m);
    std::vector<GFace *> faces;
    for(GFace *gf : m->getFaces()) {
      const auto r = reports.find(gf->tag());
      if(r == reports.end() || periodic.count(gf)) continue;
      // a discrete surface's parametrization is Gmsh's own, from a
      // classification: the remeshing's smoothing evaluates it outside its
      // domain (tutorials/t13.geo: 211 errors, "CAD evaluation failed")
      if(gf->geomType() == GEntity::DiscreteSurface) continue;
      if(gf->quadrangles.empty() || !gf->triangles.empty() ||
         !gf->polygons.empty())
        continue;
      faces.push_back(gf);
    }
    return faces;
  }

  // The pass on every surface of work, one after the other: cavity remeshing
  // tries its cavities in an order that depends on where its nodes lie in
  // memory, so that surfaces remeshed on two threads at once came out
  // differently from run to run (i12o_s5 at diagonal / 40: 208, 226 and 298
  // irregular vertices left in three runs). A surface whose pass throws keeps
  // its mesh, with a warning. Surfaces not reached before the model's budget
  // ran out are skipped: their mesh stays where it is.
  void remeshSurfaces(std::vector<std::unique_ptr<SurfaceWork>> &work,
                      const quadflow::CandidateQuality &modelQ,
                      const quadflow::TimeBudget &model)
  {
    for(auto &item : work) {
      SurfaceWork &w = *item;
      w.skipped = model.spent();
      if(w.skipped) continue;
      try {
        w.mesh = quadflowTakeMesh(w.gf, w.pool);
        w.before = {quadflowMeasure(w.mesh),
                    quadflow::interior_valences(w.mesh.mesh).irregular()};
        if(w.before.irregular) remeshSurface(w, modelQ, model);
      } catch(const std::exception &e) {
        Msg::Warning("Quadflow: surface %d: cavity remeshing failed (%s)",
                     w.gf->tag(), e.what());
        w.remeshed.reset();
      }
      w.gf->deleteMesh();
    }
  }

  // The changes select_topology_changes makes, committed (the others' meshes
  // put back)
  QuadflowTopologyTotals
  commitSelected(std::vector<std::unique_ptr<SurfaceWork>> &work,
                 const quadflow::CandidateQuality &model)
  {
    std::vector<quadflow::TopologyChange> changes;
    std::vector<std::size_t> index;
    QuadflowTopologyTotals t;
    for(std::size_t i = 0; i < work.size(); i++) {
      const SurfaceWork &w = *work[i];
      t.seconds += w.seconds;
      if(w.skipped) t.skipped.push_back(w.gf->tag());
      if(!w.before.irregular) continue;
      t.surfaces++;
      t.irregularBefore += w.before.irregular;
      if(!w.remeshed) continue;
      changes.push_back(changeOf(w, w.after));
      index.push_back(i);
    }
    const std::vector<char> made = quadflow::select_topology_changes(
      changes, model.sum_sicn, model.elements(),
      quadflowSettings().topologyMeanLoss);
    for(std::size_t k = 0; k < made.size(); k++)
      if(!made[k]) work[index[k]]->remeshed.reset();
    for(auto &w : work) {
      if(w->skipped) continue;
      const bool kept = w->remeshed.has_value();
      quadflowCommitMesh(w->gf, kept ? *w->remeshed : w->mesh, w->pool);
      if(!w->before.irregular) continue;
      t.kept += kept;
      t.irregularAfter += kept ? w->after.irregular : w->before.irregular;
    }
    return t;
  }

} // namespace

bool quadflowPrepareTopology()
{
#if defined(HAVE_QUADMESHINGTOOLS)
  initQuadPatterns();
  return true;
#else
  return false;
#endif
}

QuadflowTopologyTotals quadflowImproveTopology(
  GModel *m, const std::map<int, quadflow::SurfaceMeshReport> &reports,
  const quadflow::TimeBudget &budget, const QuadflowTopologyPass &pass)
{
  QuadflowTopologyTotals totals;
#if defined(HAVE_QUADMESHINGTOOLS)
  const std::vector<GFace *> faces = surfacesToRemesh(m, reports);
  if(faces.empty()) return totals;
  // cavity remeshing orders nodes and elements by their numbers, which
  // surfaces meshed in parallel drew in an order that changes from run to
  // run: numbered again, in the model's order, as Gmsh numbers them for a file
  m->renumberMeshVertices();
  m->renumberMeshElements();
  // the model's minimum and sum of SICN, over every surface with elements
  quadflow::CandidateQuality model;
  for(GFace *gf : m->getFaces()) {
    if(!gf->getNumMeshElements()) continue;
    const quadflow::CandidateQuality q = quadflowMeasureFace(gf);
    model.min_sicn = std::min(model.min_sicn, q.min_sicn);
    model.sum_sicn += q.sum_sicn;
    model.quads += q.quads;
    model.triangles += q.triangles;
  }
  // topology_floor then keeps each surface within kTopologySICNLoss of its own
  if(pass.ownFloor) model.min_sicn = 1.;
  std::vector<std::unique_ptr<SurfaceWork>> work;
  for(GFace *gf : faces) {
    work.push_back(std::make_unique<SurfaceWork>());
    work.back()->gf = gf;
    work.back()->faceSmoothing = pass.faceSmoothing;
  }
  remeshSurfaces(work, model, budget);
  totals = commitSelected(work, model);
#endif
  return totals;
}
