// quadflow - quad patterns on CAD surfaces: the catalogue, the corners and
// sides of a loop, and the disk patterns (seed, Section 3)
// SPDX-License-Identifier: GPL-2.0-or-later

#include "quadflowPatternsInternal.h"
#include "quadflowParity.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <set>

#include "ExtrudeParams.h"
#include "GEdge.h"
#include "GFace.h"
#include "GmshDefines.h"
#include "GModel.h"
#include "GVertex.h"
#include "GmshMessage.h"
#include "MLine.h"
#include "MQuadrangle.h"
#include "MVertex.h"
#include "SVector3.h"
#include "quadflow/chord_quantizer.h"
#include "quadflow/element_quality.h"
#include "quadflow/pattern_catalogue.h"
#include "quadflow/pattern_mesh.h"
#include "quadflow/surface_shape.h"
#include "quadflow/time_budget.h"

namespace qfp {

  // Built once, on first use (a function-local static: thread-safe), then only
  // read.
  const quadflow::CatalogueReading &catalogue()
  {
    static const quadflow::CatalogueReading c = quadflow::builtin_patterns();
    return c;
  }

  // The nodes of a curve in the order of its parameter, end points included.
  bool curveNodes(GEdge *ge, std::vector<MVertex *> &nodes)
  {
    if(ge->getBeginVertex() == nullptr || ge->getEndVertex() == nullptr)
      return false;
    if(ge->getBeginVertex()->mesh_vertices.empty() ||
       ge->getEndVertex()->mesh_vertices.empty())
      return false;
    std::vector<std::pair<double, MVertex *>> inner;
    for(MVertex *v : ge->mesh_vertices) {
      double t;
      if(!v->getParameter(0, t)) return false;
      inner.emplace_back(t, v);
    }
    std::sort(
      inner.begin(), inner.end(),
      [](const std::pair<double, MVertex *> &a,
         const std::pair<double, MVertex *> &b) { return a.first < b.first; });
    nodes.clear();
    nodes.push_back(ge->getBeginVertex()->mesh_vertices[0]);
    for(auto &p : inner) nodes.push_back(p.second);
    nodes.push_back(ge->getEndVertex()->mesh_vertices[0]);
    return true;
  }

  std::vector<Eigen::Vector3d> positions(const std::vector<MVertex *> &nodes)
  {
    std::vector<Eigen::Vector3d> p;
    for(const MVertex *v : nodes) p.emplace_back(v->x(), v->y(), v->z());
    return p;
  }

  SVector3 unit(const SVector3 &v)
  {
    const double n = norm(v);
    return n > 0. ? v * (1. / n) : v;
  }

  // The curve's unit tangent at its start (atEnd false) or end, in the loop's
  // direction; zero where the parametrization degenerates.
  SVector3 tangent(const LoopCurve &c, bool atEnd)
  {
    const Range<double> r = c.ge->parBounds(0);
    const bool high = (c.sign > 0) == atEnd;
    const SVector3 t =
      c.ge->firstDer(high ? r.high() : r.low()) * (double)c.sign;
    return norm(t) > 1e-14 ? unit(t) : SVector3(0., 0., 0.);
  }

  SVector3 segment(MVertex *a, MVertex *b)
  {
    return unit(SVector3(b->x() - a->x(), b->y() - a->y(), b->z() - a->z()));
  }

  // Su x Sv (not normalized, zero at a pole)
  SVector3 surfaceNormal(GFace *gf, const SPoint2 &uv)
  {
    const Pair<SVector3, SVector3> d = gf->firstDer(uv);
    return crossprod(d.first(), d.second());
  }

  double signedArea(const std::vector<SPoint2> &p)
  {
    double a = 0.;
    for(std::size_t k = 0; k < p.size(); k++) {
      const SPoint2 &u = p[k], &v = p[(k + 1) % p.size()];
      a += u.x() * v.y() - u.y() * v.x();
    }
    return a / 2.;
  }

  // What a loop does at a junction: +1 a convex corner, -1 a reflex one, 0
  // flat (quadflow::corner_kind). n: the surface normal there (not zero), tin
  // and tout: the tangents of the curves before and after it (not zero),
  // orientation: +1 when the loop runs counter-clockwise about n. The tangents
  // are projected onto the tangent plane. At a pole (pole true: a degenerate
  // curve, or a point where Su x Sv vanishes) the normal is a guess and a tip
  // turns by nearly 180 degrees, where the sign of the turn is lost.
  int cornerKind(SVector3 n, SVector3 tin, SVector3 tout, double orientation,
                 bool pole)
  {
    return quadflow::corner_kind(cornerTurn(n, tin, tout, orientation), pole);
  }

