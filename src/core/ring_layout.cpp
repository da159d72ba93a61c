// src/core/ring_layout.cpp: the sectors of a ring, their cross segments and their patterns.
// SPDX-License-Identifier: GPL-2.0-or-later
#include "quadflow/ring_layout.h"

#include <algorithm>
#include <cmath>

namespace quadflow {

namespace {

// Without corners, a line per 4 nodes of the shorter loop, within these bounds: fewer than 3
// sectors fold, more than 8 only add transitions.
constexpr int kFewestSpreadSectors = 3;
constexpr int kMostSpreadSectors = 8;
constexpr int kNodesPerSpreadSector = 4;
// an inner arc shorter than this leaves quad4-u no room for its U
constexpr int kShortestInnerArc = 3;

// The lines' outer ends: the corners, or k nodes spread along a loop with fewer than 3.
std::vector<int> outer_cuts(int No, int Ni, const std::vector<int> &corners)
{
  if(corners.size() >= kFewestSpreadSectors) return corners;
  const int k = std::max(kFewestSpreadSectors,
                         std::min(kMostSpreadSectors, std::min(No, Ni) / kNodesPerSpreadSector));
  std::vector<int> cuts;
  for(int j = 0; j < k; j++) cuts.push_back((int)std::lround((double)No * j / k) % No);
  return cuts;
}

// The hole's node nearest in angle (about c) to the direction of p.
int nearest_in_angle(const std::vector<Eigen::Vector2d> &inner, const Eigen::Vector2d &c,
                     const Eigen::Vector2d &p)
{
  auto angle = [&](const Eigen::Vector2d &q) { return std::atan2(q.y() - c.y(), q.x() - c.x()); };
  const double t = angle(p);
  int best = 0;
  double gap = 1e300;
  for(int q = 0; q < (int)inner.size(); q++) {
    const double d = std::abs(std::remainder(angle(inner[q]) - t, 2 * M_PI));
    if(d < gap) {
      gap = d;
      best = q;
    }
  }
  return best;
}

}  // namespace

SectorEnds ring_sector_ends(const std::vector<Eigen::Vector2d> &outer_uv,
                            const std::vector<int> &outer_corners,
                            const std::vector<Eigen::Vector2d> &inner_uv)
{
  const int No = (int)outer_uv.size(), Ni = (int)inner_uv.size();
  Eigen::Vector2d c = Eigen::Vector2d::Zero();  // the hole's centre
  for(const auto &p : inner_uv) c += p;
  c /= Ni;
  const std::vector<int> cuts = outer_cuts(No, Ni, outer_corners);
  const int k = (int)cuts.size();
  SectorEnds e;
  e.outer.assign(k + 1, 0);
  e.inner.assign(k + 1, 0);
  for(int j = 0; j < k; j++) e.outer[j] = cuts[j];
  e.outer[k] = cuts[0] + No;
  int previous = -1;
  for(int j = 0; j < k; j++) {
    const int best = nearest_in_angle(inner_uv, c, outer_uv[cuts[j]]);
    if(j == 0)
      e.inner[0] = best;
    else if(No == Ni)
      e.inner[j] = e.inner[0] + (e.outer[j] - e.outer[0]);  // equal arcs: quad4 sectors
    else {
      // ascending from inner[0], far enough from the previous end, of the outer arc's parity
      int at = best;
      while(at < previous) at += Ni;
      if(at < previous + kShortestInnerArc) at = previous + kShortestInnerArc;
      if(((e.outer[j] - e.outer[j - 1]) - (at - previous)) % 2) at += 1;
      e.inner[j] = at;
    }
    previous = e.inner[j];
  }
  e.inner[k] = e.inner[0] + Ni;
  if(e.inner[k] - e.inner[k - 1] < 1) e.why = "a hole too small for the sectors";
  for(int j = 0; j < k && e.why.empty(); j++)
    if(((e.outer[j + 1] - e.outer[j]) - (e.inner[j + 1] - e.inner[j])) % 2)
      e.why = "sectors of odd differences (a bug)";
  return e;
}

void spread_sector_differences(std::vector<int> &outer, std::vector<int> &inner)
{
  // a U closes one chord into another: one per two segments of difference, and each needs
  // about three segments of the shorter arc beside it
  constexpr int kArcPerU = 3;
  std::vector<int> b = {outer[0]}, c = {inner[0]};
  for(std::size_t j = 0; j + 1 < outer.size(); j++) {
    const int Lb = outer[j + 1] - outer[j], La = inner[j + 1] - inner[j];
    const int shortSide = std::min(La, Lb), d = std::abs(La - Lb);
    const int k = std::max(1, std::min(d / 2, shortSide / kArcPerU));
    for(int t = 1; t <= k; t++) {
      const int cs = (int)std::lround((double)shortSide * t / k);
      const int cu = (int)std::lround((double)(d / 2) * t / k);
      b.push_back(outer[j] + (Lb > La ? cs + 2 * cu : cs));
      c.push_back(inner[j] + (La > Lb ? cs + 2 * cu : cs));
    }
  }
  outer = b;
  inner = c;
}

int ring_cross_segments(const std::vector<Eigen::Vector3d> &outer_xyz,
                        const std::vector<Eigen::Vector3d> &inner_xyz, const SectorEnds &ends)
{
  const int No = (int)outer_xyz.size(), Ni = (int)inner_xyz.size();
  const int k = (int)ends.outer.size() - 1;
  double h = 0., dist = 0.;
  for(int q = 0; q < No; q++) h += (outer_xyz[q] - outer_xyz[(q + 1) % No]).norm();
  for(int q = 0; q < Ni; q++) h += (inner_xyz[q] - inner_xyz[(q + 1) % Ni]).norm();
  h /= No + Ni;
  for(int j = 0; j < k; j++)
    dist += (outer_xyz[ends.outer[j] % No] - inner_xyz[ends.inner[j] % Ni]).norm();
  // one layer across only without transitions (quad4-u needs two)
  return std::max(No == Ni ? 1 : 2, (int)std::lround(dist / k / h));
}

SectorPattern sector_pattern(const Pattern &grid, const Pattern &u, int outer_arc, int cross,
                             int inner_arc)
{
  const std::vector<int> sides = {outer_arc, cross, inner_arc, cross};
  SectorPattern s;
  s.pattern = outer_arc == inner_arc ? &grid : &u;
  const int rotation = outer_arc >= inner_arc ? 0 : 2;  // a U on the longer arc
  s.sides.resize(4);
  for(int q = 0; q < 4; q++) s.sides[q] = sides[(q + rotation) % 4];
  s.start = rotation == 0 ? 0 : outer_arc + cross;
  s.chords = quantize_chords(s.pattern->w, s.sides, chord_targets(*s.pattern, s.sides));
  return s;
}

}  // namespace quadflow
