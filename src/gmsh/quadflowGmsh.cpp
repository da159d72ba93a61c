// quadflow - the entry points Gmsh calls: the passes around Mesh2D, the
// per-surface hook, the guiding field and the optimizer
// SPDX-License-Identifier: GPL-2.0-or-later

#include "quadflowGmsh.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <memory>
#include <mutex>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "GmshConfig.h"
#include "Context.h"
#include "GFace.h"
#include "GModel.h"
#include "GmshDefines.h"
#include "GmshMessage.h"
#include "OS.h"
#if defined(HAVE_POST)
#include "PView.h"
#include "PViewData.h"
#endif
#include "ExtrudeParams.h"
#include "Field.h"
#include "GEdge.h"
#include "meshGEdge.h"
#include "meshGFace.h"
#include "meshQuadQuasiStructured.h"
#include "quadflowHooks.h"
#include "quadflowOptions.h"
#include "quadflowParity.h"
#include "quadflowPatterns.h"
#include "quadflowRun.h"
#include "quadflowSplitRepair.h"
#include "quadflowSubdivision.h"
#include "quadflowSurface.h"
#include "quadflowSurfaceMesh.h"
#include "quadflowTopology.h"
#include "quadflow/mesh_statistics.h"
#include "quadflow/quad_valence.h"

namespace {

  // The guiding field of the current GenerateMesh, and the current Mesh2D's
  // run: each made anew where it starts (QuadflowGuidingFieldScope,
  // quadflowBeforeMesh2D), never reset by hand.
  QuadflowGuidingField guiding;
  std::mutex guidingLock; // guards guiding.leftOut
  std::unique_ptr<QuadflowRun> current;

  // The surfaces of the parity problem: quadflow's, except those meshed by
  // structured methods (transfinite, extruded)
  std::vector<GFace *> quadflowSurfaces(GModel *m)
  {
    std::vector<GFace *> faces;
    for(GFace *gf : m->getFaces())
      if(quadflowMeshesSurface(gf) &&
         gf->meshAttributes.method != MESH_TRANSFINITE &&
         !(gf->meshAttributes.extrude &&
           gf->meshAttributes.extrude->mesh.ExtrudeMesh))
        faces.push_back(gf);
    return faces;
  }

  // A curve meshed with the guiding field as size is this many times finer
  // than with the model's own sizes before it is meshed again with the latter
  // (where no surface of the background mesh bounds it, see below). On
  // Pump_Nut.brep the runaway curves were 25 to 380 times finer, most above 60;
  // on the 82 models of scripts/same_meshes.py such curves are at most 30
  // times finer (A319.brep), and meshing those again at 16 lowered A319's min
  // SICN from 0.0085 to 0.0019: they are left as they are.
  const double kUnguidedOverRefinement = 32.;

  // True when the 1D mesh of ge may be replaced: a curve of its own (no
  // periodic copy either way, not transfinite, not degenerate) bounding
  // quadflow surfaces only, each left out of the guiding field
  bool unguidedCurve(GEdge *ge, const std::set<GEdge *> &periodic)
  {
    if(ge->degenerate(0) || periodic.count(ge) || ge->faces().empty() ||
       ge->meshAttributes.method == MESH_TRANSFINITE)
      return false;
    for(GFace *gf : ge->faces())
      if(!quadflowMeshesSurface(gf) || !quadflowLeftOutOfGuidingField(gf))
        return false;
    return true;
  }

  // Gmsh meshes the curves after the guiding field with the field as size: at
  // a point no background triangle holds (a curve between surfaces left out
  // of it, quadflowMeshGFace), the size of the nearest one, which may be a
  // small feature's far away. A plate around a hole (Pump_Nut.brep) so got
  // 4951 segments on its outer loop and 3017 on its hole (the hole's circle: 12
  // without the field), and a ring pattern of 1.3 million quads. Such a curve
  // is meshed again with the model's sizes when the field made it
  // kUnguidedOverRefinement times finer; returns how many were.
  int remeshUnguidedCurves(GModel *m)
  {
    if(!backgroundMeshAndGuidingFieldExists(m)) return 0;
    FieldManager *fields = m->getFields();
    const int background = fields->getBackgroundField();
    const std::set<GEdge *> periodic = quadflowPeriodicCurves(m);
    int remeshed = 0;
    for(GEdge *ge : m->getEdges()) {
      if(!unguidedCurve(ge, periodic)) continue;
      const std::size_t guided = ge->lines.size();
      fields->setBackgroundFieldId(0);
      meshGEdge()(ge);
      fields->setBackgroundFieldId(background);
      if(kUnguidedOverRefinement * ge->lines.size() <= guided) {
        Msg::Debug("Quadflow: curve %d: %zu segments with the model's sizes, "
                   "%zu with the guiding field",
                   ge->tag(), ge->lines.size(), guided);
        remeshed++;
        continue;
      }
      meshGEdge()(ge); // with the field again: the mesh it had
    }
    return remeshed;
  }

} // namespace