  double cornerTurn(SVector3 n, SVector3 tin, SVector3 tout, double orientation)
  {
    n = unit(n);
    tin = unit(tin - n * dot(tin, n));
    tout = unit(tout - n * dot(tout, n));
    return orientation *
           std::atan2(dot(n, crossprod(tin, tout)), dot(tin, tout));
  }

  const quadflow::Pattern *namedPattern(const std::string &name)
  {
    for(const quadflow::Pattern &p : catalogue().catalogue.patterns)
      if(p.name == name) return &p;
    return nullptr;
  }

  quadflow::LoopCurves loopCurves(const GEdgeLoop &edgeLoop)
  {
    quadflow::LoopCurves l;
    for(const GEdgeSigned &es : edgeLoop) {
      l.curve.push_back(es.getEdge()->tag());
      l.degenerate.push_back(es.getEdge()->degenerate(0));
    }
    return l;
  }

} // namespace qfp

using namespace qfp;

const std::vector<std::string> &quadflowPatternErrors()
{
  return catalogue().errors;
}

int quadflowPatternCount()
{
  return (int)catalogue().catalogue.patterns.size();
}

MVertex *QuadflowPatternQuads::addNode(GFace *gf, const GPoint &g)
{
  if(!g.succeeded()) return nullptr;
  _nodes.push_back(new MFaceVertex(g.x(), g.y(), g.z(), gf, g.u(), g.v()));
  return _nodes.back();
}

bool QuadflowPatternQuads::addQuad(MVertex *a, MVertex *b, MVertex *c,
                                   MVertex *d)
{
  if(a == b || b == c || c == d || d == a || a == c || b == d) return false;
  _quads.push_back({a, b, c, d});
  return true;
}

void QuadflowPatternQuads::clear()
{
  for(MVertex *v : _nodes) delete v;
  _nodes.clear();
  _quads.clear();
}

std::vector<MVertex *> QuadflowPatternQuads::releaseNodes()
{
  std::vector<MVertex *> nodes;
  nodes.swap(_nodes);
  return nodes;
}

quadflow::SurfaceShape quadflowSurfaceShape(GFace *gf)
{
  std::vector<quadflow::LoopCurves> loops;
  for(const GEdgeLoop &l : gf->edgeLoops) loops.push_back(loopCurves(l));
  return quadflow::classify_surface(loops);
}

bool quadflowTubeCircles(GFace *gf, GEdge *&a, GEdge *&b)
{
  const auto [first, second] = quadflow::tube_circles(quadflowSurfaceShape(gf));
  if(first < 0) return false;
  std::vector<GEdge *> curves;
  for(const GEdgeSigned &es : gf->edgeLoops[0]) curves.push_back(es.getEdge());
  a = curves[first];
  b = curves[second];
  return true;
}

namespace qfp {

  // Adds the interior nodes of a pattern mesh (node v at point(v)) and its
  // quads to out; nodes holds its boundary nodes. On failure out is cleared and
  // why says what went wrong.
  bool addPatternMesh(GFace *gf, QuadflowPatternQuads &out,
                      const quadflow::PatternMesh &mesh,
                      std::vector<MVertex *> nodes,
                      const std::function<GPoint(int)> &point, std::string &why)
  {
    nodes.resize(mesh.node_count, nullptr);
    for(int v = mesh.boundary_nodes; v < mesh.node_count; v++)
      if(!(nodes[v] = out.addNode(gf, point(v)))) {
        out.clear();
        why = "a node off the surface's parametrization";
        return false;
      }
    for(const auto &q : mesh.quads)
      if(!out.addQuad(nodes[q[0]], nodes[q[1]], nodes[q[2]], nodes[q[3]])) {
        out.clear();
        why = "a quad on a node twice (a side of one segment around a seam)";
        return false;
      }
    return true;
  }

  // Sweeps of relaxPatternOnSurface at most, and the move (a fraction of the
  // mesh's mean edge) below which a sweep ends it
  const int kRelaxSweeps = 200;
  const double kRelaxTolerance = 1e-3;
  // Step halvings a node's move onto the surface may take before it stays put
  const int kRelaxHalvings = 6;
  // Su and Sv this close to parallel (the sine squared of their angle) span no
  // tangent plane: a pole
  const double kDegenerateTangents = 1e-12;

