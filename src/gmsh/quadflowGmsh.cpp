// quadflow - the Gmsh adapter: the only part of quadflow that sees GModel,
// GFace and Msg
// SPDX-License-Identifier: GPL-2.0-or-later

#include "quadflowGmsh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#if defined(_OPENMP)
#include <omp.h>
#endif

#include "GmshConfig.h"
#include "Context.h"
#include "GEdge.h"
#include "Field.h"
#include "GFace.h"
#include "GModel.h"
#include "GmshDefines.h"
#include "GmshMessage.h"
#include "MLine.h"
#include "MQuadrangle.h"
#include "MTriangle.h"
#include "OS.h"
#include "Octree.h"
#if defined(HAVE_POST)
#include "PView.h"
#include "PViewData.h"
#endif
#include "SVector3.h"
#include "meshGFace.h"
#include "meshQuadQuasiStructured.h"
#include "quadflowFinish.h"
#include "quadflowOptions.h"
#include "quadflowParity.h"
#include "quadflowPatterns.h"
#include "ExtrudeParams.h"
#include "quadflow/mesh_statistics.h"

// Defined by the patch in Gmsh's GmshMessage.cpp: while demoted, Msg::Error
// reports a warning instead and counts it apart, so that a method quadflow
// falls back from does not leave an error (and gmsh's exit code 1) behind.
void MsgDemoteErrors(bool demote);
int MsgDemotedErrorCount();
// in Gmsh's meshGFaceOptimize.cpp (patched): Blossom's topological pass checks
// the surface it recombines only, not the model's every element
void RecombineChecksSurfaceOnly(bool only);
// in Gmsh's meshGFace.cpp (patched): boundary recovery leaves a surface pending
// instead of splitting curve segments
void MeshGFaceKeepCurves(bool keep);

namespace {

  // What the triangle-free finish and the smoother did, summed over surfaces.
  struct Finished {
    int surfaces = 0, trianglesBefore = 0, mergedPairs = 0, undone = 0;
    int cornersRepaired = 0, nodesRemoved = 0, chords = 0, nodesAdded = 0;
    int outOfTime = 0; // time-budget warnings given (per surface, not summed)
    int patches = 0, patchesRejected = 0, polishedNodes = 0;
    double seconds = 0.;
    void add(const Finished &o)
    {
      surfaces += o.surfaces;
      trianglesBefore += o.trianglesBefore;
      mergedPairs += o.mergedPairs;
      undone += o.undone;
      cornersRepaired += o.cornersRepaired;
      nodesRemoved += o.nodesRemoved;
      chords += o.chords;
      nodesAdded += o.nodesAdded;
      patches += o.patches;
      patchesRejected += o.patchesRejected;
      polishedNodes += o.polishedNodes;
      seconds += o.seconds;
    }
  };

  // What one quadflow run (one call of Mesh2D) has done so far. Written by the
  // serial passes, and by quadflowMeshGFace under the lock.
  struct Run {
    std::mutex lock;
    bool buildingGuidingField = false;
    double guidingFieldSeconds = 0.;
    double paritySeconds = 0.;
    QuadflowParityReport parity;
    int repairs = 0;
    // surfaces found with an odd boundary in this pass, by tag: their boundary
    // segment count
    std::map<int, int> oddBoundaries;
    // the most threads that meshed surfaces at once (Mesh2D's parallel loop)
    int threads = 1;
    double surfacesStart = 0.;
    std::map<int, quadflow::SurfaceMeshReport>
      reports; // by surface tag, the last meshing
    std::map<int, int>
      refineRequests; // by surface tag: curve refinements granted
    Finished finished;
    // patterns: surfaces that could take one (disks with at most 5 convex
    // corners), those meshed with one, kept, and why candidates got none
    int patternCandidates = 0, patternMeshes = 0, patternKept = 0;
    double patternMinSICN = 1.,
           patternSumSICN = 0.; // over the elements of kept ones
    int patternElements = 0,
        patternBelowTarget = 0; // ... and those below the option
    std::map<std::string, int> patternMisses;
    // surfaces left out of the guiding field's background mesh, by tag
    std::set<int> leftOutOfGuidingField;
    // the guiding field is built for a model whose Mesh.Algorithm is quadflow's
    bool globalQuadflow = false;
  };

  // parity repairs during one Mesh2D, at most (each may send surfaces to be
  // meshed again)
  const int kMaxParityRepairs = 3;
  // requests of Gmsh's periodic mesher to split every bounding curve of a
  // surface, granted at most (each doubles the curves' segments)
  const int kMaxRefineRequests = 2;

  Run &currentRun()
  {
    static Run run;
    return run;
  }

  // One way to mesh a surface, as a concrete Gmsh algorithm and recombination
  // flag.
  struct Method {
    const char *name;
    int algorithm;
    bool recombine;
  };

  // The fallback chain, best first, tried after a pattern
  // (quadflowPatterns.cpp) did not fit or was not good enough; quadflow's
  // finish (triangles paired into quads, Winslow smoothing) follows each
  // method. It starts with Gmsh's Packing of Parallelograms plus Blossom
  // recombination when the guiding field was built. The last method needs
  // nothing but a valid boundary and is kept whatever its quality. MeshAdapt is
  // not in the chain: with the guiding field as background size it ran without
  // end on a cone's apex face.
  const Method popBlossom = {"PoP + Blossom", ALGO_2D_PACK_PRLGRMS, true};
  const Method frontalTriangles = {"Frontal-Delaunay triangles",
                                   ALGO_2D_FRONTAL, false};
  const Method chainTail[] = {
    {"Frontal-Delaunay + Blossom", ALGO_2D_FRONTAL, true},
    frontalTriangles,
  };

