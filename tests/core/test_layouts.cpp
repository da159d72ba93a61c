// Tests of the layouts of round faces: include/quadflow/ring_layout.h, cube_sphere.h,
// cone_layout.h.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>

#include <Eigen/Geometry>

#include "quadflow/chord_quantizer.h"
#include "quadflow/cone_layout.h"
#include "quadflow/cube_sphere.h"
#include "quadflow/pattern_catalogue.h"
#include "quadflow/pattern_mesh.h"
#include "quadflow/ring_layout.h"

using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

const quadflow::Pattern &named(const std::string &name)
{
  static const quadflow::CatalogueReading c = quadflow::builtin_patterns();
  for(const quadflow::Pattern &p : c.catalogue.patterns)
    if(p.name == name) return p;
  FAIL("no pattern " << name);
  throw 0;
}

// n points counter-clockwise on a circle of radius r about c, the first at angle phase
std::vector<Vector2d> circle(int n, double r, const Vector2d &c = Vector2d::Zero(),
                             double phase = 0.)
{
  std::vector<Vector2d> p;
  for(int k = 0; k < n; k++) {
    const double t = phase + 2 * M_PI * k / n;
    p.push_back(c + r * Vector2d(std::cos(t), std::sin(t)));
  }
  return p;
}

// a square [-1, 1]^2, `per_side` segments a side, counter-clockwise from (-1, -1); its
// corners' positions
std::vector<Vector2d> square(int per_side, std::vector<int> &corners)
{
  const Vector2d corner[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  std::vector<Vector2d> p;
  corners.clear();
  for(int s = 0; s < 4; s++) {
    corners.push_back((int)p.size());
    for(int k = 0; k < per_side; k++)
      p.push_back(corner[s] + (corner[(s + 1) % 4] - corner[s]) * double(k) / per_side);
  }
  return p;
}

std::vector<Vector3d> in_space(const std::vector<Vector2d> &p)
{
  std::vector<Vector3d> q;
  for(const Vector2d &x : p) q.emplace_back(x.x(), x.y(), 0.);
  return q;
}

// each sector's arcs (outer, inner)
std::vector<std::pair<int, int>> arcs(const quadflow::SectorEnds &e)
{
  std::vector<std::pair<int, int>> a;
  for(std::size_t j = 0; j + 1 < e.outer.size(); j++)
    a.emplace_back(e.outer[j + 1] - e.outer[j], e.inner[j + 1] - e.inner[j]);
  return a;
}

}  // namespace

TEST_CASE("ring_sector_ends: a square plate with a round hole is cut at its corners",
          "[layouts]")
{
  std::vector<int> corners;
  const std::vector<Vector2d> outer = square(4, corners);  // 16 nodes
  const std::vector<Vector2d> hole = circle(24, 0.4);  // a node every 15 degrees
  const quadflow::SectorEnds e = quadflow::ring_sector_ends(outer, corners, hole);
  REQUIRE(e.why.empty());
  CHECK(e.outer == std::vector<int>({0, 4, 8, 12, 16}));
  // the corners at 225, 315, 45 and 135 degrees: the hole's nodes 15, 21, 3 and 9, on
  // ascending positions
  CHECK(e.inner == std::vector<int>({15, 21, 27, 33, 39}));
  for(auto [o, i] : arcs(e)) CHECK((o - i) % 2 == 0);  // quad4-u takes differences of 2
}

TEST_CASE("ring_sector_ends: equal loops get equal arcs, without corners spread lines",
          "[layouts]")
{
  const std::vector<Vector2d> outer = circle(24, 1.), hole = circle(24, 0.5);
  const quadflow::SectorEnds e = quadflow::ring_sector_ends(outer, {}, hole);
  REQUIRE(e.why.empty());
  // 24 / 4 = 6 lines, each from a node of the outer circle to the hole's node at its angle
  CHECK(e.outer == std::vector<int>({0, 4, 8, 12, 16, 20, 24}));
  CHECK(e.inner == e.outer);
  // fewer nodes give at least 3 sectors
  const quadflow::SectorEnds few =
    quadflow::ring_sector_ends(circle(8, 1.), {}, circle(8, 0.5));
  CHECK(few.outer.size() == 4);
}

