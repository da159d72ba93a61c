// Tests of include/quadflow/winslow_smoother.h and surface_smoother.h
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include <Eigen/Dense>

#include "mesh_fixtures.h"
#include "quadflow/element_quality.h"
#include "quadflow/surface_smoother.h"
#include "quadflow/triangle_removal.h"
#include "quadflow/winslow_smoother.h"

using quadflow::MixedMesh;

namespace {

  const double kPi = 3.14159265358979323846;

  std::vector<Eigen::Vector2d> planar(const MixedMesh &m)
  {
    std::vector<Eigen::Vector2d> p;
    for(const auto &x : m.points) p.emplace_back(x.x(), x.y());
    return p;
  }

  double min_quality(const std::vector<Eigen::Vector2d> &p, const MixedMesh &m)
  {
    double q = 1.;
    for(const auto &e : m.elements) q = std::min(q, quadflow::scaled_jacobian(p, e));
    return q;
  }

  int inverted(const std::vector<Eigen::Vector2d> &p, const MixedMesh &m)
  {
    int n = 0;
    for(const auto &e : m.elements) n += quadflow::scaled_jacobian(p, e) <= 0.;
    return n;
  }

}  // namespace

TEST_CASE("winslow_smooth: a valid grid is a minimum and stays put", "[winslow]")
{
  const MixedMesh m = fixtures::quad_grid(5, 4);
  auto p = planar(m);
  const auto r = quadflow::winslow_smooth(p, m.elements, m.locked);
  CHECK(r.untangled);
  CHECK(r.min_det_after == Approx(1.));
  CHECK(r.energy_after == Approx(r.energy_before));
  for(std::size_t i = 0; i < p.size(); i++)
    CHECK((p[i] - Eigen::Vector2d(m.points[i].x(), m.points[i].y())).norm() < 1e-6);
}

TEST_CASE("winslow_smooth: deliberately tangled quad grids are untangled", "[winslow]")
{
  std::mt19937 rng(11);
  for(int trial = 0; trial < 12; trial++) {
    const int nx = 4 + trial % 5, ny = 3 + trial % 4;
    MixedMesh m = fixtures::quad_grid(nx, ny);
    auto p = planar(m);
    // interior nodes thrown far (up to 1.5 cells), so that many quads fold
    std::uniform_real_distribution<double> d(-1.5, 1.5);
    for(std::size_t i = 0; i < p.size(); i++)
      if(!m.locked[i]) p[i] += Eigen::Vector2d(d(rng), d(rng));
    const int folded = inverted(p, m);
    const auto r = quadflow::winslow_smooth(p, m.elements, m.locked);
    INFO("trial " << trial << ": " << folded << " folded quads before, min det before "
                  << r.min_det_before << " after " << r.min_det_after);
    CHECK(r.untangled);
    CHECK(r.min_det_after > 0.);
    CHECK(inverted(p, m) == 0);
    CHECK(min_quality(p, m) > 0.3);
    // locked nodes did not move
    for(std::size_t i = 0; i < p.size(); i++)
      if(m.locked[i]) CHECK(p[i] == Eigen::Vector2d(m.points[i].x(), m.points[i].y()));
  }
}

TEST_CASE("winslow_smooth: a valid but distorted mesh gets a lower energy", "[winslow]")
{
  MixedMesh m = fixtures::quad_grid(6, 6);
  auto p = planar(m);
  for(std::size_t i = 0; i < p.size(); i++)
    if(!m.locked[i]) p[i] += Eigen::Vector2d(0.3 * std::sin(3. * i), 0.3 * std::cos(5. * i));
  REQUIRE(inverted(p, m) == 0);
  const double before = min_quality(p, m);
  const auto r = quadflow::winslow_smooth(p, m.elements, m.locked);
  CHECK(r.energy_after < r.energy_before);
  CHECK(min_quality(p, m) > before);
  CHECK(min_quality(p, m) > 0.95);
}

TEST_CASE("winslow_smooth: triangles and a concave domain", "[winslow]")
{
  // an L-shaped grid, every quad split into two triangles, interior nodes perturbed
  MixedMesh m = fixtures::quad_grid(6, 6);
  std::vector<std::array<int, 4>> kept;
  for(const auto &e : m.elements) {
    const auto &c = m.points[e[0]];
    if(c.x() >= 3 && c.y() >= 3) continue;
    kept.push_back({e[0], e[1], e[2], -1});
    kept.push_back({e[0], e[2], e[3], -1});
  }
  m.elements = kept;
  // boundary: nodes on a boundary edge of the L
  const auto boundary = fixtures::boundary_edges(m);
  for(auto &l : m.locked) l = 0;
  for(const auto &b : boundary) m.locked[b.first] = m.locked[b.second] = 1;
  auto p = planar(m);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-0.9, 0.9);
  for(std::size_t i = 0; i < p.size(); i++)
    if(!m.locked[i]) p[i] += Eigen::Vector2d(d(rng), d(rng));
  const auto r = quadflow::winslow_smooth(p, m.elements, m.locked);
  CHECK(r.untangled);
  CHECK(inverted(p, m) == 0);
}