std::unique_ptr<QuadflowRun>
quadflowReplaceRun(std::unique_ptr<QuadflowRun> run)
{
  std::swap(run, current);
  return run;
}

bool quadflowIsActive(GModel *m)
{
  if(guiding.building) return false;
  if(CTX::instance()->mesh.algo2d == ALGO_2D_QUADFLOW) return true;
  for(GFace *gf : m->getFaces())
    if(gf->getMeshingAlgo() == ALGO_2D_QUADFLOW) return true;
  return false;
}

QuadflowGuidingFieldScope::QuadflowGuidingFieldScope(bool active)
  : _active(active), _algo2d(CTX::instance()->mesh.algo2d),
    _recombineAll(CTX::instance()->mesh.recombineAll), _start(TimeOfDay())
{
  if(!_active) return;
  guiding = QuadflowGuidingField();
  guiding.globalQuadflow = _algo2d == ALGO_2D_QUADFLOW;
  // Every surface will most likely take a pattern: no guiding field (half of
  // the time on such models). BuildBackgroundMeshAndGuidingField returns at
  // once for algorithm 13; a surface whose pattern fails then falls back to
  // Frontal-Delaunay + Blossom, without PoP.
  int surfaces = 0;
  if(!GModel::current()->getNumFaces()) return; // nothing to guide
  if(_algo2d == ALGO_2D_QUADFLOW && quadflowSettings().patterns &&
     quadflowPatternsForEverySurface(GModel::current(), surfaces)) {
    Msg::Info(
      "Quadflow: all %d surfaces look fit for patterns: no guiding field for "
      "Packing of Parallelograms",
      surfaces);
    return;
  }
  // its background mesh would replace the triangles of a discrete surface,
  // which has nothing else to mesh on
  if(!quadflowDiscreteSurfaces(GModel::current(), false).empty()) {
    Msg::Info("Quadflow: no guiding field for Packing of Parallelograms: the "
              "model has a discrete surface without a parametrization");
    return;
  }
  // BuildBackgroundMeshAndGuidingField works for PoP and QQS only, and doubles
  // its target sizes when RecombineAll announces a midpoint subdivision, which
  // quadflow does not do
  if(_algo2d != ALGO_2D_PACK_PRLGRMS && _algo2d != ALGO_2D_QUAD_QUASI_STRUCT) {
    CTX::instance()->mesh.algo2d = ALGO_2D_PACK_PRLGRMS;
    CTX::instance()->mesh.recombineAll = 0;
  }
  // Gmsh 4.13.1 keeps the view of the last guiding field it built, for whatever
  // model, and fills it again for this one (BuildBackgroundField): after a
  // first model in the same process, Packing of Parallelograms looked its sizes
  // up in a stale octree ("No vector element found ... in PostView field") and
  // ran without end. A fresh view each time.
#if defined(HAVE_POST)
  while(PView *stale = PView::getViewByName("guiding_field")) delete stale;
#endif
  guiding.building = true;
  _demoted = std::make_unique<QuadflowDemotedErrorsOnEveryThread>();
  _capped = std::make_unique<QuadflowCappedCurveSplits>();
  Msg::Info("Quadflow: building the guiding field (cross field and size map) "
            "for Packing of Parallelograms");
}