  // Quality of the current mesh of a surface.
  struct FaceQuality {
    int quads = 0, triangles = 0;
    double minSICN = 1., sumSICN = 0.;
  };

  // Smallest sine of the four corner angles of a quad, each signed against a
  // normal: that of its diagonals (well defined even when a corner is flat) and
  // that of its first three nodes (the one Gmsh's SICN uses). A flat or reflex
  // corner, or a warped quad whose corner planes are square to the first three
  // nodes' plane, gives 0 or less: Gmsh's SICN of such a quad is rounding noise
  // (seen: 0.518 in memory, -0.694 after writing the coordinates with 16
  // digits).
  double quadCornerSine(MElement *e)
  {
    SVector3 p[4];
    for(int k = 0; k < 4; k++) p[k] = SVector3(e->getVertex(k)->point());
    double s = 1.;
    for(const SVector3 &n : {crossprod(p[2] - p[0], p[3] - p[1]),
                             crossprod(p[1] - p[0], p[2] - p[0])}) {
      if(norm(n) == 0.) return -1.;
      for(int k = 0; k < 4; k++) {
        const SVector3 a = p[(k + 1) % 4] - p[k], b = p[(k + 3) % 4] - p[k];
        const double den = norm(a) * norm(b) * norm(n);
        s = std::min(s, den > 0. ? dot(crossprod(a, b), n) / den : -1.);
      }
    }
    return s;
  }

  // Quality of the mesh as the user gets it: oriented like the CAD surface
  // first, as GenerateMesh does at the end, and each quad in both node orders
  // (the SICN of a warped or folded quad depends on the order of its nodes).
  FaceQuality measure(GFace *gf)
  {
    orientMeshGFace orient;
    orient(gf);
    FaceQuality q;
    q.quads = (int)gf->quadrangles.size();
    q.triangles = (int)gf->triangles.size();
    for(std::size_t i = 0; i < gf->getNumMeshElements(); i++) {
      MElement *e = gf->getMeshElement(i);
      double s = e->minSICNShapeMeasure();
      // a degenerate element's SICN can be NaN (0/0), which no comparison would
      // catch
      if(!std::isfinite(s)) s = -1.;
      if(e->getNumVertices() == 4) {
        // Gmsh measures a quad against the normal of its first three nodes, so
        // a folded quad can pass in one node order and be inverted in the
        // other: require both
        double corner = quadCornerSine(e);
        e->reverse();
        const double reversed = e->minSICNShapeMeasure();
        s = std::min(s, std::isfinite(reversed) ? reversed : -1.);
        corner = std::min(corner, quadCornerSine(e));
        e->reverse();
        // where that measure is unreliable, count the quad as degenerate
        if(!(corner >= 1e-6))
          s = std::min(s, std::isfinite(corner) ? corner : -1.);
      }
      q.minSICN = std::min(q.minSICN, s);
      q.sumSICN += s;
    }
    return q;
  }

  // Meshes the surface with a concrete Gmsh method through Gmsh's own
  // per-surface mesher, changing only the surface's own attributes for the
  // time being.
  void meshSurfaceWith(GFace *gf, const Method &method, bool print)
  {
    const int algorithm = gf->meshAttributes.algorithm;
    const int recombine = gf->meshAttributes.recombine;
    gf->meshAttributes.algorithm = method.algorithm;
    gf->meshAttributes.recombine = method.recombine ? 1 : 0;
    meshGFace mesher;
    mesher(gf, print);
    gf->meshAttributes.algorithm = algorithm;
    gf->meshAttributes.recombine = recombine;
  }

  // meshSurfaceWith in quadflow's chain. The guiding field (the model's
  // background field while quadflow runs) is PoP's: other methods mesh without
  // it, with the sizes of the boundary and the global options. With it,
  // Frontal-Delaunay on the periodic face of a cone refined without end (4.4 GB
  // after 13 minutes, BDS edge collapses), the size vanishing at the apex.
  void meshWith(GFace *gf, const Method &method, bool print)
  {
    FieldManager *fields = gf->model()->getFields();
    const int background = fields->getBackgroundField();
    if(method.algorithm != ALGO_2D_PACK_PRLGRMS &&
       backgroundMeshAndGuidingFieldExists(gf->model()))
      fields->setBackgroundFieldId(0);
    meshSurfaceWith(gf, method, print);
    fields->setBackgroundFieldId(background);
  }

  // a better surface mesh: valid before invalid, then fewer triangles, then a
  // higher minimum SICN
  bool better(const FaceQuality &a, const FaceQuality &b)
  {
    if((a.minSICN > 0.) != (b.minSICN > 0.)) return a.minSICN > 0.;
    if(a.triangles != b.triangles) return a.triangles < b.triangles;
    return a.minSICN > b.minSICN;
  }

  // A surface's mesh taken out of it, to be put back if nothing better comes.
  class HeldMesh {
  public:
    bool held = false;
    FaceQuality quality;
    std::string method;

