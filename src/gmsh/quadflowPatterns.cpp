// quadflow - quad patterns on disk-like CAD surfaces: corners, sides, and the
// pattern mesh
// SPDX-License-Identifier: GPL-2.0-or-later

#include "quadflowPatterns.h"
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

namespace {

  // Built once, on first use (a function-local static: thread-safe), then only
  // read.
  const quadflow::CatalogueReading &catalogue()
  {
    static const quadflow::CatalogueReading c = quadflow::builtin_patterns();
    return c;
  }

  // One oriented curve of the loop and its nodes, from its start to its end
  // (end excluded).
  struct LoopCurve {
    GEdge *ge;
    int sign;
    std::vector<MVertex *> nodes;
  };

  // The nodes of a curve in the order of its parameter, end points included.
  bool curveNodes(GEdge *ge, std::vector<MVertex *> &nodes)
  {
    if(ge->getBeginVertex() == nullptr || ge->getEndVertex() == nullptr)
      return false;
    if(ge->getBeginVertex()->mesh_vertices.empty() ||
       ge->getEndVertex()->mesh_vertices.empty())
      return false;
    std::vector<std::pair<double, MVertex *>> inner;
    for(MVertex *v : ge->mesh_vertices) {
      double t;
      if(!v->getParameter(0, t)) return false;
      inner.emplace_back(t, v);
    }
    std::sort(
      inner.begin(), inner.end(),
      [](const std::pair<double, MVertex *> &a,
         const std::pair<double, MVertex *> &b) { return a.first < b.first; });
    nodes.clear();
    nodes.push_back(ge->getBeginVertex()->mesh_vertices[0]);
    for(auto &p : inner) nodes.push_back(p.second);
    nodes.push_back(ge->getEndVertex()->mesh_vertices[0]);
    return true;
  }

  SVector3 unit(const SVector3 &v)
  {
    const double n = norm(v);
    return n > 0. ? v * (1. / n) : v;
  }

  // The curve's unit tangent at its start (atEnd false) or end, in the loop's
  // direction; zero where the parametrization degenerates.
  SVector3 tangent(const LoopCurve &c, bool atEnd)
  {
    const Range<double> r = c.ge->parBounds(0);
    const bool high = (c.sign > 0) == atEnd;
    const SVector3 t =
      c.ge->firstDer(high ? r.high() : r.low()) * (double)c.sign;
    return norm(t) > 1e-14 ? unit(t) : SVector3(0., 0., 0.);
  }

  SVector3 segment(MVertex *a, MVertex *b)
  {
    return unit(SVector3(b->x() - a->x(), b->y() - a->y(), b->z() - a->z()));
  }

  // Su x Sv (not normalized, zero at a pole)
  SVector3 surfaceNormal(GFace *gf, const SPoint2 &uv)
  {
    const Pair<SVector3, SVector3> d = gf->firstDer(uv);
    return crossprod(d.first(), d.second());
  }

  double signedArea(const std::vector<SPoint2> &p)
  {
    double a = 0.;
    for(std::size_t k = 0; k < p.size(); k++) {
      const SPoint2 &u = p[k], &v = p[(k + 1) % p.size()];
      a += u.x() * v.y() - u.y() * v.x();
    }
    return a / 2.;
  }

  // What a loop does at a junction: +1 a convex corner, -1 a reflex one, 0
  // flat. n: the surface normal there (not zero), tin and tout: the tangents of
  // the curves before and after it (not zero), orientation: +1 when the loop
  // runs counter-clockwise about n. The tangents are projected onto the tangent
  // plane; a turn of more than kQuadflowCornerTurn degrees either way counts.
  // At a pole (pole true: a degenerate curve, or a point where Su x Sv
  // vanishes) the normal is a guess and a tip turns by nearly 180 degrees,
  // where the sign of the turn is lost: a turn of more than 150 degrees either
  // way is taken as a tip, convex (a reflex cusp at a pole is not expected).
  int cornerKind(SVector3 n, SVector3 tin, SVector3 tout, double orientation,
                 bool pole = false)
  {
    n = unit(n);
    tin = unit(tin - n * dot(tin, n));
    tout = unit(tout - n * dot(tout, n));
    const double turn =
      orientation * std::atan2(dot(n, crossprod(tin, tout)), dot(tin, tout));
    if(pole && std::abs(turn) > 150. * M_PI / 180.) return 1;
    const double limit = kQuadflowCornerTurn * M_PI / 180.;
    return turn > limit ? 1 : (turn < -limit ? -1 : 0);
  }

  // A new interior node of gf at g, or nullptr when g failed.
  MVertex *addFaceNode(GFace *gf, const GPoint &g)
  {
    if(!g.succeeded()) return nullptr;
    MFaceVertex *v = new MFaceVertex(g.x(), g.y(), g.z(), gf, g.u(), g.v());
    gf->mesh_vertices.push_back(v);
    return v;
  }

