// quadflow - quad patterns on disk-like CAD surfaces: corners, sides, and the pattern mesh
// SPDX-License-Identifier: GPL-2.0-or-later

#include "quadflowPatterns.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "GEdge.h"
#include "GFace.h"
#include "GModel.h"
#include "GVertex.h"
#include "GmshMessage.h"
#include "MQuadrangle.h"
#include "MVertex.h"
#include "SVector3.h"
#include "quadflow/chord_quantizer.h"
#include "quadflow/pattern_catalogue.h"
#include "quadflow/pattern_mesh.h"

namespace {

  // Built once, on first use (a function-local static: thread-safe), then only read.
  const quadflow::CatalogueReading &catalogue()
  {
    static const quadflow::CatalogueReading c = quadflow::builtin_patterns();
    return c;
  }

  // One oriented curve of the loop and its nodes, from its start to its end (end excluded).
  struct LoopCurve {
    GEdge *ge;
    int sign;
    std::vector<MVertex *> nodes;
  };

  // The nodes of a curve in the order of its parameter, end points included.
  bool curveNodes(GEdge *ge, std::vector<MVertex *> &nodes)
  {
    if(ge->getBeginVertex() == nullptr || ge->getEndVertex() == nullptr) return false;
    if(ge->getBeginVertex()->mesh_vertices.empty() ||
       ge->getEndVertex()->mesh_vertices.empty())
      return false;
    std::vector<std::pair<double, MVertex *>> inner;
    for(MVertex *v : ge->mesh_vertices) {
      double t;
      if(!v->getParameter(0, t)) return false;
      inner.emplace_back(t, v);
    }
    std::sort(inner.begin(), inner.end(),
              [](const std::pair<double, MVertex *> &a,
                 const std::pair<double, MVertex *> &b) { return a.first < b.first; });
    nodes.clear();
    nodes.push_back(ge->getBeginVertex()->mesh_vertices[0]);
    for(auto &p : inner) nodes.push_back(p.second);
    nodes.push_back(ge->getEndVertex()->mesh_vertices[0]);
    return true;
  }

  SVector3 unit(const SVector3 &v)
  {
    const double n = norm(v);
    return n > 0. ? v * (1. / n) : v;
  }