QuadflowGuidingFieldScope::~QuadflowGuidingFieldScope()
{
  if(!_active) return;
  CTX::instance()->mesh.algo2d = _algo2d;
  CTX::instance()->mesh.recombineAll = _recombineAll;
  guiding.building = false;
  if(_demoted && _demoted->demoted())
    Msg::Warning("Quadflow: the guiding field: %d of Gmsh's errors taken as "
                 "warnings (above); the surfaces without a cross field are "
                 "meshed without Packing of Parallelograms",
                 _demoted->demoted());
  _demoted.reset();
  _capped.reset();
#if defined(HAVE_POST)
  // Gmsh builds a view's octree on its first lookup, behind an OpenMP barrier
  // (PViewData::searchVector). From Mesh1D's parallel loop that barrier waited
  // for ever when a thread had no curve left (-nt 2 on a one-curve sphere,
  // statreport/sphere_Rhino3D_default.igs): one lookup here, on one thread,
  // builds it first
  if(PView *view = PView::getViewByName("guiding_field")) {
    double values[64];
    view->getData()->searchVector(0., 0., 0., values, 0);
  }
#endif
  guiding.seconds = TimeOfDay() - _start;
}

bool quadflowTakesSurface(GFace *gf)
{
  if(gf->getMeshingAlgo() == ALGO_2D_QUADFLOW) return true;
  return guiding.building && guiding.globalQuadflow &&
         !gf->meshAttributes.algorithm;
}

bool quadflowLeftOutOfGuidingField(GFace *gf)
{
  std::lock_guard<std::mutex> guard(guidingLock);
  return guiding.leftOut.count(gf->tag()) > 0;
}

// Gmsh numbers nodes as they are made, so curves meshed on several threads get
// interleaved node numbers. Packing of Parallelograms starts from the boundary
// nodes in the order of their numbers (and Delaunay breaks ties by them):
// numbering the 1D mesh again in the order of the entities gives the same
// surface meshes for any thread count
static void renumberNodesOfPointsAndCurves(GModel *m)
{
  m->destroyMeshCaches();
  std::size_t n = m->getMaxVertexNumber();
  for(auto it = m->firstVertex(); it != m->lastVertex(); ++it)
    for(MVertex *v : (*it)->mesh_vertices) v->forceNum(++n);
  for(auto it = m->firstEdge(); it != m->lastEdge(); ++it)
    for(MVertex *v : (*it)->mesh_vertices) v->forceNum(++n);
}

namespace {

  // The parity pass's Info line
  void printParity(const QuadflowParityReport &p, int method, double seconds)
  {
    static const char *names[] = {"off", "minimum cost", "seed's elimination",
                                  "every curve even"};
    // the solver's optimality refers to its own costs: only the minimum-cost
    // method's are the deviation reported here
    std::string proof;
    if(method == QUADFLOW_PARITY_MIN_COST)
      proof = p.optimal ? ", optimal" :
                          ", lower bound " + std::to_string(p.lowerBound);
    // which surface stays odd where locked curves leave no solution is a rule's
    // choice, not part of the proven minimum
    if(method == QUADFLOW_PARITY_MIN_COST && p.leftOddByRule)
      proof += " for the surfaces made even; " +
               std::to_string(p.leftOddByRule) +
               " left odd by a rule (the fewest free curves)";
    std::string bands;
    if(p.bands)
      bands = ", " + std::to_string(p.bands) +
              " thin bands given as many segments on both sides";
    Msg::Info("Quadflow: parity (%s): %d of %d surfaces odd, %d curves flipped "
              "(cost %.4g%s), %d odd after%s (%.3g s)",
              names[std::max(0, std::min(3, method))], p.oddBefore, p.surfaces,
              p.flipped, p.cost, proof.c_str(), p.oddAfter, bands.c_str(),
              seconds);
  }

} // namespace

namespace {

  // The post-processing views the user has (quadflow's guiding field, made
  // before this, is not one)
  unsigned long userViews()
  {
    unsigned long n = 0;
#if defined(HAVE_POST)
    for(PView *v : PView::list) n += v->getData()->getName() != "guiding_field";
#endif
    return n;
  }

  // Whether a file read nothing: a .geo file of comments and blanks only, or
  // any other file (STEP, BREP, a mesh) that gave no entity
  bool readNothing(const std::string &file)
  {
    if(file.size() < 4 || file.compare(file.size() - 4, 4, ".geo")) return true;
    std::ifstream in(file);
    const std::string text((std::istreambuf_iterator<char>(in)),
                           std::istreambuf_iterator<char>());
    static const std::regex comments(R"(//[^\n]*|/\*[\s\S]*?\*/|\s+)");
    return std::regex_replace(text, comments, "").empty();
  }

