// quadflow - one surface, one way: candidates made (a pattern, then the
// fallback chain of Gmsh methods), each taken out of the surface once and
// finished on data, the choice asked of the core's rule, the kept one polished
// and committed once
// SPDX-License-Identifier: GPL-2.0-or-later

#ifndef QUADFLOW_SURFACE_H
#define QUADFLOW_SURFACE_H

class GFace;
struct QuadflowRun;

// Meshes gf (its curves meshed) with quadflow, recording what it did in run.
// guidingField: PoP's guiding field exists and covers gf (PoP is then the
// first method of the chain).
void quadflowMeshSurface(GFace *gf, bool print, QuadflowRun &run,
                         bool guidingField);

// Meshes gf with a concrete Gmsh algorithm and recombination flag, through
// Gmsh's own per-surface mesher, changing only gf's own attributes for the
// time being (no lock, the model's background field as it is).
void quadflowMeshSurfaceWith(GFace *gf, int algorithm, bool recombine,
                             bool print);

// One lock for the Gmsh meshers quadflow calls from Mesh2D's parallel loop.
// Recursive, should a Gmsh mesher mesh another quadflow surface from inside
// (its meshGFace would come back here on the same thread).
class QuadflowGmshLock {
public:
  QuadflowGmshLock();
  ~QuadflowGmshLock();
  QuadflowGmshLock(const QuadflowGmshLock &) = delete;
  QuadflowGmshLock &operator=(const QuadflowGmshLock &) = delete;
};

#endif
