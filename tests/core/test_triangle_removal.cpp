// Tests of include/quadflow/triangle_removal.h and element_quality.h
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <random>

#include "mesh_fixtures.h"
#include "quadflow/element_quality.h"
#include "quadflow/triangle_removal.h"
#include "quadflow/winslow_smoother.h"

using quadflow::MixedMesh;

TEST_CASE("scaled_jacobian: square, equilateral triangle, inverted and flat corners",
          "[element_quality]")
{
  const Eigen::Vector3d z(0, 0, 1);
  std::vector<Eigen::Vector3d> p = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                    {0.5, std::sqrt(3.) / 2, 0}, {0.6, 0.4, 0}};
  CHECK(quadflow::scaled_jacobian(p, {0, 1, 2, 3}, z) == Approx(1.));
  CHECK(quadflow::scaled_jacobian(p, {0, 1, 4, -1}, z) == Approx(1.));
  CHECK(quadflow::scaled_jacobian(p, {0, 3, 2, 1}, z) == Approx(-1.));
  // a reflex corner at node 5
  CHECK(quadflow::scaled_jacobian(p, {0, 1, 2, 5}, z) < 0.);
  // a flat corner: node 5 on the diagonal 0-2 makes the corner at 5 flat
  std::vector<Eigen::Vector3d> flat = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 1, 0}};
  CHECK(quadflow::scaled_jacobian(flat, {0, 1, 2, 3}, z) == Approx(0.).margin(1e-12));
  // a repeated node
  CHECK(quadflow::scaled_jacobian(p, {0, 1, 1, 3}, z) == -1.);
  std::vector<Eigen::Vector2d> q = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  CHECK(quadflow::scaled_jacobian(q, {0, 1, 2, 3}) == Approx(1.));
  CHECK(quadflow::scaled_jacobian(q, {3, 2, 1, 0}) == Approx(-1.));
}

TEST_CASE("remove_triangles: two triangles far apart merge across a row of quads",
          "[triangle_removal]")
{
  MixedMesh m = fixtures::quad_grid(8, 3);
  fixtures::split_quad(m, 0 * 8 + 1);
  fixtures::split_quad(m, 2 * 8 + 6);
  const auto boundary = fixtures::boundary_edges(m);
  const double area = fixtures::signed_area(m);
  const auto points = m.points;
  const auto r = quadflow::remove_triangles(m);
  CHECK(r.error.empty());
  CHECK(r.triangles_before == 4);
  CHECK(r.merged_pairs == 2);
  CHECK(r.triangles_left == 0);
  CHECK(quadflow::triangle_count(m) == 0);
  CHECK(m.elements.size() == 24);  // 26 elements, two pairs merged
  CHECK(fixtures::consistently_oriented(m));
  CHECK(fixtures::boundary_edges(m) == boundary);
  CHECK(fixtures::signed_area(m) == Approx(area));
  CHECK(m.points == points);
}

TEST_CASE("remove_triangles: a fully triangulated grid ends all-quad, one walk at a time",
          "[triangle_removal]")
{
  std::mt19937 rng(7);
  for(int nx : {2, 3, 6, 11}) {
    for(int ny : {2, 5, 8}) {
      MixedMesh m = fixtures::quad_grid(nx, ny);
      // split a random half of the quads, and one more if needed for an even count
      const std::size_t quads = m.elements.size();
      std::vector<std::size_t> chosen;
      for(std::size_t k = 0; k < quads; k++)
        if(rng() % 2) chosen.push_back(k);
      for(std::size_t k : chosen) fixtures::split_quad(m, k);
      const auto boundary = fixtures::boundary_edges(m);
      const double area = fixtures::signed_area(m);
      const int triangles = quadflow::triangle_count(m);
      const auto r = quadflow::remove_triangles(m);
      INFO("grid " << nx << " x " << ny << ", " << triangles << " triangles");
      CHECK(r.error.empty());
      CHECK(r.triangles_before == triangles);
      CHECK(r.triangles_left == 0);
      CHECK(r.merged_pairs == triangles / 2);
      CHECK(fixtures::consistently_oriented(m));
      CHECK(fixtures::boundary_edges(m) == boundary);
      CHECK(fixtures::signed_area(m) == Approx(area));
    }
  }
}

