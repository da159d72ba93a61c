// quadflow - a model meshed at twice the size, then every quad split into four
// (Mesh.QuadflowSubdivide), as the quasi-structured quad algorithm makes its
// structure on a coarse mesh: the irregular vertices stay where they were and
// the quads around them are four times as many
// SPDX-License-Identifier: GPL-2.0-or-later

#ifndef QUADFLOW_SUBDIVISION_H
#define QUADFLOW_SUBDIVISION_H

#include <cstddef>
#include <string>

class GModel;

// Subdivision halves every segment and every quad's sides: the sizes of the
// coarse mesh are this many times the model's
const double kQuadflowSplitFactor = 2.;

// Why the model cannot be meshed coarse and subdivided ("" when it can): every
// surface that is meshed must be quadflow's, none transfinite, extruded,
// discrete or a compound's part, no curve transfinite or extruded, since the
// split of every element would double the resolution those ask for.
std::string quadflowWhyNotSubdivided(GModel *m);

// True, once, when the scope doubled the sizes for this run: the sizes are then
// put back (the caller subdivides).
bool quadflowEndCoarseMesh();

// Says that the split left an invalid element on a surface whose coarse mesh
// had none: GenerateMesh then meshes the model again without the split
// (QuadflowCoarseScope::meshAgainWithoutSplit)
void quadflowSplitFailed();

// What quadflowSubdivide did
struct QuadflowSubdivided {
  std::size_t quadsBefore = 0, quadsAfter = 0;
  double seconds = 0.;
};

// Every element of the model split (Gmsh's RefineMesh: second-order nodes on
// the CAD, or straight with Mesh.SecondOrderLinear as Gmsh's own subdivision
// does, then four quads per quad, each curve segment in two)
QuadflowSubdivided quadflowSubdivide(GModel *m);

#endif
