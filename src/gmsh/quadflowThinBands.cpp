// quadflow - thin bands before the parity pass: an annulus or a short tube one
// element wide gets as many segments on both sides, facing each other
// SPDX-License-Identifier: GPL-2.0-or-later

#include "quadflowParity.h"
#include "quadflowParityInternal.h"
#include "quadflowPatterns.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <vector>

#include "GEdge.h"
#include "GFace.h"
#include "GModel.h"
#include "GVertex.h"
#include "GmshMessage.h"
#include "MLine.h"
#include "MVertex.h"
#include "Range.h"
#include "SPoint3.h"
#include "SVector3.h"
#include "meshGFace.h"
#include "quadflow/thin_band.h"

using qfparity::isLocked;
using qfparity::remeshCurve;
using qfparity::targetSegments;

namespace {

  // The parameter of a curve's point nearest to p, within the curve's range:
  // the nearest of evenly spaced samples, refined by ternary search on the
  // distance. Gmsh's own projection (parFromPoint) warned that it did not
  // converge on built-in circle arcs.
  double nearestParameter(GEdge *ge, const SPoint3 &p, int samples)
  {
    const Range<double> r = ge->parBounds(0);
    auto distance = [&](double t) {
      const GPoint q = ge->point(t);
      return SPoint3(q.x(), q.y(), q.z()).distance(p);
    };
    double best = r.low(), d = distance(best);
    const double step = (r.high() - r.low()) / samples;
    for(int k = 1; k <= samples; k++) {
      const double t = r.low() + k * step, e = distance(t);
      if(e < d) {
        d = e;
        best = t;
      }
    }
    double a = std::max(r.low(), best - step),
           b = std::min(r.high(), best + step);
    for(int it = 0; it < 60; it++) {
      const double m1 = a + (b - a) / 3., m2 = b - (b - a) / 3.;
      if(distance(m1) < distance(m2))
        b = m2;
      else
        a = m1;
    }
    return 0.5 * (a + b);
  }

  // Meshes a curve again with its interior nodes at the parameters ts, which
  // ascend strictly inside its range
  void meshCurveThrough(GEdge *ge, const std::vector<double> &ts)
  {
    MVertex *first = ge->getBeginVertex()->mesh_vertices[0];
    MVertex *last = ge->getEndVertex()->mesh_vertices[0];
    ge->deleteMesh();
    MVertex *previous = first;
    for(double t : ts) {
      const GPoint p = ge->point(t);
      MEdgeVertex *v = new MEdgeVertex(p.x(), p.y(), p.z(), ge, t);
      ge->mesh_vertices.push_back(v);
      ge->lines.push_back(new MLine(previous, v));
      previous = v;
    }
    ge->lines.push_back(new MLine(previous, last));
  }

  // The curves of one boundary loop of a surface, in order, with their signs.
  std::vector<GEdgeSigned> loopCurves(const GEdgeLoop &loop)
  {
    return std::vector<GEdgeSigned>(loop.begin(), loop.end());
  }

  // The nodes of a set of curves' meshes, and their total length
  std::vector<MVertex *> meshNodes(const std::vector<GEdge *> &curves,
                                   double &length)
  {
    std::vector<MVertex *> nodes;
    length = 0.;
    for(GEdge *ge : curves)
      for(MLine *l : ge->lines) {
        nodes.push_back(l->getVertex(0));
        length += l->getVertex(0)->distance(l->getVertex(1));
      }
    return nodes;
  }

  // The nodes of a loop's mesh in the loop's order, each once
  std::vector<MVertex *> loopNodes(const std::vector<GEdgeSigned> &loop)
  {
    std::vector<MVertex *> nodes;
    for(const GEdgeSigned &es : loop) {
      GEdge *ge = es.getEdge();
      std::vector<MVertex *> c;
      for(MLine *l : ge->lines) c.push_back(l->getVertex(0));
      if(!ge->lines.empty()) c.push_back(ge->lines.back()->getVertex(1));
      if(es.getSign() < 0) std::reverse(c.begin(), c.end());
      if(!c.empty()) c.pop_back(); // the next curve's first node
      nodes.insert(nodes.end(), c.begin(), c.end());
    }
    return nodes;
  }

  // A candidate thin band: its two sides' curves (an annulus's loops, in
  // order, or a tube's two circles), their segment counts, its width and
  // mean segment, the common count N and each side's curve counts
  struct ThinBand {
    std::vector<GEdge *> side[2];
    std::vector<GEdgeSigned> loops[2]; // an annulus's loops, empty for a tube
    int n[2] = {0, 0};
    double width = 0., h = 0.;
    int N = 0;
    std::vector<std::pair<GEdge *, int>> counts[2];
  };