TEST_CASE("remove_triangles then winslow_smooth: a triangulated square ends all-quad and "
          "valid",
          "[winslow][triangle_removal]")
{
  std::mt19937 rng(5);
  for(int trial = 0; trial < 6; trial++) {
    MixedMesh m = fixtures::quad_grid(7 + trial, 6);
    const std::size_t quads = m.elements.size();
    for(std::size_t k = 0; k < quads; k++)
      if(rng() % 3 == 0) fixtures::split_quad(m, k);
    if(quadflow::triangle_count(m) % 2) fixtures::split_quad(m, 0);
    const auto r = quadflow::remove_triangles(m);
    REQUIRE(r.triangles_left == 0);
    auto p = planar(m);
    const auto w = quadflow::winslow_smooth(p, m.elements, m.locked);
    INFO("trial " << trial << ", " << r.merged_pairs << " pairs, " << r.moves << " moves");
    CHECK(w.untangled);
    CHECK(inverted(p, m) == 0);
  }
}

namespace {

  double min_quality(const MixedMesh &m, const quadflow::SurfaceGeometry &g, double &mean)
  {
    double q = 1.;
    mean = 0.;
    for(const auto &e : m.elements) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      for(int k = 0; k < 4; k++) n += g.normal(m.params[e[k]]);
      const double s = quadflow::scaled_jacobian(m.points, e, n.normalized());
      q = std::min(q, s);
      mean += s;
    }
    mean /= m.elements.size();
    return q;
  }

  void check_surface(const char *name, const fixtures::Analytic &s, const MixedMesh &input)
  {
    MixedMesh m = input;
    const auto g = s.geometry();
    double mean_before, mean_after;
    const double before = min_quality(m, g, mean_before);
    const auto r = quadflow::smooth_on_surface(m, g);
    const double after = min_quality(m, g, mean_after);
    INFO(name << ": min " << before << " -> " << after << ", mean " << mean_before << " -> "
              << mean_after << ", " << r.patches << " patches, " << r.sweeps << " sweeps");
    CHECK(after >= before);
    CHECK(after > 0.);
    CHECK(mean_after > mean_before);
    CHECK(r.min_quality_after == Approx(after));
    // every node on the surface, locked nodes where they were
    for(std::size_t i = 0; i < m.points.size(); i++) {
      CHECK((m.points[i] - s.at(m.params[i])).norm() < 1e-9);
      if(m.locked[i]) CHECK(m.points[i] == input.points[i]);
    }
  }

}  // namespace

TEST_CASE("smooth_on_surface: quads on a cylinder, a sphere, a cone and a torus",
          "[surface_smoother]")
{
  const fixtures::Analytic cylinder{[](const Eigen::Vector2d &uv) {
    return Eigen::Vector3d(std::cos(uv.x()), std::sin(uv.x()), uv.y());
  }};
  check_surface("cylinder", cylinder,
                fixtures::surface_grid(cylinder, 24, 8, 0., 1.5 * kPi, 0., 2., 0.3, 1));

  // latitude from pole to pole: the first and last rows of nodes sit on the poles, where
  // the parametrization is singular
  const fixtures::Analytic sphere{[](const Eigen::Vector2d &uv) {
    return Eigen::Vector3d(std::cos(uv.y()) * std::cos(uv.x()),
                           std::cos(uv.y()) * std::sin(uv.x()), std::sin(uv.y()));
  }};
  check_surface("sphere", sphere,
                fixtures::surface_grid(sphere, 20, 12, 0., kPi, -0.45 * kPi, 0.45 * kPi, 0.3, 2));

  // a cone near its apex (v small)
  const fixtures::Analytic cone{[](const Eigen::Vector2d &uv) {
    return Eigen::Vector3d(uv.y() * std::cos(uv.x()), uv.y() * std::sin(uv.x()), uv.y());
  }};
  check_surface("cone", cone, fixtures::surface_grid(cone, 16, 10, 0., kPi, 0.05, 1., 0.3, 3));

  const fixtures::Analytic torus{[](const Eigen::Vector2d &uv) {
    const double r = 2. + 0.7 * std::cos(uv.y());
    return Eigen::Vector3d(r * std::cos(uv.x()), r * std::sin(uv.x()), 0.7 * std::sin(uv.y()));
  }};
  check_surface("torus", torus,
                fixtures::surface_grid(torus, 30, 16, 0., kPi, 0., 2. * kPi * 15 / 16, 0.3, 4));
}

