// Speed and effect of quadflow's smoothers on generated quad meshes, without Gmsh:
//  - winslow_smooth on planar n x n grids whose interior nodes are perturbed (valid, and
//    tangled), the measure of "nodes per second" the smoothing issue sets a target for;
//  - smooth_on_surface on a quarter cylinder and a sphere band (analytic closest point).
//
//   build/benchmarks/smoother_bench [max_nodes]      (default 40000)
//
// One line per mesh: nodes, free nodes, min / mean scaled Jacobian before and after,
// seconds, free nodes per second.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "quadflow/element_quality.h"
#include "quadflow/surface_smoother.h"
#include "quadflow/winslow_smoother.h"

using namespace quadflow;

namespace {

struct Grid {
  std::vector<Eigen::Vector2d> uv;
  std::vector<std::array<int, 4>> quads;
  std::vector<char> locked;
};

Grid grid(int n, double noise, std::mt19937 &rng) {
  Grid g;
  std::uniform_real_distribution<double> d(-noise, noise);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool border = i == 0 || j == 0 || i == n || j == n;
      g.uv.emplace_back(i + (border ? 0. : d(rng)), j + (border ? 0. : d(rng)));
      g.locked.push_back(border);
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i;
      g.quads.push_back({a, a + 1, a + n + 2, a + n + 1});
    }
  return g;
}

void stats(const std::vector<Eigen::Vector2d> &p, const Grid &g, double &mn, double &mean) {
  mn = 1.;
  mean = 0.;
  for (const auto &q : g.quads) {
    const double s = scaled_jacobian(p, q);
    mn = std::min(mn, s);
    mean += s;
  }
  mean /= g.quads.size();
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void planar(int n, double noise, const char *label, std::mt19937 &rng) {
  Grid g = grid(n, noise, rng);
  int free_nodes = 0;
  for (char l : g.locked) free_nodes += !l;
  double min0, mean0, min1, mean1;
  stats(g.uv, g, min0, mean0);
  const auto t0 = std::chrono::steady_clock::now();
  const WinslowReport r = winslow_smooth(g.uv, g.quads, g.locked);
  const double s = seconds_since(t0);
  stats(g.uv, g, min1, mean1);
  std::printf("planar %-8s %8zu %8d   %7.3f %6.3f -> %6.3f %6.3f   %7.3f s  %9.0f nodes/s"
              "  (%d outer, %d LBFGS)\n",
              label, g.uv.size(), free_nodes, min0, mean0, min1, mean1, s, free_nodes / s,
              r.outer_iterations, r.lbfgs_iterations);
}

void on_surface(const char *label, int nu, int nv,
                std::function<Eigen::Vector3d(const Eigen::Vector2d &)> at, double u1,
                double v0, double v1, std::mt19937 &rng) {
  auto du = [&](const Eigen::Vector2d &uv) {
    const double h = 1e-6;
    return Eigen::Vector3d((at(uv + Eigen::Vector2d(h, 0)) - at(uv - Eigen::Vector2d(h, 0))) /
                           (2 * h));
  };
  auto dv = [&](const Eigen::Vector2d &uv) {
    const double h = 1e-6;
    return Eigen::Vector3d((at(uv + Eigen::Vector2d(0, h)) - at(uv - Eigen::Vector2d(0, h))) /
                           (2 * h));
  };
  SurfaceGeometry geometry;
  geometry.normal = [&](const Eigen::Vector2d &uv) {
    return Eigen::Vector3d(du(uv).cross(dv(uv)).normalized());
  };
  geometry.project = [&](const Eigen::Vector3d &p, const Eigen::Vector2d &guess,
                         Eigen::Vector3d &closest, Eigen::Vector2d &uv) {
    uv = guess;
    for (int it = 0; it < 20; ++it) {
      const Eigen::Vector3d r = at(uv) - p, a = du(uv), b = dv(uv);
      Eigen::Matrix2d m;
      m << a.dot(a), a.dot(b), a.dot(b), b.dot(b);
      const Eigen::Vector2d step = m.ldlt().solve(Eigen::Vector2d(a.dot(r), b.dot(r)));
      uv -= step;
      if (step.norm() < 1e-12) break;
    }
    closest = at(uv);
    return true;
  };
  MixedMesh m;
  std::uniform_real_distribution<double> d(-0.3, 0.3);
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) {
      const bool border = i == 0 || j == 0 || i == nu || j == nv;
      const Eigen::Vector2d g(i + (border ? 0. : d(rng)), j + (border ? 0. : d(rng)));
      const Eigen::Vector2d uv(u1 * g.x() / nu, v0 + (v1 - v0) * g.y() / nv);
      m.params.push_back(uv);
      m.points.push_back(at(uv));
      m.locked.push_back(border);
    }
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const int a = j * (nu + 1) + i;
      m.elements.push_back({a, a + 1, a + nu + 2, a + nu + 1});
    }
  int free_nodes = 0;
  for (char l : m.locked) free_nodes += !l;
  const auto t0 = std::chrono::steady_clock::now();
  const SurfaceSmoothingReport r = smooth_on_surface(m, geometry);
  const double s = seconds_since(t0);
  std::printf("surface %-8s %7zu %8d   %7.3f %6.3f -> %6.3f %6.3f   %7.3f s  %9.0f nodes/s"
              "  (%d sweeps, %d patches, %d undone)\n",
              label, m.points.size(), free_nodes, r.min_quality_before,
              r.mean_quality_before, r.min_quality_after, r.mean_quality_after, s,
              free_nodes / s, r.sweeps, r.patches, r.patches_rejected);
}

}  // namespace

int main(int argc, char **argv) {
  const int max_nodes = argc > 1 ? std::atoi(argv[1]) : 40000;
  std::mt19937 rng(1);
  std::printf("mesh             nodes     free   min/mean quality before -> after   time"
              "       speed\n");
  for (int n = 32; (n + 1) * (n + 1) <= max_nodes; n *= 2) {
    planar(n, 0.3, "valid", rng);
    planar(n, 1.2, "tangled", rng);
  }
  const double pi = 3.14159265358979323846;
  for (int n = 32; (n + 1) * (n + 1) <= max_nodes; n *= 2) {
    on_surface("cylinder", n, n,
               [](const Eigen::Vector2d &uv) {
                 return Eigen::Vector3d(std::cos(uv.x()), std::sin(uv.x()), uv.y());
               },
               0.5 * pi, 0., 0.5 * pi, rng);
    on_surface("sphere", n, n,
               [](const Eigen::Vector2d &uv) {
                 return Eigen::Vector3d(std::cos(uv.y()) * std::cos(uv.x()),
                                        std::cos(uv.y()) * std::sin(uv.x()), std::sin(uv.y()));
               },
               pi, -0.4 * pi, 0.4 * pi, rng);
  }
  return 0;
}