  SPoint3 pointAt(GFace *gf, const SPoint2 &uv)
  {
    const GPoint g = gf->point(uv);
    return SPoint3(g.x(), g.y(), g.z());
  }

  // One Gauss-Newton step from uv towards the surface point nearest target:
  // the move in (u, v) whose tangent image is target's offset projected on
  // the tangent plane, halved until it brings the point closer. False where
  // the tangent plane degenerates (a pole).
  bool stepTowards(GFace *gf, SPoint2 &uv, const SPoint3 &target)
  {
    const GPoint at = gf->point(uv);
    const SVector3 r(target.x() - at.x(), target.y() - at.y(),
                     target.z() - at.z());
    const Pair<SVector3, SVector3> d = gf->firstDer(uv);
    const double a = dot(d.first(), d.first()), b = dot(d.first(), d.second()),
                 c = dot(d.second(), d.second());
    const double det = a * c - b * b;
    if(!(det > kDegenerateTangents * a * c)) return false;
    const double ru = dot(d.first(), r), rv = dot(d.second(), r);
    double du = (c * ru - b * rv) / det, dv = (a * rv - b * ru) / det;
    const Range<double> ur = gf->parBounds(0), vr = gf->parBounds(1);
    const double before = norm(r);
    for(int h = 0; h < kRelaxHalvings; h++, du /= 2., dv /= 2.) {
      const SPoint2 next(std::clamp(uv.x() + du, ur.low(), ur.high()),
                         std::clamp(uv.y() + dv, vr.low(), vr.high()));
      const GPoint p = gf->point(next);
      if(!p.succeeded()) continue;
      const SVector3 left(target.x() - p.x(), target.y() - p.y(),
                          target.z() - p.z());
      if(norm(left) < before) {
        uv = next;
        return true;
      }
    }
    return true;
  }

  // A pattern mesh's interior nodes from their places x in the parameter plane
  // relaxed on the surface: each node in turn moved to the mean of its
  // neighbours in space and back onto the surface (stepTowards), sweep after
  // sweep, a discrete harmonic map on the surface itself. The map in space
  // that a face with a pole gets flattens a face whose boundary lies in one
  // plane (a half sphere's great circle: its projection fell on the rim);
  // this one stays on the surface throughout. nodes: the boundary's (first
  // boundary_nodes); returns every node's parameters (the boundary's read
  // from uv). No sweep starts once seconds have passed (0: no limit).
  std::vector<SPoint2>
  relaxPatternOnSurface(GFace *gf, const quadflow::PatternMesh &mesh,
                        const std::vector<MVertex *> &nodes,
                        const std::vector<Eigen::Vector2d> &boundaryUV,
                        const std::vector<Eigen::Vector2d> &x, double seconds)
  {
    const quadflow::TimeBudget clock(seconds);
    std::vector<std::vector<int>> next(mesh.node_count);
    for(const auto &q : mesh.quads)
      for(int k = 0; k < 4; k++) {
        next[q[k]].push_back(q[(k + 1) % 4]);
        next[q[(k + 1) % 4]].push_back(q[k]);
      }
    std::vector<SPoint2> uv(mesh.node_count);
    std::vector<SPoint3> at(mesh.node_count);
    double edges = 0.;
    for(int v = 0; v < mesh.node_count; v++) {
      const bool onBoundary = v < mesh.boundary_nodes;
      uv[v] = onBoundary ? SPoint2(boundaryUV[v].x(), boundaryUV[v].y()) :
                           SPoint2(x[v].x(), x[v].y());
      at[v] = onBoundary ? nodes[v]->point() : pointAt(gf, uv[v]);
    }
    for(const auto &q : mesh.quads)
      for(int k = 0; k < 4; k++) edges += at[q[k]].distance(at[q[(k + 1) % 4]]);
    const double tolerance =
      kRelaxTolerance * edges / std::max<std::size_t>(1, 4 * mesh.quads.size());
    for(int sweep = 0; sweep < kRelaxSweeps && !clock.spent(); sweep++) {
      double moved = 0.;
      for(int v = mesh.boundary_nodes; v < mesh.node_count; v++) {
        SPoint3 mean(0., 0., 0.);
        for(int w : next[v]) mean += at[w];
        mean *= 1. / (double)next[v].size();
        if(!stepTowards(gf, uv[v], mean)) continue;
        const SPoint3 p = pointAt(gf, uv[v]);
        moved = std::max(moved, p.distance(at[v]));
        at[v] = p;
      }
      if(moved < tolerance) break;
    }
    return uv;
  }

