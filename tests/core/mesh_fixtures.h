// Meshes built in code for the core's tests: grids in the plane and on analytic surfaces.
#pragma once
#include <cmath>
#include <functional>
#include <random>
#include <set>
#include <utility>

#include <Eigen/Dense>

#include "quadflow/mixed_mesh.h"
#include "quadflow/surface_smoother.h"

namespace fixtures {

/// An nx by ny grid of unit quads, counter-clockwise, boundary nodes locked.
inline quadflow::MixedMesh quad_grid(int nx, int ny)
{
  quadflow::MixedMesh m;
  for(int j = 0; j <= ny; j++)
    for(int i = 0; i <= nx; i++) {
      m.points.emplace_back(i, j, 0.);
      m.params.emplace_back(i, j);
      m.locked.push_back(i == 0 || j == 0 || i == nx || j == ny);
    }
  auto id = [&](int i, int j) { return j * (nx + 1) + i; };
  for(int j = 0; j < ny; j++)
    for(int i = 0; i < nx; i++)
      m.elements.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return m;
}

/// Splits element k of a quad mesh into two triangles along its diagonal 0-2.
inline void split_quad(quadflow::MixedMesh &m, std::size_t k)
{
  const auto q = m.elements[k];
  m.elements[k] = {q[0], q[1], q[2], -1};
  m.elements.push_back({q[0], q[2], q[3], -1});
}

/// Directed boundary edges (used once) of a mesh.
inline std::set<std::pair<int, int>> boundary_edges(const quadflow::MixedMesh &m)
{
  std::set<std::pair<int, int>> directed;
  for(const auto &e : m.elements) {
    const int n = quadflow::corner_count(e);
    for(int k = 0; k < n; k++) directed.insert({e[k], e[(k + 1) % n]});
  }
  std::set<std::pair<int, int>> boundary;
  for(const auto &d : directed)
    if(!directed.count({d.second, d.first})) boundary.insert(d);
  return boundary;
}

/// True when every directed edge is used once (manifold, consistently oriented).
inline bool consistently_oriented(const quadflow::MixedMesh &m)
{
  std::set<std::pair<int, int>> directed;
  for(const auto &e : m.elements) {
    const int n = quadflow::corner_count(e);
    for(int k = 0; k < n; k++)
      if(!directed.insert({e[k], e[(k + 1) % n]}).second) return false;
  }
  return true;
}

/// Signed area of a planar mesh (z ignored).
inline double signed_area(const quadflow::MixedMesh &m)
{
  double a = 0.;
  for(const auto &e : m.elements) {
    const int n = quadflow::corner_count(e);
    for(int k = 0; k < n; k++) {
      const auto &p = m.points[e[k]], &q = m.points[e[(k + 1) % n]];
      a += 0.5 * (p.x() * q.y() - p.y() * q.x());
    }
  }
  return a;
}

/// An analytic surface: (u, v) -> point, normal, and the closest point by Newton from a guess.
struct Analytic {
  std::function<Eigen::Vector3d(const Eigen::Vector2d &)> at;

  Eigen::Vector3d du(const Eigen::Vector2d &uv) const
  {
    const double h = 1e-6;
    return (at(uv + Eigen::Vector2d(h, 0)) - at(uv - Eigen::Vector2d(h, 0))) / (2 * h);
  }
  Eigen::Vector3d dv(const Eigen::Vector2d &uv) const
  {
    const double h = 1e-6;
    return (at(uv + Eigen::Vector2d(0, h)) - at(uv - Eigen::Vector2d(0, h))) / (2 * h);
  }

  quadflow::SurfaceGeometry geometry() const
  {
    quadflow::SurfaceGeometry g;
    g.normal = [this](const Eigen::Vector2d &uv) {
      return Eigen::Vector3d(du(uv).cross(dv(uv)).normalized());
    };
    g.project = [this](const Eigen::Vector3d &p, const Eigen::Vector2d &guess,
                       Eigen::Vector3d &closest, Eigen::Vector2d &uv) {
      uv = guess;
      for(int it = 0; it < 30; it++) {
        const Eigen::Vector3d r = at(uv) - p, a = du(uv), b = dv(uv);
        Eigen::Matrix2d jtj;
        jtj << a.dot(a), a.dot(b), a.dot(b), b.dot(b);
        const Eigen::Vector2d step = jtj.ldlt().solve(Eigen::Vector2d(a.dot(r), b.dot(r)));
        uv -= step;
        if(step.norm() < 1e-13) break;
      }
      closest = at(uv);
      return true;
    };
    return g;
  }
};

/// An nu x nv grid of quads over [u0,u1] x [v0,v1] of a surface, interior parameters
/// perturbed; the boundary locked.
inline quadflow::MixedMesh surface_grid(const Analytic &s, int nu, int nv, double u0, double u1,
                                        double v0, double v1, double noise, unsigned seed)
{
  quadflow::MixedMesh m = quad_grid(nu, nv);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-noise, noise);
  for(std::size_t i = 0; i < m.points.size(); i++) {
    Eigen::Vector2d g = m.params[i];
    if(!m.locked[i]) g += Eigen::Vector2d(d(rng), d(rng));
    const Eigen::Vector2d uv(u0 + (u1 - u0) * g.x() / nu, v0 + (v1 - v0) * g.y() / nv);
    m.params[i] = uv;
    m.points[i] = s.at(uv);
  }
  return m;
}

}  // namespace fixtures
