// quadflow - the global parity pass on Gmsh's 1D mesh
// SPDX-License-Identifier: GPL-2.0-or-later

#include "quadflowParity.h"
#include "quadflowOptions.h"
#include "quadflowParityInternal.h"
#include "quadflowPatterns.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>

#include "BackgroundMeshTools.h"
#include "ExtrudeParams.h"
#include "discreteEdge.h"
#include "GEdge.h"
#include "GFace.h"
#include "GVertex.h"
#include "SPoint3.h"
#include "GmshDefines.h"
#include "GmshMessage.h"
#include "GModel.h"
#include "MLine.h"
#include "Range.h"
#include "SVector3.h"
#include "MVertex.h"
#include "Octree.h"
#include "meshGEdge.h"
#include "meshGFace.h"
#include "quadflow/parity_groups.h"
#include "quadflow/parity_solver.h"

namespace qfparity {

  GEdge *masterOf(GEdge *ge)
  {
    GEdge *master = dynamic_cast<GEdge *>(ge->getMeshMaster());
    return master ? master : ge;
  }

  // A surface whose mesh is made from its curves' nodes as they are: an
  // extrusion finds its nodes by extruding the source curve's (a curve flipped
  // under it: "Could not find extruded node"), a transfinite grid needs the
  // counts it was given
  bool dependsOnItsCurves(GFace *gf)
  {
    return gf->meshAttributes.method == MESH_TRANSFINITE ||
           (gf->meshAttributes.extrude &&
            gf->meshAttributes.extrude->mesh.ExtrudeMesh);
  }

  // Curves quadflow may not re-mesh: the user fixed them, they come from
  // another mesher, another surface's mesh depends on them, or they have no
  // parametrization to put new nodes on
  bool isLocked(GEdge *ge)
  {
    if(ge->lines.empty() || ge->degenerate(0) || ge->isMeshDegenerated())
      return true;
    for(GFace *gf : ge->faces())
      if(dependsOnItsCurves(gf)) return true;
    if(ge->meshAttributes.method != MESH_UNSTRUCTURED)
      return true; // transfinite, none
    if(ge->meshAttributes.extrude &&
       ge->meshAttributes.extrude->mesh.ExtrudeMesh)
      return true;
    if(ge->geomType() == GEntity::BoundaryLayerCurve) return true;
    // a discrete curve can be meshed again once it has a parametrization
    // (ClassifySurfaces + CreateGeometry, as tutorials/t13.geo does)
    if(ge->geomType() == GEntity::DiscreteCurve) {
      auto *de = dynamic_cast<discreteEdge *>(ge);
      if(!de || !de->haveParametrization()) return true;
    }
    if(!ge->compound.empty() || ge->compoundCurve) return true;
    return false;
  }

  // The real-valued number of segments the size field asks for on a curve,
  // measured on its current mesh: the sum over segments of their length divided
  // by the target size there.
  double targetSegments(GEdge *ge)
  {
    // sizes looked up from a clean start, not from the element this thread
    // found last (the curves it meshed depend on the thread count)
    Octree_ForgetPreviousElements();
    double n = 0.;
    for(MLine *l : ge->lines) {
      MVertex *a = l->getVertex(0), *b = l->getVertex(1);
      double ta = 0., tb = 0.;
      bool ha = a->getParameter(0, ta), hb = b->getParameter(0, tb);
      const double t =
        (ha && hb) ? 0.5 * (ta + tb) : (ha ? ta : (hb ? tb : 0.));
      const SPoint3 m((a->x() + b->x()) / 2, (a->y() + b->y()) / 2,
                      (a->z() + b->z()) / 2);
      const double lc = BGM_MeshSize(ge, t, 0., m.x(), m.y(), m.z());
      if(lc > 0. && std::isfinite(lc)) n += a->distance(b) / lc;
    }
    const double current = (double)ge->lines.size();
    if(!(n > 0.) || !std::isfinite(n)) return current;
    // Gmsh's own floor on the segment count (Mesh.MinimumCurveNodes,
    // MinimumCircleNodes)
    return std::max(n, (double)ge->minimumMeshSegments());
  }

  // Re-meshes a curve with exactly segments segments, nodes placed by the size
  // field
  void remeshCurve(GEdge *ge, int segments)
  {
    const auto saved = ge->meshAttributes;
    ge->meshAttributes.method = MESH_TRANSFINITE;
    ge->meshAttributes.typeTransfinite = 4;
    ge->meshAttributes.nbPointsTransfinite = segments + 1;
    meshGEdge mesher;
    mesher(ge);
    ge->meshAttributes = saved;
  }

