// quadflow - patterns on periodic CAD surfaces: structured grids on tubes and
// tori, sectors around a cone's apex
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
#include "quadflow/cone_layout.h"
#include "quadflow/ring_layout.h"
#include "quadflow/pattern_catalogue.h"
#include "quadflow/pattern_mesh.h"

namespace qfp {

  // The nodes of an oriented curve of the loop with their parameters on the
  // curve, from its start to its end (both included), in the loop's direction.
  bool orientedCurveNodes(GEdge *ge, int sign,
                          std::vector<std::pair<MVertex *, double>> &out)
  {
    std::vector<MVertex *> nodes;
    if(!curveNodes(ge, nodes)) return false;
    const Range<double> r = ge->parBounds(0);
    out.clear();
    for(std::size_t k = 0; k < nodes.size(); k++) {
      double t = k == 0 ? r.low() : (k + 1 == nodes.size() ? r.high() : 0.);
      if(k > 0 && k + 1 < nodes.size()) nodes[k]->getParameter(0, t);
      out.emplace_back(nodes[k], t);
    }
    if(sign < 0) std::reverse(out.begin(), out.end());
    return true;
  }

  namespace {

    // The lateral face of a cone as meshCone reads it: the seam from the rim to
    // the apex, the rim from the seam's rim end around and back to it, both
    // with their parameters, and the developed plane (distance to the apex,
    // angle about it along the rim).
    struct ConeFace {
      GFace *gf = nullptr;
      QuadflowPatternQuads *out = nullptr; // the mesh being made
      // the loop from just after the apex: the seam to the rim, the rim, the
      // seam back
      std::vector<std::pair<GEdge *, int>> loop;
      GEdge *seam = nullptr;
      MVertex *apex = nullptr;
      SVector3 A; // the apex's position
      std::vector<std::pair<MVertex *, double>> seamNodes; // rim to apex
      int R = 0; // the seam's segments
      int Q = 1; // the parameter that is not periodic (dev.periodic is)
      double period = 0.;
      std::vector<MVertex *> rim; // rim[n] = rim[0]
      int n = 0; // the rim's segments
      std::vector<Eigen::Vector2d> seamUV;
      // the rim's (u, v) and the developed plane
      quadflow::ConeDevelopment dev;
      double theta = 0.; // the angle at the apex along the rim
      double apexAngle = 0.; // the same on a curve close to the apex

      SVector3 fromApex(MVertex *v) const
      {
        return SVector3(v->x(), v->y(), v->z()) - A;
      }
      double distance(MVertex *v) const { return fromApex(v).norm(); }
      // a developed point on the surface
      GPoint point(double r, double angle) const
      {
        const Eigen::Vector2d uv = quadflow::cone_uv(dev, r, angle);
        return gf->point(uv.x(), uv.y());
      }
    };

    double angleBetween(const SVector3 &d0, const SVector3 &d1)
    {
      return std::atan2(norm(crossprod(d0, d1)), dot(d0, d1));
    }

    // The loop from just after the apex (the degenerate curve), its seam and
    // the apex node, of a loop quadflow::classify_surface found a cone (one
    // degenerate curve, the seam on either side of it, the rim's curves once
    // each); why not, or "".
    std::string readConeLoop(ConeFace &c)
    {
      int apexAt = 0;
      for(const GEdgeSigned &es : c.gf->edgeLoops[0]) {
        if(es.getEdge()->degenerate(0)) apexAt = (int)c.loop.size();
        c.loop.emplace_back(es.getEdge(), es.getSign());
      }
      std::rotate(c.loop.begin(), c.loop.begin() + apexAt + 1, c.loop.end());
      c.loop.pop_back();
      c.seam = c.loop.front().first;
      GVertex *apexVertex = c.loop.front().second > 0 ?
                              c.seam->getBeginVertex() :
                              c.seam->getEndVertex();
      if(!apexVertex || apexVertex->mesh_vertices.empty())
        return "an apex without a node";
      c.apex = apexVertex->mesh_vertices[0];
      c.A = SVector3(c.apex->x(), c.apex->y(), c.apex->z());
      return "";
    }