    void take(GFace *gf, const FaceQuality &q, const char *name)
    {
      release();
      _triangles.swap(gf->triangles);
      _quadrangles.swap(gf->quadrangles);
      _vertices.swap(gf->mesh_vertices);
      gf->deleteVertexArrays();
      gf->model()->destroyMeshCaches();
      held = true;
      quality = q;
      method = name;
    }
    void restore(GFace *gf)
    {
      gf->deleteMesh();
      _triangles.swap(gf->triangles);
      _quadrangles.swap(gf->quadrangles);
      _vertices.swap(gf->mesh_vertices);
      gf->meshStatistics.status = GFace::DONE;
      held = false;
    }
    ~HeldMesh() { release(); }

  private:
    void release()
    {
      for(MTriangle *t : _triangles) delete t;
      for(MQuadrangle *q : _quadrangles) delete q;
      for(MVertex *v : _vertices) delete v;
      _triangles.clear();
      _quadrangles.clear();
      _vertices.clear();
      held = false;
    }
    std::vector<MTriangle *> _triangles;
    std::vector<MQuadrangle *> _quadrangles;
    std::vector<MVertex *> _vertices;
  };

  // The warning that names a surface whose Mesh.QuadflowTimeBudget is spent;
  // what tells where
  void warnTimeBudget(GFace *gf, const std::string &what)
  {
    Msg::Warning(
      "Quadflow: surface %d: time budget (Mesh.QuadflowTimeBudget %g "
      "s) spent %s",
      gf->tag(), quadflowSettings().timeBudget, what.c_str());
  }

  // What is left until a surface's deadline (0: none), for a stage's own budget
  double secondsLeft(double deadline)
  {
    return deadline > 0. ? std::max(1e-12, deadline - TimeOfDay()) : 0.;
  }

  // The triangle-free finish and the smoother on the mesh a method made
  // (quality q), kept only if the result is valid or the input was not; returns
  // the quality of what is kept.
  FaceQuality finish(GFace *gf, const FaceQuality &q, double minQuality,
                     Finished &done, double deadline)
  {
    const QuadflowSettings &settings = quadflowSettings();
    const bool removeTriangles = settings.allQuad && q.triangles > 0;
    if(!removeTriangles && !settings.smoothing) return q;
    QuadflowFinishUndo undo;
    const QuadflowFinishReport r =
      quadflowFinishSurface(gf, removeTriangles, settings.smoothing, false,
                            undo, secondsLeft(deadline));
    if(r.outOfTime) {
      warnTimeBudget(gf, "in the triangle-free finish and smoothing");
      done.outOfTime++;
    }
    done.surfaces++;
    done.trianglesBefore += r.trianglesBefore;
    done.patches += r.patches;
    done.patchesRejected += r.patchesRejected;
    done.seconds += r.seconds;
    if(!r.error.empty()) {
      Msg::Warning("Quadflow: surface %d: no triangle-free finish (%s)",
                   gf->tag(), r.error.c_str());
      return q;
    }
    const FaceQuality after = measure(gf);
    // all-quad and valid beats mixed and valid, whatever the minimum; otherwise
    // the smoother must not have made the mesh worse. A mesh no better than
    // degenerate is still kept when it has fewer triangles and is no worse.
    const bool valid = after.minSICN > minQuality;
    const bool keep =
      (valid && (after.triangles < q.triangles || after.minSICN >= q.minSICN ||
                 q.minSICN <= minQuality)) ||
      (after.triangles <= q.triangles && after.minSICN >= q.minSICN);
    if(!keep) {
      // the undo restores the measured mesh exactly: its quality is q
      quadflowUndoFinish(gf, undo);
      done.undone++;
      Msg::Debug(
        "Quadflow: surface %d: finish undone (SICN %g -> %g, %d -> %d "
        "triangles, smoother's measure %g -> %g, %d patches, %d undone)",
        gf->tag(), q.minSICN, after.minSICN, q.triangles, after.triangles,
        r.minBefore, r.minAfter, r.patches, r.patchesRejected);
      return q;
    }
    quadflowKeepFinish(undo);
    done.mergedPairs += r.mergedPairs;
    done.cornersRepaired += r.cornersRepaired;
    done.nodesRemoved += r.nodesRemoved;
    done.chords += r.chords;
    done.nodesAdded += r.nodesAdded;
    return after;
  }

  // Why no method could shape a surface well, when its boundary tells: a curve
  // far shorter than the boundary's segments, a defect of the CAD model (no
  // element with that curve as a side has a good shape). Empty otherwise.
  std::string tinyCurveNote(GFace *gf)
  {
    std::vector<double> segments;
    GEdge *shortest = nullptr;
    double shortestLength = 0.;
    for(GEdge *ge : gf->edges()) {
      if(ge->degenerate(0) || ge->lines.empty()) continue;
      double length = 0.;
      for(MLine *l : ge->lines) {
        const double s = l->getVertex(0)->distance(l->getVertex(1));
        length += s;
        segments.push_back(s);
      }
      if(length > 0. && (!shortest || length < shortestLength)) {
        shortest = ge;
        shortestLength = length;
      }
    }
    if(!shortest || segments.size() < 3) return "";
    std::nth_element(segments.begin(), segments.begin() + segments.size() / 2,
                     segments.end());
    const double median = segments[segments.size() / 2];
    if(!(shortestLength < 1e-3 * median)) return "";
    char text[256];
    snprintf(text, sizeof(text),
             "; its curve %d is %g long, %.2g times the median segment of its "
             "boundary (%g): a defect of the CAD model (an element with that "
             "curve as a side cannot have a good shape)",
             shortest->tag(), shortestLength, shortestLength / median, median);
    return text;
  }