  // The smallest shape measure (inverse condition number, against the
  // surface's normal at the element's parameters, or its own where that
  // vanishes) of a pattern mesh's quads, its boundary nodes at nodes and its
  // interior ones at uv; the sign of every measure is the one that makes their
  // sum positive (the loop may run either way in the parameter plane)
  double placementQuality(GFace *gf, const quadflow::PatternMesh &mesh,
                          const std::vector<MVertex *> &nodes,
                          const std::vector<SPoint2> &uv)
  {
    std::vector<Eigen::Vector3d> points = positions(std::vector<MVertex *>(
      nodes.begin(), nodes.begin() + mesh.boundary_nodes));
    for(int v = mesh.boundary_nodes; v < mesh.node_count; v++) {
      const SPoint3 p = pointAt(gf, uv[v]);
      points.emplace_back(p.x(), p.y(), p.z());
    }
    std::vector<double> measures;
    double sum = 0.;
    for(const auto &q : mesh.quads) {
      SPoint2 mid(0., 0.);
      for(int k = 0; k < 4; k++) mid += uv[q[k]] * 0.25;
      const SVector3 n = unit(gf->normal(mid));
      const Eigen::Vector3d normal =
        norm(n) > 0. ?
          Eigen::Vector3d(n.x(), n.y(), n.z()) :
          quadflow::polygon_normal(points, {q[0], q[1], q[2], q[3]});
      const double m = quadflow::inverse_condition_number(points, q, normal);
      measures.push_back(m);
      sum += m;
    }
    double worst = 1.;
    for(double m : measures) worst = std::min(worst, sum < 0. ? -m : m);
    return worst;
  }

  // A pattern mesh's interior nodes next to a pole (the boundary's entries
  // left empty): the map in space (xy, z) projected onto the surface, or the
  // parameter plane's places x relaxed on it within seconds, whichever shapes
  // the quads better (placementQuality); the relaxed ones where a projection
  // fails
  std::vector<GPoint>
  placeNextToPole(GFace *gf, const quadflow::PatternMesh &mesh,
                  const std::vector<MVertex *> &nodes,
                  const std::vector<Eigen::Vector2d> &boundaryUV,
                  const std::vector<Eigen::Vector2d> &x,
                  const std::vector<Eigen::Vector2d> &xy,
                  const std::vector<Eigen::Vector2d> &z, double seconds)
  {
    const std::vector<SPoint2> relaxed =
      relaxPatternOnSurface(gf, mesh, nodes, boundaryUV, x, seconds);
    std::vector<GPoint> projected(mesh.node_count);
    std::vector<SPoint2> projectedUV = relaxed;
    bool projects = true;
    for(int v = mesh.boundary_nodes; v < mesh.node_count && projects; v++) {
      const double guess[2] = {x[v].x(), x[v].y()};
      projected[v] =
        gf->closestPoint(SPoint3(xy[v].x(), xy[v].y(), z[v].x()), guess);
      projects = projected[v].succeeded();
      projectedUV[v] = SPoint2(projected[v].u(), projected[v].v());
    }
    if(projects && placementQuality(gf, mesh, nodes, projectedUV) >=
                     placementQuality(gf, mesh, nodes, relaxed))
      return projected;
    std::vector<GPoint> onSurface(mesh.node_count);
    for(int v = mesh.boundary_nodes; v < mesh.node_count; v++)
      onSurface[v] = gf->point(relaxed[v]);
    return onSurface;
  }

