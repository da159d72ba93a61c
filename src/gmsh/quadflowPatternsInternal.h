// quadflow - what the pattern meshers share (quadflowPatterns.cpp: the
// catalogue, loops and disk patterns; quadflowPatternsPeriodic.cpp: tubes,
// tori, cones; quadflowPatternsRound.cpp: spheres, rings;
// quadflowPatternPrediction.cpp: the prediction from the CAD). Internal to the
// adapter.
// SPDX-License-Identifier: GPL-2.0-or-later

#ifndef QUADFLOW_PATTERNS_INTERNAL_H
#define QUADFLOW_PATTERNS_INTERNAL_H

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "GEdgeLoop.h"
#include "GPoint.h"
#include "SPoint2.h"
#include "SVector3.h"
#include "quadflowPatterns.h"
#include "quadflow/pattern.h"
#include "quadflow/pattern_catalogue.h"
#include "quadflow/pattern_mesh.h"

class GEdge;
class GFace;
class MVertex;

namespace qfp {

  // One oriented curve of the loop and its nodes, from its start to its end
  // (end excluded).
  struct LoopCurve {
    GEdge *ge;
    int sign;
    std::vector<MVertex *> nodes;
  };

  // One boundary loop of a face: its nodes counter-clockwise in the parameter
  // plane (in the loop's own sense: a hole's loop too), their parameters, and
  // its corners.
  struct LoopShape {
    std::vector<MVertex *> nodes;
    std::vector<Eigen::Vector2d> uv;
    std::vector<int> convex, reflex; // positions in nodes, ascending
    std::vector<double> convexTurn; // each convex corner's turn (radians)
    int poles = 0; // degenerate curves (points of the loop)
    double area = 0.; // |signed area| in the parameter plane
  };

  // the built-in catalogue, read once
  const quadflow::CatalogueReading &catalogue();
  // the nodes of a curve in the order of its parameter, end points included
  bool curveNodes(GEdge *ge, std::vector<MVertex *> &nodes);
  // the nodes' positions, in order
  std::vector<Eigen::Vector3d> positions(const std::vector<MVertex *> &nodes);
  SVector3 unit(const SVector3 &v);
  SVector3 tangent(const LoopCurve &c, bool atEnd);
  SVector3 segment(MVertex *a, MVertex *b);
  SVector3 surfaceNormal(GFace *gf, const SPoint2 &uv);
  double signedArea(const std::vector<SPoint2> &p);
  int cornerKind(SVector3 n, SVector3 tin, SVector3 tout, double orientation,
                 bool pole = false);
  // the loop's turn there, in radians, positive to its inside (cornerKind's)
  double cornerTurn(SVector3 n, SVector3 tin, SVector3 tout,
                    double orientation);
  const quadflow::Pattern *namedPattern(const std::string &name);
  bool addPatternMesh(GFace *gf, QuadflowPatternQuads &out,
                      const quadflow::PatternMesh &mesh,
                      std::vector<MVertex *> nodes,
                      const std::function<GPoint(int)> &point,
                      std::string &why);
  QuadflowPatternAttempt
  placePattern(GFace *gf, QuadflowPatternQuads &out, const quadflow::Pattern &p,
               const std::vector<int> &s, const std::vector<MVertex *> &loop,
               const std::vector<Eigen::Vector2d> &loopUV, int start,
               bool inSpace = false, bool append = false, double seconds = 0.);
  bool readLoop(GFace *gf, const GEdgeLoop &edgeLoop, LoopShape &shape,
                std::string &why);

  // quadflowPatternsPeriodic.cpp
  bool orientedCurveNodes(GEdge *ge, int sign,
                          std::vector<std::pair<MVertex *, double>> &out);
  QuadflowPatternAttempt meshCone(GFace *gf, QuadflowPatternQuads &out);
  QuadflowPatternAttempt meshPeriodicGrid(GFace *gf, QuadflowPatternQuads &out,
                                          const quadflow::SurfaceShape &shape);

  // quadflowPatternsRound.cpp
  GEdge *fullSphere(GFace *gf, SVector3 &centre, double &radius);
  QuadflowPatternAttempt meshSphere(GFace *gf, QuadflowPatternQuads &out,
                                    GEdge *seam, const SVector3 &c,
                                    double radius);
  QuadflowPatternAttempt meshSectors(
    GFace *gf, QuadflowPatternQuads &out, const std::vector<MVertex *> &Br,
    const std::vector<Eigen::Vector2d> &BrUV, const std::vector<MVertex *> &Ar,
    const std::vector<Eigen::Vector2d> &ArUV, const std::vector<int> &bi,
    const std::vector<int> &ai, std::vector<std::vector<MVertex *>> V,
    std::vector<std::vector<Eigen::Vector2d>> VUV, int Ns, bool closed);
  QuadflowPatternAttempt meshRing(GFace *gf, QuadflowPatternQuads &out);

} // namespace qfp

#endif
