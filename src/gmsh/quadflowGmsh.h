// quadflow - the entry points Gmsh calls (see
// patches/0007-*.patch)
// SPDX-License-Identifier: GPL-2.0-or-later
//
// Everything here runs serially except quadflowMeshGFace, which Mesh2D calls
// per surface.

#ifndef QUADFLOW_GMSH_H
#define QUADFLOW_GMSH_H

#include <memory>

#include "quadflowHooks.h"

class GModel;
class GFace;

// True when quadflow meshes at least one surface of the model in this run: the
// global Mesh.Algorithm is 13 (ALGO_2D_QUADFLOW) or a surface has it as its own
// algorithm. False while the background mesh for the guiding field is being
// built.
bool quadflowIsActive(GModel *m);

// Whether meshGFace hands gf to quadflowMeshGFace: its algorithm is quadflow's,
// or the guiding field's background mesh is being made (Mesh.Algorithm is then
// Frontal-Delaunay for a while) and gf will be quadflow's by the global option.
bool quadflowTakesSurface(GFace *gf);

// Held by GenerateMesh around BuildBackgroundMeshAndGuidingField when quadflow
// is active: the guiding field (cross field and size map) that Packing of
// Parallelograms needs is built as for PoP itself, at quadflow's sizes (no
// later midpoint subdivision), and quadflow surfaces are meshed with plain
// triangles inside that build. Restores every option it changes.
class QuadflowGuidingFieldScope {
public:
  explicit QuadflowGuidingFieldScope(bool active);
  ~QuadflowGuidingFieldScope();
  QuadflowGuidingFieldScope(const QuadflowGuidingFieldScope &) = delete;
  QuadflowGuidingFieldScope &
  operator=(const QuadflowGuidingFieldScope &) = delete;

private:
  bool _active;
  int _algo2d, _recombineAll;
  double _start;
  // Gmsh's errors while it is built (a face with no interior edge has no
  // cross field: PoP is not tried there) are warnings
  std::unique_ptr<QuadflowDemotedErrorsOnEveryThread> _demoted;
  // and boundary recovery's curve splits capped per surface
  std::unique_ptr<QuadflowCappedCurveSplits> _capped;
};

// Held by GenerateMesh from before the guiding field to its end: with
// Mesh.QuadflowSubdivide, when quadflow meshes every surface and the curves are
// meshed in this call (ask >= 2, no 1D mesh yet), Mesh.MeshSizeFactor is
// doubled, so that quadflowAfterMesh2D's split of every quad into four gives
// the sizes asked for; the factor is put back there, or here at the latest.
// Where the split leaves an element invalid that the coarse mesh had not (the
// new nodes of a thin fillet's quads put on the CAD can fold them), the mesh
// is thrown away and GenerateMesh meshes the model again without the split.
class QuadflowCoarseScope {
public:
  QuadflowCoarseScope(GModel *m, int ask);
  ~QuadflowCoarseScope();
  // After Mesh2D: true when the split failed; the model's mesh is then deleted,
  // its background field put back, and the caller meshes it again (this
  // scope's GenerateMesh, called inside it, does not subdivide)
  bool meshAgainWithoutSplit(GModel *m);
  QuadflowCoarseScope(const QuadflowCoarseScope &) = delete;
  QuadflowCoarseScope &operator=(const QuadflowCoarseScope &) = delete;

private:
  // this scope doubled them (not the GenerateMesh that builds the guiding
  // field's background mesh inside the first)
  bool _started = false;
  bool _meshingAgain = false;
  int _backgroundField = 0; // the model's before this run's guiding field
};

// True for a surface quadflow left out of the background triangulation of the
// guiding field (it will most likely take a pattern): BuildBackgroundMeshAnd-
// GuidingField computes no cross field there, and Packing of Parallelograms is
// not tried on it.
bool quadflowLeftOutOfGuidingField(GFace *gf);

// Global pass at the top of Mesh2D, on the 1D mesh, before any quadflow surface
// is meshed.
void quadflowBeforeMesh2D(GModel *m);

// The per-surface dispatcher, called by meshGFace for surfaces whose algorithm
// is quadflow.
void quadflowMeshGFace(GFace *gf, bool print);

// Between two passes of Mesh2D's loop over surfaces, on one thread: repairs the
// parity of the surfaces found with an odd boundary (boundary recovery split a
// curve since the global pass), so that they and the surfaces along the split
// curves are meshed again in the next pass. Returns true when quadflow is
// active: the later passes, where Gmsh's boundary recovery may split curves
// (the first pass leaves such surfaces pending), then run on one thread, which
// keeps the mesh the same for any number of threads.
bool quadflowBetweenMesh2DPasses(GModel *m);

// Global post-pass at the end of Mesh2D: statistics of the quadflow surfaces.
void quadflowAfterMesh2D(GModel *m);

// OptimizeMesh(m, "QuadflowWinslow"), i.e.
// gmsh.model.mesh.optimize("QuadflowWinslow"): the Winslow smoother on every
// meshed surface of the model, whatever made its mesh; a surface whose minimum
// SICN would decrease, or that would get an invalid element, is left as it was.
void quadflowOptimizeMesh(GModel *m);

#endif