  // Splits the longest segment of a curve at its parametric middle, keeping
  // ge->lines and ge->mesh_vertices in order along the curve. Returns false if
  // it has no usable segment.
  bool splitLongestSegment(GEdge *ge)
  {
    int longest = -1;
    double length = -1.;
    for(std::size_t i = 0; i < ge->lines.size(); i++) {
      const double l =
        ge->lines[i]->getVertex(0)->distance(ge->lines[i]->getVertex(1));
      if(l > length) {
        length = l;
        longest = (int)i;
      }
    }
    if(longest < 0 || !(length > 0.)) return false;
    MLine *line = ge->lines[longest];
    MVertex *a = line->getVertex(0), *b = line->getVertex(1);
    double ta, tb;
    if(!reparamMeshVertexOnEdge(a, ge, ta) ||
       !reparamMeshVertexOnEdge(b, ge, tb))
      return false;
    const double t = 0.5 * (ta + tb);
    const GPoint p = ge->point(t);
    MEdgeVertex *v = new MEdgeVertex(p.x(), p.y(), p.z(), ge, t);
    // mesh_vertices holds the interior nodes in curve order: the new one goes
    // after a
    auto it = std::find(ge->mesh_vertices.begin(), ge->mesh_vertices.end(), a);
    if(it != ge->mesh_vertices.end())
      ge->mesh_vertices.insert(it + 1, v);
    else
      ge->mesh_vertices.insert(ge->mesh_vertices.begin(),
                               v); // a is the first end point
    ge->lines[longest] = new MLine(a, v);
    ge->lines.insert(ge->lines.begin() + longest + 1, new MLine(v, b));
    delete line;
    return true;
  }

} // namespace qfparity

using qfparity::isLocked;
using qfparity::masterOf;
using qfparity::remeshCurve;
using qfparity::splitLongestSegment;
using qfparity::targetSegments;

bool quadflowCurveLocked(GEdge *ge) { return isLocked(ge); }

std::set<GEdge *> quadflowPeriodicCurves(GModel *m)
{
  std::set<GEdge *> periodic;
  for(GEdge *ge : m->getEdges())
    if(masterOf(ge) != ge) {
      periodic.insert(ge);
      periodic.insert(masterOf(ge));
    }
  return periodic;
}

std::set<GFace *> quadflowPeriodicSurfaces(GModel *m)
{
  std::set<GFace *> periodic;
  for(GFace *gf : m->getFaces())
    if(gf->getMeshMaster() != gf) {
      periodic.insert(gf);
      periodic.insert(dynamic_cast<GFace *>(gf->getMeshMaster()));
    }
  return periodic;
}

int quadflowBoundarySegments(GFace *gf)
{
  int n = 0;
  for(GEdge *ge : gf->edges()) n += (int)ge->getNumMeshElements();
  return n;
}

namespace {

  // The parity problem of a set of surfaces as the core sees it (curves with
  // ids, grouped into variables), the Gmsh curves behind the ids, and the
  // prices of the variables' flips.
  struct GroupedParity {
    std::vector<GEdge *> curve; // by id
    quadflow::ParityCurves curves;
    quadflow::ParityGroups groups;
    std::vector<quadflow::FlipPrice> prices;
    quadflow::ParityProblem problem;
  };

  int curveId(GEdge *ge, GroupedParity &p, std::map<GEdge *, int> &id)
  {
    auto it = id.find(ge);
    if(it != id.end()) return it->second;
    const int i = (int)p.curve.size();
    id[ge] = i;
    p.curve.push_back(ge);
    return i;
  }