  // Adds the quad a b c d to gf, unless two of its corners are one node (a side
  // of one segment on a closed curve folds a cell onto itself).
  bool addQuad(GFace *gf, MVertex *a, MVertex *b, MVertex *c, MVertex *d)
  {
    if(a == b || b == c || c == d || d == a || a == c || b == d) return false;
    gf->quadrangles.push_back(new MQuadrangle(a, b, c, d));
    return true;
  }

  const quadflow::Pattern *namedPattern(const std::string &name)
  {
    for(const quadflow::Pattern &p : catalogue().catalogue.patterns)
      if(p.name == name) return &p;
    return nullptr;
  }

} // namespace

const std::vector<std::string> &quadflowPatternErrors()
{
  return catalogue().errors;
}

int quadflowPatternCount()
{
  return (int)catalogue().catalogue.patterns.size();
}

namespace {

  // Adds the interior nodes of a pattern mesh (node v at point(v)) and its
  // quads to gf; nodes holds its boundary nodes. On failure gf's mesh is
  // deleted and why says what went wrong.
  bool addPatternMesh(GFace *gf, const quadflow::PatternMesh &mesh,
                      std::vector<MVertex *> nodes,
                      const std::function<GPoint(int)> &point, std::string &why)
  {
    nodes.resize(mesh.node_count, nullptr);
    for(int v = mesh.boundary_nodes; v < mesh.node_count; v++)
      if(!(nodes[v] = addFaceNode(gf, point(v)))) {
        gf->deleteMesh();
        why = "a node off the surface's parametrization";
        return false;
      }
    for(const auto &q : mesh.quads)
      if(!addQuad(gf, nodes[q[0]], nodes[q[1]], nodes[q[2]], nodes[q[3]])) {
        gf->deleteMesh();
        why = "a quad on a node twice (a side of one segment around a seam)";
        return false;
      }
    return true;
  }

  // Lays a pattern refined by chord counts s on gf: its boundary nodes are the
  // loop's nodes from position start on (loop runs counter-clockwise in the
  // parameter plane, or clockwise: the harmonic map does not care), interior
  // nodes placed by a harmonic map in the parameter plane, or in space and
  // projected onto the surface when inSpace (next to a pole, where the
  // parameter plane squeezes a segment into a point).
  QuadflowPatternAttempt
  placePattern(GFace *gf, const quadflow::Pattern &p, const std::vector<int> &s,
               const std::vector<MVertex *> &loop,
               const std::vector<Eigen::Vector2d> &loopUV, int start,
               bool inSpace = false, bool append = false)
  {
    QuadflowPatternAttempt a;
    const int total = (int)loop.size();
    const quadflow::PatternMesh mesh = quadflow::pattern_mesh(p, s);
    if(mesh.boundary_nodes != total) {
      a.reason = "the pattern's boundary does not match (a bug)";
      return a;
    }
    std::vector<Eigen::Vector2d> boundary(total);
    std::vector<MVertex *> nodes(mesh.node_count, nullptr);
    for(int b = 0; b < total; b++) {
      const int k = (start + b) % total;
      boundary[b] = loopUV[k];
      nodes[b] = loop[k];
    }
    const std::vector<Eigen::Vector2d> x =
      quadflow::harmonic_positions(mesh, boundary);
    std::vector<Eigen::Vector2d> xy, z;
    if(inSpace) {
      std::vector<Eigen::Vector2d> bxy(total), bz(total);
      for(int b = 0; b < total; b++) {
        MVertex *v = nodes[b];
        bxy[b] = Eigen::Vector2d(v->x(), v->y());
        bz[b] = Eigen::Vector2d(v->z(), 0.);
      }
      xy = quadflow::harmonic_positions(mesh, bxy);
      z = quadflow::harmonic_positions(mesh, bz);
    }
    if(!append) gf->deleteMesh();
    const bool added = addPatternMesh(
      gf, mesh, nodes,
      [&](int v) {
        if(!inSpace) return gf->point(x[v].x(), x[v].y());
        const double guess[2] = {x[v].x(), x[v].y()};
        return gf->closestPoint(SPoint3(xy[v].x(), xy[v].y(), z[v].x()), guess);
      },
      a.reason);
    if(!added) return a;
    gf->meshStatistics.status = GFace::DONE;
    a.meshed = true;
    a.pattern = p.name;
    return a;
  }

} // namespace

namespace {