    // The seam's nodes from the rim to the apex, and which parameter is
    // periodic: the one in which the seam's two parametric curves differ
    std::string readConeSeam(ConeFace &c)
    {
      if(!orientedCurveNodes(c.seam, -c.loop.front().second, c.seamNodes))
        return "a seam without a 1D mesh";
      if(c.seamNodes.back().first != c.apex) return "a seam not to the apex";
      c.R = (int)c.seamNodes.size() - 1;
      const Range<double> ts = c.seam->parBounds(0);
      const double tmid = 0.5 * (ts.low() + ts.high());
      const SPoint2 s1 = c.seam->reparamOnFace(c.gf, tmid, 1),
                    s2 = c.seam->reparamOnFace(c.gf, tmid, -1);
      const int P =
        std::abs(s1.x() - s2.x()) >= std::abs(s1.y() - s2.y()) ? 0 : 1;
      c.dev.periodic = P;
      c.Q = 1 - P;
      c.period = std::abs(P == 0 ? s1.x() - s2.x() : s1.y() - s2.y());
      if(!(c.period > 0.)) return "a seam with one parametric curve";
      return "";
    }

    // The rim, its periodic parameter unwrapped, and the seam's parameters on
    // either side: its periodic parameter as the rim's at its start (radial
    // line 0) or end (radial line k)
    std::string readConeRim(ConeFace &c)
    {
      std::vector<Eigen::Vector2d> &rimUV = c.dev.rim_uv;
      for(std::size_t k = 1; k + 1 < c.loop.size(); k++) {
        std::vector<std::pair<MVertex *, double>> nodes;
        if(!orientedCurveNodes(c.loop[k].first, c.loop[k].second, nodes))
          return "a rim curve without a 1D mesh";
        if(!c.rim.empty()) {
          if(c.rim.back() != nodes.front().first)
            return "a rim that does not join";
          c.rim.pop_back();
          rimUV.pop_back();
        }
        for(const auto &[v, t] : nodes) {
          const SPoint2 p = c.loop[k].first->reparamOnFace(c.gf, t, 1);
          c.rim.push_back(v);
          rimUV.emplace_back(p.x(), p.y());
        }
      }
      c.n = (int)c.rim.size() - 1;
      if(c.rim.front() != c.seamNodes.front().first ||
         c.rim.back() != c.rim.front())
        return "a rim that does not close at the seam";
      if(c.n < 4 || c.n % 2) return "an odd or too short rim";
      const int P = c.dev.periodic;
      for(int j = 1; j <= c.n; j++) {
        double &p = rimUV[j][P];
        p += c.period * std::round((rimUV[j - 1][P] - p) / c.period);
      }
      if(std::abs(std::abs(rimUV[c.n][P] - rimUV[0][P]) - c.period) >
         1e-6 * c.period)
        return "a rim that does not go once around";
      for(const auto &[v, t] : c.seamNodes) {
        const SPoint2 p = c.seam->reparamOnFace(c.gf, t, 1);
        c.seamUV.emplace_back(p.x(), p.y());
      }
      c.dev.apex_q = c.seamUV.back()[c.Q];
      return "";
    }

    // The angle at the apex itself: the rim seen from the apex, but on a curve
    // close to it (a dome's smooth pole gives 360 degrees there, its rim less)
    double angleNearApex(const ConeFace &c)
    {
      double angle = 0.;
      SVector3 previous;
      for(int j = 0; j <= c.n; j++) {
        Eigen::Vector2d uv = c.dev.rim_uv[j];
        uv[c.Q] = c.dev.apex_q + 0.02 * (uv[c.Q] - c.dev.apex_q);
        const GPoint g = c.gf->point(uv.x(), uv.y());
        const SVector3 d = SVector3(g.x(), g.y(), g.z()) - c.A;
        if(!g.succeeded() || !(d.norm() > 0.)) return c.theta;
        if(j) angle += angleBetween(previous, d);
        previous = d;
      }
      return angle;
    }

