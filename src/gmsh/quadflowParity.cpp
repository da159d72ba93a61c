// quadflow - the global parity pass on Gmsh's 1D mesh
// SPDX-License-Identifier: GPL-2.0-or-later

#include "quadflowParity.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

#include "BackgroundMeshTools.h"
#include "ExtrudeParams.h"
#include "GEdge.h"
#include "GFace.h"
#include "GmshDefines.h"
#include "GmshMessage.h"
#include "GModel.h"
#include "MLine.h"
#include "MVertex.h"
#include "Octree.h"
#include "meshGEdge.h"
#include "meshGFace.h"
#include "quadflow/parity_solver.h"

namespace {

  GEdge *masterOf(GEdge *ge)
  {
    GEdge *master = dynamic_cast<GEdge *>(ge->getMeshMaster());
    return master ? master : ge;
  }

  // Curves quadflow may not re-mesh: the user fixed them, they come from
  // another mesher, or they have no parametrization to put new nodes on
  bool isLocked(GEdge *ge)
  {
    if(ge->lines.empty() || ge->degenerate(0) || ge->isMeshDegenerated())
      return true;
    if(ge->meshAttributes.method != MESH_UNSTRUCTURED)
      return true; // transfinite, none
    if(ge->meshAttributes.extrude &&
       ge->meshAttributes.extrude->mesh.ExtrudeMesh)
      return true;
    if(ge->geomType() == GEntity::BoundaryLayerCurve ||
       ge->geomType() == GEntity::DiscreteCurve)
      return true;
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

  // Cost of changing n segments by one, for a target of nstar: the added
  // relative deviation from the target of the better of n + 1 and n - 1 (never
  // below 1 segment, nor below Gmsh's minimum for the curve). Returns the new
  // count in better.
  double flipCost(int n, double nstar, int minimum, int &better)
  {
    auto dev = [&](int k) { return std::abs(k - nstar) / nstar; };
    better = n + 1;
    double added = dev(n + 1) - dev(n);
    if(n - 1 >= std::max(1, minimum) && dev(n - 1) - dev(n) < added) {
      better = n - 1;
      added = dev(n - 1) - dev(n);
    }
    return std::max(added, 1e-6);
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

} // namespace

bool quadflowCurveLocked(GEdge *ge) { return isLocked(ge); }

int quadflowBoundarySegments(GFace *gf)
{
  int n = 0;
  for(GEdge *ge : gf->edges()) n += (int)ge->getNumMeshElements();
  return n;
}

QuadflowParityReport
quadflowMakeBoundariesEven(const std::vector<GFace *> &faces, int method,
                           bool splitOnly)
{
  QuadflowParityReport report;
  report.surfaces = (int)faces.size();

  // The two circles of a tube (a face whose loop is A, S, B, S^-1, S a seam:
  // the lateral face of a cylinder) with as many segments are one variable,
  // flipped together, so that the tube keeps its structured grid
  // (quadflowPatterns.cpp). Dropped if that leaves no solution.
  std::map<GEdge *, GEdge *> tie; // a curve -> the curve it follows
  auto rootOf = [&](GEdge *ge) {
    for(auto it = tie.find(ge); it != tie.end(); it = tie.find(ge))
      ge = it->second;
    return ge;
  };
  if(!splitOnly && method == QUADFLOW_PARITY_MIN_COST)
    for(GFace *gf : faces) {
      if(gf->edgeLoops.size() != 1) continue;
      std::vector<GEdge *> l;
      for(const GEdgeSigned &es : gf->edgeLoops[0]) l.push_back(es.getEdge());
      if(l.size() != 4) continue;
      for(int r = 0; r < 2; r++) {
        GEdge *a = l[r], *seam = l[r + 1], *b = l[r + 2];
        if(seam != l[(r + 3) % 4] || a == b || a == seam || b == seam) continue;
        if(a->degenerate(0) || b->degenerate(0) || masterOf(a) != a ||
           masterOf(b) != b)
          continue;
        if(a->lines.size() != b->lines.size() || isLocked(a) || isLocked(b))
          continue;
        GEdge *ra = rootOf(a), *rb = rootOf(b);
        if(ra != rb) tie[rb] = ra;
      }
    }

  // one variable per curve, a periodic master standing for its copies (and a
  // tube's first circle for its second)
  std::map<GEdge *, int> column;
  std::vector<GEdge *> curves;
  quadflow::ParityProblem problem;
  // copies of each master in the model (slaves have the master's segment
  // count), and the curves tied to it
  std::map<GEdge *, std::vector<GEdge *>> copies, tied;
  std::vector<int> better;
  std::vector<double> deviation;
  auto build = [&]() {
    column.clear();
    curves.clear();
    copies.clear();
    tied.clear();
    problem = quadflow::ParityProblem();
    problem.surface_curves.resize(faces.size());
    for(std::size_t i = 0; i < faces.size(); i++) {
      for(GEdge *ge : faces[i]->edges()) {
        GEdge *master = rootOf(masterOf(ge));
        auto it = column.find(master);
        if(it == column.end()) {
          it = column.insert({master, (int)curves.size()}).first;
          curves.push_back(master);
        }
        problem.surface_curves[i].push_back(it->second);
      }
    }
    for(GFace *gf : faces)
      for(GEdge *ge : gf->edges()) {
        if(masterOf(ge) != ge) copies[masterOf(ge)].push_back(ge);
        if(rootOf(ge) != ge) tied[rootOf(ge)].push_back(ge);
      }
    for(auto *m : {&copies, &tied})
      for(auto &c : *m) {
        std::set<GEdge *> unique(c.second.begin(), c.second.end());
        c.second.assign(unique.begin(), unique.end());
      }

    // the solver's cost of each curve, and the added relative deviation from
    // the size field's target that its flip causes (the same measure for every
    // method, for the report)
    better.assign(curves.size(), 0);
    deviation.assign(curves.size(), 0.);
    for(std::size_t j = 0; j < curves.size(); j++) {
      GEdge *ge = curves[j];
      const int n = (int)ge->lines.size();
      problem.segments.push_back(n);
      bool locked = isLocked(ge);
      for(GEdge *s : copies[ge])
        locked |= (s->meshAttributes.method != MESH_UNSTRUCTURED);
      double cost = quadflow::kLocked;
      better[j] = n;
      if(splitOnly) {
        // one more segment, by a split that keeps every node (those of boundary
        // recovery too); a curve along a surface meshed already costs that
        // surface's new mesh
        if(!locked && copies[ge].empty() && tied[ge].empty()) {
          const double nstar = targetSegments(ge);
          better[j] = n + 1;
          cost = std::max(std::abs(n + 1 - nstar) - std::abs(n - nstar), 1e-6) /
                 nstar;
          deviation[j] = cost;
          for(GFace *f : ge->faces())
            if(f->meshStatistics.status == GFace::DONE) cost += 1.;
        }
      }
      else if(!locked) {
        const double nstar = targetSegments(ge);
        cost = flipCost(n, nstar, ge->minimumMeshSegments(), better[j]) *
               (1 + copies[ge].size() + tied[ge].size());
        deviation[j] = cost;
        if(method == QUADFLOW_PARITY_SEED) cost = 1. / n; // the seed's weight
      }
      problem.flip_cost.push_back(cost);
    }
  };
  build();

  std::vector<int> flipped;
  try {
    if(method == QUADFLOW_PARITY_NONE) {
      report.oddBefore = (int)quadflow::odd_surfaces(problem, {}).size();
    }
    else if(method == QUADFLOW_PARITY_ALL_EVEN) {
      for(std::size_t j = 0; j < curves.size(); j++)
        if(problem.segments[j] % 2 && std::isfinite(problem.flip_cost[j]))
          flipped.push_back((int)j);
      report.oddBefore = (int)quadflow::odd_surfaces(problem, {}).size();
    }
    else {
      quadflow::ParitySolution s =
        (method == QUADFLOW_PARITY_SEED && !splitOnly) ?
          quadflow::solve_parity_by_elimination(problem) :
          quadflow::solve_parity(problem);
      if(s.status != quadflow::ParityStatus::Solved && !tie.empty()) {
        tie.clear();
        build();
        s = quadflow::solve_parity(problem);
      }
      flipped = s.flipped;
      report.oddBefore = s.odd_before;
      report.optimal = s.optimal;
      report.lowerBound = s.lower_bound;
    }
  } catch(const std::exception &e) {
    Msg::Error("Quadflow: parity: %s", e.what());
    return report;
  }

  // re-mesh (or split) the flipped curves; the surfaces along them are meshed
  // again by Mesh2D (deMeshGFace sets them back to PENDING)
  for(int j : flipped) {
    GEdge *ge = curves[j];
    std::vector<GEdge *> all = copies[ge];
    all.push_back(ge);
    for(GEdge *c : all)
      for(GFace *gf : c->faces()) {
        if(gf->meshStatistics.status == GFace::DONE) report.remeshed++;
        deMeshGFace dem;
        dem(gf);
      }
    report.cost += deviation[j];
    if(splitOnly) {
      splitLongestSegment(ge);
      continue;
    }
    remeshCurve(ge, better[j]);
    for(GEdge *s : copies[ge]) {
      meshGEdge mesher;
      mesher(s);
    }
    for(GEdge *t : tied[ge]) {
      for(GFace *gf : t->faces()) {
        if(gf->meshStatistics.status == GFace::DONE) report.remeshed++;
        deMeshGFace dem;
        dem(gf);
      }
      remeshCurve(t, better[j]);
    }
    if((int)ge->lines.size() != better[j])
      Msg::Warning("Quadflow: parity: curve %d has %d segments instead of %d",
                   ge->tag(), (int)ge->lines.size(), better[j]);
  }
  report.flipped = (int)flipped.size();
  for(GFace *gf : faces)
    if(quadflowBoundarySegments(gf) % 2) report.oddAfter++;
  return report;
}
