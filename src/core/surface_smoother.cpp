// src/core/surface_smoother.cpp: see include/quadflow/surface_smoother.h
// SPDX-License-Identifier: GPL-2.0-or-later
#include "quadflow/surface_smoother.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numeric>

#include <Eigen/Geometry>

#include "quadflow/element_quality.h"
#include "quadflow/time_budget.h"

namespace quadflow {

namespace {

  const double kPi = 3.14159265358979323846;
  // a patch's share of a budget that is all but spent: positive, since 0 means no budget
  const double kMinPatchSeconds = 1e-9;

  int corners(const std::array<int, 4> &e) { return e[3] < 0 ? 3 : 4; }

  class Smoother {
  public:
    Smoother(MixedMesh &mesh, const SurfaceGeometry &surface,
             const SurfaceSmoothingOptions &options)
      : mesh_(mesh), surface_(surface), options_(options),
        around_(mesh.points.size()), normals_(mesh.points.size()),
        element_stamp_(mesh.elements.size(), 0), local_(mesh.points.size(), -1)
    {
      for(std::size_t i = 0; i < mesh_.elements.size(); i++)
        for(int k = 0; k < corners(mesh_.elements[i]); k++)
          around_[mesh_.elements[i][k]].push_back((int)i);
      normals_ = facing_normals(mesh_, surface_);
      double length = 0.;
      int edges = 0;
      for(const auto &e : mesh_.elements)
        for(int k = 0; k < corners(e); k++, edges++)
          length += (mesh_.points[e[(k + 1) % corners(e)]] - mesh_.points[e[k]]).norm();
      mean_edge_ = edges ? length / edges : 0.;
    }

    SurfaceSmoothingReport run()
    {
      SurfaceSmoothingReport report;
      quality_of_all(report.min_quality_before, report.mean_quality_before);
      const double floor = report.min_quality_before;
      std::vector<char> moved(mesh_.points.size(), 0);
      for(int sweep = 0; sweep < options_.max_sweeps && !report.out_of_time; sweep++) {
        report.sweeps++;
        const double displacement = run_sweep(sweep, floor, moved, report);
        if(displacement <= options_.stable * mean_edge_) break;
      }
      report.nodes_moved = (int)std::count(moved.begin(), moved.end(), 1);
      quality_of_all(report.min_quality_after, report.mean_quality_after);
      return report;
    }

  private:
    double quality(int element) const
    {
      const auto &e = mesh_.elements[element];
      return scaled_jacobian(mesh_.points, e, element_normal(e, normals_));
    }

    void quality_of_all(double &min, double &mean) const
    {
      min = 1.;
      mean = 0.;
      for(std::size_t i = 0; i < mesh_.elements.size(); i++) {
        const double q = quality((int)i);
        min = std::min(min, q);
        mean += q;
      }
      if(!mesh_.elements.empty()) mean /= mesh_.elements.size();
    }

    // one pass over the mesh; returns the largest node displacement
    double run_sweep(int sweep, double floor, std::vector<char> &moved,
                     SurfaceSmoothingReport &report)
    {
      const std::size_t n = mesh_.points.size();
      std::vector<char> done(n, 0);  // free in a patch of this sweep already
      // seeds in a different order each sweep, so that patch borders move
      std::vector<int> order(n);
      std::iota(order.begin(), order.end(), 0);
      if(sweep % 2) std::reverse(order.begin(), order.end());
      if(sweep >= 2) std::rotate(order.begin(), order.begin() + (n / 2), order.end());
      double largest = 0.;
      for(int seed : order) {
        if(done[seed] || mesh_.locked[seed] || around_[seed].empty()) continue;
        if(budget_.spent()) {
          report.out_of_time = true;
          break;
        }
        largest = std::max(largest, smooth_patch(seed, floor, done, moved, report));
      }
      return largest;
    }

