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
#include "quadflow/cube_sphere.h"
#include "quadflow/ring_layout.h"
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

    SVector3 fromEigen(const Eigen::Vector3d &v)
    {
      return SVector3(v.x(), v.y(), v.z());
    }

    // The seam meshed again, its nodes where the grid crosses it (nodes gets
    // them and the poles); false, the seam unchanged, when a point does not
    // project on it
    bool remeshSphereSeam(GFace *gf, GEdge *seam,
                          const quadflow::CubeSphere &grid,
                          const std::vector<SVector3> &position, MVertex *south,
                          MVertex *north, std::vector<MVertex *> &nodes)
    {
      const std::vector<int> &onSeam = grid.seam;
      std::vector<MVertex *> seamNodes;
      for(std::size_t k = 1; k + 1 < onSeam.size(); k++) {
        const SVector3 &p = position[onSeam[k]];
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
      nodes[onSeam.front()] = south;
      nodes[onSeam.back()] = north;
      for(std::size_t k = 1; k + 1 < onSeam.size(); k++)
        nodes[onSeam[k]] = seamNodes[k - 1];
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
  QuadflowPatternAttempt meshSphere(GFace *gf, QuadflowPatternQuads &out,
                                    GEdge *seam, const SVector3 &c,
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
    const quadflow::CubeSphere grid =
      quadflow::cube_sphere({Eigen::Vector3d(x.x(), x.y(), x.z()),
                             Eigen::Vector3d(y.x(), y.y(), y.z()),
                             Eigen::Vector3d(z.x(), z.y(), z.z())},
                            n);
    if((int)grid.seam.size() != 2 * n + 1)
      return skip("a sphere grid off its seam");
    std::vector<SVector3> position;
    for(const Eigen::Vector3d &d : grid.direction)
      position.push_back(c + fromEigen(d) * radius);
    std::vector<MVertex *> nodes(position.size(), nullptr);
    if(!remeshSphereSeam(gf, seam, grid, position, south, north, nodes))
      return skip("a seam point that does not project");
    // the other nodes, on the surface
    for(std::size_t k = 0; k < position.size(); k++) {
      if(nodes[k]) continue;
      const SVector3 &p = position[k];
      const SPoint2 uv = gf->parFromPoint(SPoint3(p.x(), p.y(), p.z()));
      if(!(nodes[k] = out.addNode(gf, gf->point(uv)))) {
        out.clear();
        return skip("a sphere node that does not project");
      }
    }
    // quads facing outwards, or inwards if the surface does
    const bool inwards = sphereFacesInwards(gf, c, radius, north, x);
    for(const std::array<int, 4> &q : grid.quads)
      if(inwards)
        out.addQuad(nodes[q[0]], nodes[q[3]], nodes[q[2]], nodes[q[1]]);
      else
        out.addQuad(nodes[q[0]], nodes[q[1]], nodes[q[2]], nodes[q[3]]);
    a.meshed = true;
    a.pattern = "cube sphere";
    Msg::Debug("Quadflow: surface %d: whole sphere as a cube, %d cells along "
               "each edge (seam %d -> %d segments)",
               gf->tag(), n, segments, 2 * n);
    return a;
  }

  // Sectors around a ring: Br and Ar two chains of nodes (a tube's circles, or
  // the outer and inner loops of a face with one hole, both from the cut V_0
  // on), the k - 1 cut lines V_j (0 < j < k) from Br[b_j] to Ar[a_j] made here
  // with Ns segments each, V_0 and V_k given (a tube's seam), or made here too
  // when closed (a ring: V_k = V_0); each sector meshed with quad4 when its
  // arcs agree, quad4-u with its U on the longer arc otherwise.
  QuadflowPatternAttempt meshSectors(
    GFace *gf, QuadflowPatternQuads &out, const std::vector<MVertex *> &Br,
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
    out.clear();
    // the lines between sectors; a ring makes its first one too (V_k = V_0)
    for(int j = closed ? 0 : 1; j < k; j++) {
      const Eigen::Vector2d p0 = BrUV[bi[j]], p1 = ArUV[ai[j]];
      V[j].assign(1, Br[bi[j]]);
      VUV[j].assign(1, p0);
      for(int m = 1; m < Ns; m++) {
        const Eigen::Vector2d p = p0 + (p1 - p0) * (double(m) / Ns);
        MVertex *v = out.addNode(gf, gf->point(p.x(), p.y()));
        if(!v) {
          out.clear();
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
      const quadflow::SectorPattern sp = quadflow::sector_pattern(
        *grid, *u, bi[i + 1] - bi[i], Ns, ai[i + 1] - ai[i]);
      if(sp.chords.status != quadflow::ChordStatus::Solved) {
        out.clear();
        a.reason = "a sector whose arcs (" + std::to_string(bi[i + 1] - bi[i]) +
                   " and " + std::to_string(ai[i + 1] - ai[i]) +
                   " segments) no pattern takes";
        return a;
      }
      const QuadflowPatternAttempt made = placePattern(
        gf, out, *sp.pattern, sp.chords.s, loop, loopUV, sp.start, false, true);
      if(!made.meshed) {
        out.clear();
        return made;
      }
    }
    a.meshed = true;
    return a;
  }

  // A face with one hole: its outer loop with convex corners only, its hole
  // smooth. Cut into four-sided sectors by lines from the outer loop's corners
  // (or, without corners, from k points spread along it) to the hole, each
  // meshed with quad4 or quad4-u: the classic butterfly of a plate with a hole,
  // the O-grid of an annulus.
  QuadflowPatternAttempt meshRing(GFace *gf, QuadflowPatternQuads &out)
  {
    QuadflowPatternAttempt a;
    auto skip = [&](const std::string &why) {
      a.reason = why;
      return a;
    };
    LoopShape loops[2];
    for(int l = 0; l < 2; l++) {
      std::string why;
      if(!readLoop(gf, gf->edgeLoops[l], loops[l], why)) return skip(why);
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
    quadflow::SectorEnds ends =
      quadflow::ring_sector_ends(outer.uv, outer.convex, inner.uv);
    if(!ends.why.empty()) return skip(ends.why);
    // cut lines: segments as the mean distance over the mean boundary segment
    const int Ns = quadflow::ring_cross_segments(positions(outer.nodes),
                                                 positions(inner.nodes), ends);
    std::vector<int> &bi = ends.outer, &ai = ends.inner;
    const int k = (int)bi.size() - 1;
    // the hole runs counter-clockwise like the outer loop: Ar walks it, from
    // ai[0] on
    const std::vector<MVertex *> &Ar = inner.nodes;
    const std::vector<Eigen::Vector2d> &ArUV = inner.uv;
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
    if(outer.convex.size() >= 3) quadflow::spread_sector_differences(bi, ai);
    QuadflowPatternAttempt made = meshSectors(
      gf, out, BrLong, BrLongUV, ArLong, ArLongUV, bi, ai, {}, {}, Ns, true);
    if(!made.meshed) return made;
    made.pattern = "ring of " + std::to_string(bi.size() - 1) + " sectors";
    return made;
  }

} // namespace qfp