    // The developed plane: each rim node's distance to the apex and angle about
    // it, the whole angle along the rim and near the apex
    std::string developCone(ConeFace &c)
    {
      const std::string why = quadflow::develop_cone_rim(
        positions({c.apex}).front(), positions(c.rim), c.dev);
      if(!why.empty()) return why;
      c.theta = c.dev.psi[c.n];
      c.apexAngle = angleNearApex(c);
      return "";
    }

    // The radial lines from the rim (m = 0) to the apex (m = R) at the cuts,
    // their developed coordinates (distance, angle); the seam is the first and
    // the last. False when a node falls off the parametrization.
    bool coneRadialLines(const ConeFace &c, const std::vector<int> &cut,
                         std::vector<std::vector<MVertex *>> &line,
                         std::vector<std::vector<Eigen::Vector2d>> &developed)
    {
      const std::vector<double> &psi = c.dev.psi, &rho = c.dev.rho;
      const int k = (int)cut.size() - 1;
      line.assign(k + 1, {});
      developed.assign(k + 1, {});
      for(int i = 0; i <= k; i++) {
        const double along = psi[cut[i]];
        for(int m = 0; m <= c.R; m++) {
          MVertex *v = nullptr;
          if(m == c.R)
            v = c.apex;
          else if(m == 0)
            v = c.rim[cut[i]];
          else if(i == 0 || i == k)
            v = c.seamNodes[m].first;
          else {
            // as far down the generatrix as the seam's node m
            const double f = c.distance(c.seamNodes[m].first) / rho[0];
            v = c.out->addNode(c.gf, c.point(f * rho[cut[i]], along));
            if(!v) return false;
          }
          line[i].push_back(v);
          developed[i].emplace_back(m == c.R ? 0. : c.distance(v), along);
        }
      }
      return true;
    }

    // Sector i (apex, down line i, along the rim, up line i + 1) meshed with
    // tri3 as quadflow::cone_sector lays it out; false (why) when it cannot
    // be, the mesh made so far then cleared (addPatternMesh says why when the
    // pattern's nodes could not be added)
    bool
    meshConeSector(const ConeFace &c, const quadflow::Pattern &tri,
                   const std::vector<int> &cut, int i, bool reversed,
                   const std::vector<std::vector<MVertex *>> &line,
                   const std::vector<std::vector<Eigen::Vector2d>> &developed,
                   std::string &why)
    {
      std::vector<MVertex *> nodes;
      for(int m = c.R; m > 0; m--) nodes.push_back(line[i][m]);
      for(int j = cut[i]; j < cut[i + 1]; j++) nodes.push_back(c.rim[j]);
      for(int m = 0; m < c.R; m++) nodes.push_back(line[i + 1][m]);
      if(reversed) std::reverse(nodes.begin() + 1, nodes.end());
      const quadflow::ConeSector sector =
        quadflow::cone_sector(tri, c.dev, cut, i, reversed, developed);
      if(!sector.why.empty()) {
        c.out->clear();
        why = sector.why;
        return false;
      }
      const int first = sector.mesh.boundary_nodes;
      return addPatternMesh(
        c.gf, *c.out, sector.mesh, nodes,
        [&](int v) {
          const Eigen::Vector2d &uv = sector.uv[v - first];
          return c.gf->point(uv.x(), uv.y());
        },
        why);
    }
  } // namespace