    double smooth_patch(int seed, double floor, std::vector<char> &done,
                        std::vector<char> &moved, SurfaceSmoothingReport &report)
    {
      const double cos_max = std::cos(options_.max_normal_angle * kPi / 180.);
      const Eigen::Vector3d n0 = normals_[seed];
      // grow: an element joins when all its nodes face within the angle of the seed
      // stamps instead of per-patch arrays: a patch costs its own size, not the mesh's
      stamp_++;
      std::vector<int> nodes, elements;
      auto in_patch_element = [&](int el) { return element_stamp_[el] == stamp_; };
      std::vector<int> &local = local_;
      std::deque<int> queue{seed};
      local[seed] = 0;
      nodes.push_back(seed);
      while(!queue.empty() && (int)nodes.size() < options_.max_patch_nodes) {
        const int at = queue.front();
        queue.pop_front();
        for(int el : around_[at]) {
          if(in_patch_element(el)) continue;
          const auto &e = mesh_.elements[el];
          // the seed's own ring always (a coarse mesh of a curved surface may have no
          // element flat within the angle), within a quarter turn
          const double limit = at == seed ? 0. : cos_max;
          bool flat = true;
          for(int k = 0; k < corners(e) && flat; k++) flat = normals_[e[k]].dot(n0) > limit;
          if(!flat) continue;
          element_stamp_[el] = stamp_;
          elements.push_back(el);
          for(int k = 0; k < corners(e); k++) {
            const int v = e[k];
            if(local[v] >= 0) continue;
            local[v] = (int)nodes.size();
            nodes.push_back(v);
            // nodes smoothed already in this sweep belong to the border: not grown from
            if(!done[v] && !mesh_.locked[v]) queue.push_back(v);
          }
        }
      }
      // free: unlocked, not yet smoothed in this sweep, all its elements in the patch
      std::vector<char> fixed(nodes.size(), 1);
      int n_free = 0;
      for(std::size_t i = 0; i < nodes.size(); i++) {
        const int v = nodes[i];
        if(mesh_.locked[v] || done[v]) continue;
        bool inside = true;
        for(int el : around_[v]) inside = inside && in_patch_element(el);
        if(inside) {
          fixed[i] = 0;
          n_free++;
        }
      }
      done[seed] = 1;
      std::vector<std::array<int, 4>> patch_elements;
      patch_elements.reserve(elements.size());
      for(int el : elements) {
        std::array<int, 4> e = mesh_.elements[el];
        for(int k = 0; k < corners(e); k++) e[k] = local[e[k]];
        patch_elements.push_back(e);
      }
      for(int v : nodes) local[v] = -1;
      if(n_free == 0) return 0.;
      for(std::size_t i = 0; i < nodes.size(); i++)
        if(!fixed[i]) done[nodes[i]] = 1;

      // the mean plane
      Eigen::Vector3d origin = Eigen::Vector3d::Zero(), m = Eigen::Vector3d::Zero();
      for(int v : nodes) {
        origin += mesh_.points[v];
        m += normals_[v];
      }
      origin /= (double)nodes.size();
      if(m.norm() == 0.) return 0.;
      m.normalize();
      const Eigen::Vector3d e1 = m.unitOrthogonal(), e2 = m.cross(e1);
      std::vector<Eigen::Vector2d> flat(nodes.size());
      std::vector<double> height(nodes.size());
      for(std::size_t i = 0; i < nodes.size(); i++) {
        const Eigen::Vector3d d = mesh_.points[nodes[i]] - origin;
        flat[i] = Eigen::Vector2d(d.dot(e1), d.dot(e2));
        height[i] = d.dot(m);
      }
      double before = 1.;
      for(int el : elements) before = std::min(before, quality(el));
      // the patch's smoothing stops with the surface's budget too (one patch of
      // max_patch_nodes could otherwise run for minutes: Pump_Nut.brep, OCCT's test data)
      WinslowOptions winslow = options_.winslow;
      if(options_.time_budget > 0.)
        winslow.time_budget = std::max(kMinPatchSeconds, budget_.left());
      winslow_smooth(flat, patch_elements, fixed, winslow);
      report.patches++;

      // back onto the surface
      std::vector<Eigen::Vector3d> old_points;
      std::vector<Eigen::Vector2d> old_params;
      std::vector<Eigen::Vector3d> old_normals;
      std::vector<int> changed;
      double largest = 0.;
      for(std::size_t i = 0; i < nodes.size(); i++) {
        if(fixed[i]) continue;
        const int v = nodes[i];
        const Eigen::Vector3d target =
          origin + flat[i].x() * e1 + flat[i].y() * e2 + height[i] * m;
        Eigen::Vector3d closest;
        Eigen::Vector2d uv;
        if(!target.allFinite() || !surface_.project(target, mesh_.params[v], closest, uv) ||
           !closest.allFinite() || !uv.allFinite())
          continue;
        changed.push_back(v);
        old_points.push_back(mesh_.points[v]);
        old_params.push_back(mesh_.params[v]);
        old_normals.push_back(normals_[v]);
        largest = std::max(largest, (closest - mesh_.points[v]).norm());
        mesh_.points[v] = closest;
        mesh_.params[v] = uv;
        Eigen::Vector3d nv = surface_.normal(uv);
        if(nv.dot(old_normals.back()) < 0.) nv = -nv;
        normals_[v] = nv;
      }
      double after = 1.;
      for(int el : elements) after = std::min(after, quality(el));
      // never worse: the patch's worst element may not get worse, except above the face's
      // own worst before smoothing and a comfortable level
      const bool keep = std::isfinite(after) && (after >= before || (after >= 0.5 && after >= floor));
      if(!keep) {
        for(std::size_t k = 0; k < changed.size(); k++) {
          mesh_.points[changed[k]] = old_points[k];
          mesh_.params[changed[k]] = old_params[k];
          normals_[changed[k]] = old_normals[k];
        }
        report.patches_rejected++;
        return 0.;
      }
      for(int v : changed) moved[v] = 1;
      return largest;
    }

