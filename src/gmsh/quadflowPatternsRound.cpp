// quadflow - patterns on round CAD surfaces: a whole sphere as a projected
// cube, sectors from a face's outer loop to its one smooth hole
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

  namespace {

    using GridKey = std::array<long long, 3>;

    // The six faces of a cube projected on a sphere, n cells along each edge:
    // each grid point by a key (its cube position in the frame, rounded), its
    // position on the sphere, each face's keys row by row, and the points on
    // the seam's half plane (y = 0, x >= 0) from south to north
    struct CubeSphereGrid {
      std::map<GridKey, SVector3> position;
      std::vector<std::vector<GridKey>> keys;
      std::vector<std::pair<double, GridKey>> onSeam;
    };

    // frame: x towards the seam's middle, y, z to the north pole
    CubeSphereGrid cubeSphereGrid(const SVector3 &c, double radius,
                                  const SVector3 (&frame)[3], int n)
    {
      const SVector3 &x = frame[0], &y = frame[1], &z = frame[2];
      // the six cube faces: axis and two tangents, right-handed
      const SVector3 faces[6][3] = {{x, y, z}, {x * -1., z, y},
                                    {y, z, x}, {y * -1., x, z},
                                    {z, x, y}, {z * -1., y, x}};
      CubeSphereGrid grid;
      grid.keys.resize(6);
      for(int f = 0; f < 6; f++)
        for(int j = 0; j <= n; j++)
          for(int i = 0; i <= n; i++) {
            const double alpha = -M_PI / 4 + i * (M_PI / 2) / n;
            const double beta = -M_PI / 4 + j * (M_PI / 2) / n;
            // the cube point in the frame (x, y, z)
            const SVector3 q = faces[f][0] + faces[f][1] * std::tan(alpha) +
                               faces[f][2] * std::tan(beta);
            const SVector3 local(dot(q, x), dot(q, y), dot(q, z));
            const GridKey key = {std::llround(local.x() * 1e9),
                                 std::llround(local.y() * 1e9),
                                 std::llround(local.z() * 1e9)};
            grid.keys[f].push_back(key);
            if(grid.position.count(key)) continue;
            grid.position[key] = c + unit(q) * radius;
            if(key[1] == 0 && key[0] >= 0)
              grid.onSeam.emplace_back(dot(unit(q), z), key);
          }
      std::sort(grid.onSeam.begin(), grid.onSeam.end());
      return grid;
    }

    // The seam meshed again, its nodes where the grid crosses it (nodes gets
    // them and the poles); false, the seam unchanged, when a point does not
    // project on it
    bool remeshSphereSeam(GFace *gf, GEdge *seam, const CubeSphereGrid &grid,
                          MVertex *south, MVertex *north,
                          std::map<GridKey, MVertex *> &nodes)
    {
      const auto &onSeam = grid.onSeam;
      std::vector<MVertex *> seamNodes;
      for(std::size_t k = 1; k + 1 < onSeam.size(); k++) {
        const SVector3 &p = grid.position.at(onSeam[k].second);
        const double tp = seam->parFromPoint(SPoint3(p.x(), p.y(), p.z()));
        const GPoint g = seam->point(tp);
        if(!g.succeeded()) {
          for(MVertex *v : seamNodes) delete v;
          return false;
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
      return true;
    }

    // Whether the surface faces inwards: its normal at a point half way
    // between the north pole and the seam's middle (x)
    bool sphereFacesInwards(GFace *gf, const SVector3 &c, double radius,
                            MVertex *north, const SVector3 &x)
    {
      const SVector3 outward =
        unit(SVector3(north->x(), north->y(), north->z()) - c);
      const SPoint2 probe = gf->parFromPoint(
        SPoint3(c.x() + outward.x() * radius * 0.7 + x.x() * radius * 0.7,
                c.y() + outward.y() * radius * 0.7 + x.y() * radius * 0.7,
                c.z() + outward.z() * radius * 0.7 + x.z() * radius * 0.7));
      const GPoint g = gf->point(probe);
      const SVector3 away = unit(SVector3(g.x(), g.y(), g.z()) - c);
      return dot(surfaceNormal(gf, probe), away) < 0.;
    }

  } // namespace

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
    const SVector3 frame[3] = {x, crossprod(z, x), z};
    const CubeSphereGrid grid = cubeSphereGrid(c, radius, frame, n);
    if((int)grid.onSeam.size() != 2 * n + 1)
      return skip("a sphere grid off its seam");
    std::map<GridKey, MVertex *> nodes;
    if(!remeshSphereSeam(gf, seam, grid, south, north, nodes))
      return skip("a seam point that does not project");
    // the other nodes, on the surface
    for(const auto &[key, p] : grid.position) {
      if(nodes.count(key)) continue;
      const SPoint2 uv = gf->parFromPoint(SPoint3(p.x(), p.y(), p.z()));
      MVertex *v = addFaceNode(gf, gf->point(uv));
      if(!v) {
        gf->deleteMesh();
        return skip("a sphere node that does not project");
      }
      nodes[key] = v;
    }
    // quads facing outwards, or inwards if the surface does
    const bool inwards = sphereFacesInwards(gf, c, radius, north, x);
    for(int f = 0; f < 6; f++)
      for(int j = 0; j < n; j++)
        for(int i = 0; i < n; i++) {
          const std::vector<GridKey> &k = grid.keys[f];
          MVertex *q[4] = {nodes[k[j * (n + 1) + i]],
                           nodes[k[j * (n + 1) + i + 1]],
                           nodes[k[(j + 1) * (n + 1) + i + 1]],
                           nodes[k[(j + 1) * (n + 1) + i]]};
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

  namespace {

    // The sectors of a face with one hole: their ends on the outer loop (bi:
    // its corners, or k spread nodes when it has fewer than 3) and on the hole
    // (ai: the hole's node nearest in angle about its centre, each sector's two
    // arcs of one parity); why not, or ""
    std::string ringSectorEnds(const LoopShape &outer, const LoopShape &inner,
                               std::vector<int> &bi, std::vector<int> &ai)
    {
      const int No = (int)outer.nodes.size(), Ni = (int)inner.nodes.size();
      // the hole's centre, in the parameter plane
      Eigen::Vector2d c = Eigen::Vector2d::Zero();
      for(const auto &p : inner.uv) c += p;
      c /= Ni;
      auto angle = [&](const Eigen::Vector2d &p) {
        return std::atan2(p.y() - c.y(), p.x() - c.x());
      };
      // cuts on the outer loop: its corners, or k spread nodes when it has
      // fewer than 3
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
      bi.assign(k + 1, 0);
      ai.assign(k + 1, 0);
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
      if(ai[k] - ai[k - 1] < 1) return "a hole too small for the sectors";
      for(int j = 0; j < k; j++)
        if(((bi[j + 1] - bi[j]) - (ai[j + 1] - ai[j])) % 2)
          return "sectors of odd differences (a bug)";
      return "";
    }

  } // namespace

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
    std::vector<int> bi, ai;
    if(std::string why = ringSectorEnds(outer, inner, bi, ai); !why.empty())
      return skip(why);
    const int k = (int)bi.size() - 1;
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

} // namespace qfp