  // The lateral face of a cone: one loop of a rim (closed, any curves), the
  // seam (twice) and the degenerate curve at the apex. Cut by k lines from the
  // rim to the apex (the seam one of them) into sectors, each meshed with tri3:
  // the apex gets k quads, each sector a node of valence 3. k follows the angle
  // at the apex (seen from it, on a curve close to it), about 85 degrees per
  // sector, at least 2, none more than half the way around the axis. Nodes
  // are placed by a harmonic map in the developed plane (distance to the apex,
  // angle about it), mapped back along the generatrices, where the parameter
  // plane squeezes the apex into a line. The steps, in order: the loop, the
  // seam, the rim, the developed plane, the cuts, the radial lines, the
  // sectors.
  QuadflowPatternAttempt meshCone(GFace *gf, QuadflowPatternQuads &out)
  {
    QuadflowPatternAttempt a;
    auto skip = [&](const std::string &why) {
      a.reason = "a cone: " + why;
      return a;
    };
    ConeFace c;
    c.gf = gf;
    c.out = &out;
    for(auto step : {readConeLoop, readConeSeam, readConeRim, developCone})
      if(const std::string why = step(c); !why.empty()) return skip(why);
    const std::vector<int> cut =
      quadflow::cone_cuts(c.dev.psi, c.apexAngle, c.R);
    if(cut.empty())
      return skip("a seam of " + std::to_string(c.R) +
                  " segments for a rim of " + std::to_string(c.n));
    const int k = (int)cut.size() - 1;
    const quadflow::Pattern *tri = namedPattern("tri3");
    if(!tri) return skip("no tri3 in the catalogue");

    out.clear();
    std::vector<std::vector<MVertex *>> line;
    std::vector<std::vector<Eigen::Vector2d>> developed;
    if(!coneRadialLines(c, cut, line, developed)) {
      out.clear();
      return skip("a node off the surface's parametrization");
    }
    const bool reversed = quadflow::cone_sectors_reversed(c.dev, c.seamUV);
    for(int i = 0; i < k; i++) {
      std::string why;
      if(!meshConeSector(c, *tri, cut, i, reversed, line, developed, why))
        return skip(why);
    }
    a.meshed = true;
    a.candidate = true;
    a.pattern = "cone of " + std::to_string(k) + " tri3";
    Msg::Debug("Quadflow: surface %d: cone, angle %g degrees at the apex (%g "
               "to the rim), %d sectors (rim %d, seam %d segments)",
               gf->tag(), c.apexAngle * 180. / M_PI, c.theta * 180. / M_PI, k,
               c.n, c.R);
    return a;
  }

  namespace {

    using SignedCurve = std::pair<GEdge *, int>;

    // The four sides of a tube or a torus face cut open along its seams: each
    // chain of curves with its nodes and, per node, the curve and parameter it
    // is at; which chains are seam occurrences; their parameters once both
    // parametric curves of each seam have been tried (uv)
    struct PeriodicSides {
      std::vector<std::vector<SignedCurve>> chains;
      std::vector<int> seamChain;
      std::vector<std::vector<std::pair<MVertex *, double>>> nodes;
      std::vector<std::vector<std::pair<GEdge *, double>>> curveOf;
      std::vector<std::vector<Eigen::Vector2d>> uv;
    };

    // the chains of curves of quadflow::classify_surface's tube or torus
    void periodicChains(GFace *gf, const quadflow::SurfaceShape &shape,
                        PeriodicSides &s)
    {
      std::vector<SignedCurve> loop;
      for(const GEdgeSigned &es : gf->edgeLoops[0])
        loop.emplace_back(es.getEdge(), es.getSign());
      for(const std::vector<int> &chain : shape.chains) {
        s.chains.emplace_back();
        for(int at : chain) s.chains.back().push_back(loop[at]);
      }
      // the seam occurrences: each may take either of the seam's two
      // parametric curves (periodicRectangle)
      s.seamChain = shape.seam_chains;
    }

    // The nodes of each chain, end to end; why not, or ""
    std::string periodicChainNodes(PeriodicSides &s)
    {
      s.nodes.assign(4, {});
      s.curveOf.assign(4, {});
      for(int c = 0; c < 4; c++)
        for(const auto &[ge, sign] : s.chains[c]) {
          std::vector<std::pair<MVertex *, double>> n;
          if(!orientedCurveNodes(ge, sign, n))
            return "a curve without a 1D mesh";
          if(!s.nodes[c].empty()) {
            if(s.nodes[c].back().first != n.front().first)
              return "a chain of curves that does not join";
            s.nodes[c].pop_back();
            s.curveOf[c].pop_back();
          }
          for(const auto &x : n) {
            s.nodes[c].push_back(x);
            s.curveOf[c].emplace_back(ge, x.second);
          }
        }
      for(int c = 0; c < 4; c++)
        if(s.nodes[c].size() < 2) return "a side without segments";
      for(int c = 0; c < 4; c++)
        if(s.nodes[c].back().first != s.nodes[(c + 1) % 4].front().first)
          return "chains that do not meet at their ends";
      return "";
    }