    MixedMesh &mesh_;
    const SurfaceGeometry &surface_;
    const SurfaceSmoothingOptions &options_;
    std::vector<std::vector<int>> around_;
    std::vector<Eigen::Vector3d> normals_;
    double mean_edge_ = 0.;
    std::vector<int> element_stamp_, local_;
    int stamp_ = 0;
    TimeBudget budget_{options_.time_budget};
  };

}  // namespace

std::vector<Eigen::Vector3d> facing_normals(const MixedMesh &mesh, const SurfaceGeometry &surface)
{
  std::vector<Eigen::Vector3d> normals(mesh.points.size());
  for(std::size_t i = 0; i < normals.size(); i++) normals[i] = surface.normal(mesh.params[i]);
  double side = 0.;
  for(const auto &e : mesh.elements) {
    Eigen::Vector3d newell = Eigen::Vector3d::Zero();
    const int c = corners(e);
    for(int k = 0; k < c; k++) newell += mesh.points[e[k]].cross(mesh.points[e[(k + 1) % c]]);
    side += newell.dot(element_normal(e, normals));
  }
  if(side < 0.)
    for(auto &n : normals) n = -n;
  return normals;
}

Eigen::Vector3d element_normal(const std::array<int, 4> &element,
                               const std::vector<Eigen::Vector3d> &normals)
{
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for(int k = 0; k < corners(element); k++) n += normals[element[k]];
  const double len = n.norm();
  return len > 0. ? Eigen::Vector3d(n / len) : n;
}

SurfaceSmoothingReport smooth_on_surface(MixedMesh &mesh, const SurfaceGeometry &surface,
                                         const SurfaceSmoothingOptions &options)
{
  if(mesh.params.size() != mesh.points.size() || mesh.locked.size() != mesh.points.size())
    return SurfaceSmoothingReport();
  Smoother smoother(mesh, surface, options);
  return smoother.run();
}

}  // namespace quadflow