  // A model with no surface: nothing for a 2D algorithm to do, as Gmsh's own
  // do nothing (a warning); an error only when the file gave nothing at all
  // (no entity, no view, and an empty .geo file or a file of another format:
  // empty or unreadable)
  void reportNothingToMesh(GModel *m)
  {
    const unsigned long views = userViews();
    if(!m->getNumVertices() && !m->getNumEdges() && !m->getNumRegions() &&
       !views && readNothing(m->getFileName()))
      Msg::Error("Quadflow: the model is empty, no surface to mesh (no point, "
                 "curve, surface, volume or view)");
    else
      Msg::Warning("Quadflow: the model has no surface to mesh in 2D (%lu "
                   "curves, %lu points, %lu views)",
                   m->getNumEdges(), m->getNumVertices(), views);
  }

} // namespace

void quadflowBeforeMesh2D(GModel *m)
{
  // a run left by an exception ends here (its scopes release what they hold)
  current.reset();
  MeshGFaceKeepCurves(false);
  if(!quadflowIsActive(m)) return;
  if(const int remeshed = remeshUnguidedCurves(m))
    Msg::Info("Quadflow: %d curve%s between surfaces left out of the guiding "
              "field meshed with the model's sizes (the field's had made them "
              "at least %g times finer)",
              remeshed, remeshed > 1 ? "s" : "", kUnguidedOverRefinement);
  renumberNodesOfPointsAndCurves(m);
  current = std::make_unique<QuadflowRun>(quadflowSettings().modelTimeBudget);
  QuadflowRun &run = *current;
  if(quadflowSettings().topology) quadflowPrepareTopology();
  if(quadflowSettings().patterns)
    for(const std::string &e : quadflowPatternErrors())
      Msg::Error("Quadflow: pattern catalogue: %s", e.c_str());
  const double parityStart = TimeOfDay();

  const std::vector<GFace *> faces = quadflowSurfaces(m);
  if(faces.empty() && CTX::instance()->mesh.algo2d == ALGO_2D_QUADFLOW &&
     !m->getNumFaces())
    reportNothingToMesh(m);
  run.recombined = std::make_unique<QuadflowRecombinedTransfinite>(m);
  quadflowDiscreteSurfaces(m, true);

  const int method = (int)quadflowSettings().parity;
  run.parity = quadflowMakeBoundariesEven(faces, method);
  run.parity.method = method;
  run.paritySeconds = TimeOfDay() - parityStart;
  printParity(run.parity, method, run.paritySeconds);
  run.surfacesStart = TimeOfDay();
  run.keptCurves.keep();
}

void quadflowMeshGFace(GFace *gf, bool print)
{
  // nothing to put nodes on: its triangles stay, as with Gmsh's algorithms
  // (named by quadflowDiscreteSurfaces)
  if(gf->isFullyDiscrete()) {
    gf->meshStatistics.status = GFace::DONE;
    return;
  }
  // a surface of a compound: Gmsh joins the triangles of its surfaces into one
  // discrete surface, parametrizes it and meshes that with quadflow
  // (tutorials/t12.geo); here a triangulation is what it needs
  if(!gf->compound.empty()) {
    quadflowMeshSurfaceWith(gf, ALGO_2D_FRONTAL, false, print);
    return;
  }
  if(guiding.building) {
    // inside the background triangulation that the guiding field is computed
    // on. A surface that will most likely take a pattern needs no cross field:
    // it is left out (the cross field of such surfaces was about half of the
    // guiding field's time on the MAMBO models)
    if(quadflowSettings().patterns && quadflowLikelyPattern(gf)) {
      std::lock_guard<std::mutex> guard(guidingLock);
      guiding.leftOut.insert(gf->tag());
      gf->meshStatistics.status = GFace::DONE;
      return;
    }
    // Frontal-Delaunay triangles, as Gmsh meshes the other surfaces of the
    // background mesh. Only gf's own attributes change here: the model's
    // background field stays (a guiding field may exist already, from a
    // second mesh in one process)
    quadflowMeshSurfaceWith(gf, ALGO_2D_FRONTAL, false, print);
    return;
  }
  bool guidingField = false;
  {
    // the chain switches the model's background field off for a moment, on
    // another thread maybe: read under the same lock
    const QuadflowGmshLock lock;
    guidingField = backgroundMeshAndGuidingFieldExists(gf->model());
  }
  guidingField = guidingField && !quadflowLeftOutOfGuidingField(gf);
  if(current) {
    quadflowMeshSurface(gf, print, *current, guidingField);
    return;
  }
  // a surface meshed outside Mesh2D (no run) is meshed the same way, its
  // statistics dropped; no parity repair will come
  QuadflowRun alone;
  alone.parity.method = QUADFLOW_PARITY_NONE;
  quadflowMeshSurface(gf, print, alone, guidingField);
}