    // Parameters: both parametric curves of each seam occurrence tried until
    // the corners of the rectangle agree; false when none does
    bool periodicRectangle(GFace *gf, PeriodicSides &s)
    {
      s.uv.assign(4, {});
      const int combos = 1 << s.seamChain.size();
      for(int combo = 0; combo < combos; combo++) {
        for(int c = 0; c < 4; c++) {
          int dir = 1;
          for(std::size_t k = 0; k < s.seamChain.size(); k++)
            if(s.seamChain[k] == c) dir = (combo >> k & 1) ? -1 : 1;
          s.uv[c].clear();
          for(const auto &[ge, t] : s.curveOf[c]) {
            const SPoint2 p = ge->reparamOnFace(gf, t, dir);
            s.uv[c].emplace_back(p.x(), p.y());
          }
        }
        double size = 0.;
        for(int c = 0; c < 4; c++)
          for(const auto &p : s.uv[c])
            size = std::max(size, (p - s.uv[0][0]).norm());
        bool found = size > 0.;
        for(int c = 0; c < 4 && found; c++)
          found =
            (s.uv[c].back() - s.uv[(c + 1) % 4].front()).norm() <= 1e-6 * size;
        if(found) return true;
      }
      return false;
    }

    // A tube whose circles differ (the seam's two sides always agree): cut open
    // along the seam, it is a four-sided face with two equal opposite sides,
    // which quad4-u takes when the difference is even (the parity pass makes it
    // so); the seam's nodes close the mesh around. Around the tube: Ar the
    // first circle (chain 1), Br the second reversed (chain 3), both from the
    // seam's start side; V_0 the seam (chain 0), from Br[0] to Ar[0], and V_k
    // the seam's other side (chain 2 reversed), from Br's end to Ar's end;
    // sectors of one U each in between (spread_sector_differences, meshSectors)
    QuadflowPatternAttempt meshTubeSectors(GFace *gf, QuadflowPatternQuads &out,
                                           const PeriodicSides &s)
    {
      const int N = (int)s.nodes[0].size() - 1, M = (int)s.nodes[1].size() - 1;
      const int M3 = (int)s.nodes[3].size() - 1;
      std::vector<MVertex *> Ar, Br;
      std::vector<Eigen::Vector2d> ArUV(s.uv[1]),
        BrUV(s.uv[3].rbegin(), s.uv[3].rend());
      for(const auto &x : s.nodes[1]) Ar.push_back(x.first);
      for(auto it = s.nodes[3].rbegin(); it != s.nodes[3].rend(); ++it)
        Br.push_back(it->first);
      std::vector<int> bi = {0, M3}, ai = {0, M};
      quadflow::spread_sector_differences(bi, ai);
      const int k = (int)bi.size() - 1;
      std::vector<std::vector<MVertex *>> V(k + 1);
      std::vector<std::vector<Eigen::Vector2d>> VUV(k + 1);
      for(const auto &x : s.nodes[0]) V[0].push_back(x.first);
      VUV[0] = s.uv[0];
      for(auto it = s.nodes[2].rbegin(); it != s.nodes[2].rend(); ++it)
        V[k].push_back(it->first);
      VUV[k].assign(s.uv[2].rbegin(), s.uv[2].rend());
      QuadflowPatternAttempt made =
        meshSectors(gf, out, Br, BrUV, Ar, ArUV, bi, ai, V, VUV, N, false);
      if(!made.meshed) return made;
      made.pattern = k == 1 ? std::string("quad4-u on a tube") :
                              "quad4-u x" + std::to_string(k) + " on a tube";
      return made;
    }