  void refineSectors(std::vector<int> &bi, std::vector<int> &ai);
  QuadflowPatternAttempt meshSectors(
    GFace *gf, const std::vector<MVertex *> &Br,
    const std::vector<Eigen::Vector2d> &BrUV, const std::vector<MVertex *> &Ar,
    const std::vector<Eigen::Vector2d> &ArUV, const std::vector<int> &bi,
    const std::vector<int> &ai, std::vector<std::vector<MVertex *>> V,
    std::vector<std::vector<Eigen::Vector2d>> VUV, int Ns, bool closed);

} // namespace

namespace {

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

} // namespace

namespace {

  // One boundary loop of a face: its nodes counter-clockwise in the parameter
  // plane (in the loop's own sense: a hole's loop too), their parameters, and
  // its corners.
  struct LoopShape {
    std::vector<MVertex *> nodes;
    std::vector<Eigen::Vector2d> uv;
    std::vector<int> convex, reflex; // positions in nodes, ascending
    int poles = 0; // degenerate curves (points of the loop)
    double area = 0.; // |signed area| in the parameter plane
  };

  // Reads a loop; false with a reason when it has a seam (seam set), a curve
  // without mesh, does not close, or a corner where the surface or a curve has
  // no tangent.
  bool readLoop(GFace *gf, const GEdgeLoop &edgeLoop, LoopShape &shape,
                std::string &why, bool &seam)
  {
    seam = false;
    std::vector<LoopCurve> curves;
    std::vector<char> poleBefore; // a degenerate curve just before curves[k]
    bool pole = false;
    std::set<GEdge *> seen;
    for(const GEdgeSigned &es : edgeLoop) {
      GEdge *ge = es.getEdge();
      if(!seen.insert(ge).second) {
        seam = true;
        why = "a seam (a curve twice in the loop)";
        return false;
      }
      if(ge->degenerate(0)) {
        // a pole: a point of the loop, where the curves before and after it
        // meet
        shape.poles++;
        pole = true;
        continue;
      }
      poleBefore.push_back(pole);
      pole = false;
      LoopCurve c{ge, es.getSign(), {}};
      if(!curveNodes(ge, c.nodes)) {
        why = "a curve without a 1D mesh";
        return false;
      }
      if(c.sign < 0) std::reverse(c.nodes.begin(), c.nodes.end());
      c.nodes.pop_back();
      curves.push_back(c);
    }
    if(curves.empty()) {
      why = "an empty boundary loop";
      return false;
    }
    if(pole) poleBefore[0] = 1; // the loop ends with a pole
    for(std::size_t k = 0; k < curves.size(); k++) {
      const LoopCurve &c = curves[k], &d = curves[(k + 1) % curves.size()];
      GVertex *end = c.sign > 0 ? c.ge->getEndVertex() : c.ge->getBeginVertex();
      GVertex *start =
        d.sign > 0 ? d.ge->getBeginVertex() : d.ge->getEndVertex();
      if(end != start) {
        why = "a boundary loop that does not close";
        return false;
      }
    }
    std::vector<MVertex *> &loop = shape.nodes;
    std::vector<int> junction; // position in loop of each curve's first node
    for(const LoopCurve &c : curves) {
      junction.push_back((int)loop.size());
      loop.insert(loop.end(), c.nodes.begin(), c.nodes.end());
    }
    const int total = (int)loop.size();
    if(total < 3) {
      why = "fewer than 3 segments in a loop";
      return false;
    }
    std::vector<SPoint2> uv(total);
    for(int k = 0; k < total; k++)
      if(!reparamMeshVertexOnFace(loop[k], gf, uv[k])) {
        why = "a boundary node with no parameters on the surface";
        return false;
      }
    // +1: the loop runs counter-clockwise in (u, v), i.e. about n = Su x Sv,
    // and turns left (about n) at a convex corner; -1: the other way round
    const double signed_ = signedArea(uv);
    const double orientation = signed_ > 0. ? 1. : -1.;
    shape.area = std::abs(signed_);
    for(std::size_t k = 0; k < curves.size(); k++) {
      const int at = junction[k];
      const LoopCurve &in = curves[(k + curves.size() - 1) % curves.size()];
      SVector3 tin = tangent(in, true), tout = tangent(curves[k], false);
      if(norm(tin) == 0.)
        tin = segment(loop[(at + total - 1) % total], loop[at]);
      if(norm(tout) == 0.) tout = segment(loop[at], loop[(at + 1) % total]);
      SVector3 n = surfaceNormal(gf, uv[at]);
      // at a pole Su x Sv vanishes: the normals at the neighbouring nodes
      // instead
      const bool atPole = poleBefore[k] || norm(n) < 1e-14;
      if(norm(n) < 1e-14)
        n = unit(surfaceNormal(gf, uv[(at + total - 1) % total])) +
            unit(surfaceNormal(gf, uv[(at + 1) % total]));
      if(norm(n) < 1e-14 || norm(tin) == 0. || norm(tout) == 0.) {
        why = "a corner where the surface or a curve has no tangent";
        return false;
      }
      const int kind = cornerKind(n, tin, tout, orientation, atPole);
      if(kind > 0)
        shape.convex.push_back(at);
      else if(kind < 0)
        shape.reflex.push_back(at);
    }
    // counter-clockwise in (u, v) from here on, the first node kept first
    if(orientation < 0.) {
      std::reverse(loop.begin() + 1, loop.end());
      std::reverse(uv.begin() + 1, uv.end());
      for(auto *list : {&shape.convex, &shape.reflex})
        for(int &c : *list) c = (total - c) % total;
    }
    for(auto *list : {&shape.convex, &shape.reflex})
      std::sort(list->begin(), list->end());
    for(const SPoint2 &p : uv) shape.uv.emplace_back(p.x(), p.y());
    return true;
  }