  // The polish (quadflow::polish_worst_elements) on the mesh a surface keeps
  // (quality q), once every choice between methods is made, so that it changes
  // none of them: a pattern mesh lifted just over Mesh.QuadflowPatternQuality
  // would skip a PoP mesh that is better. Kept only if Gmsh's measure agrees
  // that it is no worse. Not started once the time budget is spent.
  FaceQuality polish(GFace *gf, const FaceQuality &q, Finished &done,
                     double deadline)
  {
    if(!quadflowSettings().polish || q.quads + q.triangles == 0) return q;
    if(deadline > 0. && TimeOfDay() > deadline) return q;
    QuadflowFinishUndo undo;
    const QuadflowFinishReport r = quadflowFinishSurface(
      gf, false, false, true, undo, secondsLeft(deadline));
    done.seconds += r.seconds;
    if(!r.error.empty()) return q; // the finish has warned about it already
    const FaceQuality after = measure(gf);
    if(after.minSICN < q.minSICN || after.triangles != q.triangles ||
       after.quads != q.quads) {
      quadflowUndoFinish(gf, undo);
      Msg::Debug("Quadflow: surface %d: polish undone (SICN %g -> %g)",
                 gf->tag(), q.minSICN, after.minSICN);
      return q;
    }
    quadflowKeepFinish(undo);
    done.polishedNodes += r.polishedNodes;
    return after;
  }

  // One lock for the Gmsh meshers quadflow calls from Mesh2D's parallel loop.
  // Recursive, should a Gmsh mesher mesh another quadflow surface from inside
  // (its meshGFace would come back here on the same thread).
  std::recursive_mutex &gmshMeshers()
  {
    static std::recursive_mutex lock;
    return lock;
  }

  bool isQuadflowFace(GFace *gf)
  {
    return gf->getMeshingAlgo() == ALGO_2D_QUADFLOW &&
           gf->meshAttributes.method != MESH_NONE;
  }

  // The surfaces of the parity problem: quadflow's, except those meshed by
  // structured methods (transfinite, extruded)
  std::vector<GFace *> quadflowSurfaces(GModel *m)
  {
    std::vector<GFace *> faces;
    for(GFace *gf : m->getFaces())
      if(isQuadflowFace(gf) && gf->meshAttributes.method != MESH_TRANSFINITE &&
         !(gf->meshAttributes.extrude &&
           gf->meshAttributes.extrude->mesh.ExtrudeMesh))
        faces.push_back(gf);
    return faces;
  }

} // namespace