TEST_CASE("remove_triangles: an odd boundary keeps one triangle; components are separate",
          "[triangle_removal]")
{
  // one triangle alone: nothing to pair with
  MixedMesh single;
  single.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  single.elements = {{0, 1, 2, -1}};
  auto r = quadflow::remove_triangles(single);
  CHECK(r.error.empty());
  CHECK(r.triangles_left == 1);
  CHECK(r.merged_pairs == 0);

  // two grids side by side, not connected, each with one triangle pair after a split
  MixedMesh m = fixtures::quad_grid(3, 3);
  MixedMesh other = fixtures::quad_grid(3, 3);
  const int offset = (int)m.points.size();
  for(auto p : other.points) m.points.push_back(p + Eigen::Vector3d(10, 0, 0));
  for(auto e : other.elements) {
    for(int &v : e) v += offset;
    m.elements.push_back(e);
  }
  fixtures::split_quad(m, 4);
  fixtures::split_quad(m, 9 + 4);
  r = quadflow::remove_triangles(m);
  CHECK(r.triangles_left == 0);
  CHECK(r.merged_pairs == 2);
  CHECK(fixtures::consistently_oriented(m));
}

TEST_CASE("remove_triangles: elements listed backwards are reversed; a non-manifold mesh "
          "is refused untouched",
          "[triangle_removal]")
{
  MixedMesh m = fixtures::quad_grid(3, 2);
  fixtures::split_quad(m, 0);
  fixtures::split_quad(m, 5);
  const double area = fixtures::signed_area(m);
  std::swap(m.elements[2][1], m.elements[2][3]);  // one quad reversed
  std::swap(m.elements[6][1], m.elements[6][2]);  // and one triangle
  CHECK_FALSE(fixtures::consistently_oriented(m));
  auto r = quadflow::remove_triangles(m);
  CHECK(r.error.empty());
  CHECK(r.reoriented == 2);
  CHECK(r.triangles_left == 0);
  CHECK(fixtures::consistently_oriented(m));
  CHECK(fixtures::signed_area(m) == Approx(area));  // the majority's side

  // a third element on the interior edge 1-4 of a grid: a fin
  MixedMesh n = fixtures::quad_grid(2, 1);
  fixtures::split_quad(n, 0);
  n.points.emplace_back(1, 1, 1);
  n.points.emplace_back(1, 0, 1);
  n.locked.insert(n.locked.end(), {1, 1});
  n.params.insert(n.params.end(), {{1, 1}, {1, 0}});
  n.elements.push_back({1, 4, (int)n.points.size() - 2, (int)n.points.size() - 1});
  const auto before = n.elements;
  r = quadflow::remove_triangles(n);
  CHECK_FALSE(r.error.empty());
  CHECK(r.error.find("non-manifold") != std::string::npos);
  CHECK(n.elements == before);
  r = quadflow::repair_frozen_corners(n);
  CHECK_FALSE(r.error.empty());
  CHECK(n.elements == before);
}

namespace {

  // A mesh of the given polygons over integer points, every node locked (all on the
  // boundary in the strips below).
  MixedMesh polygons(const std::vector<std::vector<std::pair<int, int>>> &elements)
  {
    MixedMesh m;
    std::map<std::pair<int, int>, int> id;
    for(const auto &e : elements) {
      std::array<int, 4> el{-1, -1, -1, -1};
      for(std::size_t k = 0; k < e.size(); k++) {
        auto it = id.find(e[k]);
        if(it == id.end()) {
          it = id.emplace(e[k], (int)m.points.size()).first;
          m.points.emplace_back(e[k].first, e[k].second, 0.);
          m.params.emplace_back(e[k].first, e[k].second);
          m.normals.emplace_back(0., 0., 1.);
          m.locked.push_back(1);
        }
        el[k] = it->second;
      }
      m.elements.push_back(el);
    }
    return m;
  }