  // The curves of the faces (and their masters, and the curves of the ties)
  // with what the core needs of each: segments, master, tie, locked, held
  quadflow::ParityCurves parityCurves(const std::vector<GFace *> &faces,
                                      const std::map<GEdge *, GEdge *> &tie,
                                      const std::set<GEdge *> &bandFixed,
                                      GroupedParity &p)
  {
    std::map<GEdge *, int> id;
    quadflow::ParityCurves c;
    for(GFace *gf : faces) {
      c.surface_curves.emplace_back();
      for(GEdge *ge : gf->edges())
        c.surface_curves.back().push_back(curveId(ge, p, id));
    }
    for(std::size_t i = 0; i < p.curve.size(); i++)
      curveId(masterOf(p.curve[i]), p, id);
    for(const auto &t : tie) {
      curveId(t.first, p, id);
      curveId(t.second, p, id);
    }
    for(GEdge *ge : p.curve) {
      const bool copy = masterOf(ge) != ge;
      c.segments.push_back((int)ge->lines.size());
      c.master.push_back(copy ? id[masterOf(ge)] : -1);
      auto t = tie.find(ge);
      c.follows.push_back(t != tie.end() ? id[t->second] : -1);
      // a copy is made anew from its master's mesh unless the user fixed it
      c.locked.push_back(copy ? ge->meshAttributes.method != MESH_UNSTRUCTURED :
                                isLocked(ge));
      c.held.push_back(bandFixed.count(ge) > 0);
    }
    return c;
  }

  quadflow::FlipPricing pricingOf(int method, bool splitOnly)
  {
    if(splitOnly) return quadflow::FlipPricing::split_only;
    return method == QUADFLOW_PARITY_SEED ? quadflow::FlipPricing::seed :
                                            quadflow::FlipPricing::deviation;
  }

  // Groups the curves and prices each group's flip from the size field (the
  // target is looked up only for the groups that may flip)
  void priceGroups(GroupedParity &p, bool withTies, int method, bool splitOnly)
  {
    p.groups = quadflow::group_parity_curves(p.curves, withTies);
    p.prices.clear();
    const quadflow::FlipPricing pricing = pricingOf(method, splitOnly);
    for(std::size_t v = 0; v < p.groups.root.size(); v++) {
      GEdge *ge = p.curve[p.groups.root[v]];
      const int n = (int)ge->lines.size();
      if(!quadflow::flip_needs_target(p.groups, (int)v, pricing)) {
        p.prices.push_back(
          quadflow::price_flip(p.groups, (int)v, n, 1., 1, pricing));
        continue;
      }
      int meshed = 0;
      if(splitOnly)
        for(GFace *f : ge->faces())
          meshed += f->meshStatistics.status == GFace::DONE;
      p.prices.push_back(
        quadflow::price_flip(p.groups, (int)v, n, targetSegments(ge),
                             ge->minimumMeshSegments(), pricing, meshed));
    }
    p.problem = quadflow::grouped_problem(p.groups, p.curves, p.prices);
  }

  // The flips of the method; report's counts set
  std::vector<int> solveGrouped(GroupedParity &p, int method, bool splitOnly,
                                bool softConstraints,
                                QuadflowParityReport &report)
  {
    if(method == QUADFLOW_PARITY_NONE) {
      report.oddBefore = (int)quadflow::odd_surfaces(p.problem, {}).size();
      return {};
    }
    if(method == QUADFLOW_PARITY_ALL_EVEN) {
      std::vector<int> flipped;
      for(std::size_t j = 0; j < p.problem.segments.size(); j++)
        if(p.problem.segments[j] % 2 && std::isfinite(p.problem.flip_cost[j]))
          flipped.push_back((int)j);
      report.oddBefore = (int)quadflow::odd_surfaces(p.problem, {}).size();
      return flipped;
    }
    // the whole pass gets one surface's budget (Mesh.QuadflowTimeBudget):
    // past it, the flips found so far, not proven optimal
    quadflow::ParityOptions options;
    options.time_budget = quadflowSettings().timeBudget;
    quadflow::ParitySolution s =
      (method == QUADFLOW_PARITY_SEED && !splitOnly) ?
        quadflow::solve_parity_by_elimination(p.problem) :
        quadflow::solve_parity(p.problem, options);
    // the ties and the bands' equal sides dropped when they leave no solution
    if(s.status != quadflow::ParityStatus::Solved && softConstraints) {
      priceGroups(p, false, method, splitOnly);
      s = quadflow::solve_parity(p.problem, options);
    }
    report.oddBefore = s.odd_before;
    report.optimal = s.optimal;
    report.leftOddByRule = s.left_odd_by_rule;
    report.lowerBound = s.lower_bound;
    return s.flipped;
  }

  // The surfaces along a curve lose their mesh: Mesh2D meshes them again
  // (deMeshGFace sets them back to PENDING)
  void unmeshSurfacesAlong(GEdge *ge, QuadflowParityReport &report)
  {
    for(GFace *gf : ge->faces()) {
      if(gf->meshStatistics.status == GFace::DONE) report.remeshed++;
      deMeshGFace dem;
      dem(gf);
    }
  }