  // The band's two sides: the loops of a ring (quadflowSurfaceShape) without
  // corners (a circle cut in arcs, not a polygon: quadflowLoopCorners), or a
  // tube's two circles (the loop A, S, B, S^-1 with a seam S)
  bool bandSides(GFace *gf, ThinBand &b)
  {
    if(gf->edgeLoops.size() == 2) {
      if(quadflowSurfaceShape(gf).kind != quadflow::SurfaceKind::ring)
        return false;
      for(int l = 0; l < 2; l++) {
        b.loops[l] = loopCurves(gf->edgeLoops[l]);
        for(const GEdgeSigned &es : b.loops[l])
          b.side[l].push_back(es.getEdge());
        quadflow::LoopCorners corners;
        if(!quadflowLoopCorners(gf, gf->edgeLoops[l], corners) ||
           corners.convex || corners.reflex)
          return false;
      }
      return true;
    }
    GEdge *a, *c;
    if(!quadflowTubeCircles(gf, a, c)) return false;
    b.side[0] = {a};
    b.side[1] = {c};
    return true;
  }

  // Each curve in one band at most, once; none locked or periodic
  bool bandCurvesFree(const ThinBand &b, const std::set<GEdge *> &periodic,
                      const std::set<GEdge *> &taken)
  {
    std::set<GEdge *> mine;
    for(int l = 0; l < 2; l++)
      for(GEdge *ge : b.side[l])
        if(isLocked(ge) || periodic.count(ge) || taken.count(ge) ||
           !mine.insert(ge).second)
          return false;
    return true;
  }

  // A side's nodes, length and target count (the size field's), as
  // measure_thin_band reads them
  quadflow::BandSide bandSide(const std::vector<GEdge *> &curves)
  {
    quadflow::BandSide side;
    for(MVertex *v : meshNodes(curves, side.length))
      side.nodes.emplace_back(v->x(), v->y(), v->z());
    for(GEdge *ge : curves) side.target += targetSegments(ge);
    return side;
  }

  // Thin as measure_thin_band says; then both sides are to get its count (N)
  bool bandIsThin(ThinBand &b)
  {
    const quadflow::BandSide first = bandSide(b.side[0]);
    const quadflow::BandSide second = bandSide(b.side[1]);
    b.n[0] = (int)first.nodes.size();
    b.n[1] = (int)second.nodes.size();
    const quadflow::ThinBand band = quadflow::measure_thin_band(first, second);
    b.h = band.segment;
    b.width = band.width;
    b.N = band.count;
    return band.thin;
  }

  // Each side's change to N spread over its longest curves
  // (spread_segment_change); false when the curves' minimum counts forbid it
  bool spreadBandCounts(ThinBand &b)
  {
    for(int l = 0; l < 2; l++) {
      std::vector<double> lengths;
      std::vector<int> counts, minimum;
      for(GEdge *ge : b.side[l]) {
        lengths.push_back(ge->length());
        counts.push_back((int)ge->lines.size());
        minimum.push_back(ge->minimumMeshSegments());
      }
      const std::vector<std::pair<int, int>> made =
        quadflow::spread_segment_change(lengths, counts, minimum, b.N);
      if(made.empty()) return false;
      for(const auto &[curve, count] : made)
        b.counts[l].push_back({b.side[l][curve], count});
    }
    return true;
  }

  // Each curve meshed again with its count (its surfaces lose their mesh)
  void applyBandCounts(const std::vector<std::pair<GEdge *, int>> &counts,
                       std::set<GEdge *> &taken)
  {
    for(auto &gc : counts) {
      if((int)gc.first->lines.size() != gc.second) {
        for(GFace *f : gc.first->faces()) {
          deMeshGFace dem;
          dem(f);
        }
        remeshCurve(gc.first, gc.second);
      }
      taken.insert(gc.first);
    }
  }

  // Where the first side's nodes face an annulus's second side: the first
  // side's loop nodes (ref), for each curve of the second side the node of
  // ref nearest its start (at), and the way round the second side runs against
  // ref (dir)
  struct FacingNodes {
    std::vector<MVertex *> ref;
    std::vector<int> at;
    int dir = 1;
  };

