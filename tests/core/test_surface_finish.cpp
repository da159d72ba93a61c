// Tests of include/quadflow/surface_finish.h: the finish, smoothing and polish of a surface's
// mesh, on data.
#include <catch2/catch.hpp>

#include <algorithm>

#include "mesh_fixtures.h"
#include "quadflow/element_quality.h"
#include "quadflow/surface_finish.h"

using quadflow::MixedMesh;
using quadflow::SurfaceFinishOptions;

namespace {

  // a gentle bowl over the unit grid's parameters: no mesh of straight edges lies on it
  const fixtures::Analytic bowl{[](const Eigen::Vector2d &uv) {
    return Eigen::Vector3d(uv.x(), uv.y(), 0.05 * (uv.x() * uv.x() + uv.y() * uv.y()));
  }};

  quadflow::SurfaceGeometry bowl_geometry()
  {
    quadflow::SurfaceGeometry g = bowl.geometry();
    // over the whole surface: the point right above or below (exact on a height field only
    // to first order, refined from there like the local search)
    g.closest = [g](const Eigen::Vector3d &p, Eigen::Vector3d &closest, Eigen::Vector2d &uv) {
      return g.project(p, Eigen::Vector2d(p.x(), p.y()), closest, uv);
    };
    return g;
  }

  MixedMesh bowl_grid_with_triangles()
  {
    MixedMesh m = fixtures::surface_grid(bowl, 6, 5, 0., 6., 0., 5., 0.15, 7);
    fixtures::split_quad(m, 7);
    fixtures::split_quad(m, 22);
    for(const auto &uv : m.params) m.normals.push_back(bowl.geometry().normal(uv));
    return m;
  }

  double min_quality(const MixedMesh &m)
  {
    double q = 1.;
    for(const auto &e : m.elements)
      q = std::min(q, quadflow::scaled_jacobian(m.points, e, Eigen::Vector3d(0, 0, 1)));
    return q;
  }

  double distance_to_bowl(const Eigen::Vector3d &p, const Eigen::Vector2d &uv)
  {
    return (bowl.at(uv) - p).norm();
  }

}  // namespace

TEST_CASE("finish_surface: triangles paired, nodes smoothed on the surface, the boundary kept",
          "[surface_finish]")
{
  MixedMesh m = bowl_grid_with_triangles();
  const MixedMesh before = m;
  SurfaceFinishOptions options;
  options.pair_triangles = options.smooth = true;
  const auto r = quadflow::finish_surface(m, bowl_geometry(), options);
  CHECK(r.error.empty());
  CHECK(r.removal.triangles_before == 4);
  CHECK(r.removal.merged_pairs == 2);
  CHECK(quadflow::triangle_count(m) == 0);
  CHECK(r.elements_changed());
  CHECK(r.smoothing.patches > 0);
  CHECK(fixtures::consistently_oriented(m));
  CHECK(fixtures::boundary_edges(m) == fixtures::boundary_edges(before));
  for(std::size_t i = 0; i < before.points.size(); i++) {
    if(before.locked[i]) CHECK(m.points[i] == before.points[i]);
    CHECK(distance_to_bowl(m.points[i], m.params[i]) < 1e-9);
  }
  CHECK(min_quality(m) > 0.);
}

TEST_CASE("finish_surface: the nodes a chord adds are put onto the surface", "[surface_finish]")
{
  // a strip one quad wide, every node on the boundary, a triangle at each end: no walk gets
  // through, a chord of new nodes at the middle of the rungs joins the two triangles
  const int n = 6;
  MixedMesh m;
  for(int i = 0; i <= n; i++)
    for(int j = 0; j <= 1; j++) {
      m.params.emplace_back(i, j);
      m.points.push_back(bowl.at(m.params.back()));
      m.normals.push_back(bowl.geometry().normal(m.params.back()));
      m.locked.push_back(1);
    }
  auto id = [](int i, int j) { return 2 * i + j; };
  m.elements.push_back({id(0, 0), id(1, 0), id(1, 1), -1});
  for(int i = 1; i + 1 < n; i++)
    m.elements.push_back({id(i, 0), id(i + 1, 0), id(i + 1, 1), id(i, 1)});
  m.elements.push_back({id(n - 1, 0), id(n, 0), id(n - 1, 1), -1});
  SurfaceFinishOptions options;
  options.pair_triangles = true;
  SECTION("from their guess")
  {
    const auto r = quadflow::finish_surface(m, bowl_geometry(), options);
    REQUIRE(r.removal.chords == 1);
    REQUIRE((int)m.points.size() > r.first_new_node);
    for(std::size_t i = r.first_new_node; i < m.points.size(); i++) {
      CHECK(distance_to_bowl(m.points[i], m.params[i]) < 1e-9);
      CHECK(m.normals[i].isApprox(bowl.geometry().normal(m.params[i])));
    }
  }
  SECTION("from anywhere when the search from the guess finds nothing")
  {
    quadflow::SurfaceGeometry lost = bowl_geometry();
    lost.project = [](const Eigen::Vector3d &, const Eigen::Vector2d &, Eigen::Vector3d &,
                      Eigen::Vector2d &) { return false; };
    const auto r = quadflow::finish_surface(m, lost, options);
    REQUIRE(r.removal.chords == 1);
    for(std::size_t i = r.first_new_node; i < m.points.size(); i++)
      CHECK(distance_to_bowl(m.points[i], m.params[i]) < 1e-9);
  }
}