TEST_CASE("ring_sector_ends: a hole of too few nodes for the lines is refused", "[layouts]")
{
  std::vector<int> corners;
  const std::vector<Vector2d> outer = square(4, corners);
  // after each line the next ends 3 nodes further on the hole: 4 lines need 10 of its nodes
  const quadflow::SectorEnds e = quadflow::ring_sector_ends(outer, corners, circle(6, 0.3));
  CHECK(e.why == "a hole too small for the sectors");
}

TEST_CASE("spread_sector_differences: one U per sector where the arcs allow", "[layouts]")
{
  std::vector<int> outer = {0, 10}, inner = {0, 4};  // one sector, arcs 10 and 4
  quadflow::spread_sector_differences(outer, inner);
  // difference 6: three U's, but the short arc of 4 makes room for one only
  CHECK(outer == std::vector<int>({0, 10}));
  CHECK(inner == std::vector<int>({0, 4}));
  outer = {0, 18};
  inner = {0, 12};  // difference 6, short arc 12: three sectors of 6 and 4 each
  quadflow::spread_sector_differences(outer, inner);
  CHECK(outer == std::vector<int>({0, 6, 12, 18}));
  CHECK(inner == std::vector<int>({0, 4, 8, 12}));
  for(std::size_t j = 0; j + 1 < outer.size(); j++)
    CHECK((outer[j + 1] - outer[j]) - (inner[j + 1] - inner[j]) == 2);
}

TEST_CASE("ring_cross_segments: the lines' length over the mean segment", "[layouts]")
{
  // circles of radius 1 and 0.5, 24 nodes each: the mean segment 0.196, the lines 0.5 long:
  // 2.55 segments, rounded to 3
  const std::vector<Vector2d> outer = circle(24, 1.), hole = circle(24, 0.5);
  const quadflow::SectorEnds e = quadflow::ring_sector_ends(outer, {}, hole);
  CHECK(quadflow::ring_cross_segments(in_space(outer), in_space(hole), e) == 3);
  // a thin ring: one layer when the loops agree, two when a U needs them
  const std::vector<Vector2d> near = circle(24, 0.99);
  CHECK(quadflow::ring_cross_segments(in_space(outer), in_space(near), e) == 1);
  const std::vector<Vector2d> near22 = circle(22, 0.99);
  const quadflow::SectorEnds e22 = quadflow::ring_sector_ends(outer, {}, near22);
  CHECK(quadflow::ring_cross_segments(in_space(outer), in_space(near22), e22) == 2);
}

TEST_CASE("sector_pattern: quad4 for equal arcs, quad4-u turned onto the longer arc",
          "[layouts]")
{
  const quadflow::Pattern &grid = named("quad4"), &u = named("quad4-u");
  const quadflow::SectorPattern even = quadflow::sector_pattern(grid, u, 5, 3, 5);
  CHECK(even.pattern == &grid);
  CHECK(even.sides == std::vector<int>({5, 3, 5, 3}));
  CHECK(even.start == 0);
  REQUIRE(even.chords.status == quadflow::ChordStatus::Solved);

  // U on the outer arc: side 1 starts at the sector's start
  const quadflow::SectorPattern outer = quadflow::sector_pattern(grid, u, 8, 2, 6);
  CHECK(outer.pattern == &u);
  CHECK(outer.sides == std::vector<int>({8, 2, 6, 2}));
  CHECK(outer.start == 0);
  // U on the inner arc: side 1 is the inner arc, which starts after the outer arc and a line
  const quadflow::SectorPattern inner = quadflow::sector_pattern(grid, u, 6, 2, 8);
  CHECK(inner.sides == std::vector<int>({8, 2, 6, 2}));
  CHECK(inner.start == 8);
  for(const quadflow::SectorPattern *s : {&outer, &inner}) {
    REQUIRE(s->chords.status == quadflow::ChordStatus::Solved);
    // the refined pattern has as many boundary nodes as the sector
    CHECK(quadflow::pattern_mesh(*s->pattern, s->chords.s).boundary_nodes == 18);
  }
  // arcs of an odd difference: no pattern
  CHECK(quadflow::sector_pattern(grid, u, 7, 2, 6).chords.status ==
        quadflow::ChordStatus::NoSolution);
}