  // Smooths the planar mesh with the core's smoother and returns its worst element.
  double smoothed_min_quality(MixedMesh &m)
  {
    std::vector<Eigen::Vector2d> p;
    for(const auto &x : m.points) p.emplace_back(x.x(), x.y());
    quadflow::winslow_smooth(p, m.elements, m.locked);
    for(std::size_t i = 0; i < p.size(); i++) m.points[i] = Eigen::Vector3d(p[i].x(), p[i].y(), 0.);
    double worst = 1.;
    for(const auto &e : m.elements)
      worst = std::min(worst, quadflow::scaled_jacobian(m.points, e, Eigen::Vector3d(0, 0, 1)));
    return worst;
  }

  // What every chord test checks: all-quad, the boundary and the old nodes as they were,
  // the new nodes free, and a valid mesh once smoothed.
  void check_chords(MixedMesh &m, int chords, int added)
  {
    const auto boundary = fixtures::boundary_edges(m);
    const double area = fixtures::signed_area(m);
    const auto points = m.points;
    const auto r = quadflow::remove_triangles(m);
    CHECK(r.error.empty());
    CHECK(r.merged_pairs == 0);
    CHECK(r.chords == chords);
    CHECK(r.nodes_added == added);
    CHECK(r.triangles_left == 0);
    CHECK(quadflow::triangle_count(m) == 0);
    CHECK(fixtures::consistently_oriented(m));
    CHECK(fixtures::boundary_edges(m) == boundary);
    CHECK(fixtures::signed_area(m) == Approx(area));
    REQUIRE(m.points.size() == points.size() + added);
    REQUIRE(m.params.size() == m.points.size());
    REQUIRE(m.normals.size() == m.points.size());
    REQUIRE(m.locked.size() == m.points.size());
    CHECK(std::equal(points.begin(), points.end(), m.points.begin()));
    for(std::size_t i = points.size(); i < m.points.size(); i++) CHECK_FALSE(m.locked[i]);
    std::vector<int> uses(m.points.size(), 0);
    for(const auto &e : m.elements)
      for(int k = 0; k < 4; k++) uses[e[k]]++;
    CHECK(std::count(uses.begin(), uses.end(), 0) == 0);
    const double worst = smoothed_min_quality(m);
    INFO("worst element after smoothing: " << worst);
    CHECK(worst > 0.1);
  }

}  // namespace

TEST_CASE("remove_triangles: a strip one element wide gets a chord where no walk gets through",
          "[triangle_removal]")
{
  // a triangle at each end of a row of quads, every node on the boundary: the last merge
  // would leave a straight corner on three locked nodes, so the walks give up
  const int n = 7;
  std::vector<std::vector<std::pair<int, int>>> e{{{0, 0}, {1, 0}, {1, 1}}};
  for(int i = 1; i + 1 < n; i++) e.push_back({{i, 0}, {i + 1, 0}, {i + 1, 1}, {i, 1}});
  e.push_back({{n - 1, 0}, {n, 0}, {n - 1, 1}});
  MixedMesh m = polygons(e);
  // one node on each of the n - 1 rungs crossed, none at the centre of a quad
  check_chords(m, 1, n - 1);
  CHECK(m.elements.size() == 2 + 2 * (n - 2));
}

TEST_CASE("remove_triangles: a chord turning a corner gets a node at the corner quad's centre",
          "[triangle_removal]")
{
  // an L of unit squares, one wide, with a triangle at each end
  MixedMesh m = polygons({{{0, 0}, {1, 0}, {1, 1}},
                          {{1, 0}, {2, 0}, {2, 1}, {1, 1}},
                          {{2, 0}, {3, 0}, {3, 1}, {2, 1}},
                          {{2, 1}, {3, 1}, {3, 2}, {2, 2}},
                          {{2, 2}, {3, 2}, {2, 3}}});
  // four rungs crossed, one turn
  check_chords(m, 1, 5);
  CHECK(m.elements.size() == 2 + 2 + 3 + 2);
}

TEST_CASE("remove_triangles: two touching triangles whose quad is reflex become five quads",
          "[triangle_removal]")
{
  // the sliver at a cusp of the CAD: only a reflex quad joins them, nothing else is near
  MixedMesh m = polygons({{{0, 0}, {6, 0}, {4, 2}}, {{0, 0}, {4, 2}, {6, 6}}});
  check_chords(m, 1, 4);
  CHECK(m.elements.size() == 5);
}