  // A whole sphere: one loop of a seam (a meridian, twice) and the degenerate
  // curves at its poles, every sampled point at one distance from the centre of
  // its box. Returns the seam, and the centre and radius.
  GEdge *fullSphere(GFace *gf, SVector3 &centre, double &radius)
  {
    // any parametrization (a B-spline sphere from IGES too): the samples below
    // must lie on the sphere of its box
    if(gf->edgeLoops.size() != 1 || !gf->haveParametrization()) return nullptr;
    std::map<GEdge *, int> count;
    for(const GEdgeSigned &es : gf->edgeLoops[0])
      if(!es.getEdge()->degenerate(0)) count[es.getEdge()]++;
    if(count.size() != 1 || count.begin()->second != 2) return nullptr;
    GEdge *seam = count.begin()->first;
    // the seam's 1D mesh is made again: only where the parity pass could too
    if(quadflowCurveLocked(seam)) return nullptr;
    if(seam->faces().size() != 1 || !seam->getBeginVertex() ||
       !seam->getEndVertex() || seam->getBeginVertex() == seam->getEndVertex())
      return nullptr;
    const SBoundingBox3d box = gf->bounds();
    const SPoint3 c = box.center();
    centre = SVector3(c.x(), c.y(), c.z());
    radius = 0.5 * (box.max().x() - box.min().x());
    if(!(radius > 0.)) return nullptr;
    // every sampled point on the sphere of the box
    const Range<double> u = gf->parBounds(0), v = gf->parBounds(1);
    for(int i = 0; i <= 4; i++)
      for(int j = 1; j < 4; j++) {
        const GPoint p = gf->point(u.low() + (u.high() - u.low()) * i / 4.,
                                   v.low() + (v.high() - v.low()) * j / 4.);
        const SVector3 d = SVector3(p.x(), p.y(), p.z()) - centre;
        if(std::abs(d.norm() - radius) > 1e-6 * radius) return nullptr;
      }
    return seam;
  }