TEST_CASE("cube_sphere: 6 n^2 quads on the unit sphere, outward, each point once, the seam "
          "a meridian from pole to pole",
          "[layouts]")
{
  // a tilted frame, so that no coordinate is trivially 0
  const Vector3d z = Vector3d(1., 2., 2.) / 3.;
  const Vector3d x = z.unitOrthogonal();
  const std::array<Vector3d, 3> frame = {x, z.cross(x), z};
  for(int n : {2, 4, 6}) {
    const quadflow::CubeSphere s = quadflow::cube_sphere(frame, n);
    CHECK(s.direction.size() == std::size_t(6 * n * n + 2));  // Euler: V = Q + 2
    REQUIRE(s.quads.size() == std::size_t(6 * n * n));
    for(const Vector3d &d : s.direction) CHECK(d.norm() == Approx(1.));
    std::map<std::pair<int, int>, int> edge_uses;
    for(const auto &q : s.quads) {
      const Vector3d centre = (s.direction[q[0]] + s.direction[q[1]] + s.direction[q[2]] +
                               s.direction[q[3]]) / 4.;
      const Vector3d normal = (s.direction[q[2]] - s.direction[q[0]])
                                .cross(s.direction[q[3]] - s.direction[q[1]]);
      CHECK(normal.dot(centre) > 0.);
      for(int k = 0; k < 4; k++) edge_uses[{q[k], q[(k + 1) % 4]}]++;
    }
    // a closed, consistently oriented surface: every edge once each way
    for(const auto &[e, uses] : edge_uses) {
      CHECK(uses == 1);
      CHECK(edge_uses.count({e.second, e.first}) == 1);
    }
    REQUIRE(s.seam.size() == std::size_t(2 * n + 1));
    CHECK((s.direction[s.seam.front()] + z).norm() < 1e-12);
    CHECK((s.direction[s.seam.back()] - z).norm() < 1e-12);
    for(std::size_t k = 0; k < s.seam.size(); k++) {
      const Vector3d &d = s.direction[s.seam[k]];
      CHECK(std::abs(d.dot(frame[1])) < 1e-12);
      CHECK(d.dot(x) > -1e-12);
      if(k) CHECK(d.dot(z) > s.direction[s.seam[k - 1]].dot(z));
    }
  }
  CHECK_THROWS(quadflow::cube_sphere(frame, 3));
}

TEST_CASE("cone_cuts: sectors of about equal angles, even, that tri3 takes", "[layouts]")
{
  // a rim of 24 segments around a full turn, equal angles
  std::vector<double> psi;
  for(int j = 0; j <= 24; j++) psi.push_back(2 * M_PI * j / 24);
  // 360 / 85 = 4.2: 4 sectors of 6 segments
  CHECK(quadflow::cone_cuts(psi, 2 * M_PI, 8) == std::vector<int>({0, 6, 12, 18, 24}));
  // a short seam: half a sector's rim must stay below it, so more sectors
  CHECK(quadflow::cone_cuts(psi, 2 * M_PI, 3) == std::vector<int>({0, 4, 8, 12, 16, 20, 24}));
  // a pointed apex seen as 90 degrees: 2 sectors at least, but neither past half the turn
  CHECK(quadflow::cone_cuts(psi, M_PI / 2, 20) == std::vector<int>({0, 12, 24}));
  // rim nodes bunched at the start: the cuts follow the angles, not the node count
  std::vector<double> bunched;
  for(int j = 0; j <= 24; j++) bunched.push_back(2 * M_PI * std::pow(j / 24., 2.));
  const std::vector<int> cut = quadflow::cone_cuts(bunched, 2 * M_PI, 20);
  REQUIRE(cut.size() == 5);
  for(std::size_t i = 0; i + 1 < cut.size(); i++) {
    CHECK((cut[i + 1] - cut[i]) % 2 == 0);
    CHECK(bunched[cut[i + 1]] - bunched[cut[i]] <= 0.5 * 2 * M_PI);
  }
  CHECK(cut[1] > 6);  // a quarter turn is past the rim's quarter
  // rim nodes too few where the angle is: the sector from 30 to 220 degrees (53% of the turn)
  // would fold its apex quad, and no other even cut is nearer equal angles
  std::vector<double> gap;
  for(double degrees : {0., 10., 20., 30., 220., 240., 260., 280., 360.})
    gap.push_back(degrees * M_PI / 180.);
  CHECK(quadflow::cone_cuts(gap, M_PI, 10).empty());
  // a rim of 34 equal segments (Cone_1.brep at size 18.5, 113.7 degrees developed): two even
  // sectors are 16 and 18, the second past half the turn, whose apex quad folds: three
  std::vector<double> odd_half;
  for(int j = 0; j <= 34; j++) odd_half.push_back(113.7 * M_PI / 180. * j / 34);
  const std::vector<int> three = quadflow::cone_cuts(odd_half, 113.7 * M_PI / 180., 18);
  REQUIRE(three.size() == 4);
  for(std::size_t i = 0; i + 1 < three.size(); i++) CHECK(three[i + 1] - three[i] <= 17);
  // a seam of one segment: no tri3 fits
  CHECK(quadflow::cone_cuts(psi, 2 * M_PI, 1).empty());
}

