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

namespace qfp {

  // The corners of a loop from the CAD alone (no mesh yet): each curve sampled
  // in the parameter plane for the loop's orientation, the turns at the
  // junctions from the curves' tangents, as readLoop measures them on the mesh.
  // False when the loop cannot be read so.
  bool cadLoopCorners(GFace *gf, const GEdgeLoop &edgeLoop, int &convex,
                      int &reflex, double &area)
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
    area = std::abs(signed_);
    const double orientation = signed_ > 0. ? 1. : -1.;
    convex = reflex = 0;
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
      convex += kind > 0;
      reflex += kind < 0;
    }
    return true;
  }

  // Whether a surface will most likely get a pattern, from its CAD alone: a
  // disk with at most 5 convex corners and no reflex one, a tube, a torus or a
  // cone, a face with one smooth hole whose outer loop has no reflex corner.
  // The side counts are not known yet.
  bool likelyPattern(GFace *gf)
  {
    if(gf->getMeshMaster() != gf) return true; // a copy of its master's mesh
    if(!gf->embeddedEdges().empty() || !gf->embeddedVertices().empty())
      return false;
    if(gf->edgeLoops.size() == 1) {
      SVector3 centre;
      double radius;
      if(fullSphere(gf, centre, radius)) return true;
      std::map<GEdge *, int> count;
      bool degenerate = false;
      for(const GEdgeSigned &es : gf->edgeLoops[0]) {
        count[es.getEdge()]++;
        degenerate |= es.getEdge()->degenerate(0);
      }
      int seams = 0;
      for(const auto &c : count) seams += c.second == 2;
      if(seams == 1 && degenerate) {
        // a cone: a rim of any curves, the seam twice and the apex
        int apexes = 0;
        for(const auto &c : count) apexes += c.first->degenerate(0);
        return apexes == 1 && count.size() >= 3;
      }
      if(seams) {
        // a tube (A, S, B, S^-1) or a torus (S1, S2, S1^-1, S2^-1), chains of
        // one curve
        if(degenerate || gf->edgeLoops[0].count() != 4) return false;
        std::vector<GEdge *> l;
        for(const GEdgeSigned &es : gf->edgeLoops[0]) l.push_back(es.getEdge());
        return (l[0] == l[2] || l[1] == l[3]);
      }
      int convex, reflex;
      double area;
      if(!cadLoopCorners(gf, gf->edgeLoops[0], convex, reflex, area))
        return false;
      return reflex == 0 && convex <= 5;
    }
    if(gf->edgeLoops.size() == 2) {
      int convex[2], reflex[2];
      double area[2];
      for(int l = 0; l < 2; l++) {
        for(const GEdgeSigned &es : gf->edgeLoops[l])
          if(es.getEdge()->degenerate(0)) return false;
        if(!cadLoopCorners(gf, gf->edgeLoops[l], convex[l], reflex[l], area[l]))
          return false;
      }
      const int outer = area[0] >= area[1] ? 0 : 1, inner = 1 - outer;
      return reflex[outer] == 0 && convex[inner] == 0 && reflex[inner] == 0;
    }
    return false;
  }

} // namespace qfp

using namespace qfp;

bool quadflowLikelyPattern(GFace *gf) { return likelyPattern(gf); }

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