  // The curve's unit tangent at its start (atEnd false) or end, in the loop's direction;
  // zero where the parametrization degenerates.
  SVector3 tangent(const LoopCurve &c, bool atEnd)
  {
    const Range<double> r = c.ge->parBounds(0);
    const bool high = (c.sign > 0) == atEnd;
    const SVector3 t = c.ge->firstDer(high ? r.high() : r.low()) * (double)c.sign;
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

} // namespace

const std::vector<std::string> &quadflowPatternErrors() { return catalogue().errors; }

int quadflowPatternCount() { return (int)catalogue().catalogue.patterns.size(); }

QuadflowPatternAttempt quadflowMeshWithPattern(GFace *gf)
{
  QuadflowPatternAttempt a;
  auto skip = [&](const char *why) {
    a.reason = why;
    return a;
  };
  if(gf->getMeshMaster() != gf) return skip("a periodic copy");
  if(gf->edgeLoops.size() != 1) return skip("not one boundary loop");
  if(!gf->embeddedEdges().empty() || !gf->embeddedVertices().empty())
    return skip("embedded curves or points");

  // the loop's curves and nodes
  std::vector<LoopCurve> curves;
  int poles = 0;
  std::set<GEdge *> seen;
  for(const GEdgeSigned &es : gf->edgeLoops[0]) {
    GEdge *ge = es.getEdge();
    if(!seen.insert(ge).second) return skip("a seam (a curve twice in the loop)");
    if(ge->degenerate(0)) {
      // a pole: a point of the loop, where the curves before and after it meet
      poles++;
      continue;
    }
    LoopCurve c{ge, es.getSign(), {}};
    if(!curveNodes(ge, c.nodes)) return skip("a curve without a 1D mesh");
    if(c.sign < 0) std::reverse(c.nodes.begin(), c.nodes.end());
    c.nodes.pop_back();
    curves.push_back(c);
  }
  if(curves.empty()) return skip("an empty boundary loop");
  for(std::size_t k = 0; k < curves.size(); k++) {
    const LoopCurve &c = curves[k], &d = curves[(k + 1) % curves.size()];
    GVertex *end = c.sign > 0 ? c.ge->getEndVertex() : c.ge->getBeginVertex();
    GVertex *start = d.sign > 0 ? d.ge->getBeginVertex() : d.ge->getEndVertex();
    if(end != start) return skip("a boundary loop that does not close");
  }
  std::vector<MVertex *> loop;
  std::vector<int> junction; // position in loop of each curve's first node
  for(const LoopCurve &c : curves) {
    junction.push_back((int)loop.size());
    loop.insert(loop.end(), c.nodes.begin(), c.nodes.end());
  }
  const int total = (int)loop.size();
  if(total < 4) return skip("fewer than 4 boundary segments");
  if(total % 2) return skip("an odd number of boundary segments");
  {
    std::set<MVertex *> distinct(loop.begin(), loop.end());
    if((int)distinct.size() != total) return skip("a boundary node twice in the loop");
  }

  std::vector<SPoint2> uv(total);
  for(int k = 0; k < total; k++)
    if(!reparamMeshVertexOnFace(loop[k], gf, uv[k]))
      return skip("a boundary node with no parameters on the surface");
  // +1: the loop runs counter-clockwise in (u, v), i.e. about n = Su x Sv, and turns left
  // (about n) at a convex corner; -1: the other way round
  const double orientation = signedArea(uv) > 0. ? 1. : -1.;

  // convex corners at the junctions, measured in the tangent plane
  std::vector<int> corners; // positions in loop
  const double limit = kQuadflowCornerTurn * M_PI / 180.;
  for(std::size_t k = 0; k < curves.size(); k++) {
    const int at = junction[k];
    const LoopCurve &in = curves[(k + curves.size() - 1) % curves.size()];
    SVector3 tin = tangent(in, true), tout = tangent(curves[k], false);
    if(norm(tin) == 0.) tin = segment(loop[(at + total - 1) % total], loop[at]);
    if(norm(tout) == 0.) tout = segment(loop[at], loop[(at + 1) % total]);
    SVector3 n = surfaceNormal(gf, uv[at]);
    // at a pole Su x Sv vanishes: the normals at the neighbouring nodes instead
    if(norm(n) < 1e-14)
      n = unit(surfaceNormal(gf, uv[(at + total - 1) % total])) +
          unit(surfaceNormal(gf, uv[(at + 1) % total]));
    if(norm(n) < 1e-14 || norm(tin) == 0. || norm(tout) == 0.)
      return skip("a corner where the surface or a curve has no tangent");
    n = unit(n);
    tin = unit(tin - n * dot(tin, n));
    tout = unit(tout - n * dot(tout, n));
    const double turn =
      orientation * std::atan2(dot(n, crossprod(tin, tout)), dot(tin, tout));
    if(turn > limit)
      corners.push_back(at);
    else if(turn < -limit)
      return skip("a reflex corner");
  }
  // from here on, the loop runs counter-clockwise in (u, v)
  if(orientation < 0.) {
    std::reverse(loop.begin() + 1, loop.end());
    std::reverse(uv.begin() + 1, uv.end());
    for(int &c : corners) c = (total - c) % total;
  }
  std::sort(corners.begin(), corners.end());
  a.corners = (int)corners.size();
  if(corners.size() > 5) return skip("more than 5 convex corners");
  a.candidate = true;

  // sides, from the first corner (or the loop's first node)
  const int m = (int)corners.size();
  if(m <= 1) a.sides = {total};
  else
    for(int i = 0; i < m; i++) a.sides.push_back((corners[(i + 1) % m] - corners[i] + total) % total);
  for(int n : a.sides)
    if(n <= 0) return skip("two corners at one node");
  const int first = m ? corners[0] : 0;

  const quadflow::PatternMatch match =
    quadflow::match_pattern(catalogue().catalogue, a.sides, m);
  if(match.pattern < 0) return skip("no pattern solves its side counts");
  const quadflow::Pattern &p = catalogue().catalogue.patterns[match.pattern];
  const quadflow::PatternMesh mesh = quadflow::pattern_mesh(p, match.s);
  if(mesh.boundary_nodes != total) {
    a.reason = "the pattern's boundary does not match (a bug)";
    return a;
  }
  // pattern side 0 starts at the face's corner `rotation`
  int start = first;
  for(int i = 0; i < match.rotation; i++) start += a.sides[i];
  std::vector<Eigen::Vector2d> boundary(total);
  std::vector<MVertex *> nodes(mesh.node_count, nullptr);
  for(int b = 0; b < total; b++) {
    const int k = (start + b) % total;
    boundary[b] = Eigen::Vector2d(uv[k].x(), uv[k].y());
    nodes[b] = loop[k];
  }
  const std::vector<Eigen::Vector2d> x = quadflow::harmonic_positions(mesh, boundary);
  // Next to a pole the parametric plane squeezes a segment into a point: the harmonic map is
  // then taken in space, each node projected onto the surface from its parameters
  std::vector<Eigen::Vector2d> xy, z;
  if(poles) {
    std::vector<Eigen::Vector2d> bxy(total), bz(total);
    for(int b = 0; b < total; b++) {
      MVertex *v = nodes[b];
      bxy[b] = Eigen::Vector2d(v->x(), v->y());
      bz[b] = Eigen::Vector2d(v->z(), 0.);
    }
    xy = quadflow::harmonic_positions(mesh, bxy);
    z = quadflow::harmonic_positions(mesh, bz);
  }

  gf->deleteMesh();
  for(int v = total; v < mesh.node_count; v++) {
    GPoint g = gf->point(x[v].x(), x[v].y());
    if(poles) {
      const double guess[2] = {x[v].x(), x[v].y()};
      g = gf->closestPoint(SPoint3(xy[v].x(), xy[v].y(), z[v].x()), guess);
    }
    if(!g.succeeded()) {
      gf->deleteMesh();
      a.reason = "a node off the surface's parametrization";
      return a;
    }
    MFaceVertex *fv = new MFaceVertex(g.x(), g.y(), g.z(), gf, g.u(), g.v());
    gf->mesh_vertices.push_back(fv);
    nodes[v] = fv;
  }
  for(const auto &q : mesh.quads)
    gf->quadrangles.push_back(
      new MQuadrangle(nodes[q[0]], nodes[q[1]], nodes[q[2]], nodes[q[3]]));
  gf->meshStatistics.status = GFace::DONE;
  a.meshed = true;
  a.pattern = p.name;
  return a;
}
