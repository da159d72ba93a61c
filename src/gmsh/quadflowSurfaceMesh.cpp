// quadflow - a surface's mesh as data (see quadflowSurfaceMesh.h)
// SPDX-License-Identifier: GPL-2.0-or-later

#include "quadflowSurfaceMesh.h"
#include "quadflowPatterns.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include "BasisFactory.h"
#include "CondNumBasis.h"
#include "GFace.h"
#include "GModel.h"
#include "GmshDefines.h"
#include "GmshMessage.h"
#include "MElementCut.h"
#include "MQuadrangle.h"
#include "MTriangle.h"
#include "MVertex.h"
#include "Numeric.h"
#include "fullMatrix.h"
#include "meshGFace.h"

namespace {

  // Gauss-Newton steps of the local projection, at most: from a good guess it
  // converges in a few
  const int kProjectionSteps = 12;
  // a quad corner whose sine is below this cannot be measured reliably
  const double kMeasurableCornerSine = 1e-6;

  // the point of gf closest to p, by Gauss-Newton from the guess (fast, and it
  // stays on the guess's side of a seam), else by Gmsh's own global projection
  // brought back to the guess's period
  bool project(GFace *gf, const Eigen::Vector3d &p,
               const Eigen::Vector2d &guess, Eigen::Vector3d &closest,
               Eigen::Vector2d &uv)
  {
    const Range<double> ub = gf->parBounds(0), vb = gf->parBounds(1);
    const double scale = std::max(ub.high() - ub.low(), vb.high() - vb.low());
    uv = guess;
    for(int it = 0; it < kProjectionSteps; it++) {
      const GPoint s = gf->point(uv.x(), uv.y());
      const Pair<SVector3, SVector3> d = gf->firstDer(SPoint2(uv.x(), uv.y()));
      const SVector3 r(s.x() - p.x(), s.y() - p.y(), s.z() - p.z());
      const double a = dot(d.first(), d.first()),
                   b = dot(d.first(), d.second()),
                   c = dot(d.second(), d.second());
      const double det = a * c - b * b;
      if(!(det > 1e-24 * (a + c) * (a + c)))
        break; // singular: a pole, a degenerate edge
      const double gu = dot(d.first(), r), gv = dot(d.second(), r);
      const Eigen::Vector2d step((c * gu - b * gv) / det,
                                 (a * gv - b * gu) / det);
      uv -= step;
      if(!gf->periodic(0))
        uv.x() = std::max(ub.low(), std::min(ub.high(), uv.x()));
      if(!gf->periodic(1))
        uv.y() = std::max(vb.low(), std::min(vb.high(), uv.y()));
      if(step.norm() < 1e-12 * scale) {
        const GPoint q = gf->point(uv.x(), uv.y());
        closest = Eigen::Vector3d(q.x(), q.y(), q.z());
        return true;
      }
    }
    const double g[2] = {guess.x(), guess.y()};
    const GPoint q = gf->closestPoint(SPoint3(p.x(), p.y(), p.z()), g);
    if(!q.succeeded()) return false;
    uv = Eigen::Vector2d(q.u(), q.v());
    for(int dim = 0; dim < 2; dim++) {
      if(!gf->periodic(dim)) continue;
      const double period = gf->period(dim);
      if(period > 0.)
        uv[dim] += period * std::round((guess[dim] - uv[dim]) / period);
    }
    closest = Eigen::Vector3d(q.x(), q.y(), q.z());
    return true;
  }

  // the point of gf closest to p over the whole surface (Gmsh's own search)
  bool projectAnywhere(GFace *gf, const Eigen::Vector3d &p,
                       Eigen::Vector3d &closest, Eigen::Vector2d &uv)
  {
    const SPoint2 g = gf->parFromPoint(SPoint3(p.x(), p.y(), p.z()));
    const GPoint q = gf->point(g);
    const Eigen::Vector3d global(q.x(), q.y(), q.z());
    if(!q.succeeded() || !global.allFinite()) return false;
    closest = global;
    uv = Eigen::Vector2d(g.x(), g.y());
    return true;
  }