TEST_CASE("remove_triangles: a node of two quads whose merged quad would be flat becomes five "
          "quads",
          "[triangle_removal]")
{
  // v (free) in two quads only; merging them would leave a straight corner at x on three
  // boundary nodes a, x, b
  MixedMesh m;
  m.points = {{1, 0.4, 0}, {0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 1, 0}};  // v, a, x, b, y
  m.params = {{1, 0.4}, {0, 0}, {1, 0}, {2, 0}, {1, 1}};
  m.normals.assign(5, Eigen::Vector3d(0, 0, 1));
  m.locked = {0, 1, 1, 1, 1};
  m.elements = {{0, 1, 2, 3}, {0, 3, 4, 1}};
  const auto boundary = fixtures::boundary_edges(m);
  const double area = fixtures::signed_area(m);
  const auto r = quadflow::remove_triangles(m);
  CHECK(r.error.empty());
  CHECK(r.nodes_removed == std::vector<int>{0});
  CHECK(r.nodes_added == 4);
  CHECK(m.elements.size() == 5);
  CHECK(fixtures::consistently_oriented(m));
  CHECK(fixtures::boundary_edges(m) == boundary);
  CHECK(fixtures::signed_area(m) == Approx(area));
  for(const auto &e : m.elements)
    for(int k = 0; k < 4; k++) CHECK(e[k] != 0);  // v is in no element any more
  CHECK(smoothed_min_quality(m) > 0.1);
}

namespace {

  // A repair of the corner at node: all-quad, oriented, the boundary and the area kept, the
  // node in two elements
  template <class Edges>
  void check_repaired_at(const MixedMesh &m, const Edges &boundary, double area, int node)
  {
    CHECK(quadflow::triangle_count(m) == 0);
    CHECK(fixtures::consistently_oriented(m));
    CHECK(fixtures::boundary_edges(m) == boundary);
    CHECK(fixtures::signed_area(m) == Approx(area));
    int at_node = 0;
    for(const auto &e : m.elements)
      for(int k = 0; k < 4; k++) at_node += e[k] == node;
    CHECK(at_node == 2);
  }

}  // namespace

TEST_CASE("repair_frozen_corners: a quad on three boundary nodes in a row, its neighbours along "
          "the boundary too, becomes five quads",
          "[triangle_removal]")
{
  // p0..p4 on a straight boundary, d free; the quad (p1, p2, p3, d) has a straight corner
  // at p2, and merging it with either neighbour and splitting again from p2 leaves a
  // straight corner at p1 or p3 (i01o_m1's flange: min SICN 0.055 there, a quad on three
  // nodes of a circle)
  MixedMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0},  // p0..p4
              {2, 1, 0},                                              // d
              {0, 2, 0}, {2, 2.6, 0}, {4, 2, 0}};                     // e, g, f
  for(const auto &x : m.points) m.params.emplace_back(x.x(), x.y());
  m.normals.assign(m.points.size(), Eigen::Vector3d(0, 0, 1));
  m.locked = {1, 1, 1, 1, 1, 0, 1, 1, 1};
  m.elements = {{0, 1, 5, 6}, {1, 2, 3, 5}, {3, 4, 8, 5}, {6, 5, 8, 7}};
  const auto boundary = fixtures::boundary_edges(m);
  const double area = fixtures::signed_area(m);
  CHECK(smoothed_min_quality(m) < 0.01);  // no position of d helps the corner at p2
  const auto r = quadflow::repair_frozen_corners(m);
  CHECK(r.error.empty());
  CHECK(r.corners_repaired == 1);
  CHECK(r.nodes_added == 4);
  CHECK(m.elements.size() == 8);
  // p2 is in two quads now, and the smoother makes every element good
  check_repaired_at(m, boundary, area, 2);
  CHECK(smoothed_min_quality(m) > 0.4);
}

