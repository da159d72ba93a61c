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

  // The parameter of a curve's point nearest to p, within the curve's range:
  // the nearest of evenly spaced samples, refined by ternary search on the
  // distance. Gmsh's own projection (parFromPoint) warned that it did not
  // converge on built-in circle arcs.
  double nearestParameter(GEdge *ge, const SPoint3 &p, int samples)
  {
    const Range<double> r = ge->parBounds(0);
    auto distance = [&](double t) {
      const GPoint q = ge->point(t);
      return SPoint3(q.x(), q.y(), q.z()).distance(p);
    };
    double best = r.low(), d = distance(best);
    const double step = (r.high() - r.low()) / samples;
    for(int k = 1; k <= samples; k++) {
      const double t = r.low() + k * step, e = distance(t);
      if(e < d) {
        d = e;
        best = t;
      }
    }
    double a = std::max(r.low(), best - step),
           b = std::min(r.high(), best + step);
    for(int it = 0; it < 60; it++) {
      const double m1 = a + (b - a) / 3., m2 = b - (b - a) / 3.;
      if(distance(m1) < distance(m2))
        b = m2;
      else
        a = m1;
    }
    return 0.5 * (a + b);
  }

  // Meshes a curve again with its interior nodes at the parameters ts, which
  // ascend strictly inside its range
  void meshCurveThrough(GEdge *ge, const std::vector<double> &ts)
  {
    MVertex *first = ge->getBeginVertex()->mesh_vertices[0];
    MVertex *last = ge->getEndVertex()->mesh_vertices[0];
    ge->deleteMesh();
    MVertex *previous = first;
    for(double t : ts) {
      const GPoint p = ge->point(t);
      MEdgeVertex *v = new MEdgeVertex(p.x(), p.y(), p.z(), ge, t);
      ge->mesh_vertices.push_back(v);
      ge->lines.push_back(new MLine(previous, v));
      previous = v;
    }
    ge->lines.push_back(new MLine(previous, last));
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

  // A tube's two circles: the surface's one loop is A, S, B, S^-1 with S a
  // seam (the lateral face of a cylinder). False for any other surface.
  bool tubeCircles(GFace *gf, GEdge *&a, GEdge *&b)
  {
    if(gf->edgeLoops.size() != 1) return false;
    std::vector<GEdge *> l;
    for(const GEdgeSigned &es : gf->edgeLoops[0]) l.push_back(es.getEdge());
    if(l.size() != 4) return false;
    for(int r = 0; r < 2; r++) {
      GEdge *seam = l[r + 1];
      if(seam != l[(r + 3) % 4] || l[r] == l[r + 2] || l[r] == seam ||
         l[r + 2] == seam)
        continue;
      a = l[r];
      b = l[r + 2];
      return true;
    }
    return false;
  }

  // The curves of one boundary loop of a surface, in order, with their signs.
  std::vector<GEdgeSigned> loopCurves(const GEdgeLoop &loop)
  {
    return std::vector<GEdgeSigned>(loop.begin(), loop.end());
  }

  // Whether a loop turns by less than kBandCornerDegrees where its curves meet:
  // the loop of a circle cut in arcs, not that of a polygon
  bool loopIsSmooth(const std::vector<GEdgeSigned> &loop)
  {
    const double kBandCornerDegrees = 30.;
    for(std::size_t i = 0; i < loop.size(); i++) {
      const GEdgeSigned &a = loop[i], &b = loop[(i + 1) % loop.size()];
      const Range<double> ra = a.getEdge()->parBounds(0),
                          rb = b.getEdge()->parBounds(0);
      SVector3 ta =
        a.getEdge()->firstDer(a.getSign() > 0 ? ra.high() : ra.low());
      SVector3 tb =
        b.getEdge()->firstDer(b.getSign() > 0 ? rb.low() : rb.high());
      if(a.getSign() < 0) ta *= -1.;
      if(b.getSign() < 0) tb *= -1.;
      if(!(ta.norm() > 0.) || !(tb.norm() > 0.)) return false;
      const double c = dot(ta, tb) / (ta.norm() * tb.norm());
      if(c < std::cos(kBandCornerDegrees * M_PI / 180.)) return false;
    }
    return true;
  }

  // The nodes of a set of curves' meshes, and their total length
  std::vector<MVertex *> meshNodes(const std::vector<GEdge *> &curves,
                                   double &length)
  {
    std::vector<MVertex *> nodes;
    length = 0.;
    for(GEdge *ge : curves)
      for(MLine *l : ge->lines) {
        nodes.push_back(l->getVertex(0));
        length += l->getVertex(0)->distance(l->getVertex(1));
      }
    return nodes;
  }

  // The nodes of a loop's mesh in the loop's order, each once
  std::vector<MVertex *> loopNodes(const std::vector<GEdgeSigned> &loop)
  {
    std::vector<MVertex *> nodes;
    for(const GEdgeSigned &es : loop) {
      GEdge *ge = es.getEdge();
      std::vector<MVertex *> c;
      for(MLine *l : ge->lines) c.push_back(l->getVertex(0));
      if(!ge->lines.empty()) c.push_back(ge->lines.back()->getVertex(1));
      if(es.getSign() < 0) std::reverse(c.begin(), c.end());
      if(!c.empty()) c.pop_back(); // the next curve's first node
      nodes.insert(nodes.end(), c.begin(), c.end());
    }
    return nodes;
  }

  // Mean distance from the nodes of a to the nearest node of b
  double meanGap(const std::vector<MVertex *> &a,
                 const std::vector<MVertex *> &b)
  {
    double sum = 0.;
    for(MVertex *u : a) {
      double d = 1e300;
      for(MVertex *v : b) d = std::min(d, u->distance(v));
      sum += d;
    }
    return a.empty() ? 0. : sum / (double)a.size();
  }

} // namespace