  // Lays a pattern refined by chord counts s on gf, into out (cleared first
  // unless append): its boundary nodes are the
  // loop's nodes from position start on (loop runs counter-clockwise in the
  // parameter plane, or clockwise: the harmonic map does not care), interior
  // nodes placed by a harmonic map in the parameter plane, or when inSpace
  // (next to a pole, where the parameter plane squeezes a segment into a
  // point) in space and projected onto the surface, or relaxed on it, the
  // relaxation within seconds (0: no limit).
  QuadflowPatternAttempt
  placePattern(GFace *gf, QuadflowPatternQuads &out, const quadflow::Pattern &p,
               const std::vector<int> &s, const std::vector<MVertex *> &loop,
               const std::vector<Eigen::Vector2d> &loopUV, int start,
               bool inSpace, bool append, double seconds)
  {
    QuadflowPatternAttempt a;
    const int total = (int)loop.size();
    const quadflow::PatternMesh mesh = quadflow::pattern_mesh(p, s);
    if(mesh.boundary_nodes != total) {
      a.reason = "the pattern's boundary does not match (a bug)";
      return a;
    }
    std::vector<Eigen::Vector2d> boundary(total);
    std::vector<MVertex *> nodes(mesh.node_count, nullptr);
    for(int b = 0; b < total; b++) {
      const int k = (start + b) % total;
      boundary[b] = loopUV[k];
      nodes[b] = loop[k];
    }
    const std::vector<Eigen::Vector2d> x =
      quadflow::harmonic_positions(mesh, boundary);
    std::vector<Eigen::Vector2d> xy, z;
    if(inSpace) {
      std::vector<Eigen::Vector2d> bxy(total), bz(total);
      for(int b = 0; b < total; b++) {
        MVertex *v = nodes[b];
        bxy[b] = Eigen::Vector2d(v->x(), v->y());
        bz[b] = Eigen::Vector2d(v->z(), 0.);
      }
      xy = quadflow::harmonic_positions(mesh, bxy);
      z = quadflow::harmonic_positions(mesh, bz);
    }
    const std::vector<GPoint> placed =
      inSpace ? placeNextToPole(gf, mesh, nodes, boundary, x, xy, z, seconds) :
                std::vector<GPoint>();
    if(!append) out.clear();
    const bool added = addPatternMesh(
      gf, out, mesh, nodes,
      [&](int v) {
        if(!inSpace) return gf->point(x[v].x(), x[v].y());
        return placed[v];
      },
      a.reason);
    if(!added) return a;
    a.meshed = true;
    a.pattern = p.name;
    return a;
  }

} // namespace qfp

namespace qfp {