  // A whole sphere as a cube's six faces projected on it (equal angles along
  // each cube edge), n cells along each, n even: the poles at the centres of
  // two cube faces, the seam along grid lines (n segments on the side face, n/2
  // on each polar face). The seam's 1D mesh is made again to match (2n
  // segments, about as many as it had): the seam bounds this surface only.
  QuadflowPatternAttempt meshSphere(GFace *gf, GEdge *seam, const SVector3 &c,
                                    double radius)
  {
    QuadflowPatternAttempt a;
    a.candidate = true;
    auto skip = [&](const std::string &why) {
      a.reason = why;
      return a;
    };
    MVertex *south = seam->getBeginVertex()->mesh_vertices.empty() ?
                       nullptr :
                       seam->getBeginVertex()->mesh_vertices[0];
    MVertex *north = seam->getEndVertex()->mesh_vertices.empty() ?
                       nullptr :
                       seam->getEndVertex()->mesh_vertices[0];
    if(!south || !north) return skip("a sphere whose poles have no node");
    const int segments = (int)seam->lines.size();
    const int n = std::max(2, 2 * (int)std::lround(segments / 4.));
    // the frame: z to the north pole, x towards the seam's middle
    const SVector3 z =
      unit(SVector3(north->x() - south->x(), north->y() - south->y(),
                    north->z() - south->z()));
    const Range<double> t = seam->parBounds(0);
    const GPoint mid = seam->point(0.5 * (t.low() + t.high()));
    SVector3 x = SVector3(mid.x(), mid.y(), mid.z()) - c;
    x -= z * dot(x, z);
    if(x.norm() < 1e-6 * radius)
      return skip("a sphere whose seam is not a meridian");
    x = unit(x);
    const SVector3 y = crossprod(z, x);
    // the six cube faces: axis and two tangents, right-handed
    const SVector3 faces[6][3] = {{x, y, z}, {x * -1., z, y},
                                  {y, z, x}, {y * -1., x, z},
                                  {z, x, y}, {z * -1., y, x}};
    std::map<std::array<long long, 3>, MVertex *> nodes;
    std::vector<std::pair<double, std::array<long long, 3>>> onSeam;
    std::vector<std::vector<std::array<long long, 3>>> keys(6);
    std::map<std::array<long long, 3>, SVector3> position;
    for(int f = 0; f < 6; f++)
      for(int j = 0; j <= n; j++)
        for(int i = 0; i <= n; i++) {
          const double alpha = -M_PI / 4 + i * (M_PI / 2) / n;
          const double beta = -M_PI / 4 + j * (M_PI / 2) / n;
          // the cube point in the frame (x, y, z)
          const SVector3 q = faces[f][0] + faces[f][1] * std::tan(alpha) +
                             faces[f][2] * std::tan(beta);
          const SVector3 local(dot(q, x), dot(q, y), dot(q, z));
          const std::array<long long, 3> key = {std::llround(local.x() * 1e9),
                                                std::llround(local.y() * 1e9),
                                                std::llround(local.z() * 1e9)};
          keys[f].push_back(key);
          if(position.count(key)) continue;
          position[key] = c + unit(q) * radius;
          if(key[1] == 0 && key[0] >= 0)
            onSeam.emplace_back(dot(unit(q), z), key);
        }
    std::sort(onSeam.begin(), onSeam.end());
    if((int)onSeam.size() != 2 * n + 1)
      return skip("a sphere grid off its seam");

    // the seam again: its nodes where the grid crosses it
    std::vector<MVertex *> seamNodes;
    for(std::size_t k = 1; k + 1 < onSeam.size(); k++) {
      const SVector3 &p = position[onSeam[k].second];
      const double tp = seam->parFromPoint(SPoint3(p.x(), p.y(), p.z()));
      const GPoint g = seam->point(tp);
      if(!g.succeeded()) {
        for(MVertex *v : seamNodes) delete v;
        return skip("a seam point that does not project");
      }
      seamNodes.push_back(new MEdgeVertex(g.x(), g.y(), g.z(), seam, tp));
    }
    for(MLine *l : seam->lines) delete l;
    seam->lines.clear();
    for(MVertex *v : seam->mesh_vertices) delete v;
    seam->mesh_vertices = seamNodes;
    nodes[onSeam.front().second] = south;
    nodes[onSeam.back().second] = north;
    for(std::size_t k = 1; k + 1 < onSeam.size(); k++)
      nodes[onSeam[k].second] = seamNodes[k - 1];
    MVertex *prev = south;
    for(MVertex *v : seamNodes) {
      seam->lines.push_back(new MLine(prev, v));
      prev = v;
    }
    seam->lines.push_back(new MLine(prev, north));
    gf->model()->destroyMeshCaches();

    // the other nodes, on the surface
    for(const auto &[key, p] : position) {
      if(nodes.count(key)) continue;
      const SPoint2 uv = gf->parFromPoint(SPoint3(p.x(), p.y(), p.z()));
      MVertex *v = addFaceNode(gf, gf->point(uv));
      if(!v) {
        gf->deleteMesh();
        return skip("a sphere node that does not project");
      }
      nodes[key] = v;
    }
    // quads facing outwards, or inwards if the surface does: its normal at a
    // point half way between the north pole and the seam's middle
    const SVector3 outward =
      unit(SVector3(north->x(), north->y(), north->z()) - c);
    const SPoint2 probe = gf->parFromPoint(
      SPoint3(c.x() + outward.x() * radius * 0.7 + x.x() * radius * 0.7,
              c.y() + outward.y() * radius * 0.7 + x.y() * radius * 0.7,
              c.z() + outward.z() * radius * 0.7 + x.z() * radius * 0.7));
    const GPoint g = gf->point(probe);
    const SVector3 away = unit(SVector3(g.x(), g.y(), g.z()) - c);
    const bool inwards = dot(surfaceNormal(gf, probe), away) < 0.;
    for(int f = 0; f < 6; f++)
      for(int j = 0; j < n; j++)
        for(int i = 0; i < n; i++) {
          MVertex *q[4] = {nodes[keys[f][j * (n + 1) + i]],
                           nodes[keys[f][j * (n + 1) + i + 1]],
                           nodes[keys[f][(j + 1) * (n + 1) + i + 1]],
                           nodes[keys[f][(j + 1) * (n + 1) + i]]};
          if(inwards) std::swap(q[1], q[3]);
          addQuad(gf, q[0], q[1], q[2], q[3]);
        }
    gf->meshStatistics.status = GFace::DONE;
    a.meshed = true;
    a.pattern = "cube sphere";
    Msg::Debug("Quadflow: surface %d: whole sphere as a cube, %d cells along "
               "each edge (seam %d -> %d segments)",
               gf->tag(), n, segments, 2 * n);
    return a;
  }