namespace {

// A right circular cone of half-angle 45 degrees, its apex at (0, 0, 1) over a rim of n nodes
// on the unit circle (rim[n] = rim[0]), parametrized by u = the angle about the axis
// (periodic) and v = the height (0 at the rim, 1 at the apex), u running along the rim.
struct UnitCone {
  Vector3d apex{0., 0., 1.};
  std::vector<Vector3d> rim;
  quadflow::ConeDevelopment dev;
  std::vector<Vector2d> seam_uv;  // from the rim to the apex, R segments

  UnitCone(int n, int R)
  {
    for(int j = 0; j <= n; j++) {
      const double u = 2 * M_PI * j / n;
      rim.emplace_back(std::cos(u), std::sin(u), 0.);
      dev.rim_uv.emplace_back(u, 0.);
    }
    dev.periodic = 0;
    dev.apex_q = 1.;
    for(int m = 0; m <= R; m++) seam_uv.emplace_back(0., double(m) / R);
  }
};

}  // namespace

TEST_CASE("develop_cone_rim: distances to the apex and the angle along the rim", "[layouts]")
{
  UnitCone cone(16, 4);
  REQUIRE(quadflow::develop_cone_rim(cone.apex, cone.rim, cone.dev) == "");
  REQUIRE(cone.dev.rho.size() == 17);
  for(double r : cone.dev.rho) CHECK(r == Approx(std::sqrt(2.)));
  // developed, a 45-degree cone is a disk of radius sqrt(2) less a sector: its whole angle is
  // the rim's length over that radius, 2 pi / sqrt(2) (the chords slightly less)
  const double chord = 2 * std::sin(M_PI / 16);
  CHECK(cone.dev.psi.front() == 0.);
  CHECK(cone.dev.psi.back() == Approx(16 * 2 * std::asin(chord / 2 / std::sqrt(2.))));
  CHECK(cone.dev.psi.back() == Approx(2 * M_PI / std::sqrt(2.)).epsilon(0.01));
  for(std::size_t j = 1; j < cone.dev.psi.size(); j++)
    CHECK(cone.dev.psi[j] > cone.dev.psi[j - 1]);

  std::vector<Vector3d> touching = cone.rim;
  touching[3] = cone.apex;
  CHECK(quadflow::develop_cone_rim(cone.apex, touching, cone.dev) == "a rim node at the apex");
  const std::vector<Vector3d> flat(17, Vector3d(1., 0., 0.));
  CHECK(quadflow::develop_cone_rim(cone.apex, flat, cone.dev) == "a flat apex");
}

TEST_CASE("cone_uv: along the generatrix at the angle, clamped to the rim and the apex",
          "[layouts]")
{
  UnitCone cone(8, 4);
  REQUIRE(quadflow::develop_cone_rim(cone.apex, cone.rim, cone.dev) == "");
  const std::vector<double> &psi = cone.dev.psi;
  const double rho = cone.dev.rho[0];
  // at a rim node's angle, half way to the apex
  const Vector2d half = quadflow::cone_uv(cone.dev, rho / 2, psi[3]);
  CHECK(half.x() == Approx(2 * M_PI * 3 / 8));
  CHECK(half.y() == Approx(0.5));
  // between two rim nodes: their parameters interpolated
  const Vector2d between = quadflow::cone_uv(cone.dev, rho, 0.5 * (psi[5] + psi[6]));
  CHECK(between.x() == Approx(2 * M_PI * 5.5 / 8));
  CHECK(between.y() == Approx(0.).margin(1e-12));
  // beyond the rim: on it; at the apex: the apex's parameter
  CHECK(quadflow::cone_uv(cone.dev, 2 * rho, psi[2]).y() == 0.);
  CHECK(quadflow::cone_uv(cone.dev, 0., psi[2]).y() == 1.);
  // angles past either end: the first or the last generatrix's side
  CHECK(quadflow::cone_uv(cone.dev, rho, -0.1).x() < 0.);
  CHECK(quadflow::cone_uv(cone.dev, rho, psi.back() + 0.1).x() > 2 * M_PI);
}

