// src/core/surface_shape.cpp: the kinds of surfaces the patterns take, and their corners.
// SPDX-License-Identifier: GPL-2.0-or-later
#include "quadflow/surface_shape.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace quadflow {

namespace {

// how often each curve is in a loop
std::map<int, int> occurrences(const LoopCurves &loop)
{
  std::map<int, int> count;
  for(int c : loop.curve) count[c]++;
  return count;
}

int pole_count(const LoopCurves &loop)
{
  int poles = 0;
  for(char d : loop.degenerate) poles += d != 0;
  return poles;
}

SurfaceShape other(const std::string &why)
{
  SurfaceShape s;
  s.why = why;
  return s;
}

// A loop whose only curve that is not a pole is twice in it: a sphere's seam.
bool only_a_seam(const LoopCurves &loop, const std::map<int, int> &count)
{
  std::set<int> solid;
  for(std::size_t k = 0; k < loop.curve.size(); k++)
    if(!loop.degenerate[k]) solid.insert(loop.curve[k]);
  return solid.size() == 1 && count.at(*solid.begin()) == 2;
}

// One loop with one pole and a seam: the cone (the pole once, the seam on either side of it,
// the rim's curves once each).
SurfaceShape classify_cone(const LoopCurves &loop, const std::map<int, int> &count)
{
  if(pole_count(loop) != 1) return other("two degenerate curves");
  const int n = (int)loop.curve.size();
  int apex = 0;
  while(!loop.degenerate[apex]) apex++;
  const int after = loop.curve[(apex + 1) % n], before = loop.curve[(apex + n - 1) % n];
  if(n < 4 || after != before || count.at(after) != 2) return other("a pole, but not a cone");
  for(const auto &[c, k] : count)
    if(c != after && k != 1) return other("a curve twice in a cone's rim");
  SurfaceShape s;
  s.kind = SurfaceKind::cone;
  s.poles = 1;
  s.seams = 1;
  return s;
}

// One loop with seams and no pole: four chains from the first seam occurrence, a seam
// occurrence alone and the curves between seam occurrences together; a tube when two of them
// are seam occurrences, a torus when all four are (S1, S2, S1, S2).
SurfaceShape classify_periodic(const LoopCurves &loop, const std::map<int, int> &count)
{
  for(const auto &[c, k] : count)
    if(k > 2) return other("a curve three times in the loop");
  const int n = (int)loop.curve.size();
  int first = 0;
  while(count.at(loop.curve[first]) != 2) first++;  // the caller found a seam
  SurfaceShape s;
  for(int k = 0; k < n; k++) {
    const int at = (first + k) % n;
    const int times = count.at(loop.curve[at]);
    if(times == 2 || s.chains.empty() || count.at(loop.curve[s.chains.back().back()]) == 2)
      s.chains.emplace_back();
    s.chains.back().push_back(at);
  }
  if(s.chains.size() != 4) return other("a seam, but not a tube or a torus");
  for(int c = 0; c < 4; c++)
    if(count.at(loop.curve[s.chains[c][0]]) == 2) s.seam_chains.push_back(c);
  s.seams = (int)s.seam_chains.size() / 2;
  s.kind = s.seam_chains.size() == 4 ? SurfaceKind::torus : SurfaceKind::tube;
  // a torus's seams face each other (S1, S2, S1, S2), as a tube's two occurrences do
  const auto curve_of = [&](int c) { return loop.curve[s.chains[c][0]]; };
  if(s.kind == SurfaceKind::torus && (curve_of(0) != curve_of(2) || curve_of(1) != curve_of(3)))
    return other("four seam occurrences that do not face each other");
  return s;
}

SurfaceShape classify_one_loop(const LoopCurves &loop)
{
  const std::map<int, int> count = occurrences(loop);
  SurfaceShape s;
  s.poles = pole_count(loop);
  if(only_a_seam(loop, count)) {
    s.kind = SurfaceKind::sphere;
    s.seams = 1;
    return s;
  }
  bool seam = false;
  for(const auto &[c, k] : count) seam |= k > 1;
  if(seam && s.poles) return classify_cone(loop, count);
  if(seam) return classify_periodic(loop, count);
  s.kind = SurfaceKind::disk;
  return s;
}

}  // namespace

int corner_kind(double turn, bool pole)
{
  if(pole && std::abs(turn) > kPoleTipDegrees * M_PI / 180.) return 1;
  const double limit = kCornerTurnDegrees * M_PI / 180.;
  return turn > limit ? 1 : (turn < -limit ? -1 : 0);
}

SurfaceShape classify_surface(const std::vector<LoopCurves> &loops)
{
  for(const LoopCurves &l : loops)
    if(l.curve.empty() || l.degenerate.size() != l.curve.size())
      return other("an empty or malformed boundary loop");
  if(loops.size() == 1) return classify_one_loop(loops[0]);
  if(loops.size() != 2) return other("not one boundary loop");
  SurfaceShape s;
  for(const LoopCurves &l : loops) {
    s.poles += pole_count(l);
    for(const auto &[c, k] : occurrences(l)) s.seams += k > 1;
  }
  if(s.poles) s.why = "a hole and a pole";
  else if(s.seams) {
    s.why = "a hole and a seam";
    s.holed_wall = true;
  }
  else
    s.kind = SurfaceKind::ring;
  return s;
}

std::pair<int, int> tube_circles(const SurfaceShape &shape)
{
  if(shape.kind != SurfaceKind::tube) return {-1, -1};
  std::vector<int> circles;
  for(int c = 0; c < 4; c++) {
    if(shape.chains[c].size() != 1) return {-1, -1};
    if(c != shape.seam_chains[0] && c != shape.seam_chains[1])
      circles.push_back(shape.chains[c][0]);
  }
  return {std::min(circles[0], circles[1]), std::max(circles[0], circles[1])};
}

bool prediction_reads_corners(const SurfaceShape &shape)
{
  return shape.kind == SurfaceKind::disk || shape.kind == SurfaceKind::ring || shape.holed_wall;
}

namespace {

  // a ring's outer loop (the larger) with no reflex corner, its hole with no corner
  bool ring_corners_fit(const std::vector<LoopCorners> &corners)
  {
    if(corners.size() != 2) return false;
    const int outer = corners[0].area >= corners[1].area ? 0 : 1, inner = 1 - outer;
    return corners[outer].reflex == 0 && corners[inner].convex == 0 &&
           corners[inner].reflex == 0;
  }

}  // namespace

bool likely_pattern(const SurfaceShape &shape, const std::vector<LoopCorners> &corners,
                    bool round)
{
  switch(shape.kind) {
  case SurfaceKind::sphere: return round;
  case SurfaceKind::cone: return true;
  case SurfaceKind::tube:
  case SurfaceKind::torus:
    for(const std::vector<int> &chain : shape.chains)
      if(chain.size() != 1) return false;
    return true;
  case SurfaceKind::disk:
    // at most pent5's corners: a disk with 6 to 8 corners rarely gets a pattern (at 2% of
    // the diagonal over 50 CAD models, 14 of them none of hex6, hept7 and oct8 solves), and
    // a disk predicted to get one is left out of the guiding field, which moves the curves'
    // meshes around it
    return corners.size() == 1 && corners[0].reflex == 0 &&
           corners[0].convex <= kMostSeedDiskCorners;
  case SurfaceKind::ring: return ring_corners_fit(corners);
  case SurfaceKind::other: return shape.holed_wall && ring_corners_fit(corners);
  default: return false;
  }
}

}  // namespace quadflow