    // The structured grid: bottom chain 0, right chain 1, top chain 2
    // reversed, left chain 3 reversed, its interior by transfinite
    // interpolation in the parameter plane; why not, or ""
    std::string meshPeriodicCells(GFace *gf, QuadflowPatternQuads &out,
                                  const PeriodicSides &s)
    {
      const int N = (int)s.nodes[0].size() - 1, M = (int)s.nodes[1].size() - 1;
      std::vector<Eigen::Vector2d> bottom = s.uv[0], right = s.uv[1],
                                   top(s.uv[2].rbegin(), s.uv[2].rend()),
                                   left(s.uv[3].rbegin(), s.uv[3].rend());
      const std::vector<Eigen::Vector2d> inner =
        quadflow::transfinite_interior(bottom, top, left, right);
      std::vector<MVertex *> grid((N + 1) * (M + 1), nullptr);
      auto at = [&](int i, int j) -> MVertex *& {
        return grid[j * (N + 1) + i];
      };
      for(int i = 0; i <= N; i++) {
        at(i, 0) = s.nodes[0][i].first;
        at(i, M) = s.nodes[2][N - i].first;
      }
      for(int j = 0; j <= M; j++) {
        at(N, j) = s.nodes[1][j].first;
        at(0, j) = s.nodes[3][M - j].first;
      }
      out.clear();
      for(int j = 1; j < M; j++)
        for(int i = 1; i < N; i++) {
          const Eigen::Vector2d &p = inner[(j - 1) * (N - 1) + i - 1];
          if(!(at(i, j) = out.addNode(gf, gf->point(p.x(), p.y())))) {
            out.clear();
            return "a node off the surface's parametrization";
          }
        }
      for(int j = 0; j < M; j++)
        for(int i = 0; i < N; i++)
          if(!out.addQuad(at(i, j), at(i + 1, j), at(i + 1, j + 1),
                          at(i, j + 1))) {
            out.clear();
            return "a degenerate cell (a side of one segment on a closed "
                   "curve)";
          }
      return "";
    }

  } // namespace

  // A face whose loop is four chains of curves (a, b, a', b'), where a and a'
  // have as many segments, and b and b': the lateral face of a cylinder (a, a'
  // its two circles, b and b' the two sides of its seam) or of a torus (two
  // seams): shape's tube or torus. Its mesh: the structured grid, by
  // transfinite interpolation in the parametric plane, where the seams are two
  // sides of a rectangle; a tube whose circles differ gets quad4-u sectors
  // (meshTubeSectors).
  QuadflowPatternAttempt meshPeriodicGrid(GFace *gf, QuadflowPatternQuads &out,
                                          const quadflow::SurfaceShape &shape)
  {
    QuadflowPatternAttempt a;
    auto skip = [&](const std::string &why) {
      a.reason = why;
      return a;
    };
    PeriodicSides s;
    periodicChains(gf, shape, s);
    if(std::string why = periodicChainNodes(s); !why.empty()) return skip(why);
    if(!periodicRectangle(gf, s))
      return skip("the seam's parametric curves do not close a rectangle");
    const int N = (int)s.nodes[0].size() - 1, M = (int)s.nodes[1].size() - 1;
    const int N2 = (int)s.nodes[2].size() - 1, M3 = (int)s.nodes[3].size() - 1;
    if(N2 != N || M3 != M) {
      if(s.seamChain.size() != 2 || N2 != N || (M3 - M) % 2)
        return skip("opposite sides with different segment counts (" +
                    std::to_string(N) + " and " + std::to_string(N2) + ", " +
                    std::to_string(M) + " and " + std::to_string(M3) + ")");
      return meshTubeSectors(gf, out, s);
    }
    if(std::string why = meshPeriodicCells(gf, out, s); !why.empty())
      return skip(why);
    a.meshed = true;
    a.pattern = s.seamChain.size() == 4 ? "periodic grid (torus)" :
                                          "periodic grid (tube)";
    return a;
  }

} // namespace qfp
