// quadflow - the all-quad finish and the smoother, applied to a surface Gmsh
// has meshed
// SPDX-License-Identifier: GPL-2.0-or-later

#include "quadflowFinish.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "GFace.h"
#include "GModel.h"
#include "MQuadrangle.h"
#include "MTriangle.h"
#include "MVertex.h"
#include "GmshMessage.h"
#include "OS.h"
#include "quadflow/quality_polisher.h"
#include "quadflow/surface_smoother.h"
#include "quadflow/triangle_removal.h"

namespace {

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
    for(int it = 0; it < 12; it++) {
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

} // namespace

namespace {

  // replaces gf's elements by those of the node lists (nullptr in the last
  // slot: triangle)
  template <class Elements>
  void setElements(GFace *gf, const Elements &elements)
  {
    for(MTriangle *t : gf->triangles) delete t;
    for(MQuadrangle *q : gf->quadrangles) delete q;
    gf->triangles.clear();
    gf->quadrangles.clear();
    for(const auto &e : elements) {
      if(!e[3])
        gf->triangles.push_back(new MTriangle(e[0], e[1], e[2]));
      else
        gf->quadrangles.push_back(new MQuadrangle(e[0], e[1], e[2], e[3]));
    }
    gf->deleteVertexArrays();
    gf->model()->destroyMeshCaches();
  }

} // namespace

void quadflowKeepFinish(QuadflowFinishUndo &undo)
{
  for(MVertex *v : undo.removed) delete v;
  undo = QuadflowFinishUndo();
}

void quadflowUndoFinish(GFace *gf, QuadflowFinishUndo &undo)
{
  for(MVertex *v : undo.removed) gf->mesh_vertices.push_back(v);
  undo.removed.clear();

  for(std::size_t i = 0; i < undo.nodes.size(); i++) {
    const auto &p = undo.positions[i];
    undo.nodes[i]->setXYZ(p[0], p[1], p[2]);
    undo.nodes[i]->setParameter(0, p[3]);
    undo.nodes[i]->setParameter(1, p[4]);
  }
  if(undo.elementsChanged) setElements(gf, undo.elements);
  if(!undo.added.empty()) {
    std::unordered_set<MVertex *> added(undo.added.begin(), undo.added.end());
    std::vector<MVertex *> kept;
    for(MVertex *v : gf->mesh_vertices)
      if(!added.count(v)) kept.push_back(v);
    gf->mesh_vertices.swap(kept);
    for(MVertex *v : undo.added) delete v;
    undo.added.clear();
  }
}

QuadflowFinishReport quadflowFinishSurface(GFace *gf, bool removeTriangles,
                                           bool smooth, bool polish,
                                           QuadflowFinishUndo &undo,
                                           double timeBudget)
{
  QuadflowFinishReport report;
  undo = QuadflowFinishUndo();
  const double start = TimeOfDay();
  // what is left of the time budget for the next stage (0: no limit)
  auto remaining = [&]() {
    return timeBudget > 0. ?
             std::max(1e-12, timeBudget - (TimeOfDay() - start)) :
             0.;
  };

  // the mesh as quadflow's core sees it
  quadflow::MixedMesh mesh;
  std::vector<MVertex *> nodes;
  std::unordered_map<MVertex *, int> index;
  auto node = [&](MVertex *v) {
    auto it = index.find(v);
    if(it != index.end()) return it->second;
    const int i = (int)nodes.size();
    index[v] = i;
    nodes.push_back(v);
    mesh.points.emplace_back(v->x(), v->y(), v->z());
    SPoint2 p;
    double u, w;
    const bool inside =
      v->onWhat() == gf && v->getParameter(0, u) && v->getParameter(1, w);
    if(inside)
      p = SPoint2(u, w);
    else if(!reparamMeshVertexOnFace(v, gf, p))
      p = gf->parFromPoint(SPoint3(v->x(), v->y(), v->z()));
    mesh.params.emplace_back(p.x(), p.y());
    mesh.normals.emplace_back(0., 0., 0.); // below, once the elements are known
    // nodes on curves, points and embedded entities stay where they are
    mesh.locked.push_back(!inside);
    return i;
  };
  for(MTriangle *t : gf->triangles)
    mesh.elements.push_back({node(t->getVertex(0)), node(t->getVertex(1)),
                             node(t->getVertex(2)), -1});
  for(MQuadrangle *q : gf->quadrangles)
    mesh.elements.push_back({node(q->getVertex(0)), node(q->getVertex(1)),
                             node(q->getVertex(2)), node(q->getVertex(3))});
  if(mesh.elements.empty() || !gf->polygons.empty()) {
    report.error = mesh.elements.empty() ? "no element" : "polygons";
    return report;
  }
  // A plane's normal is the same everywhere: taken once, at the centre of an
  // element. Gmsh's built-in plane surfaces work it out from the boundary's
  // winding around the point asked about, which is slow and warns ("Could not
  // orient normal") at a point off the surface, in a hole.
  bool plane = gf->geomType() == GEntity::Plane;
  SVector3 planeNormal(0., 0., 0.);
  if(plane) {
    const auto &e = mesh.elements[0];
    const int k = e[3] < 0 ? 3 : 4;
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for(int j = 0; j < k; j++) c += mesh.params[e[j]] / k;
    planeNormal = gf->normal(SPoint2(c.x(), c.y()));
    plane = planeNormal.norm() > 0.;
  }
  auto normalAt = [gf, plane, planeNormal](const Eigen::Vector2d &uv) {
    const SVector3 n =
      plane ? planeNormal : gf->normal(SPoint2(uv.x(), uv.y()));
    return Eigen::Vector3d(n.x(), n.y(), n.z());
  };
  for(std::size_t i = 0; i < mesh.points.size(); i++)
    mesh.normals[i] = normalAt(mesh.params[i]);

  quadflow::TriangleRemovalReport removal;
  removal.triangles_before = removal.triangles_left =
    quadflow::triangle_count(mesh);
  if(removeTriangles && removal.triangles_before > 0) {
    quadflow::TriangleRemovalOptions options;
    options.time_budget = timeBudget;
    removal = quadflow::remove_triangles(mesh, options);
    report.outOfTime = removal.out_of_time;
    if(!removal.error.empty()) {
      report.error = removal.error;
      return report;
    }
  }
  else if(smooth) {
    // a polish alone keeps the elements as they are: it runs on a mesh that was
    // finished already, and the repairs there would make it another mesh
    removal = quadflow::repair_frozen_corners(mesh);
    if(!removal.error.empty()) {
      report.error = removal.error;
      return report;
    }
  }
  report.cornersRepaired = removal.corners_repaired;

  report.nodesRemoved = (int)removal.nodes_removed.size();
  // removed nodes stay where they are and are taken out of the surface below
  for(int i : removal.nodes_removed) mesh.locked[i] = 1;
  report.trianglesBefore = removal.triangles_before;
  report.mergedPairs = removal.merged_pairs;
  report.trianglesLeft = removal.triangles_left;
  report.chords = removal.chords;
  report.nodesAdded = removal.nodes_added;
  // the chords' nodes, placed at the middle of what they split: onto the
  // surface
  for(std::size_t i = nodes.size(); i < mesh.points.size(); i++) {
    const Eigen::Vector3d p = mesh.points[i];
    Eigen::Vector3d closest;
    Eigen::Vector2d uv;
    bool found = project(gf, p, mesh.params[i], closest, uv);
    // the guess may be far off (the mean of parameters on either side of a
    // seam, when every node around is on a curve): Gmsh's global projection
    // then, if it lands closer
    const SPoint2 g = gf->parFromPoint(SPoint3(p.x(), p.y(), p.z()));
    const GPoint q = gf->point(g);
    const Eigen::Vector3d global(q.x(), q.y(), q.z());
    if(q.succeeded() && global.allFinite() &&
       (!found || (global - p).norm() < (closest - p).norm())) {
      closest = global;
      uv = Eigen::Vector2d(g.x(), g.y());
      found = true;
    }
    if(!found) continue;
    mesh.points[i] = closest;
    mesh.params[i] = uv;
    mesh.normals[i] = normalAt(uv);
  }
  if(removal.reoriented > 0)
    Msg::Debug("Quadflow: surface %d: %d elements listed backwards reversed",
               gf->tag(), removal.reoriented);
  if(removal.pillows > 0)
    Msg::Debug("Quadflow: surface %d: %d triangles listed twice at a node of "
               "no other element (a cone's apex) replaced",
               gf->tag(), removal.pillows);
  int locked = 0;
  for(char l : mesh.locked) locked += l;
  Msg::Debug(
    "Quadflow: surface %d: finish on %zu nodes (%d on curves or points), "
    "%d triangles: %d pairs merged, %d chords (%d nodes added), %d left, %d "
    "corners split, %zu nodes removed",
    gf->tag(), mesh.points.size(), locked, removal.triangles_before,
    removal.merged_pairs, removal.chords, removal.nodes_added,
    removal.triangles_left, removal.corners_repaired,
    removal.nodes_removed.size());

  quadflow::SurfaceGeometry surface;
  surface.project = [gf](const Eigen::Vector3d &p, const Eigen::Vector2d &guess,
                         Eigen::Vector3d &closest, Eigen::Vector2d &uv) {
    return project(gf, p, guess, closest, uv);
  };
  surface.normal = normalAt;
  if(smooth) {
    quadflow::SurfaceSmoothingOptions smoothing;
    smoothing.time_budget = remaining(); // what the triangle removal left of it
    const quadflow::SurfaceSmoothingReport s =
      quadflow::smooth_on_surface(mesh, surface, smoothing);
    report.outOfTime = report.outOfTime || s.out_of_time;
    report.patches = s.patches;
    report.patchesRejected = s.patches_rejected;
    report.minBefore = s.min_quality_before;
    report.minAfter = s.min_quality_after;
    Msg::Debug("Quadflow: surface %d: smoothing: %d sweeps, %d patches (%d "
               "undone), %d nodes moved, min %g -> %g (%.3g s)",
               gf->tag(), s.sweeps, s.patches, s.patches_rejected,
               s.nodes_moved, s.min_quality_before, s.min_quality_after,
               TimeOfDay() - start);
  }
  if(polish) {
    quadflow::PolishOptions polishing;
    polishing.time_budget = remaining();
    const quadflow::PolishReport p =
      quadflow::polish_worst_elements(mesh, surface, polishing);
    report.outOfTime = report.outOfTime || p.out_of_time;
    report.polishedNodes = p.nodes_moved;
    Msg::Debug("Quadflow: surface %d: polish: %d sweeps, %d moves of %d "
               "nodes, min SICN %g -> %g (%.3g s)",
               gf->tag(), p.sweeps, p.moves, p.nodes_moved, p.min_before,
               p.min_after, TimeOfDay() - start);
  }

  // back into Gmsh: the interior nodes' positions and parameters, then the
  // elements
  for(std::size_t i = 0; i < nodes.size(); i++) {
    if(mesh.locked[i]) continue;
    MVertex *v = nodes[i];
    double u = 0., w = 0.;
    v->getParameter(0, u);
    v->getParameter(1, w);
    undo.nodes.push_back(v);
    undo.positions.push_back({v->x(), v->y(), v->z(), u, w});
    v->setXYZ(mesh.points[i].x(), mesh.points[i].y(), mesh.points[i].z());
    v->setParameter(0, mesh.params[i].x());
    v->setParameter(1, mesh.params[i].y());
  }
  std::vector<char> gone(mesh.points.size(), 0);
  for(int i : removal.nodes_removed) gone[i] = 1;
  if(!removal.nodes_removed.empty()) {
    for(int i : removal.nodes_removed)
      if(i < (int)nodes.size()) undo.removed.push_back(nodes[i]);
    std::vector<MVertex *> kept;
    for(MVertex *v : gf->mesh_vertices) {
      auto it = index.find(v);
      if(it == index.end() || !gone[it->second]) kept.push_back(v);
    }
    gf->mesh_vertices.swap(kept);
  }
  // the chords' nodes become nodes of the surface
  for(std::size_t i = nodes.size(); i < mesh.points.size(); i++) {
    if(gone[i]) { // no element uses it
      nodes.push_back(nullptr);
      continue;
    }
    MVertex *v = new MFaceVertex(mesh.points[i].x(), mesh.points[i].y(),
                                 mesh.points[i].z(), gf, mesh.params[i].x(),
                                 mesh.params[i].y());
    gf->mesh_vertices.push_back(v);
    undo.added.push_back(v);
    nodes.push_back(v);
  }
  if(removal.merged_pairs > 0 || removal.chords > 0 ||
     removal.corners_repaired > 0 || removal.reoriented > 0 ||
     removal.pillows > 0 || !removal.nodes_removed.empty()) {
    undo.elementsChanged = true;
    for(MTriangle *t : gf->triangles)
      undo.elements.push_back(
        {t->getVertex(0), t->getVertex(1), t->getVertex(2), nullptr});
    for(MQuadrangle *q : gf->quadrangles)
      undo.elements.push_back(
        {q->getVertex(0), q->getVertex(1), q->getVertex(2), q->getVertex(3)});
    std::vector<std::array<MVertex *, 4>> elements;
    for(const auto &e : mesh.elements)
      elements.push_back({nodes[e[0]], nodes[e[1]], nodes[e[2]],
                          e[3] < 0 ? nullptr : nodes[e[3]]});
    setElements(gf, elements);
  }
  report.seconds = TimeOfDay() - start;
  return report;
}