TEST_CASE("finish_surface: a mesh it cannot finish is left as it was, with the reason",
          "[surface_finish]")
{
  SurfaceFinishOptions options;
  options.pair_triangles = options.smooth = true;
  MixedMesh empty;
  CHECK(quadflow::finish_surface(empty, bowl_geometry(), options).error == "no element");
  // a fin: a third element on the interior edge between the first two quads
  MixedMesh fin = bowl_grid_with_triangles();
  fin.points.push_back(Eigen::Vector3d(1, 1, 1));
  fin.params.emplace_back(1, 1);
  fin.normals.emplace_back(0, 0, 1);
  fin.locked.push_back(1);
  REQUIRE(fin.elements[0][1] == fin.elements[1][0]);
  fin.elements.push_back({fin.elements[0][1], fin.elements[0][2], (int)fin.points.size() - 1, -1});
  const MixedMesh before = fin;
  const auto r = quadflow::finish_surface(fin, bowl_geometry(), options);
  CHECK_FALSE(r.error.empty());
  CHECK(fin.elements == before.elements);
  CHECK(fin.points == before.points);
}

TEST_CASE("finish_surface: a spent budget stops every stage with a valid mesh",
          "[surface_finish]")
{
  MixedMesh m = fixtures::surface_grid(bowl, 8, 8, 0., 8., 0., 8., 0.1, 3);
  for(std::size_t k = 0; k < 64; k++) fixtures::split_quad(m, k);
  for(const auto &uv : m.params) m.normals.push_back(bowl.geometry().normal(uv));
  const MixedMesh before = m;
  SurfaceFinishOptions options;
  options.pair_triangles = options.smooth = options.polish = true;
  options.time_budget = 1e-9;
  const auto r = quadflow::finish_surface(m, bowl_geometry(), options);
  CHECK(r.error.empty());
  CHECK(r.out_of_time);
  CHECK(quadflow::triangle_count(m) > 0);
  CHECK(fixtures::consistently_oriented(m));
  CHECK(fixtures::boundary_edges(m) == fixtures::boundary_edges(before));
  CHECK(min_quality(m) > 0.);
}

TEST_CASE("finish_surface: a polish alone keeps the elements", "[surface_finish]")
{
  MixedMesh m = fixtures::surface_grid(bowl, 5, 5, 0., 5., 0., 5., 0.2, 11);
  // one node far towards a corner of its ring: its quads measure well below the target
  const int pulled = 2 * 6 + 2;
  m.params[pulled] += Eigen::Vector2d(0.6, 0.55);
  m.points[pulled] = bowl.at(m.params[pulled]);
  for(const auto &uv : m.params) m.normals.push_back(bowl.geometry().normal(uv));
  const MixedMesh before = m;
  SurfaceFinishOptions options;
  options.polish = true;
  const auto r = quadflow::finish_surface(m, bowl_geometry(), options);
  CHECK(r.error.empty());
  CHECK_FALSE(r.elements_changed());
  CHECK(m.elements == before.elements);
  CHECK(r.polish.min_before < 0.5);
  CHECK(r.polish.nodes_moved > 0);
  CHECK(r.polish.min_after > r.polish.min_before);
}

TEST_CASE("FinishTotals: counts of kept finishes only, attempts of all", "[surface_finish]")
{
  quadflow::SurfaceFinishReport r;
  r.removal.triangles_before = 6;
  r.removal.merged_pairs = 3;
  r.removal.nodes_removed = {4, 9};
  r.smoothing.patches = 2;
  quadflow::FinishTotals t;
  t.count_finish(r, true);
  t.count_finish(r, false);
  CHECK(t.surfaces == 2);
  CHECK(t.undone == 1);
  CHECK(t.triangles_before == 12);
  CHECK(t.patches == 4);
  CHECK(t.merged_pairs == 3);
  CHECK(t.nodes_removed == 2);
  r.polish.nodes_moved = 5;
  t.count_polish(r, true);
  t.count_polish(r, false);
  CHECK(t.polished_nodes == 5);
}