bool quadflowIsActive(GModel *m)
{
  if(currentRun().buildingGuidingField) return false;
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
  currentRun().leftOutOfGuidingField.clear();
  currentRun().globalQuadflow = _algo2d == ALGO_2D_QUADFLOW;
  // Every surface will most likely take a pattern: no guiding field (half of
  // the time on such models). BuildBackgroundMeshAndGuidingField returns at
  // once for algorithm 13; a surface whose pattern fails then falls back to
  // Frontal-Delaunay + Blossom, without PoP.
  int surfaces = 0;
  if(_algo2d == ALGO_2D_QUADFLOW && quadflowSettings().patterns &&
     quadflowPatternsForEverySurface(GModel::current(), surfaces)) {
    Msg::Info(
      "Quadflow: all %d surfaces look fit for patterns: no guiding field for "
      "Packing of Parallelograms",
      surfaces);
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
  currentRun().buildingGuidingField = true;
  Msg::Info("Quadflow: building the guiding field (cross field and size map) "
            "for Packing of Parallelograms");
}

QuadflowGuidingFieldScope::~QuadflowGuidingFieldScope()
{
  if(!_active) return;
  CTX::instance()->mesh.algo2d = _algo2d;
  CTX::instance()->mesh.recombineAll = _recombineAll;
  Run &run = currentRun();
  run.buildingGuidingField = false;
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
  run.guidingFieldSeconds = TimeOfDay() - _start;
}

bool quadflowTakesSurface(GFace *gf)
{
  if(gf->getMeshingAlgo() == ALGO_2D_QUADFLOW) return true;
  const Run &run = currentRun();
  return run.buildingGuidingField && run.globalQuadflow &&
         !gf->meshAttributes.algorithm;
}

bool quadflowLeftOutOfGuidingField(GFace *gf)
{
  Run &run = currentRun();
  std::lock_guard<std::mutex> guard(run.lock);
  return run.leftOutOfGuidingField.count(gf->tag()) > 0;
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

void quadflowBeforeMesh2D(GModel *m)
{
  // a Mesh2D left by an exception may have kept it set
  MeshGFaceKeepCurves(false);
  if(!quadflowIsActive(m)) return;
  renumberNodesOfPointsAndCurves(m);
  Run &run = currentRun();
  run.reports.clear();
  run.refineRequests.clear();
  run.oddBoundaries.clear();
  run.threads = 1;
  run.finished = Finished();
  run.patternCandidates = run.patternMeshes = run.patternKept = 0;
  run.patternMinSICN = 1.;
  run.patternSumSICN = 0.;
  run.patternElements = run.patternBelowTarget = 0;
  run.patternMisses.clear();
  if(quadflowSettings().patterns)
    for(const std::string &e : quadflowPatternErrors())
      Msg::Error("Quadflow: pattern catalogue: %s", e.c_str());
  const double parityStart = TimeOfDay();

  const std::vector<GFace *> faces = quadflowSurfaces(m);
  if(faces.empty() && CTX::instance()->mesh.algo2d == ALGO_2D_QUADFLOW &&
     !m->getNumFaces())
    Msg::Error("Quadflow: the model has no surface to mesh (%lu curves, %lu "
               "points)",
               m->getNumEdges(), m->getNumVertices());

  const int method = (int)quadflowSettings().parity;
  const QuadflowParityReport p = quadflowMakeBoundariesEven(faces, method);
  run.parity = p;
  run.parity.method = method;
  run.repairs = 0;
  run.paritySeconds = TimeOfDay() - parityStart;
  static const char *names[] = {"off", "minimum cost", "seed's elimination",
                                "every curve even"};
  // the solver's optimality refers to its own costs: only the minimum-cost
  // method's are the deviation reported here
  std::string proof;
  if(method == QUADFLOW_PARITY_MIN_COST)
    proof =
      p.optimal ? ", optimal" : ", lower bound " + std::to_string(p.lowerBound);
  std::string bands;
  if(p.bands)
    bands = ", " + std::to_string(p.bands) +
            " thin bands given as many segments on both sides";
  Msg::Info("Quadflow: parity (%s): %d of %d surfaces odd, %d curves flipped "
            "(cost %.4g%s), %d odd after%s (%.3g s)",
            names[std::max(0, std::min(3, method))], p.oddBefore, p.surfaces,
            p.flipped, p.cost, proof.c_str(), p.oddAfter, bands.c_str(),
            run.paritySeconds);
  run.surfacesStart = TimeOfDay();
  // the first pass over the surfaces changes no curve (see
  // quadflowBetweenMesh2DPasses)
  MeshGFaceKeepCurves(true);
}

void quadflowMeshGFace(GFace *gf, bool print)
{
  Run &run = currentRun();
  if(run.buildingGuidingField) {
    // inside the background triangulation that the guiding field is computed
    // on. A surface that will most likely take a pattern needs no cross field:
    // it is left out (the cross field of such surfaces was about half of the
    // guiding field's time on the MAMBO models)
    if(quadflowSettings().patterns && quadflowLikelyPattern(gf)) {
      std::lock_guard<std::mutex> guard(run.lock);
      run.leftOutOfGuidingField.insert(gf->tag());
      gf->meshStatistics.status = GFace::DONE;
      return;
    }
    // Frontal-Delaunay triangles, as Gmsh meshes the other surfaces of the
    // background mesh. Only gf's own attributes change here: meshWith would
    // also switch the model's background field off and on when a guiding field
    // exists already (a second mesh in one process)
    meshSurfaceWith(gf, frontalTriangles, print);
    return;
  }

  // Packing of Parallelograms looks the guiding field up: from a clean start
  // on each surface, so that its mesh does not depend on what this thread
  // looked up before (the curves and surfaces it happened to mesh)
  Octree_ForgetPreviousElements();

  std::vector<Method> chain;
  bool guidingField = false;
  {
    // meshWith switches the model's background field off for a moment, on
    // another thread maybe: read under the same lock
    std::lock_guard<std::recursive_mutex> guard(gmshMeshers());
    guidingField = backgroundMeshAndGuidingFieldExists(gf->model());
  }
  if(guidingField && !quadflowLeftOutOfGuidingField(gf))
    chain.push_back(popBlossom);
  else
    Msg::Debug("Quadflow: surface %d: no guiding field, skipping Packing of "
               "Parallelograms",
               gf->tag());
  chain.insert(chain.end(), std::begin(chainTail), std::end(chainTail));

  const int boundary = quadflowBoundarySegments(gf);
  if(boundary % 2 && run.parity.method != QUADFLOW_PARITY_NONE &&
     run.repairs < kMaxParityRepairs) {
    // boundary recovery split a curve segment since the global pass: the
    // surface waits for the repair between Mesh2D's passes
    // (quadflowBetweenMesh2DPasses), which changes curves other surfaces read;
    // so on any number of threads
    Msg::Debug("Quadflow: surface %d has an odd boundary (%d segments): it "
               "waits for a parity repair",
               gf->tag(), boundary);
    {
      std::lock_guard<std::mutex> guard(run.lock);
      run.oddBoundaries[gf->tag()] = boundary;
    }
    gf->meshStatistics.status = GFace::PENDING;
    return;
  }
  if(quadflowBoundarySegments(gf) % 2)
    Msg::Warning(
      "Quadflow: surface %d has an odd number of boundary segments (%d): it "
      "cannot be meshed with quads only",
      gf->tag(), quadflowBoundarySegments(gf));

  // below this an element is degenerate: its SICN sign is rounding noise, and
  // the written mesh can read back inverted (a quad with two corners of
  // Jacobian 1e-16 did)
  const double kDegenerateSICN = 1e-6;
  // a mesh made all-quad by chords (quadflowFinish) is kept without trying the
  // next method only from this min SICN up
  const double kChordQuality = 0.5;
  const double minQuality =
    std::max(quadflowSettings().minQuality, kDegenerateSICN);
  // an odd boundary leaves one triangle at least
  const int triangleFloor = quadflowBoundarySegments(gf) % 2;
  const double start = TimeOfDay();
  const double budget = quadflowSettings().timeBudget;
  const double deadline = budget > 0. ? start + budget : 0.;
  quadflow::SurfaceMeshReport report;
  report.tag = gf->tag();
  report.attempts = 0;
  // the best valid mesh with triangles met so far, in case no method ends
  // all-quad (or a valid pattern mesh not good enough to be kept without trying
  // PoP)
  HeldMesh best;
  Finished finished;
  std::string patternName;
  QuadflowPatternAttempt pattern;
  if(quadflowSettings().patterns && !triangleFloor) {
    pattern = quadflowMeshWithPattern(gf);
    if(pattern.meshed) {
      report.attempts++;
      patternName = "pattern " + pattern.pattern;
      FaceQuality q = finish(gf, measure(gf), minQuality, finished, deadline);
      if(q.minSICN > minQuality && q.triangles == 0 &&
         q.minSICN >= quadflowSettings().patternQuality) {
        report.method = patternName;
        report.quads = q.quads;
        report.triangles = q.triangles;
        report.min_sicn = q.minSICN;
        report.sum_sicn = q.sumSICN;
        chain.clear();
      }
      else if(q.minSICN > minQuality) {
        Msg::Debug("Quadflow: surface %d: %s has min SICN %g, trying %s too",
                   gf->tag(), patternName.c_str(), q.minSICN, chain[0].name);
        best.take(gf, q, patternName.c_str());
      }
      else {
        Msg::Debug("Quadflow: surface %d: %s left an element of SICN %g",
                   gf->tag(), patternName.c_str(), q.minSICN);
        gf->deleteMesh();
      }
    }
    else {
      std::string sides;
      for(int n : pattern.sides) sides += " " + std::to_string(n);
      Msg::Debug("Quadflow: surface %d: no pattern (%s; %d corners, sides%s)",
                 gf->tag(), pattern.reason.c_str(), pattern.corners,
                 sides.c_str());
    }
  }
  for(std::size_t k = 0; k < chain.size(); k++) {
    const Method &method = chain[k];
    const bool last = (k + 1 == chain.size());
    report.attempts++;
    const int errors = MsgDemotedErrorCount();
    if(!last) MsgDemoteErrors(true);
    {
      // the Gmsh meshers are not thread-safe (PoP, Blossom, the switch of the
      // background field): one surface at a time, while the other threads run
      // quadflow's own stages (patterns, finish, smoothing) on theirs
      std::lock_guard<std::recursive_mutex> guard(gmshMeshers());
      RecombineChecksSurfaceOnly(true);
      meshWith(gf, method, print);
      RecombineChecksSurfaceOnly(false);
    }
    if(!last) MsgDemoteErrors(false);
    const bool reportedError = MsgDemotedErrorCount() > errors;
    // Gmsh's periodic mesher asks for every bounding curve to be split and the
    // surface meshed again when it fails: Mesh2D then doubles those curves up
    // to Mesh.MaxRetries times (a cone's apex face failed each time, 96 ->
    // 98304 segments). A failure of this method. The last method may have its
    // request granted twice per surface (the surface is then meshed again with
    // its curves split), so that a surface every method fails on still ends
    // meshed: a cone's lateral face was left empty without it.
    bool refineRequest = false;
    if(gf->meshStatistics.status == GFace::PENDING &&
       gf->meshStatistics.refineAllEdges) {
      int granted = 0;
      {
        std::lock_guard<std::mutex> guard(run.lock);
        granted = run.refineRequests[gf->tag()];
        if(last && granted < kMaxRefineRequests)
          run.refineRequests[gf->tag()]++;
      }
      if(last && granted < kMaxRefineRequests) {
        Msg::Warning(
          "Quadflow: surface %d: every method failed, its bounding curves are "
          "split and it is meshed again (%d of %d)",
          gf->tag(), granted + 1, kMaxRefineRequests);
        return;
      }
      gf->meshStatistics.refineAllEdges = false;
      gf->meshStatistics.status = GFace::FAILED;
      refineRequest = true;
    }
    // boundary recovery changed a curve: Mesh2D meshes this surface again later
    if(gf->meshStatistics.status == GFace::PENDING) return;

    FaceQuality q = measure(gf);
    std::string reason;
    if(refineRequest)
      reason = "failed (asked for its bounding curves to be refined)";
    else if(gf->meshStatistics.status != GFace::DONE)
      reason = "failed";
    else if(reportedError)
      reason = "reported an error";
    else if(q.quads + q.triangles == 0)
      reason = "produced no element";
    const int chordsBefore = finished.chords;
    if(reason.empty()) q = finish(gf, q, minQuality, finished, deadline);
    const bool chords = finished.chords > chordsBefore;
    if(reason.empty() && q.minSICN <= minQuality) {
      char text[128];
      snprintf(text, sizeof(text), "left an element of SICN %g (at most %g)",
               q.minSICN, minQuality);
      reason = text;
    }
    // the time budget is spent: no further method, if there is a mesh to keep
    // (this one, or one held); otherwise the chain goes on, never leaving the
    // surface empty
    const bool outOfTime = !last && deadline > 0. && TimeOfDay() > deadline &&
                           (reason.empty() || best.held);
    if(outOfTime) {
      warnTimeBudget(gf, std::string("after ") + method.name +
                           ": no further method tried");
      finished.outOfTime++;
    }
    const bool final = last || outOfTime;
    if(reason.empty() && q.triangles > triangleFloor && !final &&
       quadflowSettings().allQuad) {
      // valid, but not all-quad: kept aside while the next method tries
      if(!best.held || better(q, best.quality)) best.take(gf, q, method.name);
      Msg::Debug("Quadflow: surface %d: %s left %d triangles, trying %s",
                 gf->tag(), method.name, q.triangles, chain[k + 1].name);
      continue;
    }
    if(reason.empty() && chords && !final && q.minSICN < kChordQuality) {
      // all-quad only thanks to chords, and not good: the next method might
      // need none (what was tried before chords existed); the better is kept
      if(!best.held || better(q, best.quality)) best.take(gf, q, method.name);
      Msg::Debug("Quadflow: surface %d: %s needed chords (min SICN %g), "
                 "trying %s too",
                 gf->tag(), method.name, q.minSICN, chain[k + 1].name);
      continue;
    }

    // a held mesh wins over this one when it is better: a mesh with triangles
    // never beats an all-quad valid one, a pattern mesh can
    if(best.held && (final || reason.empty()) &&
       (!reason.empty() || better(best.quality, q))) {
      best.restore(gf);
      q = best.quality;
      if(q.minSICN <= minQuality)
        Msg::Warning(
          "Quadflow: surface %d: every method failed, keeping the mesh of %s, "
          "which has an element of SICN %g",
          gf->tag(), best.method.c_str(), q.minSICN);
      reason.clear();
      report.method = best.method;
    }
    else
      report.method = method.name;
    if(reason.empty() || final) {
      if(!reason.empty())
        Msg::Warning(
          "Quadflow: surface %d: every method failed, the last one (%s) "
          "%s",
          gf->tag(), method.name, reason.c_str());
      report.quads = q.quads;
      report.triangles = q.triangles;
      report.min_sicn = q.minSICN;
      report.sum_sicn = q.sumSICN;
      break;
    }
    Msg::Warning("Quadflow: surface %d: %s %s, falling back to %s", gf->tag(),
                 method.name, reason.c_str(), chain[k + 1].name);
    // a complete but invalid mesh is still better than none, should every later
    // method fail to mesh the surface at all (a cone's apex face did): held as
    // a last resort
    if(gf->meshStatistics.status == GFace::DONE && q.quads + q.triangles > 0 &&
       (!best.held || better(q, best.quality)))
      best.take(gf, q, method.name);
  }
  if(report.quads + report.triangles > 0) {
    FaceQuality kept;
    kept.quads = report.quads;
    kept.triangles = report.triangles;
    kept.minSICN = report.min_sicn;
    kept.sumSICN = report.sum_sicn;
    const FaceQuality q = polish(gf, kept, finished, deadline);
    report.min_sicn = q.minSICN;
    report.sum_sicn = q.sumSICN;
    // a nearly flat element the boundary explains: the user is told where
    if(report.min_sicn < 0.01) {
      const std::string note = tinyCurveNote(gf);
      if(!note.empty())
        Msg::Warning("Quadflow: surface %d: min SICN %g%s", gf->tag(),
                     report.min_sicn, note.c_str());
    }
  }
  report.seconds = TimeOfDay() - start;
  if(deadline > 0. && TimeOfDay() > deadline && !finished.outOfTime) {
    char took[32];
    snprintf(took, sizeof(took), "(%.3g s)", report.seconds);
    warnTimeBudget(gf, took);
  }
  Msg::Debug("Quadflow: surface %d: kept %s, %d quads, %d triangles, min SICN "
             "%g (%.3g s)",
             gf->tag(), report.method.c_str(), report.quads, report.triangles,
             report.min_sicn, report.seconds);

  std::lock_guard<std::mutex> guard(run.lock);
#if defined(_OPENMP)
  run.threads = std::max(run.threads, omp_get_num_threads());
#endif
  run.reports[report.tag] = report;
  run.finished.add(finished);
  if(pattern.candidate) {
    run.patternCandidates++;
    if(pattern.meshed)
      run.patternMeshes++;
    else
      run.patternMisses[pattern.reason]++;
    if(pattern.meshed && report.method == patternName) {
      run.patternKept++;
      run.patternMinSICN = std::min(run.patternMinSICN, report.min_sicn);
      run.patternSumSICN += report.sum_sicn;
      run.patternElements += report.quads + report.triangles;
      if(report.min_sicn < quadflowSettings().patternQuality)
        run.patternBelowTarget++;
    }
    else if(pattern.meshed)
      run.patternMisses["the pattern mesh was worse"]++;
  }
}

bool quadflowBetweenMesh2DPasses(GModel *m)
{
  if(!quadflowIsActive(m)) return false;
  MeshGFaceKeepCurves(false);
  Run &run = currentRun();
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

void quadflowAfterMesh2D(GModel *m)
{
  MeshGFaceKeepCurves(false);
  if(!quadflowIsActive(m)) return;
  Run &run = currentRun();
  const double surfacesSeconds = TimeOfDay() - run.surfacesStart;
  const double postStart = TimeOfDay();

  // Every quadflow surface measured on its final mesh (a surface may have been
  // meshed again since the dispatcher measured it), with the method that made
  // it; surfaces meshed without the dispatcher: transfinite, extruded, periodic
  // copies.
  std::vector<quadflow::SurfaceMeshReport> reports;
  for(GFace *gf : m->getFaces()) {
    if(!isQuadflowFace(gf)) continue;
    quadflow::SurfaceMeshReport r;
    r.tag = gf->tag();
    auto dispatched = run.reports.find(gf->tag());
    if(dispatched != run.reports.end()) r = dispatched->second;
    if(r.method.empty()) {
      if(gf->getMeshMaster() != gf)
        r.method = "copy of its periodic master";
      else if(gf->meshAttributes.method == MESH_TRANSFINITE)
        r.method = "transfinite";
      else if(gf->meshAttributes.extrude)
        r.method = "extruded";
      else
        r.method = "not meshed";
    }
    const FaceQuality q = measure(gf);
    r.quads = q.quads;
    r.triangles = q.triangles;
    r.min_sicn = q.minSICN;
    r.sum_sicn = q.sumSICN;
    if(q.quads + q.triangles > 0 && q.minSICN <= 0.)
      Msg::Warning(
        "Quadflow: surface %d has an invalid element in its final mesh "
        "(min SICN %g, %s)",
        gf->tag(), q.minSICN, r.method.c_str());
    reports.push_back(r);
  }

  const quadflow::MeshSummary s = quadflow::summarize_meshes(reports);
  for(const auto &r : reports)
    if(r.quads + r.triangles == 0)
      Msg::Warning("Quadflow: surface %d has no element", r.tag);
  const double postSeconds = TimeOfDay() - postStart;

  Msg::Info("Quadflow: %s", quadflow::describe_counts(s).c_str());
  Msg::Info("Quadflow: quad fraction %.4g, SICN min %.4g mean %.4g, %d parity "
            "flips, %d surfaces needed a fallback",
            s.quad_fraction(), s.min_sicn, s.mean_sicn, run.parity.flipped,
            s.fallbacks);
  const Finished &f = run.finished;
  if(f.surfaces)
    Msg::Info(
      "Quadflow: finish: %d triangle pairs turned into quads (of %d "
      "triangles), %d more joined by a chord (%d nodes added), "
      "%d flat boundary corners split, %d nodes of two quads removed; "
      "smoothing: "
      "%d patches (%d undone); polish: %d nodes moved; %d of %d surfaces kept "
      "as they were (%.3g s)",
      f.mergedPairs, f.trianglesBefore, f.chords, f.nodesAdded,
      f.cornersRepaired, f.nodesRemoved, f.patches, f.patchesRejected,
      f.polishedNodes, f.undone, f.surfaces, f.seconds);
  if(quadflowSettings().patterns) {
    std::string misses;
    for(const auto &[why, n] : run.patternMisses)
      misses +=
        (misses.empty() ? "; not: " : ", ") + std::to_string(n) + " " + why;
    Msg::Info(
      "Quadflow: patterns: %d of %d disk surfaces with at most 5 convex "
      "corners "
      "meshed by a pattern, SICN min %.4g mean %.4g, %d below %g (%d pattern "
      "meshes made, %d patterns in the catalogue)%s",
      run.patternKept, run.patternCandidates, run.patternMinSICN,
      run.patternElements ? run.patternSumSICN / run.patternElements : 0.,
      run.patternBelowTarget, quadflowSettings().patternQuality,
      run.patternMeshes, quadflowPatternCount(), misses.c_str());
  }
  Msg::Info(
    "Quadflow: time: guiding field %.3g s, parity %.3g s, surfaces %.3g s, "
    "post-pass %.3g s; surfaces on %d thread%s",
    run.guidingFieldSeconds, run.paritySeconds, surfacesSeconds, postSeconds,
    run.threads, run.threads == 1 ? "" : "s");
  run.guidingFieldSeconds = 0.;
}

void quadflowOptimizeMesh(GModel *m)
{
  const double start = TimeOfDay();
  int smoothed = 0, kept = 0, patches = 0, polished = 0;
  double minBefore = 1., minAfter = 1., sumBefore = 0., sumAfter = 0.;
  std::size_t elements = 0;
  for(GFace *gf : m->getFaces()) {
    if(gf->getNumMeshElements() == 0 || !gf->polygons.empty()) continue;
    const FaceQuality before = measure(gf);
    QuadflowFinishUndo undo;
    const QuadflowFinishReport r =
      quadflowFinishSurface(gf, false, true, quadflowSettings().polish, undo);
    FaceQuality after = before;
    if(r.error.empty()) {
      after = measure(gf);
      // never worse: the minimum may not decrease, nothing may become invalid
      if(after.minSICN < before.minSICN || after.minSICN <= 0. ||
         after.triangles != before.triangles) {
        quadflowUndoFinish(gf, undo); // exactly the mesh measured as before
        after = before;
        kept++;
      }
      else {
        quadflowKeepFinish(undo);
        smoothed++;
        patches += r.patches;
        polished += r.polishedNodes;
      }
    }
    else
      Msg::Warning("Quadflow: surface %d not smoothed (%s)", gf->tag(),
                   r.error.c_str());
    minBefore = std::min(minBefore, before.minSICN);
    minAfter = std::min(minAfter, after.minSICN);
    sumBefore += before.sumSICN;
    sumAfter += after.sumSICN;
    elements += gf->getNumMeshElements();
  }
  Msg::Info("Quadflow: Winslow smoothing: %d surfaces smoothed (%d patches, "
            "%d nodes polished), %d left as "
            "they were; SICN min %.4g -> %.4g, mean %.4g -> %.4g (%.3g s)",
            smoothed, patches, polished, kept, minBefore, minAfter,
            elements ? sumBefore / elements : 0.,
            elements ? sumAfter / elements : 0., TimeOfDay() - start);
}