  // Splits each sector [bi[j], bi[j+1]] x [ai[j], ai[j+1]] whose arcs differ by
  // d (even) into min(d / 2, shorter arc / 3) sectors, the difference spread so
  // that each takes a single U (s_U = 1) where the arcs are long enough.
  void refineSectors(std::vector<int> &bi, std::vector<int> &ai)
  {
    std::vector<int> b = {bi[0]}, c = {ai[0]};
    for(std::size_t j = 0; j + 1 < bi.size(); j++) {
      const int Lb = bi[j + 1] - bi[j], La = ai[j + 1] - ai[j];
      const int shortSide = std::min(La, Lb), d = std::abs(La - Lb);
      const int k = std::max(1, std::min(d / 2, shortSide / 3));
      for(int t = 1; t <= k; t++) {
        const int cs = (int)std::lround((double)shortSide * t / k);
        const int cu = (int)std::lround((double)(d / 2) * t / k);
        b.push_back(bi[j] + (Lb > La ? cs + 2 * cu : cs));
        c.push_back(ai[j] + (La > Lb ? cs + 2 * cu : cs));
      }
    }
    bi = b;
    ai = c;
  }

  // Sectors around a ring: Br and Ar two chains of nodes (a tube's circles, or
  // the outer and inner loops of a face with one hole, both from the cut V_0
  // on), the k - 1 cut lines V_j (0 < j < k) from Br[b_j] to Ar[a_j] made here
  // with Ns segments each, V_0 and V_k given (a tube's seam), or made here too
  // when closed (a ring: V_k = V_0); each sector meshed with quad4 when its
  // arcs agree, quad4-u with its U on the longer arc otherwise.
  QuadflowPatternAttempt meshSectors(
    GFace *gf, const std::vector<MVertex *> &Br,
    const std::vector<Eigen::Vector2d> &BrUV, const std::vector<MVertex *> &Ar,
    const std::vector<Eigen::Vector2d> &ArUV, const std::vector<int> &bi,
    const std::vector<int> &ai, std::vector<std::vector<MVertex *>> V,
    std::vector<std::vector<Eigen::Vector2d>> VUV, int Ns, bool closed)
  {
    QuadflowPatternAttempt a;
    const int k = (int)bi.size() - 1;
    const quadflow::Pattern *u = namedPattern("quad4-u"),
                            *grid = namedPattern("quad4");
    if(!u || !grid) {
      a.reason = "no quad4 or quad4-u in the catalogue";
      return a;
    }
    V.resize(k + 1);
    VUV.resize(k + 1);
    gf->deleteMesh();
    // the lines between sectors; a ring makes its first one too (V_k = V_0)
    for(int j = closed ? 0 : 1; j < k; j++) {
      const Eigen::Vector2d p0 = BrUV[bi[j]], p1 = ArUV[ai[j]];
      V[j].assign(1, Br[bi[j]]);
      VUV[j].assign(1, p0);
      for(int m = 1; m < Ns; m++) {
        const Eigen::Vector2d p = p0 + (p1 - p0) * (double(m) / Ns);
        MVertex *v = addFaceNode(gf, gf->point(p.x(), p.y()));
        if(!v) {
          gf->deleteMesh();
          a.reason = "a node off the surface's parametrization";
          return a;
        }
        V[j].push_back(v);
        VUV[j].push_back(p);
      }
      V[j].push_back(Ar[ai[j]]);
      VUV[j].push_back(p1);
    }
    if(closed) {
      V[k] = V[0];
      VUV[k] = VUV[0];
    }
    for(int i = 0; i < k; i++) {
      std::vector<MVertex *> loop;
      std::vector<Eigen::Vector2d> loopUV;
      auto add = [&](MVertex *v, const Eigen::Vector2d &p) {
        loop.push_back(v);
        loopUV.push_back(p);
      };
      for(int t = bi[i]; t < bi[i + 1]; t++)
        add(Br[t % Br.size()], BrUV[t % Br.size()]);
      for(int m = 0; m < Ns; m++) add(V[i + 1][m], VUV[i + 1][m]);
      for(int t = ai[i + 1]; t > ai[i]; t--)
        add(Ar[t % Ar.size()], ArUV[t % Ar.size()]);
      for(int m = Ns; m > 0; m--) add(V[i][m], VUV[i][m]);
      const std::vector<int> sides = {bi[i + 1] - bi[i], Ns, ai[i + 1] - ai[i],
                                      Ns};
      const quadflow::Pattern *p = sides[0] == sides[2] ? grid : u;
      const int rotation =
        sides[0] >= sides[2] ? 0 : 2; // a U on the longer arc
      std::vector<int> rotated(4);
      for(int q = 0; q < 4; q++) rotated[q] = sides[(q + rotation) % 4];
      const quadflow::ChordSolution sol = quadflow::quantize_chords(
        p->w, rotated, quadflow::chord_targets(*p, rotated));
      if(sol.status != quadflow::ChordStatus::Solved) {
        gf->deleteMesh();
        a.reason = "a sector whose arcs (" + std::to_string(sides[0]) +
                   " and " + std::to_string(sides[2]) +
                   " segments) no pattern takes";
        return a;
      }
      const int start = rotation == 0 ? 0 : sides[0] + sides[1];
      const QuadflowPatternAttempt made =
        placePattern(gf, *p, sol.s, loop, loopUV, start, false, true);
      if(!made.meshed) {
        gf->deleteMesh();
        return made;
      }
    }
    gf->meshStatistics.status = GFace::DONE;
    a.meshed = true;
    return a;
  }