TEST_CASE("remove_triangles: a triangle listed twice at a cone's apex becomes two quads through "
          "the apex",
          "[triangle_removal]")
{
  // A cone, apex 8 above a base of radius 5; an inner ring of 4 nodes at radius 2, the
  // outer ring at the base. As Gmsh's periodic mesher leaves it: one quad over the inner
  // ring cuts the tip off below the apex, and the triangle (apex, r0, r3) is listed twice
  // on the edge r3-r0, which that quad and the outer quad below it share.
  const double pi = std::acos(-1.);
  auto cone = [&](double r, double angle) {
    return Eigen::Vector3d(r * std::cos(angle), r * std::sin(angle), 8. * (1. - r / 5.));
  };
  MixedMesh m;
  for(int i = 0; i < 4; i++) m.points.push_back(cone(2., i * pi / 2));  // r0..r3: 0..3
  for(int i = 0; i < 4; i++) m.points.push_back(cone(5., i * pi / 2));  // o0..o3: 4..7
  m.points.push_back({0, 0, 8});                                         // the apex: 8
  m.locked = {0, 0, 0, 0, 1, 1, 1, 1, 1};
  m.elements.push_back({0, 1, 2, 3});
  for(int i = 0; i < 4; i++) m.elements.push_back({(i + 1) % 4, i, 4 + i, 4 + (i + 1) % 4});
  m.elements.push_back({8, 3, 0, -1});
  m.elements.push_back({8, 0, 3, -1});
  const MixedMesh bare = m;
  // the surface's outward normals at the nodes (the apex's is not defined: straight up)
  for(const auto &p : m.points) {
    const double r = std::hypot(p.x(), p.y());
    m.normals.push_back(r > 0. ? Eigen::Vector3d(p.x() / r, p.y() / r, 5. / 8.).normalized()
                               : Eigen::Vector3d(0, 0, 1));
  }
  const auto r = quadflow::remove_triangles(m);
  CHECK(r.error.empty());
  CHECK(r.pillows == 1);
  CHECK(r.triangles_before == 2);
  CHECK(quadflow::triangle_count(m) == 0);
  CHECK(m.elements.size() == 6);  // the cap quad split in two, the outer four
  int atApex = 0;
  for(const auto &e : m.elements) atApex += std::count(e.begin(), e.end(), 8);
  CHECK(atApex == 2);
  CHECK(fixtures::consistently_oriented(m));
  for(const auto &e : m.elements) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for(int v : e) c += m.points[v] / 4.;
    const Eigen::Vector3d outward = Eigen::Vector3d(c.x(), c.y(), 5. / 8. * std::hypot(c.x(), c.y()))
                                      .normalized();
    CHECK(quadflow::scaled_jacobian(m.points, e, outward) > 0.3);
  }
  // without normals, the same (each new quad judged against its own normal)
  MixedMesh n = bare;
  CHECK(quadflow::remove_triangles(n).pillows == 1);
  CHECK(n.elements == m.elements);

  // a repeated triangle whose nodes all have other elements is not a pillow: the mesh is
  // reported non-manifold and left as it was
  MixedMesh bad = fixtures::quad_grid(3, 3);
  fixtures::split_quad(bad, 4);
  bad.elements.push_back(bad.elements.back());
  const auto before = bad.elements;
  const auto rb = quadflow::remove_triangles(bad);
  CHECK_FALSE(rb.error.empty());
  CHECK(rb.pillows == 0);
  CHECK(bad.elements == before);
}

TEST_CASE("repair_frozen_corners: a sharp corner of the boundary stays in one quad",
          "[triangle_removal]")
{
  // a wedge of 10 degrees at p0 (a cusp-like CAD corner), boundary p0 .. p5 around the free
  // nodes d and e: the quad (p0, p1, d, p5) covers the whole corner. Split between two
  // quads, each would get 5 degrees there; the repair must leave it (part.step's plane
  // surface 20 had its 2.4 degree corner split that way: min SICN 0.021, 0.041 in one quad).
  // The corner at p3, on three locked nodes too, is not sharp enough to matter (78 degrees).
  const double t = 10. * 3.14159265358979323846 / 180.;
  MixedMesh m;
  m.points = {{0, 0, 0},                                    // p0, the corner
              {2, 0, 0},         {4, 0, 0},                 // p1, p2 on one side
              {4.4, 0.35, 0},                               // p3, closing the wedge
              {4 * std::cos(t), 4 * std::sin(t), 0},        // p4, p5 on the other side
              {2 * std::cos(t), 2 * std::sin(t), 0},
              {3, 0.28, 0},      {3.6, 0.3, 0}};            // d, e, free
  for(const auto &x : m.points) m.params.emplace_back(x.x(), x.y());
  m.normals.assign(m.points.size(), Eigen::Vector3d(0, 0, 1));
  m.locked = {1, 1, 1, 1, 1, 1, 0, 0};
  m.elements = {{0, 1, 6, 5}, {1, 2, 7, 6}, {7, 2, 3, 4}, {6, 7, 4, 5}};
  REQUIRE(fixtures::consistently_oriented(m));
  REQUIRE(fixtures::boundary_edges(m).size() == 6);
  const auto before = m.elements;
  const auto r = quadflow::repair_frozen_corners(m);
  CHECK(r.error.empty());
  CHECK(r.corners_repaired == 0);
  CHECK(m.elements == before);
  CHECK(m.points.size() == 8);
}