  // The corners in ascending positions, each convex one's turn beside it
  void sortCorners(LoopShape &shape)
  {
    std::vector<int> order(shape.convex.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return shape.convex[a] < shape.convex[b]; });
    std::vector<int> convex;
    std::vector<double> turn;
    for(int i : order) {
      convex.push_back(shape.convex[i]);
      turn.push_back(shape.convexTurn[i]);
    }
    shape.convex.swap(convex);
    shape.convexTurn.swap(turn);
    std::sort(shape.reflex.begin(), shape.reflex.end());
  }

  // Reads a loop of a disk or a ring (quadflow::classify_surface: no curve
  // twice); false with a reason when it has a curve without mesh, does not
  // close, or a corner where the surface or a curve has no tangent.
  bool readLoop(GFace *gf, const GEdgeLoop &edgeLoop, LoopShape &shape,
                std::string &why)
  {
    std::vector<LoopCurve> curves;
    std::vector<char> poleBefore; // a degenerate curve just before curves[k]
    bool pole = false;
    for(const GEdgeSigned &es : edgeLoop) {
      GEdge *ge = es.getEdge();
      if(ge->degenerate(0)) {
        // a pole: a point of the loop, where the curves before and after it
        // meet
        shape.poles++;
        pole = true;
        continue;
      }
      poleBefore.push_back(pole);
      pole = false;
      LoopCurve c{ge, es.getSign(), {}};
      if(!curveNodes(ge, c.nodes)) {
        why = "a curve without a 1D mesh";
        return false;
      }
      if(c.sign < 0) std::reverse(c.nodes.begin(), c.nodes.end());
      c.nodes.pop_back();
      curves.push_back(c);
    }
    if(curves.empty()) {
      why = "an empty boundary loop";
      return false;
    }
    if(pole) poleBefore[0] = 1; // the loop ends with a pole
    for(std::size_t k = 0; k < curves.size(); k++) {
      const LoopCurve &c = curves[k], &d = curves[(k + 1) % curves.size()];
      GVertex *end = c.sign > 0 ? c.ge->getEndVertex() : c.ge->getBeginVertex();
      GVertex *start =
        d.sign > 0 ? d.ge->getBeginVertex() : d.ge->getEndVertex();
      if(end != start) {
        why = "a boundary loop that does not close";
        return false;
      }
    }
    std::vector<MVertex *> &loop = shape.nodes;
    std::vector<int> junction; // position in loop of each curve's first node
    for(const LoopCurve &c : curves) {
      junction.push_back((int)loop.size());
      loop.insert(loop.end(), c.nodes.begin(), c.nodes.end());
    }
    const int total = (int)loop.size();
    if(total < 3) {
      why = "fewer than 3 segments in a loop";
      return false;
    }
    std::vector<SPoint2> uv(total);
    for(int k = 0; k < total; k++)
      if(!reparamMeshVertexOnFace(loop[k], gf, uv[k])) {
        why = "a boundary node with no parameters on the surface";
        return false;
      }
    // +1: the loop runs counter-clockwise in (u, v), i.e. about n = Su x Sv,
    // and turns left (about n) at a convex corner; -1: the other way round
    const double signed_ = signedArea(uv);
    const double orientation = signed_ > 0. ? 1. : -1.;
    shape.area = std::abs(signed_);
    for(std::size_t k = 0; k < curves.size(); k++) {
      const int at = junction[k];
      const LoopCurve &in = curves[(k + curves.size() - 1) % curves.size()];
      SVector3 tin = tangent(in, true), tout = tangent(curves[k], false);
      if(norm(tin) == 0.)
        tin = segment(loop[(at + total - 1) % total], loop[at]);
      if(norm(tout) == 0.) tout = segment(loop[at], loop[(at + 1) % total]);
      SVector3 n = surfaceNormal(gf, uv[at]);
      // at a pole Su x Sv vanishes: the normals at the neighbouring nodes
      // instead
      const bool atPole = poleBefore[k] || norm(n) < 1e-14;
      if(norm(n) < 1e-14)
        n = unit(surfaceNormal(gf, uv[(at + total - 1) % total])) +
            unit(surfaceNormal(gf, uv[(at + 1) % total]));
      if(norm(n) < 1e-14 || norm(tin) == 0. || norm(tout) == 0.) {
        why = "a corner where the surface or a curve has no tangent";
        return false;
      }
      const double turn = cornerTurn(n, tin, tout, orientation);
      const int kind = quadflow::corner_kind(turn, atPole);
      if(kind > 0) {
        shape.convex.push_back(at);
        shape.convexTurn.push_back(turn);
      }
      else if(kind < 0)
        shape.reflex.push_back(at);
    }
    // counter-clockwise in (u, v) from here on, the first node kept first
    if(orientation < 0.) {
      std::reverse(loop.begin() + 1, loop.end());
      std::reverse(uv.begin() + 1, uv.end());
      for(auto *list : {&shape.convex, &shape.reflex})
        for(int &c : *list) c = (total - c) % total;
    }
    sortCorners(shape);
    for(const SPoint2 &p : uv) shape.uv.emplace_back(p.x(), p.y());
    return true;
  }

} // namespace qfp

namespace qfp {

  // A pattern for the loop with some of its convex corners taken as flat
  // (quadflow::match_pattern_flattening): corners becomes the positions of
  // those kept. False when none fits.
  bool matchFlattened(const LoopShape &shape, double seconds,
                      std::vector<int> &corners, quadflow::PatternMatch &match)
  {
    quadflow::FlattenOptions flatten;
    flatten.chords.time_budget = seconds;
    flatten.max_corners = quadflow::kMostDiskCorners;
    const quadflow::FlattenedMatch flat = quadflow::match_pattern_flattening(
      catalogue().catalogue, (int)shape.nodes.size(), shape.convex,
      shape.convexTurn, flatten);
    if(flat.match.pattern < 0) return false;
    match = flat.match;
    corners.clear();
    for(int i : flat.kept) corners.push_back(shape.convex[i]);
    return true;
  }