  // where a node of gf's mesh lies in gf's parameter plane, and whether it may
  // move (a node inside the surface with known parameters)
  SPoint2 nodeParameters(MVertex *v, GFace *gf, bool &inside)
  {
    double u, w;
    inside =
      v->onWhat() == gf && v->getParameter(0, u) && v->getParameter(1, w);
    if(inside) return SPoint2(u, w);
    SPoint2 p;
    if(!reparamMeshVertexOnFace(v, gf, p))
      p = gf->parFromPoint(SPoint3(v->x(), v->y(), v->z()));
    return p;
  }

  // adds v as a point of m (when new) and returns its index
  int pointOf(MVertex *v, GFace *gf, QuadflowSurfaceMesh &m,
              std::unordered_map<MVertex *, int> &index)
  {
    auto it = index.find(v);
    if(it != index.end()) return it->second;
    const int i = (int)m.vertices.size();
    index[v] = i;
    bool inside = false;
    const SPoint2 p = nodeParameters(v, gf, inside);
    m.vertices.push_back(v);
    m.mesh.points.emplace_back(v->x(), v->y(), v->z());
    m.mesh.params.emplace_back(p.x(), p.y());
    m.mesh.normals.emplace_back(0., 0., 0.); // quadflowGeometry sets them
    // nodes on curves, points and embedded entities stay where they are
    m.mesh.locked.push_back(!inside);
    return i;
  }

  // Gmsh's minSICN of a straight element on these points, as
  // MElement::minSICNShapeMeasure computes it (against the normal of its first
  // three nodes)
  double gmshMinSICN(const std::vector<Eigen::Vector3d> &points,
                     const std::array<int, 4> &e)
  {
    const int n = quadflow::corner_count(e);
    const CondNumBasis *basis =
      BasisFactory::getCondNumBasis(n == 3 ? MSH_TRI_3 : MSH_QUA_4);
    fullMatrix<double> xyz(basis->getNumMapNodes(), 3), normal(1, 3);
    for(int k = 0; k < n; k++)
      for(int d = 0; d < 3; d++) xyz(k, d) = points[e[k]][d];
    double nrm[3];
    normal3points(xyz(0, 0), xyz(0, 1), xyz(0, 2), xyz(1, 0), xyz(1, 1),
                  xyz(1, 2), xyz(2, 0), xyz(2, 1), xyz(2, 2), nrm);
    for(int d = 0; d < 3; d++) normal(0, d) = nrm[d];
    fullVector<double> icn(basis->getNumCondNumNodes());
    basis->getSignedInvCondNum(xyz, normal, icn);
    return *std::min_element(icn.getDataPtr(),
                             icn.getDataPtr() + basis->getNumCondNumNodes());
  }

