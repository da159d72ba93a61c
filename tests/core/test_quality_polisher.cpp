// Tests of include/quadflow/quality_polisher.h and inverse_condition_number
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include <Eigen/Dense>

#include "mesh_fixtures.h"
#include "quadflow/element_quality.h"
#include "quadflow/quality_polisher.h"

using quadflow::MixedMesh;

namespace {

  const double kPi = 3.14159265358979323846;
  const Eigen::Vector3d kUp(0., 0., 1.);

  double icn(const std::vector<Eigen::Vector3d> &p, const std::array<int, 4> &e)
  {
    return quadflow::inverse_condition_number(p, e, kUp);
  }

  // the plane z = 0 as a SurfaceGeometry: parameters are (x, y)
  quadflow::SurfaceGeometry plane()
  {
    quadflow::SurfaceGeometry g;
    g.normal = [](const Eigen::Vector2d &) { return kUp; };
    g.project = [](const Eigen::Vector3d &p, const Eigen::Vector2d &, Eigen::Vector3d &closest,
                   Eigen::Vector2d &uv) {
      uv = Eigen::Vector2d(p.x(), p.y());
      closest = Eigen::Vector3d(p.x(), p.y(), 0.);
      return true;
    };
    return g;
  }

  // the smallest measure over a mesh, each element against the mean of its nodes' normals
  double min_measure(const MixedMesh &m, const quadflow::SurfaceGeometry &g)
  {
    const auto normals = quadflow::facing_normals(m, g);
    double q = 1.;
    for(const auto &e : m.elements)
      q = std::min(q, quadflow::inverse_condition_number(m.points, e,
                                                         quadflow::element_normal(e, normals)));
    return q;
  }

  // A lens: two circular arcs of radius r through (-1, 0) and (1, 0), bulging up and down,
  // three segments each, meshed by four quads around two interior nodes (the layout a
  // two-corner face of 3 + 3 segments gets), the interior nodes placed off-centre.
  MixedMesh lens(double r)
  {
    MixedMesh m;
    const double half = std::asin(1. / r), c = std::sqrt(r * r - 1.);
    auto arc = [&](double t, double side) {  // t in [0, 1] from (-1, 0) to (1, 0)
      const double a = -half + 2. * half * t;
      return Eigen::Vector3d(r * std::sin(a), side * (r * std::cos(a) - c), 0.);
    };
    // 0, 3: the corners; 1, 2 on the upper arc; 4, 5 on the lower one; 6, 7 inside
    m.points = {arc(0., 1.), arc(1. / 3., 1.), arc(2. / 3., 1.), arc(1., 1.),
                arc(1. / 3., -1.), arc(2. / 3., -1.)};
    m.points.push_back(Eigen::Vector3d(-0.2, 0.05, 0.));
    m.points.push_back(Eigen::Vector3d(0.45, -0.02, 0.));
    for(const auto &p : m.points) m.params.emplace_back(p.x(), p.y());
    m.locked = {1, 1, 1, 1, 1, 1, 0, 0};
    m.elements = {{0, 4, 6, 1}, {4, 5, 7, 6}, {5, 3, 2, 7}, {6, 7, 2, 1}};
    return m;
  }

}  // namespace

