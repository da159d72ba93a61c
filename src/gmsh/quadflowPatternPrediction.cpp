// quadflow - which surfaces will most likely take a pattern, from the CAD alone
// SPDX-License-Identifier: GPL-2.0-or-later

#include "quadflowPatternsInternal.h"
#include "quadflowParity.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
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
#include "quadflow/pattern_catalogue.h"
#include "quadflow/pattern_mesh.h"
#include "quadflow/surface_shape.h"

namespace qfp {

  // The corners of a loop from the CAD alone (no mesh yet): each curve sampled
  // in the parameter plane for the loop's orientation, the turns at the
  // junctions from the curves' tangents, as readLoop measures them on the mesh.
  // False when the loop cannot be read so.
  bool cadLoopCorners(GFace *gf, const GEdgeLoop &edgeLoop,
                      quadflow::LoopCorners &corners)
  {
    std::vector<LoopCurve> pieces; // without nodes: there is no mesh yet
    std::vector<SPoint2> polygon;
    std::vector<SPoint2> startUV; // of each piece, in the parameter plane
    for(const GEdgeSigned &es : edgeLoop) {
      GEdge *ge = es.getEdge();
      if(ge->degenerate(0)) continue; // a pole: a point of the loop
      const Range<double> r = ge->parBounds(0);
      const int samples = 8;
      std::vector<SPoint2> p;
      for(int k = 0; k < samples; k++) {
        const double t = r.low() + (r.high() - r.low()) * k / samples;
        p.push_back(ge->reparamOnFace(gf, t, 1));
      }
      p.push_back(ge->reparamOnFace(gf, r.high(), 1));
      if(es.getSign() < 0) std::reverse(p.begin(), p.end());
      startUV.push_back(p.front());
      polygon.insert(polygon.end(), p.begin(), p.end() - 1);
      pieces.push_back({ge, es.getSign(), {}});
    }
    if(pieces.empty() || polygon.size() < 3) return false;
    const double signed_ = signedArea(polygon);
    corners.area = std::abs(signed_);
    const double orientation = signed_ > 0. ? 1. : -1.;
    corners.convex = corners.reflex = 0;
    for(std::size_t k = 0; k < pieces.size(); k++) {
      const LoopCurve &in = pieces[(k + pieces.size() - 1) % pieces.size()],
                      &out = pieces[k];
      const Range<double> ri = in.ge->parBounds(0), ro = out.ge->parBounds(0);
      const SVector3 tin = tangent(in, true), tout = tangent(out, false);
      const SPoint2 at = startUV[k];
      SVector3 n = surfaceNormal(gf, at);
      if(norm(n) < 1e-14) {
        // a pole: the normals a little along the two curves
        const SPoint2 a =
          in.ge->reparamOnFace(gf,
                               in.sign > 0 ? 0.9 * ri.high() + 0.1 * ri.low() :
                                             0.9 * ri.low() + 0.1 * ri.high(),
                               1);
        const SPoint2 b = out.ge->reparamOnFace(
          gf,
          out.sign > 0 ? 0.9 * ro.low() + 0.1 * ro.high() :
                         0.9 * ro.high() + 0.1 * ro.low(),
          1);
        n = unit(surfaceNormal(gf, a)) + unit(surfaceNormal(gf, b));
      }
      if(norm(n) < 1e-14 || norm(tin) < 1e-14 || norm(tout) < 1e-14)
        return false;
      // without the tip rule: a face that is a pattern only with it (a sliver)
      // stays in the guiding field, whose sizes its neighbours' curves use
      const int kind = cornerKind(n, tin, tout, orientation);
      corners.convex += kind > 0;
      corners.reflex += kind < 0;
    }
    return true;
  }

  // Whether a surface will most likely get a pattern, from its CAD alone
  // (quadflow::likely_pattern on its shape and its loops' corners), or is left
  // out of the guiding field as one (a holed wall). The side counts are not
  // known yet.
  bool likelyPattern(GFace *gf)
  {
    if(gf->getMeshMaster() != gf) return true; // a copy of its master's mesh
    if(!gf->embeddedEdges().empty() || !gf->embeddedVertices().empty())
      return false;
    const quadflow::SurfaceShape shape = quadflowSurfaceShape(gf);
    std::vector<quadflow::LoopCorners> corners;
    if(quadflow::prediction_reads_corners(shape))
      for(const GEdgeLoop &l : gf->edgeLoops) {
        quadflow::LoopCorners c;
        if(!cadLoopCorners(gf, l, c)) return false;
        corners.push_back(c);
      }
    SVector3 centre;
    double radius;
    const bool round = shape.kind == quadflow::SurfaceKind::sphere &&
                       fullSphere(gf, centre, radius);
    return quadflow::likely_pattern(shape, corners, round);
  }

} // namespace qfp

using namespace qfp;

bool quadflowLikelyPattern(GFace *gf) { return likelyPattern(gf); }

bool quadflowLoopCorners(GFace *gf, const GEdgeLoop &loop,
                         quadflow::LoopCorners &corners)
{
  return cadLoopCorners(gf, loop, corners);
}

bool quadflowPatternsForEverySurface(GModel *m, int &surfaces)
{
  surfaces = 0;
  for(GFace *gf : m->getFaces()) {
    // a surface meshed by PoP or QQS itself needs the guiding field anyway
    if(gf->getMeshingAlgo() == ALGO_2D_PACK_PRLGRMS ||
       gf->getMeshingAlgo() == ALGO_2D_QUAD_QUASI_STRUCT)
      return false;
    if(gf->getMeshingAlgo() != ALGO_2D_QUADFLOW ||
       gf->meshAttributes.method == MESH_NONE)
      continue;
    surfaces++;
    if(gf->meshAttributes.method == MESH_TRANSFINITE) continue;
    if(gf->meshAttributes.extrude &&
       gf->meshAttributes.extrude->mesh.ExtrudeMesh)
      continue;
    if(!likelyPattern(gf)) return false;
  }
  return surfaces > 0;
}