  // Smallest sine of the four corner angles of a quad, each signed against a
  // normal: that of its diagonals (well defined even when a corner is flat) and
  // that of its first three nodes (the one Gmsh's SICN uses). A flat or reflex
  // corner, or a warped quad whose corner planes are square to the first three
  // nodes' plane, gives 0 or less: Gmsh's SICN of such a quad is rounding noise
  // (seen: 0.518 in memory, -0.694 after writing the coordinates with 16
  // digits).
  double quadCornerSine(const std::vector<Eigen::Vector3d> &points,
                        const std::array<int, 4> &e)
  {
    SVector3 p[4];
    for(int k = 0; k < 4; k++)
      p[k] = SVector3(points[e[k]].x(), points[e[k]].y(), points[e[k]].z());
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

  // the element with its nodes in the other order, as MElement::reverse makes
  // it
  std::array<int, 4> reversed(std::array<int, 4> e)
  {
    if(e[3] < 0)
      std::swap(e[1], e[2]);
    else
      std::swap(e[1], e[3]);
    return e;
  }

  // a degenerate element's SICN can be NaN (0/0), which no comparison would
  // catch
  double sicnOrInvalid(double s) { return std::isfinite(s) ? s : -1.; }

  // one element's share of the measure: a quad in both node orders (Gmsh
  // measures it against the normal of its first three nodes, so a folded quad
  // can pass in one order and be inverted in the other), a quad too warped to
  // measure counted as degenerate
  double elementQuality(const std::vector<Eigen::Vector3d> &points,
                        const std::array<int, 4> &e)
  {
    double s = sicnOrInvalid(gmshMinSICN(points, e));
    if(e[3] < 0) return s;
    const std::array<int, 4> r = reversed(e);
    s = std::min(s, sicnOrInvalid(gmshMinSICN(points, r)));
    const double corner =
      std::min(quadCornerSine(points, e), quadCornerSine(points, r));
    if(!(corner >= kMeasurableCornerSine))
      s = std::min(s, sicnOrInvalid(corner));
    return s;
  }

  // the normal Gmsh's orientMeshGFace compares an element with: at its first
  // node inside the surface, or (fromNodes false) at the mean of its nodes'
  // parameters
  bool surfaceNormalAt(GFace *gf, const QuadflowSurfaceMesh &m,
                       const std::array<int, 4> &e, bool fromNodes,
                       SVector3 &normal)
  {
    const int n = quadflow::corner_count(e);
    SPoint2 mean(0., 0.);
    for(int k = 0; k < n; k++) {
      const Eigen::Vector2d &uv = m.mesh.params[e[k]];
      if(fromNodes && !m.mesh.locked[e[k]]) {
        normal = gf->normal(SPoint2(uv.x(), uv.y()));
        return true;
      }
      if(fromNodes) continue;
      SPoint2 p(uv.x(), uv.y());
      MVertex *v = m.vertices[e[k]];
      if(v && !reparamMeshVertexOnFace(v, gf, p, false)) return false;
      mean += p;
    }
    if(fromNodes) return false;
    mean *= 1.0 / n;
    normal = gf->normal(mean);
    return true;
  }

  // the indices of the elements in Gmsh's order: triangles first
  std::vector<int> gmshElementOrder(const quadflow::MixedMesh &mesh)
  {
    std::vector<int> order;
    for(int pass = 0; pass < 2; pass++)
      for(std::size_t k = 0; k < mesh.elements.size(); k++)
        if((quadflow::corner_count(mesh.elements[k]) == 3) == (pass == 0))
          order.push_back((int)k);
    return order;
  }

  // The Gmsh nodes of the points a finish removed (the points it made and
  // removed again have none)
  std::vector<MVertex *> removedNodes(const QuadflowSurfaceMesh &m,
                                      const std::vector<int> &removed)
  {
    std::vector<MVertex *> nodes;
    for(int i : removed)
      if(m.vertices[i]) nodes.push_back(m.vertices[i]);
    return nodes;
  }

  // The surface's nodes without the given ones, in their order
  std::vector<MVertex *> withoutNodes(const std::vector<MVertex *> &own,
                                      const std::vector<MVertex *> &nodes)
  {
    const std::unordered_set<MVertex *> gone(nodes.begin(), nodes.end());
    std::vector<MVertex *> kept;
    for(MVertex *v : own)
      if(!gone.count(v)) kept.push_back(v);
    return kept;
  }

} // namespace

void quadflowListRemovedLast(const QuadflowFinished &f, QuadflowSurfaceMesh &m)
{
  const std::vector<MVertex *> removed =
    removedNodes(f.mesh, f.report.removal.nodes_removed);
  if(removed.empty()) return;
  m.own = withoutNodes(m.own, removed);
  m.own.insert(m.own.end(), removed.begin(), removed.end());
}

QuadflowNodePool::~QuadflowNodePool()
{
  for(MElement *e : _elements) delete e;
  for(MVertex *v : _vertices) delete v;
}

void QuadflowNodePool::release(const std::vector<MVertex *> &vertices,
                               const std::vector<MElement *> &elements)
{
  const std::unordered_set<MVertex *> v(vertices.begin(), vertices.end());
  const std::unordered_set<MElement *> e(elements.begin(), elements.end());
  _vertices.erase(std::remove_if(_vertices.begin(), _vertices.end(),
                                 [&](MVertex *x) { return v.count(x) > 0; }),
                  _vertices.end());
  _elements.erase(std::remove_if(_elements.begin(), _elements.end(),
                                 [&](MElement *x) { return e.count(x) > 0; }),
                  _elements.end());
}

QuadflowSurfaceMesh quadflowTakeMesh(GFace *gf, QuadflowNodePool &pool)
{
  orientMeshGFace orient;
  orient(gf);
  QuadflowSurfaceMesh m;
  std::unordered_map<MVertex *, int> index;
  auto node = [&](MElement *e, int k) {
    return pointOf(e->getVertex(k), gf, m, index);
  };
  for(MTriangle *t : gf->triangles)
    m.mesh.elements.push_back({node(t, 0), node(t, 1), node(t, 2), -1});
  for(MQuadrangle *q : gf->quadrangles)
    m.mesh.elements.push_back({node(q, 0), node(q, 1), node(q, 2), node(q, 3)});
  for(MTriangle *t : gf->triangles) delete t;
  for(MQuadrangle *q : gf->quadrangles) delete q;
  m.own = gf->mesh_vertices;
  for(MVertex *v : m.own) pool.own(v);
  for(MPolygon *p : gf->polygons) {
    m.polygons.push_back(p);
    pool.own(p);
  }
  m.status = gf->meshStatistics.status;
  gf->triangles.clear();
  gf->quadrangles.clear();
  gf->polygons.clear();
  gf->mesh_vertices.clear();
  gf->deleteVertexArrays();
  gf->model()->destroyMeshCaches();
  return m;
}

QuadflowSurfaceMesh quadflowPatternCandidate(GFace *gf,
                                             QuadflowPatternQuads &quads,
                                             QuadflowNodePool &pool)
{
  QuadflowSurfaceMesh m;
  std::unordered_map<MVertex *, int> index;
  for(const std::array<MVertex *, 4> &q : quads.quads())
    m.mesh.elements.push_back(
      {pointOf(q[0], gf, m, index), pointOf(q[1], gf, m, index),
       pointOf(q[2], gf, m, index), pointOf(q[3], gf, m, index)});
  m.own = quads.releaseNodes();
  for(MVertex *v : m.own) pool.own(v);
  m.status = GFace::DONE;
  // oriented first, numbered after, as a take of gf's mesh does it
  quadflowOrientMesh(gf, m);
  quadflowCanonicalOrder(m);
  return m;
}

void quadflowAdoptNewNodes(GFace *gf, QuadflowSurfaceMesh &m,
                           QuadflowNodePool &pool)
{
  std::vector<char> used(m.vertices.size(), 0);
  for(const auto &e : m.mesh.elements)
    for(int k = 0; k < quadflow::corner_count(e); k++) used[e[k]] = 1;
  for(std::size_t i = 0; i < m.vertices.size(); i++) {
    if(m.vertices[i] || !used[i]) continue;
    const Eigen::Vector3d &p = m.mesh.points[i];
    const Eigen::Vector2d &uv = m.mesh.params[i];
    MVertex *v = new MFaceVertex(p.x(), p.y(), p.z(), gf, uv.x(), uv.y());
    pool.own(v);
    m.vertices[i] = v;
    m.own.push_back(v);
  }
}

void quadflowCommitMesh(GFace *gf, const QuadflowSurfaceMesh &m,
                        QuadflowNodePool &pool)
{
  if(gf->getNumMeshElements() || !gf->mesh_vertices.empty()) gf->deleteMesh();
  for(std::size_t i = 0; i < m.vertices.size(); i++) {
    MVertex *v = m.vertices[i];
    if(!v || m.mesh.locked[i] || v->onWhat() != gf) continue;
    const Eigen::Vector3d &p = m.mesh.points[i];
    v->setXYZ(p.x(), p.y(), p.z());
    v->setParameter(0, m.mesh.params[i].x());
    v->setParameter(1, m.mesh.params[i].y());
  }
  gf->mesh_vertices = m.own;
  for(int k : gmshElementOrder(m.mesh)) {
    const auto &e = m.mesh.elements[k];
    MVertex *n[4];
    for(int j = 0; j < quadflow::corner_count(e); j++) n[j] = m.vertices[e[j]];
    if(e[3] < 0)
      gf->triangles.push_back(new MTriangle(n[0], n[1], n[2]));
    else
      gf->quadrangles.push_back(new MQuadrangle(n[0], n[1], n[2], n[3]));
  }
  for(MElement *p : m.polygons) gf->polygons.push_back((MPolygon *)p);
  gf->meshStatistics.status = (GEntity::MeshGenerationStatus)m.status;
  pool.release(m.own, m.polygons);
  gf->deleteVertexArrays();
  gf->model()->destroyMeshCaches();
}

void quadflowOrientMesh(GFace *gf, QuadflowSurfaceMesh &m)
{
  // as orientMeshGFace: periodic copies and discrete surfaces stay as they are
  if(m.mesh.elements.empty() && m.polygons.empty()) return;
  if(gf->getMeshMaster() != gf || gf->isFullyDiscrete() ||
     gf->geomType() == GEntity::BoundaryLayerSurface) {
    if(gf->meshAttributes.reverseMesh)
      for(auto &e : m.mesh.elements) e = reversed(e);
    return;
  }
  const std::vector<int> order = gmshElementOrder(m.mesh);
  int orientation = 0;
  for(bool fromNodes : {true, false}) {
    for(int k : order) {
      const auto &e = m.mesh.elements[k];
      SVector3 normal;
      if(!surfaceNormalAt(gf, m, e, fromNodes, normal)) continue;
      const Eigen::Vector3d &a = m.mesh.points[e[0]], &b = m.mesh.points[e[1]],
                            &c = m.mesh.points[e[2]];
      double n[3];
      normal3points(a.x(), a.y(), a.z(), b.x(), b.y(), b.z(), c.x(), c.y(),
                    c.z(), n);
      orientation = dot(SVector3(n[0], n[1], n[2]), normal) > 0. ? 1 : -1;
      break;
    }
    if(orientation) break;
  }
  // a surface whose orientation cannot be told stays as it is (without
  // boundary layers, Gmsh says nothing either); the user's reversal applies
  // after the CAD's
  const bool reverse =
    (orientation < 0) != (gf->meshAttributes.reverseMesh != 0);
  if(!reverse) return;
  for(auto &e : m.mesh.elements) e = reversed(e);
  for(MElement *p : m.polygons) p->reverse();
}

quadflow::CandidateQuality quadflowMeasure(const QuadflowSurfaceMesh &m)
{
  quadflow::CandidateQuality q;
  for(int k : gmshElementOrder(m.mesh)) {
    const auto &e = m.mesh.elements[k];
    (e[3] < 0 ? q.triangles : q.quads)++;
    const double s = elementQuality(m.mesh.points, e);
    q.min_sicn = std::min(q.min_sicn, s);
    q.sum_sicn += s;
  }
  for(MElement *p : m.polygons) {
    const double s = sicnOrInvalid(p->minSICNShapeMeasure());
    q.min_sicn = std::min(q.min_sicn, s);
    q.sum_sicn += s;
  }
  return q;
}

quadflow::CandidateQuality quadflowMeasureFace(GFace *gf)
{
  quadflow::CandidateQuality q;
  for(std::size_t i = 0; i < gf->getNumMeshElements(); i++) {
    MElement *e = gf->getMeshElement(i);
    const int n = (int)e->getNumVertices();
    double s;
    if(e->getType() == TYPE_TRI || e->getType() == TYPE_QUA) {
      std::vector<Eigen::Vector3d> points;
      for(int k = 0; k < n; k++) {
        const MVertex *v = e->getVertex(k);
        points.emplace_back(v->x(), v->y(), v->z());
      }
      (n == 3 ? q.triangles : q.quads)++;
      s = elementQuality(points, {0, 1, 2, n == 4 ? 3 : -1});
    }
    else
      s = sicnOrInvalid(e->minSICNShapeMeasure());
    q.min_sicn = std::min(q.min_sicn, s);
    q.sum_sicn += s;
  }
  return q;
}

double quadflowMeanSICN(const quadflow::CandidateQuality &q)
{
  return q.elements() ? q.sum_sicn / q.elements() : 0.;
}

quadflow::SurfaceGeometry quadflowGeometry(GFace *gf, QuadflowSurfaceMesh &m)
{
  // A plane's normal is the same everywhere: taken once, at the centre of an
  // element. Gmsh's built-in plane surfaces work it out from the boundary's
  // winding around the point asked about, which is slow and warns ("Could not
  // orient normal") at a point off the surface, in a hole.
  bool plane = gf->geomType() == GEntity::Plane && !m.mesh.elements.empty();
  SVector3 planeNormal(0., 0., 0.);
  if(plane) {
    const auto &e = m.mesh.elements[0];
    const int k = quadflow::corner_count(e);
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for(int j = 0; j < k; j++) c += m.mesh.params[e[j]] / k;
    planeNormal = gf->normal(SPoint2(c.x(), c.y()));
    plane = planeNormal.norm() > 0.;
  }
  quadflow::SurfaceGeometry surface;
  surface.normal = [gf, plane, planeNormal](const Eigen::Vector2d &uv) {
    const SVector3 n =
      plane ? planeNormal : gf->normal(SPoint2(uv.x(), uv.y()));
    return Eigen::Vector3d(n.x(), n.y(), n.z());
  };
  surface.project = [gf](const Eigen::Vector3d &p, const Eigen::Vector2d &guess,
                         Eigen::Vector3d &closest, Eigen::Vector2d &uv) {
    return project(gf, p, guess, closest, uv);
  };
  surface.closest = [gf](const Eigen::Vector3d &p, Eigen::Vector3d &closest,
                         Eigen::Vector2d &uv) {
    return projectAnywhere(gf, p, closest, uv);
  };
  for(std::size_t i = 0; i < m.mesh.points.size(); i++)
    m.mesh.normals[i] = surface.normal(m.mesh.params[i]);
  return surface;
}

void quadflowCanonicalOrder(QuadflowSurfaceMesh &m)
{
  quadflow::MixedMesh &mesh = m.mesh;
  std::vector<int> renumbered(mesh.points.size(), -1);
  QuadflowSurfaceMesh c;
  c.own = m.own;
  c.polygons = m.polygons;
  c.status = m.status;
  for(int k : gmshElementOrder(mesh)) {
    std::array<int, 4> e = mesh.elements[k];
    for(int j = 0; j < quadflow::corner_count(e); j++) {
      int &to = renumbered[e[j]];
      if(to < 0) {
        to = (int)c.vertices.size();
        c.vertices.push_back(m.vertices[e[j]]);
        c.mesh.points.push_back(mesh.points[e[j]]);
        c.mesh.params.push_back(mesh.params[e[j]]);
        c.mesh.normals.push_back(mesh.normals[e[j]]);
        c.mesh.locked.push_back(mesh.locked[e[j]]);
      }
      e[j] = to;
    }
    c.mesh.elements.push_back(e);
  }
  m = std::move(c);
}

QuadflowFinished quadflowFinish(GFace *gf, const QuadflowSurfaceMesh &m,
                                const quadflow::SurfaceFinishOptions &options,
                                QuadflowNodePool &pool)
{
  QuadflowFinished f{m, {}};
  quadflowCanonicalOrder(f.mesh);
  if(!f.mesh.polygons.empty()) {
    f.report.error = "polygons";
    return f;
  }
  const quadflow::SurfaceGeometry surface = quadflowGeometry(gf, f.mesh);
  const std::vector<std::array<int, 4>> elements = f.mesh.mesh.elements;
  f.report = quadflow::finish_surface(f.mesh.mesh, surface, options);
  if(!f.report.error.empty()) return f;
  // elements the stages did not change stay as they were listed, each from
  // the same first node (the stages may list them otherwise), so that Gmsh's
  // measure, which depends on the first three nodes, does not change either
  if(!f.report.elements_changed()) f.mesh.mesh.elements = elements;
  // the points the stages made get Gmsh nodes now, kept or not: Gmsh numbers
  // nodes as they are made, and its Delaunay meshers depend on the numbers'
  // values, not only their order (a ring of presse_asm was triangulated
  // otherwise when a finish that was not kept had made no node)
  f.mesh.vertices.resize(f.mesh.mesh.points.size(), nullptr);
  f.mesh.own = withoutNodes(
    f.mesh.own, removedNodes(f.mesh, f.report.removal.nodes_removed));
  quadflowAdoptNewNodes(gf, f.mesh, pool);
  quadflowOrientMesh(gf, f.mesh);
  return f;
}
