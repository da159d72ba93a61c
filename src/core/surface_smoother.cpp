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

    // A patch of the mesh around a seed: its nodes and elements (mesh indices),
    // which of its nodes stay (fixed, in the order of nodes) and how many move
    struct Patch {
      std::vector<int> nodes, elements;
      std::vector<char> fixed;
      int n_free = 0;
    };

    // The plane a patch is smoothed in: through its centroid, normal to its
    // nodes' mean normal m
    struct MeanPlane {
      Eigen::Vector3d origin, m, e1, e2;
    };

    // The positions a patch's nodes had before they moved, to undo a patch
    struct PatchUndo {
      std::vector<int> changed;
      std::vector<Eigen::Vector3d> points, normals;
      std::vector<Eigen::Vector2d> params;
    };

    // Grows a patch from seed: an element joins when all its nodes face within
    // the angle of the seed (the seed's own ring always: a coarse mesh of a
    // curved surface may have no element flat within the angle), up to
    // max_patch_nodes. Leaves local_ set for the patch's nodes (their position
    // in nodes) and element_stamp_ for its elements.
    Patch grow_patch(int seed, const std::vector<char> &done)
    {
      const double cos_max = std::cos(options_.max_normal_angle * kPi / 180.);
      const Eigen::Vector3d n0 = normals_[seed];
      // stamps instead of per-patch arrays: a patch costs its own size, not the mesh's
      stamp_++;
      Patch p;
      std::deque<int> queue{seed};
      local_[seed] = 0;
      p.nodes.push_back(seed);
      while(!queue.empty() && (int)p.nodes.size() < options_.max_patch_nodes) {
        const int at = queue.front();
        queue.pop_front();
        for(int el : around_[at]) {
          if(in_patch(el)) continue;
          const auto &e = mesh_.elements[el];
          const double limit = at == seed ? 0. : cos_max;
          bool flat = true;
          for(int k = 0; k < corners(e) && flat; k++) flat = normals_[e[k]].dot(n0) > limit;
          if(!flat) continue;
          element_stamp_[el] = stamp_;
          p.elements.push_back(el);
          for(int k = 0; k < corners(e); k++) {
            const int v = e[k];
            if(local_[v] >= 0) continue;
            local_[v] = (int)p.nodes.size();
            p.nodes.push_back(v);
            // nodes smoothed already in this sweep belong to the border: not grown from
            if(!done[v] && !mesh_.locked[v]) queue.push_back(v);
          }
        }
      }
      return p;
    }

    bool in_patch(int element) const { return element_stamp_[element] == stamp_; }

    // Free: unlocked, not yet smoothed in this sweep, all its elements in the patch
    void mark_free_nodes(Patch &p, const std::vector<char> &done) const
    {
      p.fixed.assign(p.nodes.size(), 1);
      for(std::size_t i = 0; i < p.nodes.size(); i++) {
        const int v = p.nodes[i];
        if(mesh_.locked[v] || done[v]) continue;
        bool inside = true;
        for(int el : around_[v]) inside = inside && in_patch(el);
        if(inside) {
          p.fixed[i] = 0;
          p.n_free++;
        }
      }
    }

    // The patch's elements on its own node numbers (local_)
    std::vector<std::array<int, 4>> local_elements(const Patch &p) const
    {
      std::vector<std::array<int, 4>> out;
      out.reserve(p.elements.size());
      for(int el : p.elements) {
        std::array<int, 4> e = mesh_.elements[el];
        for(int k = 0; k < corners(e); k++) e[k] = local_[e[k]];
        out.push_back(e);
      }
      return out;
    }

    // The mean plane of a patch; false when its normals cancel
    bool mean_plane(const Patch &p, MeanPlane &plane) const
    {
      plane.origin = Eigen::Vector3d::Zero();
      plane.m = Eigen::Vector3d::Zero();
      for(int v : p.nodes) {
        plane.origin += mesh_.points[v];
        plane.m += normals_[v];
      }
      plane.origin /= (double)p.nodes.size();
      if(plane.m.norm() == 0.) return false;
      plane.m.normalize();
      plane.e1 = plane.m.unitOrthogonal();
      plane.e2 = plane.m.cross(plane.e1);
      return true;
    }

    double worst_of(const std::vector<int> &elements) const
    {
      double worst = 1.;
      for(int el : elements) worst = std::min(worst, quality(el));
      return worst;
    }

    // The free nodes, smoothed in the plane (flat, with their heights above it),
    // projected back onto the surface; what they were goes to undo. Returns the
    // largest displacement.
    double project_back(const Patch &p, const MeanPlane &plane,
                        const std::vector<Eigen::Vector2d> &flat,
                        const std::vector<double> &height, PatchUndo &undo)
    {
      double largest = 0.;
      for(std::size_t i = 0; i < p.nodes.size(); i++) {
        if(p.fixed[i]) continue;
        const int v = p.nodes[i];
        const Eigen::Vector3d target = plane.origin + flat[i].x() * plane.e1 +
                                       flat[i].y() * plane.e2 + height[i] * plane.m;
        Eigen::Vector3d closest;
        Eigen::Vector2d uv;
        if(!target.allFinite() || !surface_.project(target, mesh_.params[v], closest, uv) ||
           !closest.allFinite() || !uv.allFinite())
          continue;
        undo.changed.push_back(v);
        undo.points.push_back(mesh_.points[v]);
        undo.params.push_back(mesh_.params[v]);
        undo.normals.push_back(normals_[v]);
        largest = std::max(largest, (closest - mesh_.points[v]).norm());
        mesh_.points[v] = closest;
        mesh_.params[v] = uv;
        Eigen::Vector3d nv = surface_.normal(uv);
        if(nv.dot(undo.normals.back()) < 0.) nv = -nv;
        normals_[v] = nv;
      }
      return largest;
    }

    void restore(const PatchUndo &undo)
    {
      for(std::size_t k = 0; k < undo.changed.size(); k++) {
        mesh_.points[undo.changed[k]] = undo.points[k];
        mesh_.params[undo.changed[k]] = undo.params[k];
        normals_[undo.changed[k]] = undo.normals[k];
      }
    }

    // One patch around seed smoothed in its mean plane (Winslow) and projected
    // back; kept unless its worst element got worse (see below). Returns the
    // largest displacement kept.
    double smooth_patch(int seed, double floor, std::vector<char> &done,
                        std::vector<char> &moved, SurfaceSmoothingReport &report)
    {
      Patch patch = grow_patch(seed, done);
      mark_free_nodes(patch, done);
      done[seed] = 1;
      const std::vector<std::array<int, 4>> patch_elements = local_elements(patch);
      for(int v : patch.nodes) local_[v] = -1;
      if(patch.n_free == 0) return 0.;
      for(std::size_t i = 0; i < patch.nodes.size(); i++)
        if(!patch.fixed[i]) done[patch.nodes[i]] = 1;

      MeanPlane plane;
      if(!mean_plane(patch, plane)) return 0.;
      std::vector<Eigen::Vector2d> flat(patch.nodes.size());
      std::vector<double> height(patch.nodes.size());
      for(std::size_t i = 0; i < patch.nodes.size(); i++) {
        const Eigen::Vector3d d = mesh_.points[patch.nodes[i]] - plane.origin;
        flat[i] = Eigen::Vector2d(d.dot(plane.e1), d.dot(plane.e2));
        height[i] = d.dot(plane.m);
      }
      const double before = worst_of(patch.elements);
      // the patch's smoothing stops with the surface's budget too (one patch of
      // max_patch_nodes could otherwise run for minutes: Pump_Nut.brep, OCCT's test data)
      WinslowOptions winslow = options_.winslow;
      if(options_.time_budget > 0.)
        winslow.time_budget = std::max(kMinPatchSeconds, budget_.left());
      winslow_smooth(flat, patch_elements, patch.fixed, winslow);
      report.patches++;

      PatchUndo undo;
      const double largest = project_back(patch, plane, flat, height, undo);
      const double after = worst_of(patch.elements);
      // never worse: the patch's worst element may not get worse, except above the face's
      // own worst before smoothing and a comfortable level
      const bool keep = std::isfinite(after) && (after >= before || (after >= 0.5 && after >= floor));
      if(!keep) {
        restore(undo);
        report.patches_rejected++;
        return 0.;
      }
      for(int v : undo.changed) moved[v] = 1;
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