bool quadflowBetweenMesh2DPasses(GModel *m)
{
  if(!quadflowIsActive(m) || !current) return false;
  QuadflowRun &run = *current;
  run.keptCurves.release();
  if(run.oddBoundaries.empty()) return true;
  // one solve for all of them, adding nodes only; the surfaces along split
  // curves are meshed again in the next pass
  run.repairs++;
  const QuadflowParityReport p =
    quadflowMakeBoundariesEven(quadflowSurfaces(m), run.parity.method, true);
  for(auto &odd : run.oddBoundaries)
    Msg::Info("Quadflow: surface %d had an odd boundary (%d segments) after "
              "boundary recovery",
              odd.first, odd.second);
  Msg::Info("Quadflow: parity repaired: %d curves split, %d surfaces meshed "
            "again",
            p.flipped, p.remeshed);
  run.parity.flipped += p.flipped;
  run.oddBoundaries.clear();
  return true;
}

namespace {

  // Whether gf is a surface of a compound that has elements on one of its
  // surfaces: the compound is meshed as one, then its elements are given back
  // by where they lie, and a thin surface may get none (tutorials/t12.geo's
  // surface 10, with Gmsh's own algorithms too)
  bool compoundHasElements(GFace *gf)
  {
    for(GEntity *e : gf->compound)
      if(e->getNumMeshElements() > 0) return true;
    return false;
  }

  // What the error of a surface every method failed on adds when its boundary
  // has degenerate curves (a pole, an apex). On OCCT's bug25013_25013face.stp,
  // a sphere's patch up to its pole, every method leaves an inverted triangle
  // by the degenerate curve and no curve split removes it, while OpenCASCADE's
  // healing at import (Geometry.OCCFixDegenerated) rebuilds the face without
  // that curve, which quadflow then meshes (min SICN 0.82).
  std::string unmeshedNote(GFace *gf)
  {
    std::vector<int> degenerate;
    for(GEdge *ge : gf->edges())
      if(ge->degenerate(0)) degenerate.push_back(ge->tag());
    if(degenerate.empty() || CTX::instance()->geom.occFixDegenerated) return "";
    const bool one = degenerate.size() == 1;
    return std::string("; its boundary has ") +
           (one ? "a degenerate curve (" : "degenerate curves (") +
           quadflow::describe_tag_ranges(degenerate) +
           "): Geometry.OCCFixDegenerated 1 rebuilds " + (one ? "it" : "them") +
           " at import";
  }

