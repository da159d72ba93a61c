// quadflow - the surfaces whose mesh the user's settings decide, with
// quadflow as their algorithm: transfinite grids (made of quads, as quadflow
// makes quads), extrusions (as their layers ask), discrete surfaces without a
// parametrization (their triangles kept, as Gmsh keeps them)
// SPDX-License-Identifier: GPL-2.0-or-later

#ifndef QUADFLOW_USER_SETTINGS_H
#define QUADFLOW_USER_SETTINGS_H

#include <string>
#include <vector>

#include "quadflow/mesh_statistics.h"

class GFace;
class GModel;

// Whether quadflow is gf's algorithm (its own or the model's) and gf is meshed
// at all (not `Mesh Surface{...} = none`)
bool quadflowMeshesSurface(GFace *gf);

// While it lives, the transfinite quadflow surfaces without Recombine are
// recombined (Gmsh's transfinite mesher then makes its grid of quads, as
// `Recombine Surface` asks), unless the user keeps triangles
// (Mesh.QuadflowAllQuad = 0); their attribute is put back at the end.
class QuadflowRecombinedTransfinite {
public:
  explicit QuadflowRecombinedTransfinite(GModel *m);
  ~QuadflowRecombinedTransfinite();
  QuadflowRecombinedTransfinite(const QuadflowRecombinedTransfinite &) = delete;
  QuadflowRecombinedTransfinite &
  operator=(const QuadflowRecombinedTransfinite &) = delete;

private:
  std::vector<GFace *> _faces;
};

// The quadflow surfaces that are discrete with no parametrization: nothing to
// put new nodes on, so they keep the triangles they were read with. One
// warning names them and says how to give them a parametrization.
std::vector<GFace *> quadflowDiscreteSurfaces(GModel *m, bool warn);

// The method name of a surface the dispatcher does not mesh, or "" when it does
std::string quadflowMethodOutsideDispatcher(GFace *gf);

// One Info line naming the surfaces that keep triangles because of the
// user's settings, grouped by the setting; one warning for each other surface
// that keeps triangles, saying why (SurfaceMeshReport::triangles_kept)
void quadflowPrintKeptTriangles(
  GModel *m, const std::vector<quadflow::SurfaceMeshReport> &reports);

#endif