std::set<GEdge *> quadflowEqualizeThinBands(const std::vector<GFace *> &faces,
                                            int &bands,
                                            std::map<GEdge *, GEdge *> &tie)
{
  std::set<GEdge *> fixed, taken;
  bands = 0;
  // curves that are periodic copies, or have copies: left alone
  std::set<GEdge *> periodic;
  if(!faces.empty())
    for(auto it = faces[0]->model()->firstEdge();
        it != faces[0]->model()->lastEdge(); ++it)
      if(masterOf(*it) != *it) {
        periodic.insert(*it);
        periodic.insert(masterOf(*it));
      }
  for(GFace *gf : faces) {
    // the band's two sides: the loops of a face with one hole, or a tube's two
    // circles (the loop A, S, B, S^-1 with a seam S)
    std::vector<GEdge *> side[2];
    std::vector<GEdgeSigned> loops[2]; // an annulus's loops, in order
    if(gf->edgeLoops.size() == 2) {
      bool ok = true;
      for(int l = 0; l < 2 && ok; l++) {
        loops[l] = loopCurves(gf->edgeLoops[l]);
        ok = !loops[l].empty() && loopIsSmooth(loops[l]);
        for(const GEdgeSigned &es : loops[l]) side[l].push_back(es.getEdge());
      }
      if(!ok) continue;
    }
    else {
      GEdge *a, *b;
      if(!tubeCircles(gf, a, b)) continue;
      side[0] = {a};
      side[1] = {b};
    }

    // each curve in one band at most, once
    bool usable = true;
    std::set<GEdge *> mine;
    for(int l = 0; l < 2; l++)
      for(GEdge *ge : side[l])
        usable &= !isLocked(ge) && !periodic.count(ge) && !taken.count(ge) &&
                  mine.insert(ge).second;
    if(!usable) continue;
    // thin: the two sides' counts within 20% of each other, and one layer of
    // quads across (the ring pattern's count of segments across rounds to 1)
    double length[2];
    const std::vector<MVertex *> nodes[2] = {meshNodes(side[0], length[0]),
                                             meshNodes(side[1], length[1])};
    const int n[2] = {(int)nodes[0].size(), (int)nodes[1].size()};
    if(!n[0] || !n[1]) continue;
    if(std::abs(n[0] - n[1]) > std::max(2., 0.2 * 0.5 * (n[0] + n[1])))
      continue;
    const double h = (length[0] + length[1]) / (n[0] + n[1]);
    const double width =
      std::max(meanGap(nodes[0], nodes[1]), meanGap(nodes[1], nodes[0]));
    if(!(width < 1.5 * h)) continue;

    // both sides get the count between theirs that deviates least from what
    // the size field asks for
    double target[2] = {0., 0.};
    for(int l = 0; l < 2; l++)
      for(GEdge *ge : side[l]) target[l] += targetSegments(ge);
    auto deviation = [&](int N) {
      return std::abs(N - target[0]) / target[0] +
             std::abs(N - target[1]) / target[1];
    };
    int N = (n[0] + n[1]) / 2;
    if((n[0] + n[1]) % 2 && deviation(N + 1) < deviation(N)) N++;

    // each side's change spread over its longest curves, one segment each in
    // turn
    bool feasible = true;
    std::vector<std::pair<GEdge *, int>> counts[2];
    for(int l = 0; l < 2 && feasible; l++) {
      std::vector<GEdge *> order = side[l];
      std::stable_sort(order.begin(), order.end(), [](GEdge *a, GEdge *b) {
        return a->length() > b->length();
      });
      std::vector<int> c;
      for(GEdge *ge : order) c.push_back((int)ge->lines.size());
      int delta = N - n[l];
      for(int pass = 0; delta && pass < 2 * N + 2; pass++)
        for(std::size_t i = 0; i < order.size() && delta; i++) {
          const int step = delta > 0 ? 1 : -1;
          if(c[i] + step < std::max(1, order[i]->minimumMeshSegments()))
            continue;
          c[i] += step;
          delta -= step;
        }
      feasible = (delta == 0);
      for(std::size_t i = 0; i < order.size(); i++)
        counts[l].push_back({order[i], c[i]});
    }
    if(!feasible) continue;
    auto apply = [&](const std::vector<std::pair<GEdge *, int>> &cs) {
      for(auto &gc : cs) {
        if((int)gc.first->lines.size() != gc.second) {
          for(GFace *f : gc.first->faces()) {
            deMeshGFace dem;
            dem(f);
          }
          remeshCurve(gc.first, gc.second);
        }
        taken.insert(gc.first);
      }
    };
    apply(counts[0]);
    // an annulus's second side then gets, on each of its curves, as many
    // segments as the first side has between the nodes nearest to that curve's
    // ends (facing arcs of 11 and 12 segments had drifted a whole segment
    // apart, folding the quads between them), and its nodes where the first
    // side's nodes project onto it: a phase between the two sides' nodes, or
    // arcs cut at other angles, shear the quads across the band
    std::vector<int> at;
    std::vector<MVertex *> ref;
    int dir = 1;
    if(!loops[0].empty()) {
      ref = loopNodes(loops[0]);
      const int M = (int)ref.size(), K = (int)loops[1].size();
      auto nearest = [&](const SPoint3 &p) {
        int best = 0;
        for(int i = 1; i < M; i++)
          if(ref[i]->point().distance(p) < ref[best]->point().distance(p))
            best = i;
        return best;
      };
      for(const GEdgeSigned &es : loops[1])
        at.push_back(nearest(es.getBeginVertex()->xyz()));
      // the loops may run either way round: the way the middle node of the
      // second side's first curve says
      const std::vector<MVertex *> own = loopNodes(loops[1]);
      const int middle =
        std::min((int)own.size() - 1, (int)side[1][0]->lines.size() / 2);
      const int ahead = ((nearest(own[middle]->point()) - at[0]) % M + M) % M;
      dir = ahead <= M / 2 ? 1 : -1;
      if(K > 1) {
        std::vector<std::pair<GEdge *, int>> facing;
        int total = 0;
        for(int i = 0; i < K; i++) {
          GEdge *ge = loops[1][i].getEdge();
          const int m = (((at[(i + 1) % K] - at[i]) * dir) % M + M) % M;
          if(m < std::max(1, ge->minimumMeshSegments())) break;
          facing.push_back({ge, m});
          total += m;
        }
        if((int)facing.size() == K && total == M) counts[1] = facing;
      }
    }
    apply(counts[1]);
    if(!at.empty()) {
      const int M = (int)ref.size(), K = (int)loops[1].size();
      for(int i = 0; i < K; i++) {
        GEdge *ge = loops[1][i].getEdge();
        const int m = (int)ge->lines.size();
        const Range<double> r = ge->parBounds(0);
        const double margin = 1e-9 * (r.high() - r.low());
        std::vector<double> ts;
        for(int j = 1; j < m; j++) {
          const MVertex *v = ref[((at[i] + dir * j) % M + M) % M];
          ts.push_back(nearestParameter(ge, v->point(), 32 * m));
        }
        // in the curve's own direction, strictly inside its range: else the
        // size field's nodes stay
        if(loops[1][i].getSign() < 0) std::reverse(ts.begin(), ts.end());
        bool ok = true;
        for(std::size_t j = 0; j < ts.size(); j++)
          ok &= ts[j] > r.low() + margin && ts[j] < r.high() - margin &&
                (j == 0 || ts[j] > ts[j - 1] + margin);
        if(ok && (int)ts.size() == m - 1) meshCurveThrough(ge, ts);
      }
    }
    // two single curves: tied, so that the parity pass may flip both; the
    // curves of other sides are fixed as they are
    if(side[0].size() == 1 && side[1].size() == 1)
      tie[side[1][0]] = side[0][0];
    else
      for(int l = 0; l < 2; l++)
        for(auto &gc : counts[l]) fixed.insert(gc.first);
    bands++;
    Msg::Debug("Quadflow: surface %d: a thin band (width %g, segments %g): "
               "%d and %d segments made %d and %d",
               gf->tag(), width, h, n[0], n[1], N, N);
  }
  return fixed;
}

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
  // Thin bands (a narrow annulus, a short tube) first get as many segments on
  // both sides, one layer of quads across instead of transitions where a
  // side's nodes drift from the other's; those sides then flip together (tied)
  // or not at all (bandFixed)
  std::set<GEdge *> bandFixed;
  if(!splitOnly && method == QUADFLOW_PARITY_MIN_COST) {
    bandFixed = quadflowEqualizeThinBands(faces, report.bands, tie);
    for(GFace *gf : faces) {
      GEdge *a, *b;
      if(!tubeCircles(gf, a, b)) continue;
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
      bool locked = isLocked(ge) || bandFixed.count(ge);
      for(GEdge *s : copies[ge])
        locked |= (s->meshAttributes.method != MESH_UNSTRUCTURED);
      for(GEdge *t : tied[ge]) locked |= (bool)bandFixed.count(t);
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
      if(s.status != quadflow::ParityStatus::Solved &&
         (!tie.empty() || !bandFixed.empty())) {
        tie.clear();
        bandFixed.clear();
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