TEST_CASE("cone_sectors_reversed: the face cut open along the seam, clockwise in (u, v)",
          "[layouts]")
{
  UnitCone cone(8, 4);
  // u grows along the rim: the cut-open face (down the seam at u = 0, along the rim, up at
  // 2 pi) runs counter-clockwise
  CHECK_FALSE(quadflow::cone_sectors_reversed(cone.dev, cone.seam_uv));
  // u falls along the rim: clockwise
  for(Vector2d &uv : cone.dev.rim_uv) uv.x() = -uv.x();
  CHECK(quadflow::cone_sectors_reversed(cone.dev, cone.seam_uv));
  // the other parameter periodic: the same rim, v and u swapped, mirrors the plane
  UnitCone swapped(8, 4);
  for(Vector2d &uv : swapped.dev.rim_uv) uv = Vector2d(uv.y(), uv.x());
  for(Vector2d &uv : swapped.seam_uv) uv = Vector2d(uv.y(), uv.x());
  swapped.dev.periodic = 1;
  CHECK(quadflow::cone_sectors_reversed(swapped.dev, swapped.seam_uv));
}

namespace {

// The radial lines of a unit cone at the cuts, as the adapter makes them: R + 1 developed
// points (distance, angle) from the rim to the apex, equally spaced
std::vector<std::vector<Vector2d>> radialLines(const UnitCone &cone, const std::vector<int> &cut,
                                               int R)
{
  std::vector<std::vector<Vector2d>> line(cut.size());
  for(std::size_t i = 0; i < cut.size(); i++)
    for(int m = 0; m <= R; m++)
      line[i].emplace_back(cone.dev.rho[cut[i]] * (R - m) / R, cone.dev.psi[cut[i]]);
  return line;
}

}  // namespace

TEST_CASE("cone_sector: tri3 in a sector, its nodes inside it in (u, v)", "[layouts]")
{
  const int n = 24, R = 5;
  UnitCone cone(n, R);
  REQUIRE(quadflow::develop_cone_rim(cone.apex, cone.rim, cone.dev) == "");
  const std::vector<int> cut = quadflow::cone_cuts(cone.dev.psi, 2 * M_PI, R);
  REQUIRE(cut == std::vector<int>({0, 6, 12, 18, 24}));
  const std::vector<std::vector<Vector2d>> line = radialLines(cone, cut, R);
  for(int i = 0; i < 4; i++) {
    const quadflow::ConeSector s = quadflow::cone_sector(named("tri3"), cone.dev, cut, i,
                                                         false, line);
    REQUIRE(s.why == "");
    // its boundary: the apex, R - 1 nodes down line i, the rim's 6 segments, R nodes up
    CHECK(s.mesh.boundary_nodes == 1 + (R - 1) + 6 + R);
    REQUIRE(s.uv.size() == std::size_t(s.mesh.node_count - s.mesh.boundary_nodes));
    REQUIRE(!s.uv.empty());
    for(const Vector2d &uv : s.uv) {
      CHECK(uv.x() > 2 * M_PI * cut[i] / n);
      CHECK(uv.x() < 2 * M_PI * cut[i + 1] / n);
      CHECK(uv.y() > 0.);
      CHECK(uv.y() < 1.);
    }
    // the sector's boundary runs counter-clockwise in (u, v), and so do its quads
    int inner = 0;
    for(const auto &q : s.mesh.quads) {
      if(*std::min_element(q.begin(), q.end()) < s.mesh.boundary_nodes) continue;
      double area = 0.;
      for(int c = 0; c < 4; c++) {
        const Vector2d &a = s.uv[q[c] - s.mesh.boundary_nodes],
                       &b = s.uv[q[(c + 1) % 4] - s.mesh.boundary_nodes];
        area += a.x() * b.y() - a.y() * b.x();
      }
      CHECK(area > 0.);
      inner++;
    }
    CHECK(inner > 0);
  }
  // a sector whose rim needs more chords than its sides allow: refused, with the reason
  const std::vector<int> whole = {0, 24};
  const quadflow::ConeSector wide = quadflow::cone_sector(named("tri3"), cone.dev, whole, 0,
                                                          false, radialLines(cone, whole, 2));
  CHECK(wide.why == "a sector no tri3 takes");
}
