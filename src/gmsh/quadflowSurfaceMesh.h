// quadflow - a surface's mesh as data: taken out of a GFace once, worked on by
// the core's stages, measured and compared, and written back once
// SPDX-License-Identifier: GPL-2.0-or-later

#ifndef QUADFLOW_SURFACE_MESH_H
#define QUADFLOW_SURFACE_MESH_H

#include <vector>

#include "quadflow/method_choice.h"
#include "quadflow/mixed_mesh.h"
#include "quadflow/surface_finish.h"
#include "quadflow/surface_smoother.h"

class GFace;
class MElement;
class MVertex;
class QuadflowPatternQuads;

// The Gmsh objects that the candidate meshes of one surface refer to, owned
// here from the moment a mesh is taken out of the surface until it is
// committed back: whatever no committed mesh uses is deleted with the pool.
class QuadflowNodePool {
public:
  QuadflowNodePool() = default;
  QuadflowNodePool(const QuadflowNodePool &) = delete;
  QuadflowNodePool &operator=(const QuadflowNodePool &) = delete;
  ~QuadflowNodePool();
  void own(MVertex *v) { _vertices.push_back(v); }
  void own(MElement *e) { _elements.push_back(e); }
  // gives up the objects a committed mesh hands to its surface
  void release(const std::vector<MVertex *> &vertices,
               const std::vector<MElement *> &elements);

private:
  std::vector<MVertex *> _vertices;
  std::vector<MElement *> _elements;
};

// One candidate mesh of a surface, a value. Points are numbered as Gmsh's
// element lists would number them on a fresh import (triangles first, each
// node where it first appears), so that a stage sees the same mesh whether it
// follows another stage or a write-back.
struct QuadflowSurfaceMesh {
  quadflow::MixedMesh mesh; // points, params, elements, locked, normals
  std::vector<MVertex *> vertices; // #N: each point's Gmsh node; nullptr for
                                   // a point a stage made
  std::vector<MVertex *> own; // the surface's own nodes, in its order (also
                              // those no element uses)
  std::vector<MElement *> polygons; // kept as they are (no stage takes them)
  int status = 0; // the surface's meshing status (GFace::DONE, ...)
};

// Takes the mesh of gf out of it (gf is left without mesh), oriented first as
// Gmsh orients a surface's mesh at the end of meshing.
QuadflowSurfaceMesh quadflowTakeMesh(GFace *gf, QuadflowNodePool &pool);

// A pattern mesher's quads as a candidate of gf, numbered and oriented as
// quadflowTakeMesh would leave them had they been written into gf; their nodes
// handed to the pool. gf is not touched.
QuadflowSurfaceMesh quadflowPatternCandidate(GFace *gf,
                                             QuadflowPatternQuads &quads,
                                             QuadflowNodePool &pool);

// Writes a candidate back into gf, which must hold no mesh: interior nodes
// moved, nodes the stages made created, nodes they removed left to the pool.
void quadflowCommitMesh(GFace *gf, const QuadflowSurfaceMesh &m,
                        QuadflowNodePool &pool);

// Gives the nodes that a kept finish made (points without a Gmsh node that an
// element uses) Gmsh nodes of gf, owned by the pool until committed, listed
// after the surface's other nodes as a write-back lists them.
void quadflowAdoptNewNodes(GFace *gf, QuadflowSurfaceMesh &m,
                           QuadflowNodePool &pool);

// Reverses every element when the mesh faces away from gf's normal, judged as
// Gmsh's orientMeshGFace judges it (the first element with a node inside the
// surface, else the first whose parameters are known).
void quadflowOrientMesh(GFace *gf, QuadflowSurfaceMesh &m);

// The candidate's quality as the user gets it: Gmsh's minSICN of each element,
// a quad measured in both node orders, a quad whose corners are too warped to
// measure counted as degenerate (quadflowCornerSine).
quadflow::CandidateQuality quadflowMeasure(const QuadflowSurfaceMesh &m);

// The same measure of the mesh gf holds (the same in either orientation).
quadflow::CandidateQuality quadflowMeasureFace(GFace *gf);

// The mean SICN of a measured mesh, for the log (0 with no element).
double quadflowMeanSICN(const quadflow::CandidateQuality &q);

// The surface as the core's stages see it (projection from a guess, from
// anywhere, the normal), with the normals of the candidate's nodes set from
// it.
quadflow::SurfaceGeometry quadflowGeometry(GFace *gf, QuadflowSurfaceMesh &m);

// A candidate in Gmsh's order: triangles before quads, each in its order, and
// points numbered where they first appear (points no element uses dropped),
// as a write-back and a fresh import would leave it.
void quadflowCanonicalOrder(QuadflowSurfaceMesh &m);

// The core's stages (quadflow::finish_surface) on a copy of a candidate, in
// Gmsh's order; the copy comes back oriented like the surface, without the
// nodes the stages removed and with Gmsh nodes (owned by the pool) for those
// they made, ready to be measured, with the stages' report (error set when
// they did nothing).
struct QuadflowFinished {
  QuadflowSurfaceMesh mesh;
  quadflow::SurfaceFinishReport report;
};
QuadflowFinished quadflowFinish(GFace *gf, const QuadflowSurfaceMesh &m,
                                const quadflow::SurfaceFinishOptions &options,
                                QuadflowNodePool &pool);

// After a finish that is not kept: the nodes it had removed listed last among
// the surface's nodes, as the adapter's former write-back and undo left them.
// No stage reads this order; it keeps the written meshes byte-identical to
// those of the former adapter (scripts/same_meshes.py).
void quadflowListRemovedLast(const QuadflowFinished &f, QuadflowSurfaceMesh &m);

#endif