  FacingNodes facingNodes(const ThinBand &b)
  {
    FacingNodes f;
    f.ref = loopNodes(b.loops[0]);
    const int M = (int)f.ref.size();
    auto nearest = [&](const SPoint3 &p) {
      int best = 0;
      for(int i = 1; i < M; i++)
        if(f.ref[i]->point().distance(p) < f.ref[best]->point().distance(p))
          best = i;
      return best;
    };
    for(const GEdgeSigned &es : b.loops[1])
      f.at.push_back(nearest(es.getBeginVertex()->xyz()));
    // the loops may run either way round: the way the middle node of the
    // second side's first curve says
    const std::vector<MVertex *> own = loopNodes(b.loops[1]);
    const int middle =
      std::min((int)own.size() - 1, (int)b.side[1][0]->lines.size() / 2);
    const int ahead = ((nearest(own[middle]->point()) - f.at[0]) % M + M) % M;
    f.dir = ahead <= M / 2 ? 1 : -1;
    return f;
  }

  // The counts of an annulus's second side that face the first side's nodes
  // (facing_segment_counts), when they add up
  void facingCounts(ThinBand &b, const FacingNodes &f)
  {
    std::vector<int> minimum;
    for(const GEdgeSigned &es : b.loops[1])
      minimum.push_back(es.getEdge()->minimumMeshSegments());
    const std::vector<int> counts =
      quadflow::facing_segment_counts((int)f.ref.size(), f.at, f.dir, minimum);
    if(counts.empty()) return;
    b.counts[1].clear();
    for(std::size_t i = 0; i < counts.size(); i++)
      b.counts[1].push_back({b.loops[1][i].getEdge(), counts[i]});
  }

  // The second side's nodes where the first side's nodes project onto it: a
  // phase between the two sides' nodes, or arcs cut at other angles, shear the
  // quads across the band
  void placeFacingNodes(const ThinBand &b, const FacingNodes &f)
  {
    const int M = (int)f.ref.size(), K = (int)b.loops[1].size();
    for(int i = 0; i < K; i++) {
      GEdge *ge = b.loops[1][i].getEdge();
      const int m = (int)ge->lines.size();
      const Range<double> r = ge->parBounds(0);
      const double margin = 1e-9 * (r.high() - r.low());
      std::vector<double> ts;
      for(int j = 1; j < m; j++) {
        const MVertex *v = f.ref[((f.at[i] + f.dir * j) % M + M) % M];
        ts.push_back(nearestParameter(ge, v->point(), 32 * m));
      }
      // in the curve's own direction, strictly inside its range: else the
      // size field's nodes stay
      if(b.loops[1][i].getSign() < 0) std::reverse(ts.begin(), ts.end());
      bool ok = true;
      for(std::size_t j = 0; j < ts.size(); j++)
        ok &= ts[j] > r.low() + margin && ts[j] < r.high() - margin &&
              (j == 0 || ts[j] > ts[j - 1] + margin);
      if(ok && (int)ts.size() == m - 1) meshCurveThrough(ge, ts);
    }
  }

} // namespace

std::set<GEdge *> quadflowEqualizeThinBands(const std::vector<GFace *> &faces,
                                            int &bands,
                                            std::map<GEdge *, GEdge *> &tie)
{
  std::set<GEdge *> fixed, taken;
  bands = 0;
  // periodic copies and their masters are left alone
  const std::set<GEdge *> periodic =
    faces.empty() ? std::set<GEdge *>() :
                    quadflowPeriodicCurves(faces[0]->model());
  for(GFace *gf : faces) {
    ThinBand b;
    if(!bandSides(gf, b) || !bandCurvesFree(b, periodic, taken) ||
       !bandIsThin(b) || !spreadBandCounts(b))
      continue;
    applyBandCounts(b.counts[0], taken);
    // an annulus's second side then gets counts and nodes that face the
    // first side's
    FacingNodes facing;
    if(!b.loops[0].empty()) {
      facing = facingNodes(b);
      facingCounts(b, facing);
    }
    applyBandCounts(b.counts[1], taken);
    if(!facing.at.empty()) placeFacingNodes(b, facing);
    // two single curves: tied, so that the parity pass may flip both; the
    // curves of other sides are fixed as they are
    if(b.side[0].size() == 1 && b.side[1].size() == 1)
      tie[b.side[1][0]] = b.side[0][0];
    else
      for(int l = 0; l < 2; l++)
        for(auto &gc : b.counts[l]) fixed.insert(gc.first);
    bands++;
    Msg::Debug("Quadflow: surface %d: a thin band (width %g, segments %g): "
               "%d and %d segments made %d and %d",
               gf->tag(), b.width, b.h, b.n[0], b.n[1], b.N, b.N);
  }
  return fixed;
}