TEST_CASE("corner_sine_after_split: the turn at a corner of a circle arc halves with its chords",
          "[triangle_removal]")
{
  // chords spanning 2a of arc either side: the corner between them turns by 2a; split in
  // two, the chords span a and the corner turns by a
  for(double a : {0.05, 0.1, 0.2, 0.5}) {
    const double coarse = std::sin(2. * a), fine = std::sin(a);
    CHECK(quadflow::corner_sine_after_split(coarse, 2.) == Approx(fine));
  }
  CHECK(quadflow::corner_sine_after_split(0.3, 1.) == Approx(0.3));
  // a corner a mesh kept (sine above 0.3) has a sine above 0.152 once split (about 171
  // degrees: sin(asin(0.3) / 2) = 0.1518)
  CHECK(quadflow::corner_sine_after_split(quadflow::kRepairCornerSine, 2.) ==
        Approx(0.1518).epsilon(1e-3));
}

TEST_CASE("repair_frozen_corners: a corner of 165 degrees on a circle arc is repaired at the "
          "default sine, not at a lighter one",
          "[triangle_removal]")
{
  // p0..p4 on a circle arc of radius 4, 15 degrees apart, the domain inside the circle: the
  // quad (p1, p2, p3, d) has a corner of 165 degrees at p2 (sine 0.26), as a split leaves a
  // corner of 150 degrees of the mesh it split
  const double pi = std::acos(-1.), step = pi / 12., radius = 4.;
  MixedMesh m;
  for(int k = 0; k < 5; k++) {
    const double t = (k - 2) * step;
    m.points.emplace_back(2. + radius * std::sin(t), radius - radius * std::cos(t), 0.);
  }
  m.points.insert(m.points.end(), {{2, 1, 0},                                      // d
                                   {0.0, 2.2, 0}, {2, 2.6, 0}, {4.0, 2.2, 0}});  // e, g, f
  for(const auto &x : m.points) m.params.emplace_back(x.x(), x.y());
  m.normals.assign(m.points.size(), Eigen::Vector3d(0, 0, 1));
  m.locked = {1, 1, 1, 1, 1, 0, 1, 1, 1};
  m.elements = {{0, 1, 5, 6}, {1, 2, 3, 5}, {3, 4, 8, 5}, {6, 5, 8, 7}};
  REQUIRE(fixtures::consistently_oriented(m));
  const auto boundary = fixtures::boundary_edges(m);
  const double area = fixtures::signed_area(m);
  const auto before = m.elements;
  const MixedMesh original = m;
  const double lighter = quadflow::corner_sine_after_split(quadflow::kRepairCornerSine, 2.);
  auto r = quadflow::repair_frozen_corners(m, lighter);
  CHECK(r.error.empty());
  CHECK(r.corners_repaired == 0);
  CHECK(m.elements == before);
  r = quadflow::repair_frozen_corners(m);
  CHECK(r.error.empty());
  CHECK(r.corners_repaired >= 1);
  check_repaired_at(m, boundary, area, 2);

  // remove_triangles repairs at the sine its options say
  MixedMesh walked = original;
  quadflow::TriangleRemovalOptions options;
  options.repair_sine = lighter;
  CHECK(quadflow::remove_triangles(walked, options).corners_repaired == 0);
  CHECK(walked.elements == before);
  walked = original;
  options.repair_sine = quadflow::kRepairCornerSine;
  CHECK(quadflow::remove_triangles(walked, options).corners_repaired >= 1);
}