  // A face with one hole: its outer loop with convex corners only, its hole
  // smooth. Cut into four-sided sectors by lines from the outer loop's corners
  // (or, without corners, from k points spread along it) to the hole, each
  // meshed with quad4 or quad4-u: the classic butterfly of a plate with a hole,
  // the O-grid of an annulus.
  QuadflowPatternAttempt meshRing(GFace *gf)
  {
    QuadflowPatternAttempt a;
    auto skip = [&](const std::string &why) {
      a.reason = why;
      return a;
    };
    LoopShape loops[2];
    for(int l = 0; l < 2; l++) {
      std::string why;
      bool seam;
      if(!readLoop(gf, gf->edgeLoops[l], loops[l], why, seam)) return skip(why);
      if(loops[l].poles) return skip("a hole and a pole");
    }
    if(loops[1].area > loops[0].area) std::swap(loops[0], loops[1]);
    LoopShape &outer = loops[0], &inner = loops[1];
    if(!outer.reflex.empty())
      return skip("a hole, and a reflex corner outside");
    if(!inner.convex.empty() || !inner.reflex.empty())
      return skip("a hole with corners");
    const int No = (int)outer.nodes.size(), Ni = (int)inner.nodes.size();
    if((No + Ni) % 2) return skip("an odd number of boundary segments");
    // the hole's centre, in the parameter plane
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for(const auto &p : inner.uv) c += p;
    c /= Ni;
    auto angle = [&](const Eigen::Vector2d &p) {
      return std::atan2(p.y() - c.y(), p.x() - c.x());
    };
    // cuts on the outer loop: its corners, or k spread nodes when it has fewer
    // than 3
    std::vector<int> cuts = outer.convex;
    if(cuts.size() < 3) {
      const int k = std::max(3, std::min(8, std::min(No, Ni) / 4));
      cuts.clear();
      for(int j = 0; j < k; j++)
        cuts.push_back((int)std::lround((double)No * j / k) % No);
    }
    const int k = (int)cuts.size();
    // inner ends: the hole's node nearest in angle, each sector's two arcs of
    // one parity
    std::vector<int> bi(k + 1), ai(k + 1);
    for(int j = 0; j < k; j++) bi[j] = cuts[j];
    bi[k] = cuts[0] + No;
    int previous = -1;
    for(int j = 0; j < k; j++) {
      const double t = angle(outer.uv[cuts[j]]);
      int best = 0;
      double gap = 1e300;
      for(int q = 0; q < Ni; q++) {
        double d = std::abs(std::remainder(angle(inner.uv[q]) - t, 2 * M_PI));
        if(d < gap) {
          gap = d;
          best = q;
        }
      }
      if(j == 0)
        ai[0] = best;
      else if(No == Ni)
        ai[j] = ai[0] + (bi[j] - bi[0]); // equal arcs: quad4 sectors
      else {
        // ascending from ai[0], at least 3 segments after the previous end
        int at = best;
        while(at < previous) at += Ni;
        if(at < previous + 3) at = previous + 3;
        if(((bi[j] - bi[j - 1]) - (at - previous)) % 2) at += 1;
        ai[j] = at;
      }
      previous = ai[j];
    }
    ai[k] = ai[0] + Ni;
    if(ai[k] - ai[k - 1] < 1) return skip("a hole too small for the sectors");
    for(int j = 0; j < k; j++)
      if(((bi[j + 1] - bi[j]) - (ai[j + 1] - ai[j])) % 2)
        return skip("sectors of odd differences (a bug)");
    // the hole runs counter-clockwise like the outer loop: Ar walks it, from
    // ai[0] on
    std::vector<MVertex *> Ar(Ni);
    std::vector<Eigen::Vector2d> ArUV(Ni);
    for(int q = 0; q < Ni; q++) {
      Ar[q] = inner.nodes[q];
      ArUV[q] = inner.uv[q];
    }
    // cut lines: segments as the mean distance over the mean boundary segment
    double h = 0., dist = 0.;
    for(int q = 0; q < No; q++)
      h += outer.nodes[q]->distance(outer.nodes[(q + 1) % No]);
    for(int q = 0; q < Ni; q++)
      h += inner.nodes[q]->distance(inner.nodes[(q + 1) % Ni]);
    h /= No + Ni;
    for(int j = 0; j < k; j++)
      dist += outer.nodes[bi[j] % No]->distance(Ar[ai[j] % Ni]);
    // one layer across only without transitions (quad4-u needs two)
    const int Ns = std::max(No == Ni ? 1 : 2, (int)std::lround(dist / k / h));
    // Ar's indices run on a doubled range: wrap them
    std::vector<MVertex *> ArLong;
    std::vector<Eigen::Vector2d> ArLongUV;
    for(int rep = 0; rep < 3; rep++)
      for(int q = 0; q < Ni; q++) {
        ArLong.push_back(Ar[q]);
        ArLongUV.push_back(ArUV[q]);
      }
    std::vector<MVertex *> BrLong;
    std::vector<Eigen::Vector2d> BrLongUV;
    for(int rep = 0; rep < 2; rep++)
      for(int q = 0; q < No; q++) {
        BrLong.push_back(outer.nodes[q]);
        BrLongUV.push_back(outer.uv[q]);
      }
    if(ai[k] >= (int)ArLong.size() || bi[k] >= (int)BrLong.size())
      return skip("sectors around the hole out of range (a bug)");
    // sectors from corners may hold large differences: spread them (without
    // corners the cuts are spread already; refining there made an annulus
    // worse, 0.80 -> 0.67)
    if(outer.convex.size() >= 3) refineSectors(bi, ai);
    QuadflowPatternAttempt made = meshSectors(
      gf, BrLong, BrLongUV, ArLong, ArLongUV, bi, ai, {}, {}, Ns, true);
    if(!made.meshed) return made;
    made.pattern = "ring of " + std::to_string(bi.size() - 1) + " sectors";
    return made;
  }

} // namespace

