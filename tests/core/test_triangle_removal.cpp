// Tests of include/quadflow/triangle_removal.h and element_quality.h
#include <catch2/catch.hpp>

#include <random>

#include "mesh_fixtures.h"
#include "quadflow/element_quality.h"
#include "quadflow/triangle_removal.h"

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

TEST_CASE("remove_triangles: an inconsistently oriented mesh is refused untouched",
          "[triangle_removal]")
{
  MixedMesh m = fixtures::quad_grid(3, 2);
  fixtures::split_quad(m, 0);
  fixtures::split_quad(m, 5);
  std::swap(m.elements[2][1], m.elements[2][3]);  // one quad reversed
  const auto before = m.elements;
  const auto r = quadflow::remove_triangles(m);
  CHECK_FALSE(r.error.empty());
  CHECK(r.triangles_left == 4);
  CHECK(m.elements == before);
}