  // Every quadflow surface measured on its final mesh (a surface may have been
  // meshed again since the dispatcher measured it), with the method that made
  // it; surfaces meshed without the dispatcher: transfinite, extruded, periodic
  // copies, discrete, parts of a compound.
  std::vector<quadflow::SurfaceMeshReport> finalReports(GModel *m,
                                                        const QuadflowRun &run)
  {
    // a compound's discrete surface: Gmsh gives its elements back to the
    // compound's surfaces (Mesh.CompoundClassify), reported there
    std::set<GFace *> compounds;
    for(GFace *gf : m->getFaces())
      if(gf->compoundSurface) compounds.insert(gf->compoundSurface);
    std::vector<quadflow::SurfaceMeshReport> reports;
    for(GFace *gf : m->getFaces()) {
      if(!quadflowMeshesSurface(gf) || compounds.count(gf)) continue;
      quadflow::SurfaceMeshReport r;
      r.tag = gf->tag();
      auto dispatched = run.reports.find(gf->tag());
      if(dispatched != run.reports.end()) r = dispatched->second;
      if(r.method.empty()) r.method = quadflowMethodOutsideDispatcher(gf);
      // oriented first, as GenerateMesh orients it at the end (which is not
      // always the same: where an element's first three nodes are in a row,
      // each orientation reverses the mesh again)
      orientMeshGFace orient;
      orient(gf);
      const quadflow::CandidateQuality q = quadflowMeasureFace(gf);
      r.quads = q.quads;
      r.triangles = q.triangles;
      r.min_sicn = q.min_sicn;
      r.sum_sicn = q.sum_sicn;
      if(q.elements() > 0 && q.min_sicn <= 0.)
        Msg::Warning(
          "Quadflow: surface %d has an invalid element in its final mesh "
          "(min SICN %g, %s)",
          gf->tag(), q.min_sicn, r.method.c_str());
      // nothing usable on a surface quadflow tried: an error, so that gmsh
      // exits non-zero, unless the user goes on (Mesh.QuadflowUnmeshedError
      // 0); one it never got (a partition's surface, t21.geo) is only named
      const bool tried = dispatched != run.reports.end();
      if(q.elements() == 0 && !compoundHasElements(gf)) {
        const std::string why = tried ? unmeshedNote(gf) : "";
        if(tried && quadflowSettings().unmeshedError)
          Msg::Error("Quadflow: surface %d has no element: every method "
                     "failed on it (the warnings above say how)%s",
                     r.tag, why.c_str());
        else if(tried)
          Msg::Warning("Quadflow: surface %d has no element: every method "
                       "failed on it (the warnings above say how)%s; going "
                       "on, as Mesh.QuadflowUnmeshedError is 0",
                       r.tag, why.c_str());
        else
          Msg::Warning("Quadflow: surface %d has no element", r.tag);
      }
      reports.push_back(r);
    }
    return reports;
  }

  void printFinish(const quadflow::FinishTotals &f)
  {
    if(!f.surfaces) return;
    Msg::Info(
      "Quadflow: finish: %d triangle pairs turned into quads (of %d "
      "triangles), %d more joined by a chord (%d nodes added), "
      "%d flat boundary corners split, %d nodes of two quads removed; "
      "smoothing: %d patches (%d undone); polish: %d nodes moved; %d of %d "
      "surfaces kept as they were (%.3g s)",
      f.merged_pairs, f.triangles_before, f.chords, f.nodes_added,
      f.corners_repaired, f.nodes_removed, f.patches, f.patches_rejected,
      f.polished_nodes, f.undone, f.surfaces, f.seconds);
  }

  // The surfaces a whole-face pattern meshed, by tag: compare.py counts the
  // irregular vertices of these and of the others apart
  void
  printPatternSurfaces(const std::vector<quadflow::SurfaceMeshReport> &reports)
  {
    std::vector<int> tags;
    for(const quadflow::SurfaceMeshReport &r : reports)
      if(quadflowIsPatternMethod(r.method)) tags.push_back(r.tag);
    if(tags.empty()) return;
    Msg::Info("Quadflow: surfaces meshed by a whole-face pattern: %s",
              quadflow::describe_tag_ranges(tags).c_str());
  }

  void printTopology(const QuadflowTopologyTotals &t)
  {
    if(!t.surfaces) return;
    Msg::Info("Quadflow: cavity remeshing: %d of %d surfaces changed, interior "
              "irregular vertices %d -> %d on the %d (%.3g s)",
              t.kept, t.surfaces, t.irregularBefore, t.irregularAfter,
              t.surfaces, t.seconds);
  }

  // Interior irregular vertices stage by stage, on the surfaces the
  // dispatcher meshed: as the kept meshes' methods made them, after the
  // triangle-free finish (its chords add some, its merges remove some), after
  // cavity remeshing
  // subdivided: after the subdivision and its smoothing, -1 without one
  void printIrregular(const quadflow::MeshSummary &s,
                      const QuadflowTopologyTotals &t, int subdivided)
  {
    if(!s.surfaces) return;
    const std::string split =
      subdivided < 0 ? "" :
                       ", " + std::to_string(subdivided) +
                         " after the subdivision (Mesh.QuadflowSubdivide)";
    Msg::Info("Quadflow: interior irregular vertices: %d as the methods made "
              "them, %d after the triangle-free finish, %d after cavity "
              "remeshing%s",
              s.irregular_made, s.irregular_finished,
              s.irregular_finished - (t.irregularBefore - t.irregularAfter),
              split.c_str());
  }

