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

  // The lateral face of a cone: one loop of a rim (closed, any curves), the
  // seam (twice) and the degenerate curve at the apex. Cut by k lines from the
  // rim to the apex (the seam one of them) into sectors, each meshed with tri3:
  // the apex gets k quads, each sector a node of valence 3. k follows the angle
  // at the apex (seen from it, on a curve close to it), about 85 degrees per
  // sector, at least 2, none more than 53% of the way around the axis. Nodes
  // are placed by a harmonic map in the developed plane (distance to the apex,
  // angle about it), mapped back along the generatrices, where the parameter
  // plane squeezes the apex into a line.
  QuadflowPatternAttempt meshCone(GFace *gf)
  {
    QuadflowPatternAttempt a;
    auto skip = [&](const std::string &why) {
      a.reason = "a cone: " + why;
      return a;
    };
    std::vector<std::pair<GEdge *, int>> loop;
    std::map<GEdge *, int> count;
    int apexAt = -1;
    for(const GEdgeSigned &es : gf->edgeLoops[0]) {
      if(es.getEdge()->degenerate(0)) {
        if(apexAt >= 0) return skip("two degenerate curves");
        apexAt = (int)loop.size();
      }
      loop.emplace_back(es.getEdge(), es.getSign());
      count[es.getEdge()]++;
    }
    // from just after the apex: the seam to the rim, the rim, the seam back
    std::rotate(loop.begin(), loop.begin() + apexAt + 1, loop.end());
    loop.pop_back();
    if(loop.size() < 3 || loop.front().first != loop.back().first ||
       count[loop.front().first] != 2)
      return skip("not a rim, a seam and an apex");
    GEdge *seam = loop.front().first;
    for(std::size_t k = 1; k + 1 < loop.size(); k++)
      if(count[loop[k].first] != 1) return skip("a curve twice in the rim");
    GVertex *apexVertex =
      loop.front().second > 0 ? seam->getBeginVertex() : seam->getEndVertex();
    if(!apexVertex || apexVertex->mesh_vertices.empty())
      return skip("an apex without a node");
    MVertex *apex = apexVertex->mesh_vertices[0];
    const SVector3 A(apex->x(), apex->y(), apex->z());

    // the seam, from the rim to the apex, with its parameters on the curve
    std::vector<std::pair<MVertex *, double>> seamNodes;
    if(!orientedCurveNodes(seam, -loop.front().second, seamNodes))
      return skip("a seam without a 1D mesh");
    if(seamNodes.back().first != apex) return skip("a seam not to the apex");
    const int R = (int)seamNodes.size() - 1;
    // which parameter is periodic: the one in which the seam's two parametric
    // curves differ
    const Range<double> ts = seam->parBounds(0);
    const double tmid = 0.5 * (ts.low() + ts.high());
    const SPoint2 s1 = seam->reparamOnFace(gf, tmid, 1),
                  s2 = seam->reparamOnFace(gf, tmid, -1);
    const int P =
      std::abs(s1.x() - s2.x()) >= std::abs(s1.y() - s2.y()) ? 0 : 1;
    const int Q = 1 - P;
    const double period = std::abs(P == 0 ? s1.x() - s2.x() : s1.y() - s2.y());
    if(!(period > 0.)) return skip("a seam with one parametric curve");

    // the rim, from the seam's rim end around and back to it (rim[n] = rim[0]),
    // its periodic parameter unwrapped
    std::vector<MVertex *> rim;
    std::vector<Eigen::Vector2d> rimUV;
    for(std::size_t k = 1; k + 1 < loop.size(); k++) {
      std::vector<std::pair<MVertex *, double>> n;
      if(!orientedCurveNodes(loop[k].first, loop[k].second, n))
        return skip("a rim curve without a 1D mesh");
      if(!rim.empty()) {
        if(rim.back() != n.front().first)
          return skip("a rim that does not join");
        rim.pop_back();
        rimUV.pop_back();
      }
      for(const auto &[v, t] : n) {
        const SPoint2 p = loop[k].first->reparamOnFace(gf, t, 1);
        rim.push_back(v);
        rimUV.emplace_back(p.x(), p.y());
      }
    }
    const int n = (int)rim.size() - 1;
    if(rim.front() != seamNodes.front().first || rim.back() != rim.front())
      return skip("a rim that does not close at the seam");
    if(n < 4 || n % 2) return skip("an odd or too short rim");
    for(int j = 1; j <= n; j++) {
      double &p = rimUV[j][P];
      p += period * std::round((rimUV[j - 1][P] - p) / period);
    }
    if(std::abs(std::abs(rimUV[n][P] - rimUV[0][P]) - period) > 1e-6 * period)
      return skip("a rim that does not go once around");
    // the seam's parameters on either side: its periodic parameter as the
    // rim's at its start (radial line 0) or end (radial line k)
    std::vector<Eigen::Vector2d> seamUV;
    for(const auto &[v, t] : seamNodes) {
      const SPoint2 p = seam->reparamOnFace(gf, t, 1);
      seamUV.emplace_back(p.x(), p.y());
    }
    const double qApex = seamUV.back()[Q];

    // the developed plane: distance to the apex, angle about it along the rim
    auto fromApex = [&](MVertex *v) {
      return SVector3(v->x(), v->y(), v->z()) - A;
    };
    auto distance = [&](MVertex *v) { return fromApex(v).norm(); };
    auto angleBetween = [](const SVector3 &d0, const SVector3 &d1) {
      return std::atan2(norm(crossprod(d0, d1)), dot(d0, d1));
    };
    std::vector<double> psi(n + 1, 0.), rho(n + 1);
    for(int j = 0; j <= n; j++) {
      rho[j] = distance(rim[j]);
      if(!(rho[j] > 0.)) return skip("a rim node at the apex");
      if(j)
        psi[j] =
          psi[j - 1] + angleBetween(fromApex(rim[j - 1]), fromApex(rim[j]));
    }
    const double theta = psi[n];
    if(!(theta > 0.)) return skip("a flat apex");
    // the angle at the apex itself: the rim seen from the apex, but on a curve
    // close to it (a dome's smooth pole gives 360 degrees there, its rim less)
    double apexAngle = 0.;
    {
      SVector3 previous;
      for(int j = 0; j <= n; j++) {
        Eigen::Vector2d uv = rimUV[j];
        uv[Q] = qApex + 0.02 * (uv[Q] - qApex);
        const GPoint g = gf->point(uv.x(), uv.y());
        const SVector3 d = SVector3(g.x(), g.y(), g.z()) - A;
        if(!g.succeeded() || !(d.norm() > 0.)) {
          apexAngle = theta;
          break;
        }
        if(j) apexAngle += angleBetween(previous, d);
        previous = d;
      }
    }

    // k sectors, the rim split at even positions nearest equal angles; each
    // sector's tri3 needs its rim half shorter than the seam
    std::vector<int> cut;
    const int k0 =
      std::max(2, (int)std::lround(apexAngle / (85. * M_PI / 180.)));
    for(int k = std::min(k0, 6); k <= n / 2 && cut.empty(); k++) {
      std::vector<int> c = {0};
      for(int i = 1; i < k; i++) {
        int best = c.back() + 2;
        for(int j = best; j <= n - 2 * (k - i); j += 2)
          if(std::abs(psi[j] - theta * i / k) <
             std::abs(psi[best] - theta * i / k))
            best = j;
        c.push_back(best);
      }
      c.push_back(n);
      // a sector around more than half the axis folds its apex quad (two of 160
      // and 200 degrees on a rim of 18 segments): more sectors then
      bool fits = true;
      for(int i = 0; i < k; i++)
        fits &= c[i + 1] - c[i] >= 2 && (c[i + 1] - c[i]) / 2 <= R - 1 &&
                psi[c[i + 1]] - psi[c[i]] <= 0.53 * theta;
      if(fits) cut = c;
    }
    if(cut.empty())
      return skip("a seam of " + std::to_string(R) + " segments for a rim of " +
                  std::to_string(n));
    const int k = (int)cut.size() - 1;
    const quadflow::Pattern *tri = namedPattern("tri3");
    if(!tri) return skip("no tri3 in the catalogue");

    // a point of the developed plane back on the surface: its angle gives the
    // generatrix (between two rim nodes), its distance the place along it
    auto onSurface = [&](double r, double angle) {
      int j =
        (int)(std::upper_bound(psi.begin(), psi.end(), angle) - psi.begin());
      j = std::max(1, std::min(n, j));
      const double w =
        psi[j] > psi[j - 1] ? (angle - psi[j - 1]) / (psi[j] - psi[j - 1]) : 0.;
      const Eigen::Vector2d uvRim =
        rimUV[j - 1] + (rimUV[j] - rimUV[j - 1]) * w;
      const double rr = rho[j - 1] + (rho[j] - rho[j - 1]) * w;
      Eigen::Vector2d uv = uvRim;
      uv[Q] = qApex + (uvRim[Q] - qApex) * std::max(0., std::min(1., r / rr));
      return gf->point(uv.x(), uv.y());
    };

    gf->deleteMesh();
    // radial lines from the rim (m = 0) to the apex (m = R), their developed
    // coordinates (distance, angle)
    std::vector<std::vector<MVertex *>> line(k + 1);
    std::vector<std::vector<Eigen::Vector2d>> developed(k + 1);
    for(int i = 0; i <= k; i++) {
      const double along = psi[cut[i]];
      for(int m = 0; m <= R; m++) {
        MVertex *v = nullptr;
        if(m == R)
          v = apex;
        else if(m == 0)
          v = rim[cut[i]];
        else if(i == 0 || i == k)
          v = seamNodes[m].first;
        else {
          // as far down the generatrix as the seam's node m
          const double f = distance(seamNodes[m].first) / rho[0];
          if(!(v = addFaceNode(gf, onSurface(f * rho[cut[i]], along)))) {
            gf->deleteMesh();
            return skip("a node off the surface's parametrization");
          }
        }
        line[i].push_back(v);
        developed[i].emplace_back(m == R ? 0. : distance(v), along);
      }
    }
    auto plane = [](const Eigen::Vector2d &polar) {
      return Eigen::Vector2d(polar[0] * std::cos(polar[1]),
                             polar[0] * std::sin(polar[1]));
    };
    // the sectors: apex, down line i, along the rim, up line i + 1
    // in the sectors' order, the face cut open along the seam runs clockwise in
    // (u, v) or counter-clockwise: the quads must turn as Su x Sv does
    const bool reversed = [&]() {
      std::vector<SPoint2> open;
      Eigen::Vector2d uv;
      uv[P] = 0.5 * (rimUV[0][P] + rimUV[n][P]);
      uv[Q] = qApex;
      open.emplace_back(uv.x(), uv.y());
      for(int m = R - 1; m > 0; m--) {
        uv = seamUV[m];
        uv[P] = rimUV[0][P];
        open.emplace_back(uv.x(), uv.y());
      }
      for(int j = 0; j <= n; j++) open.emplace_back(rimUV[j].x(), rimUV[j].y());
      for(int m = 1; m < R; m++) {
        uv = seamUV[m];
        uv[P] = rimUV[n][P];
        open.emplace_back(uv.x(), uv.y());
      }
      return signedArea(open) < 0.;
    }();
    for(int i = 0; i < k; i++) {
      std::vector<MVertex *> nodes;
      std::vector<Eigen::Vector2d> at;
      auto add = [&](MVertex *v, const Eigen::Vector2d &polar) {
        nodes.push_back(v);
        at.push_back(plane(polar));
      };
      for(int m = R; m > 0; m--) add(line[i][m], developed[i][m]);
      for(int j = cut[i]; j < cut[i + 1]; j++)
        add(rim[j], Eigen::Vector2d(rho[j], psi[j]));
      for(int m = 0; m < R; m++) add(line[i + 1][m], developed[i + 1][m]);
      if(reversed) {
        std::reverse(nodes.begin() + 1, nodes.end());
        std::reverse(at.begin() + 1, at.end());
      }
      const int ni = cut[i + 1] - cut[i];
      const std::vector<int> sides = {R, ni, R};
      const quadflow::ChordSolution sol = quadflow::quantize_chords(
        tri->w, sides, quadflow::chord_targets(*tri, sides));
      if(sol.status != quadflow::ChordStatus::Solved) {
        gf->deleteMesh();
        return skip("a sector no tri3 takes");
      }
      const quadflow::PatternMesh mesh = quadflow::pattern_mesh(*tri, sol.s);
      if(mesh.boundary_nodes != (int)nodes.size()) {
        gf->deleteMesh();
        return skip("a sector's boundary does not match (a bug)");
      }
      const std::vector<Eigen::Vector2d> x =
        quadflow::harmonic_positions(mesh, at);
      std::string why;
      const bool added = addPatternMesh(
        gf, mesh, nodes,
        [&](int v) {
          const double r = x[v].norm(), angle = std::atan2(x[v].y(), x[v].x());
          // angles run from 0 to theta, beyond pi too
          const double middle = 0.5 * (psi[cut[i]] + psi[cut[i + 1]]);
          return onSurface(
            r, angle + 2 * M_PI * std::round((middle - angle) / (2 * M_PI)));
        },
        why);
      if(!added) return skip(why);
    }
    gf->meshStatistics.status = GFace::DONE;
    a.meshed = true;
    a.candidate = true;
    a.pattern = "cone of " + std::to_string(k) + " tri3";
    Msg::Debug("Quadflow: surface %d: cone, angle %g degrees at the apex (%g "
               "to the rim), %d sectors (rim %d, seam %d segments)",
               gf->tag(), apexAngle * 180. / M_PI, theta * 180. / M_PI, k, n,
               R);
    return a;
  }

  // A face whose loop is four chains of curves (a, b, a', b'), where a and a'
  // have as many segments, and b and b': the lateral face of a cylinder (a, a'
  // its two circles, b and b' the two sides of its seam) or of a torus (two
  // seams). Its mesh: the structured grid, by transfinite interpolation in the
  // parametric plane, where the seams are two sides of a rectangle.
  QuadflowPatternAttempt meshPeriodicGrid(GFace *gf)
  {
    QuadflowPatternAttempt a;
    auto skip = [&](const std::string &why) {
      a.reason = why;
      return a;
    };
    std::vector<std::pair<GEdge *, int>> loop;
    std::map<GEdge *, int> count;
    for(const GEdgeSigned &es : gf->edgeLoops[0]) {
      if(es.getEdge()->degenerate(0)) return meshCone(gf);
      loop.emplace_back(es.getEdge(), es.getSign());
      count[es.getEdge()]++;
    }
    // chains: each seam occurrence alone, the curves between them together
    int first = -1;
    for(std::size_t k = 0; k < loop.size(); k++)
      if(count[loop[k].first] == 2) {
        first = (int)k;
        break;
      }
    if(first < 0) return skip("no seam");
    std::vector<std::vector<std::pair<GEdge *, int>>> chains;
    for(std::size_t k = 0; k < loop.size(); k++) {
      const auto &e = loop[(first + k) % loop.size()];
      if(count[e.first] > 2) return skip("a curve three times in the loop");
      const bool seam = count[e.first] == 2;
      if(seam || chains.empty() || count[chains.back().back().first] == 2)
        chains.emplace_back();
      chains.back().push_back(e);
    }
    if(chains.size() != 4) return skip("a seam, but not a tube or a torus");
    // the seam occurrences: each may take either of the seam's two parametric
    // curves
    std::vector<int> seamChain;
    for(int c = 0; c < 4; c++)
      if(count[chains[c][0].first] == 2) seamChain.push_back(c);
    std::vector<std::vector<std::pair<MVertex *, double>>> nodes(4);
    std::vector<std::vector<std::pair<GEdge *, double>>> curveOf(4);
    for(int c = 0; c < 4; c++)
      for(const auto &[ge, sign] : chains[c]) {
        std::vector<std::pair<MVertex *, double>> n;
        if(!orientedCurveNodes(ge, sign, n))
          return skip("a curve without a 1D mesh");
        if(!nodes[c].empty()) {
          if(nodes[c].back().first != n.front().first)
            return skip("a chain of curves that does not join");
          nodes[c].pop_back();
          curveOf[c].pop_back();
        }
        for(const auto &x : n) {
          nodes[c].push_back(x);
          curveOf[c].emplace_back(ge, x.second);
        }
      }
    for(int c = 0; c < 4; c++)
      if(nodes[c].size() < 2) return skip("a side without segments");
    for(int c = 0; c < 4; c++)
      if(nodes[c].back().first != nodes[(c + 1) % 4].front().first)
        return skip("chains that do not meet at their ends");

    // parameters: try both parametric curves of each seam occurrence until the
    // corners of the rectangle agree
    std::vector<std::vector<Eigen::Vector2d>> uv(4);
    bool found = false;
    for(int combo = 0; combo < (1 << seamChain.size()) && !found; combo++) {
      for(int c = 0; c < 4; c++) {
        int dir = 1;
        for(std::size_t k = 0; k < seamChain.size(); k++)
          if(seamChain[k] == c) dir = (combo >> k & 1) ? -1 : 1;
        uv[c].clear();
        for(const auto &[ge, t] : curveOf[c]) {
          const SPoint2 p = ge->reparamOnFace(gf, t, dir);
          uv[c].emplace_back(p.x(), p.y());
        }
      }
      double size = 0.;
      for(int c = 0; c < 4; c++)
        for(const auto &p : uv[c]) size = std::max(size, (p - uv[0][0]).norm());
      found = size > 0.;
      for(int c = 0; c < 4 && found; c++)
        found = (uv[c].back() - uv[(c + 1) % 4].front()).norm() <= 1e-6 * size;
    }
    if(!found)
      return skip("the seam's parametric curves do not close a rectangle");

    const int N = (int)nodes[0].size() - 1, M = (int)nodes[1].size() - 1;
    const int N2 = (int)nodes[2].size() - 1, M3 = (int)nodes[3].size() - 1;
    if(N2 != N || M3 != M) {
      // a tube whose circles differ (the seam's two sides always agree): cut
      // open along the seam, it is a four-sided face with two equal opposite
      // sides, which quad4-u takes when the difference is even (the parity pass
      // makes it so); the seam's nodes close the mesh around
      if(seamChain.size() != 2 || N2 != N || (M3 - M) % 2)
        return skip("opposite sides with different segment counts (" +
                    std::to_string(N) + " and " + std::to_string(N2) + ", " +
                    std::to_string(M) + " and " + std::to_string(M3) + ")");
      // Around the tube: Ar the first circle (chain 1), Br the second reversed
      // (chain 3), both from the seam's start side; V_0 the seam (chain 0),
      // from Br[0] to Ar[0], and V_k the seam's other side (chain 2 reversed),
      // from Br's end to Ar's end; sectors of one U each in between
      // (refineSectors, meshSectors)
      std::vector<MVertex *> Ar, Br;
      std::vector<Eigen::Vector2d> ArUV(uv[1]),
        BrUV(uv[3].rbegin(), uv[3].rend());
      for(const auto &x : nodes[1]) Ar.push_back(x.first);
      for(auto it = nodes[3].rbegin(); it != nodes[3].rend(); ++it)
        Br.push_back(it->first);
      std::vector<int> bi = {0, M3}, ai = {0, M};
      refineSectors(bi, ai);
      const int k = (int)bi.size() - 1;
      std::vector<std::vector<MVertex *>> V(k + 1);
      std::vector<std::vector<Eigen::Vector2d>> VUV(k + 1);
      for(const auto &x : nodes[0]) V[0].push_back(x.first);
      VUV[0] = uv[0];
      for(auto it = nodes[2].rbegin(); it != nodes[2].rend(); ++it)
        V[k].push_back(it->first);
      VUV[k].assign(uv[2].rbegin(), uv[2].rend());
      QuadflowPatternAttempt made =
        meshSectors(gf, Br, BrUV, Ar, ArUV, bi, ai, V, VUV, N, false);
      if(!made.meshed) return made;
      made.pattern = k == 1 ? std::string("quad4-u on a tube") :
                              "quad4-u x" + std::to_string(k) + " on a tube";
      return made;
    }

    // the grid: bottom chain 0, right chain 1, top chain 2 reversed, left chain
    // 3 reversed
    std::vector<Eigen::Vector2d> bottom = uv[0], right = uv[1],
                                 top(uv[2].rbegin(), uv[2].rend()),
                                 left(uv[3].rbegin(), uv[3].rend());
    const std::vector<Eigen::Vector2d> inner =
      quadflow::transfinite_interior(bottom, top, left, right);
    std::vector<MVertex *> grid((N + 1) * (M + 1), nullptr);
    auto at = [&](int i, int j) -> MVertex *& { return grid[j * (N + 1) + i]; };
    for(int i = 0; i <= N; i++) {
      at(i, 0) = nodes[0][i].first;
      at(i, M) = nodes[2][N - i].first;
    }
    for(int j = 0; j <= M; j++) {
      at(N, j) = nodes[1][j].first;
      at(0, j) = nodes[3][M - j].first;
    }
    gf->deleteMesh();
    for(int j = 1; j < M; j++)
      for(int i = 1; i < N; i++) {
        const Eigen::Vector2d &p = inner[(j - 1) * (N - 1) + i - 1];
        if(!(at(i, j) = addFaceNode(gf, gf->point(p.x(), p.y())))) {
          gf->deleteMesh();
          return skip("a node off the surface's parametrization");
        }
      }
    for(int j = 0; j < M; j++)
      for(int i = 0; i < N; i++)
        if(!addQuad(gf, at(i, j), at(i + 1, j), at(i + 1, j + 1),
                    at(i, j + 1))) {
          gf->deleteMesh();
          return skip(
            "a degenerate cell (a side of one segment on a closed curve)");
        }
    gf->meshStatistics.status = GFace::DONE;
    a.meshed = true;
    a.pattern =
      seamChain.size() == 4 ? "periodic grid (torus)" : "periodic grid (tube)";
    return a;
  }

} // namespace qfp