TEST_CASE("inverse_condition_number is Gmsh's minSICN of straight-sided elements",
          "[element_quality]")
{
  const std::vector<Eigen::Vector3d> p = {
    {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {4, 0, 0}, {4, 1, 0}, {0.5, std::sqrt(3.) / 2, 0}};
  CHECK(icn(p, {0, 1, 2, 3}) == Approx(1.));
  CHECK(icn(p, {0, 4, 5, 3}) == Approx(8. / 17.));  // a 4 x 1 rectangle
  CHECK(icn(p, {0, 1, 6, -1}) == Approx(1.));       // equilateral
  CHECK(icn(p, {0, 1, 3, -1}) == Approx(std::sqrt(3.) / 2.));
  // values Gmsh 4.13.1 reports (getElementQualities "minSICN") for these two
  const std::vector<Eigen::Vector3d> r = {{0, 0, 0}, {2, 0, 0}, {1.2, 0.5, 0}, {0.8, 0.5, 0},
                                          {3, 0, 0}, {0.2, 0.4, 0}};
  CHECK(icn(r, {0, 1, 2, 3}) == Approx(0.3809523809523809));
  CHECK(icn(r, {0, 4, 5, -1}) == Approx(0.2416815080328669));
  // listed clockwise: negative; against the other normal: positive
  CHECK(icn(p, {0, 3, 2, 1}) == Approx(-1.));
  CHECK(quadflow::inverse_condition_number(p, {0, 3, 2, 1}, -kUp) == Approx(1.));
  // a corner of a non-convex quad is inverted; all nodes at one place is degenerate
  const std::vector<Eigen::Vector3d> dart = {{0, 0, 0}, {2, 1, 0}, {0, 2, 0}, {0.5, 1, 0}};
  CHECK(icn(dart, {0, 1, 2, 3}) < 0.);
  CHECK(icn({{1, 1, 1}}, {0, 0, 0, 0}) == -1.);
}

TEST_CASE("polish_worst_elements: a misplaced node of a grid goes back to where the grid is "
          "square",
          "[quality_polisher]")
{
  MixedMesh m = fixtures::quad_grid(4, 4);
  const int v = 2 * 5 + 2;  // the middle node
  REQUIRE_FALSE(m.locked[v]);
  m.points[v] += Eigen::Vector3d(0.45, -0.3, 0.);
  m.params[v] = m.points[v].head<2>();
  const auto g = plane();
  const double before = min_measure(m, g);
  quadflow::PolishOptions all;
  all.target = 1.;  // every element below 1 is worked on
  const auto r = quadflow::polish_worst_elements(m, g, all);
  INFO("min " << before << " -> " << r.min_after << ", " << r.moves << " moves");
  CHECK(r.min_before == Approx(before));
  CHECK(r.min_after == Approx(min_measure(m, g)));
  CHECK(r.min_after > 0.999);
  CHECK((m.points[v] - Eigen::Vector3d(2., 2., 0.)).norm() < 1e-2);
  // with the default target, the work stops once no element is below 0.5
  MixedMesh d = fixtures::quad_grid(4, 4);
  d.points[v] += Eigen::Vector3d(0.45, -0.3, 0.);
  d.params[v] = d.points[v].head<2>();
  const auto rd = quadflow::polish_worst_elements(d, g);
  CHECK(rd.min_after >= 0.5);
  CHECK(rd.min_after < r.min_after);
}

TEST_CASE("polish_worst_elements: a lens of four quads gets a minimum no single move raises",
          "[quality_polisher]")
{
  for(double r : {1.5, 2.5, 4.}) {
    MixedMesh m = lens(r);
    const MixedMesh input = m;
    const auto g = plane();
    const double before = min_measure(m, g);
    quadflow::PolishOptions all;
    all.target = 1.;
    const auto rep = quadflow::polish_worst_elements(m, g, all);
    const double after = min_measure(m, g);
    INFO("radius " << r << ": min " << before << " -> " << after << " in " << rep.sweeps
                   << " sweeps, " << rep.moves << " moves");
    CHECK(after > before + 0.05);
    CHECK(rep.min_after == Approx(after));
    for(int i = 0; i < 6; i++) CHECK(m.points[i] == input.points[i]);
    // no move of one inner node by 1e-3 of the lens in any of 32 directions does better
    // (the compass search's own directions are 8)
    for(int v : {6, 7})
      for(int d = 0; d < 32; d++) {
        MixedMesh t = m;
        const double a = 2. * kPi * d / 32.;
        t.points[v] += 1e-3 * Eigen::Vector3d(std::cos(a), std::sin(a), 0.);
        CHECK(min_measure(t, g) < after + 1e-4);
      }
  }
}

TEST_CASE("polish_worst_elements on curved surfaces: never worse, nodes stay on the surface, "
          "locked nodes stay",
          "[quality_polisher]")
{
  const fixtures::Analytic cylinder{[](const Eigen::Vector2d &uv) {
    return Eigen::Vector3d(std::cos(uv.x()), std::sin(uv.x()), uv.y());
  }};
  const fixtures::Analytic sphere{[](const Eigen::Vector2d &uv) {
    return Eigen::Vector3d(std::cos(uv.x()) * std::cos(uv.y()),
                           std::sin(uv.x()) * std::cos(uv.y()), std::sin(uv.y()));
  }};
  struct Case {
    const char *name;
    const fixtures::Analytic &surface;
    MixedMesh input;
  };
  const Case cases[] = {
    {"cylinder", cylinder, fixtures::surface_grid(cylinder, 12, 6, 0., kPi, 0., 1., 0.3, 3)},
    {"sphere", sphere, fixtures::surface_grid(sphere, 10, 8, 0., kPi, -1.2, 1.2, 0.3, 4)},
    {"sphere, listed the other way", sphere,
     fixtures::surface_grid(sphere, 10, 8, 0., kPi, -1.2, 1.2, 0.3, 5)}};
  for(const Case &c : cases) {
    MixedMesh m = c.input;
    if(std::string(c.name).find("other way") != std::string::npos)
      for(auto &e : m.elements) std::swap(e[1], e[3]);
    const MixedMesh input = m;
    const auto g = c.surface.geometry();
    const double before = min_measure(m, g);
    const auto r = quadflow::polish_worst_elements(m, g);
    const double after = min_measure(m, g);
    INFO(c.name << ": min " << before << " -> " << after << ", " << r.nodes_moved
                << " nodes moved");
    CHECK(before > 0.);
    CHECK(after > before + 0.05);
    CHECK(r.min_after == Approx(after));
    CHECK(r.nodes_moved > 0);
    for(std::size_t i = 0; i < m.points.size(); i++) {
      CHECK((m.points[i] - c.surface.at(m.params[i])).norm() < 1e-9);
      if(m.locked[i]) CHECK(m.points[i] == input.points[i]);
    }
  }
}

TEST_CASE("polish_worst_elements: a triangle and quads together, and a spent time budget",
          "[quality_polisher]")
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> d(-0.4, 0.4);
  MixedMesh m = fixtures::quad_grid(6, 5);
  for(std::size_t i = 0; i < m.points.size(); i++)
    if(!m.locked[i]) {
      m.points[i] += Eigen::Vector3d(d(rng), d(rng), 0.);
      m.params[i] = m.points[i].head<2>();
    }
  fixtures::split_quad(m, 7);
  fixtures::split_quad(m, 20);
  const auto g = plane();

  MixedMesh spent = m;
  quadflow::PolishOptions none;
  none.time_budget = 1e-12;
  const auto r0 = quadflow::polish_worst_elements(spent, g, none);
  CHECK(r0.out_of_time);
  CHECK(r0.moves == 0);
  CHECK(spent.points == m.points);

  const double before = min_measure(m, g);
  const auto r = quadflow::polish_worst_elements(m, g);
  INFO("min " << before << " -> " << r.min_after);
  CHECK_FALSE(r.out_of_time);
  CHECK(r.min_after > before + 0.05);
  CHECK(r.min_after == Approx(min_measure(m, g)));
  // the target bounds the work: with a target below the minimum nothing moves
  MixedMesh again = m;
  quadflow::PolishOptions low;
  low.target = 0.5 * r.min_after;
  CHECK(quadflow::polish_worst_elements(again, g, low).moves == 0);
  CHECK(again.points == m.points);
}