  // The curves of ids, in the order the adapter has always re-meshed them: by
  // address. Gmsh numbers the nodes as the curves are meshed, and its surface
  // meshers depend on the numbers' values: another order changed a surface of
  // tough_second_order. (Addresses are the same from run to run: the parity
  // pass runs on one thread.)
  std::vector<GEdge *> inMeshingOrder(const GroupedParity &p,
                                      const std::vector<int> &ids)
  {
    std::vector<GEdge *> curves;
    for(int c : ids) curves.push_back(p.curve[c]);
    std::sort(curves.begin(), curves.end(), std::less<GEdge *>());
    return curves;
  }

  // Re-meshes (or splits) the curves of a flipped variable
  void applyFlip(const GroupedParity &p, int v, bool splitOnly,
                 QuadflowParityReport &report)
  {
    GEdge *ge = p.curve[p.groups.root[v]];
    const int segments = p.prices[v].segments;
    const std::vector<GEdge *> copies = inMeshingOrder(p, p.groups.copies[v]);
    for(GEdge *c : copies) unmeshSurfacesAlong(c, report);
    unmeshSurfacesAlong(ge, report);
    report.cost += p.prices[v].deviation;
    if(splitOnly) {
      splitLongestSegment(ge);
      return;
    }
    remeshCurve(ge, segments);
    for(GEdge *t : inMeshingOrder(p, p.groups.tied[v])) {
      unmeshSurfacesAlong(t, report);
      remeshCurve(t, segments);
    }
    // the copies last: some copy a tied curve
    for(GEdge *c : copies) {
      meshGEdge mesher;
      mesher(c);
    }
    if((int)ge->lines.size() != segments)
      Msg::Warning("Quadflow: parity: curve %d has %d segments instead of %d",
                   ge->tag(), (int)ge->lines.size(), segments);
  }

  // The two circles of a tube (a face whose loop is A, S, B, S^-1, S a seam:
  // the lateral face of a cylinder) with as many segments are tied: they flip
  // together, so that the tube keeps its structured grid
  // (quadflowPatternsPeriodic.cpp)
  void tieTubeCircles(const std::vector<GFace *> &faces,
                      std::map<GEdge *, GEdge *> &tie)
  {
    auto rootOf = [&](GEdge *ge) {
      for(auto it = tie.find(ge); it != tie.end(); it = tie.find(ge))
        ge = it->second;
      return ge;
    };
    for(GFace *gf : faces) {
      GEdge *a, *b;
      if(!quadflowTubeCircles(gf, a, b)) continue;
      if(a->degenerate(0) || b->degenerate(0) || masterOf(a) != a ||
         masterOf(b) != b)
        continue;
      if(a->lines.size() != b->lines.size() || isLocked(a) || isLocked(b))
        continue;
      GEdge *ra = rootOf(a), *rb = rootOf(b);
      if(ra != rb) tie[rb] = ra;
    }
  }

} // namespace

QuadflowParityReport
quadflowMakeBoundariesEven(const std::vector<GFace *> &faces, int method,
                           bool splitOnly)
{
  QuadflowParityReport report;
  report.surfaces = (int)faces.size();
  // Thin bands (a narrow annulus, a short tube) first get as many segments on
  // both sides, one layer of quads across instead of transitions where a
  // side's nodes drift from the other's; those sides then flip together (tied)
  // or not at all (held). Tube circles are tied too. Both are dropped if that
  // leaves no solution.
  std::map<GEdge *, GEdge *> tie; // a curve -> the curve it follows
  std::set<GEdge *> bandFixed;
  if(!splitOnly && method == QUADFLOW_PARITY_MIN_COST) {
    bandFixed = quadflowEqualizeThinBands(faces, report.bands, tie);
    tieTubeCircles(faces, tie);
  }
  GroupedParity p;
  std::vector<int> flipped;
  try {
    p.curves = parityCurves(faces, tie, bandFixed, p);
    priceGroups(p, true, method, splitOnly);
    flipped = solveGrouped(p, method, splitOnly,
                           !tie.empty() || !bandFixed.empty(), report);
  } catch(const std::exception &e) {
    Msg::Error("Quadflow: parity: %s", e.what());
    return report;
  }
  for(int v : flipped) applyFlip(p, v, splitOnly, report);
  report.flipped = (int)flipped.size();
  for(GFace *gf : faces)
    if(quadflowBoundarySegments(gf) % 2) report.oddAfter++;
  return report;
}