TEST_CASE("smooth_on_surface: a tangled patch on a cylinder is untangled", "[surface_smoother]")
{
  const fixtures::Analytic cylinder{[](const Eigen::Vector2d &uv) {
    return Eigen::Vector3d(std::cos(uv.x()), std::sin(uv.x()), uv.y());
  }};
  MixedMesh m = fixtures::surface_grid(cylinder, 12, 8, 0., kPi, 0., 2., 0.8, 9);
  const auto g = cylinder.geometry();
  double mean;
  const double before = min_quality(m, g, mean);
  REQUIRE(before < 0.);
  quadflow::smooth_on_surface(m, g);
  CHECK(min_quality(m, g, mean) > 0.);
}

TEST_CASE("smooth_on_surface and remove_triangles: a spent time budget stops them cleanly",
          "[surface_smoother][triangle_removal]")
{
  const fixtures::Analytic cylinder{[](const Eigen::Vector2d &uv) {
    return Eigen::Vector3d(std::cos(uv.x()), std::sin(uv.x()), uv.y());
  }};
  const MixedMesh input = fixtures::surface_grid(cylinder, 24, 8, 0., 1.5 * kPi, 0., 2., 0.3, 1);
  const auto g = cylinder.geometry();
  quadflow::SurfaceSmoothingOptions spent;
  spent.time_budget = 1e-12;
  MixedMesh m = input;
  auto r = quadflow::smooth_on_surface(m, g, spent);
  CHECK(r.out_of_time);
  CHECK(r.patches == 0);
  CHECK(m.points == input.points);
  // a budget large enough changes nothing to the result
  quadflow::SurfaceSmoothingOptions ample;
  ample.time_budget = 1e6;
  MixedMesh a = input, b = input;
  const auto ra = quadflow::smooth_on_surface(a, g, ample);
  quadflow::smooth_on_surface(b, g);
  CHECK_FALSE(ra.out_of_time);
  CHECK(a.points == b.points);

  // triangles: none paired once the budget is spent, the mesh still consistent
  MixedMesh t = fixtures::quad_grid(6, 4);
  for(std::size_t k : {1u, 8u, 15u, 22u}) fixtures::split_quad(t, k);
  const int triangles = quadflow::triangle_count(t);
  quadflow::TriangleRemovalOptions stop;
  stop.time_budget = 1e-12;
  const auto rt = quadflow::remove_triangles(t, stop);
  CHECK(rt.error.empty());
  CHECK(rt.out_of_time);
  CHECK(rt.merged_pairs == 0);
  CHECK(rt.triangles_left == triangles);
  CHECK(fixtures::consistently_oriented(t));
}

TEST_CASE("winslow_smooth: a budget spent mid-way stops it, valid or back where it was",
          "[winslow]")
{
  // a grid large enough that its untangling takes many epsilon updates
  MixedMesh m = fixtures::quad_grid(40, 40);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> d(-1.2, 1.2);
  auto tangled = planar(m);
  for(std::size_t i = 0; i < tangled.size(); i++)
    if(!m.locked[i]) tangled[i] += Eigen::Vector2d(d(rng), d(rng));
  REQUIRE(inverted(tangled, m) > 0);

  quadflow::WinslowOptions spent;
  spent.time_budget = 1e-12;
  auto p = tangled;
  const auto r = quadflow::winslow_smooth(p, m.elements, m.locked, spent);
  CHECK(r.out_of_time);
  CHECK(r.outer_iterations == 0);
  CHECK(p == tangled);

  // a valid input, a budget that runs out after an update or two: never folded at the end
  auto distorted = planar(m);
  for(std::size_t i = 0; i < distorted.size(); i++)
    if(!m.locked[i])
      distorted[i] += Eigen::Vector2d(0.15 * std::sin(3. * i), 0.15 * std::cos(5. * i));
  REQUIRE(inverted(distorted, m) == 0);
  quadflow::WinslowOptions short_budget;
  short_budget.time_budget = 1e-3;
  short_budget.tolerance = 0.;  // would otherwise stop on its own once settled
  auto q = distorted;
  const auto rs = quadflow::winslow_smooth(q, m.elements, m.locked, short_budget);
  CHECK(rs.out_of_time);
  CHECK(rs.outer_iterations < short_budget.max_outer);
  CHECK(inverted(q, m) == 0);
  CHECK(rs.untangled);

  // an ample budget gives what no budget gives
  quadflow::WinslowOptions ample;
  ample.time_budget = 1e6;
  auto a = distorted, b = distorted;
  const auto ra = quadflow::winslow_smooth(a, m.elements, m.locked, ample);
  quadflow::winslow_smooth(b, m.elements, m.locked);
  CHECK_FALSE(ra.out_of_time);
  CHECK(a == b);
}