QuadflowPatternAttempt quadflowMeshWithPattern(GFace *gf)
{
  QuadflowPatternAttempt a;
  auto skip = [&](const std::string &why) {
    a.reason = why;
    return a;
  };
  if(gf->getMeshMaster() != gf) return skip("a periodic copy");
  if(!gf->embeddedEdges().empty() || !gf->embeddedVertices().empty())
    return skip("embedded curves or points");
  if(gf->edgeLoops.size() == 2) return meshRing(gf);
  if(gf->edgeLoops.size() != 1) return skip("not one boundary loop");
  {
    SVector3 centre;
    double radius;
    if(GEdge *seam = fullSphere(gf, centre, radius))
      return meshSphere(gf, seam, centre, radius);
  }

  LoopShape shape;
  std::string why;
  bool seam = false;
  if(!readLoop(gf, gf->edgeLoops[0], shape, why, seam))
    // a seam: the lateral face of a cylinder or a torus gets a structured grid,
    // if any
    return seam ? meshPeriodicGrid(gf) : skip(why);
  const int total = (int)shape.nodes.size();
  if(total < 4) return skip("fewer than 4 boundary segments");
  if(total % 2) return skip("an odd number of boundary segments");
  {
    std::set<MVertex *> distinct(shape.nodes.begin(), shape.nodes.end());
    if((int)distinct.size() != total)
      return skip("a boundary node twice in the loop");
  }
  if(!shape.reflex.empty()) return skip("a reflex corner");
  const std::vector<int> &corners = shape.convex;
  a.corners = (int)corners.size();
  if(corners.size() > 5) return skip("more than 5 convex corners");
  a.candidate = true;

  // sides, from the first corner (or the loop's first node)
  const int m = (int)corners.size();
  if(m <= 1)
    a.sides = {total};
  else
    for(int i = 0; i < m; i++)
      a.sides.push_back((corners[(i + 1) % m] - corners[i] + total) % total);
  for(int n : a.sides)
    if(n <= 0) return skip("two corners at one node");
  const int first = m ? corners[0] : 0;

  const quadflow::PatternMatch match =
    quadflow::match_pattern(catalogue().catalogue, a.sides, m);
  if(match.pattern < 0) return skip("no pattern solves its side counts");
  const quadflow::Pattern &p = catalogue().catalogue.patterns[match.pattern];
  // pattern side 0 starts at the face's corner `rotation`
  int start = first;
  for(int i = 0; i < match.rotation; i++) start += a.sides[i];
  const QuadflowPatternAttempt made =
    placePattern(gf, p, match.s, shape.nodes, shape.uv, start, shape.poles);
  if(!made.meshed) return skip(made.reason);
  a.meshed = true;
  a.pattern = p.name;
  return a;
}

namespace {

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

} // namespace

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