  // A disk: the best pattern of the catalogue for its corners and side counts
  QuadflowPatternAttempt meshDisk(GFace *gf, QuadflowPatternQuads &out,
                                  double seconds)
  {
    QuadflowPatternAttempt a;
    auto skip = [&](const std::string &why) {
      a.reason = why;
      return a;
    };
    LoopShape shape;
    std::string why;
    if(!readLoop(gf, gf->edgeLoops[0], shape, why)) return skip(why);
    const int total = (int)shape.nodes.size();
    if(total < 4) return skip("fewer than 4 boundary segments");
    if(total % 2) return skip("an odd number of boundary segments");
    {
      std::set<MVertex *> distinct(shape.nodes.begin(), shape.nodes.end());
      if((int)distinct.size() != total)
        return skip("a boundary node twice in the loop");
    }
    if(!shape.reflex.empty()) return skip("a reflex corner");
    std::vector<int> corners = shape.convex;
    a.corners = (int)corners.size();
    a.candidate = a.corners <= quadflow::kMostDiskCorners;
    // sides, from the first corner (or the loop's first node)
    a.sides = quadflow::sides_between(total, corners);
    for(int n : a.sides)
      if(n <= 0) return skip("two corners at one node");

    // the search stops at the deadline only once it has a match: no match is
    // never the budget's doing
    const quadflow::TimeBudget budget(seconds);
    quadflow::ChordOptions search;
    search.time_budget = seconds;
    quadflow::PatternMatch match;
    if(a.candidate)
      match = quadflow::match_pattern(catalogue().catalogue, a.sides, a.corners,
                                      search);
    // none for the face's own corners: some of its weakest taken as flat
    if(match.pattern < 0 &&
       !matchFlattened(shape, budget.left(), corners, match))
      return skip(a.candidate ?
                    "no pattern solves its side counts" :
                    "more than " + std::to_string(quadflow::kMostDiskCorners) +
                      " convex corners");
    a.flattened = a.corners - (int)corners.size();
    const std::vector<int> sides = quadflow::sides_between(total, corners);
    const quadflow::Pattern &p = catalogue().catalogue.patterns[match.pattern];
    // pattern side 0 starts at the face's corner `rotation`
    int start = corners.empty() ? 0 : corners[0];
    for(int i = 0; i < match.rotation; i++) start += sides[i];
    const QuadflowPatternAttempt made =
      placePattern(gf, out, p, match.s, shape.nodes, shape.uv, start,
                   shape.poles, false, seconds);
    if(!made.meshed) return skip(made.reason);
    a.meshed = true;
    a.pattern = p.name;
    // B0.step's two six-cornered faces: hex6 at min SICN 0.61 where
    // Frontal-Delaunay + Blossom reached 0.66
    a.untried =
      a.flattened > 0 || (int)p.corners.size() > quadflow::kMostSeedDiskCorners;
    if(a.flattened)
      Msg::Debug("Quadflow: surface %d: %s with %d of its %d convex corners "
                 "taken as flat",
                 gf->tag(), p.name.c_str(), a.flattened, a.corners);
    return a;
  }

  // The mesher of the surface's kind
  QuadflowPatternAttempt meshOfKind(GFace *gf,
                                    const quadflow::SurfaceShape &surface,
                                    QuadflowPatternQuads &out, double seconds)
  {
    switch(surface.kind) {
    case quadflow::SurfaceKind::disk: return meshDisk(gf, out, seconds);
    case quadflow::SurfaceKind::ring: return meshRing(gf, out);
    case quadflow::SurfaceKind::cone: return meshCone(gf, out);
    case quadflow::SurfaceKind::tube:
    case quadflow::SurfaceKind::torus:
      return meshPeriodicGrid(gf, out, surface);
    case quadflow::SurfaceKind::sphere: {
      SVector3 centre;
      double radius;
      if(GEdge *seam = fullSphere(gf, centre, radius))
        return meshSphere(gf, out, seam, centre, radius);
      QuadflowPatternAttempt a;
      a.reason = "a sphere's seam, but not a whole round sphere";
      return a;
    }
    default: {
      QuadflowPatternAttempt a;
      a.reason = surface.why;
      return a;
    }
    }
  }

} // namespace qfp

QuadflowPatternAttempt quadflowMeshWithPattern(GFace *gf, double seconds)
{
  QuadflowPatternAttempt a;
  auto skip = [&](const std::string &why) {
    a.reason = why;
    return a;
  };
  if(gf->getMeshMaster() != gf) return skip("a periodic copy");
  if(!gf->embeddedEdges().empty() || !gf->embeddedVertices().empty())
    return skip("embedded curves or points");
  const quadflow::SurfaceShape surface = quadflowSurfaceShape(gf);
  auto quads = std::make_shared<QuadflowPatternQuads>();
  QuadflowPatternAttempt made = meshOfKind(gf, surface, *quads, seconds);
  if(made.meshed) made.quads = quads;
  return made;
}