  // One warning for the surfaces the model's time budget cut short: meshed
  // with the first valid mesh of their chain, or left out of cavity remeshing
  void warnModelBudget(const QuadflowRun &run, const QuadflowTopologyTotals &t)
  {
    if(run.cutByModelBudget.empty() && t.skipped.empty()) return;
    std::string what;
    if(!run.cutByModelBudget.empty()) {
      const std::vector<int> cut(run.cutByModelBudget.begin(),
                                 run.cutByModelBudget.end());
      what = std::to_string(cut.size()) +
             " surfaces cut short, each keeping the first valid mesh of its "
             "chain as far as its finish had gone (" +
             quadflow::describe_tag_ranges(cut) + ")";
    }
    if(!t.skipped.empty())
      what += (what.empty() ? "" : "; ") + std::to_string(t.skipped.size()) +
              " surfaces left out of cavity remeshing (" +
              quadflow::describe_tag_ranges(t.skipped) + ")";
    Msg::Warning("Quadflow: the model's time budget "
                 "(Mesh.QuadflowModelTimeBudget %g s) ran out after %.3g s: %s",
                 quadflowSettings().modelTimeBudget, run.budget.elapsed(),
                 what.c_str());
  }

  void printPatterns(const QuadflowPatternTotals &p)
  {
    if(!quadflowSettings().patterns) return;
    std::string misses;
    for(const auto &[why, n] : p.misses)
      misses +=
        (misses.empty() ? "; not: " : ", ") + std::to_string(n) + " " + why;
    Msg::Info(
      "Quadflow: patterns: %d of %d disk surfaces with at most %d convex "
      "corners meshed by a pattern, SICN min %.4g mean %.4g, %d below %g (%d "
      "pattern meshes made, %d patterns in the catalogue, %d with convex "
      "corners taken as flat)%s",
      p.kept, p.candidates, quadflow::kMostDiskCorners, p.minSICN,
      p.elements ? p.sumSICN / p.elements : 0., p.belowTarget,
      quadflowSettings().patternQuality, p.meshes, quadflowPatternCount(),
      p.flattened, misses.c_str());
  }

} // namespace

void quadflowAfterMesh2D(GModel *m)
{
  MeshGFaceKeepCurves(false);
  if(!quadflowIsActive(m) || !current) return;
  const std::unique_ptr<QuadflowRun> ended = std::move(current);
  QuadflowRun &run = *ended;
  const double surfacesSeconds = TimeOfDay() - run.surfacesStart;
  const double topologyStart = TimeOfDay();
  QuadflowTopologyTotals topology;
  if(quadflowSettings().topology)
    topology = quadflowImproveTopology(m, run.reports, run.budget);
  topology.seconds = TimeOfDay() - topologyStart;
  const double postStart = TimeOfDay();
  const QuadflowSplitOutcome split = quadflowSubdivideCoarseMesh(m, run);
  if(split.failed) return; // this mesh is thrown away
  const std::vector<quadflow::SurfaceMeshReport> reports = finalReports(m, run);
  const quadflow::MeshSummary s = quadflow::summarize_meshes(reports);
  const double postSeconds = TimeOfDay() - postStart;
  Msg::Info("Quadflow: %s", quadflow::describe_counts(s).c_str());
  quadflowPrintKeptTriangles(m, reports);
  Msg::Info("Quadflow: quad fraction %.4g, SICN min %.4g mean %.4g, %d parity "
            "flips, %d surfaces needed a fallback",
            s.quad_fraction(), s.min_sicn, s.mean_sicn, run.parity.flipped,
            s.fallbacks);
  printFinish(run.finished);
  printPatterns(run.patterns);
  printPatternSurfaces(reports);
  printTopology(topology);
  printIrregular(s, topology, split.asked ? split.irregular : -1);
  warnModelBudget(run, topology);
  Msg::Info(
    "Quadflow: time: guiding field %.3g s, parity %.3g s, surfaces %.3g s, "
    "post-pass %.3g s; surfaces on %d thread%s, at most %d at once",
    guiding.seconds, run.paritySeconds, surfacesSeconds, postSeconds,
    run.threads, run.threads == 1 ? "" : "s", run.mostAtOnce.load());
  guiding.seconds = 0.;
}
