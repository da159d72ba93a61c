// src/core/quality_polisher.cpp: see include/quadflow/quality_polisher.h
// SPDX-License-Identifier: GPL-2.0-or-later
#include "quadflow/quality_polisher.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "quadflow/element_quality.h"
#include "quadflow/time_budget.h"

namespace quadflow {

namespace {

  // a move must raise the smallest measure around its node by this much to be kept: no
  // endless exchange of rounding errors between neighbours
  const double kGain = 1e-6;
  // compass search: directions, steps, and how far a node may go in one move, in units of
  // the shortest edge at the node
  const int kDirections = 8;
  const int kMaxSteps = 100;
  const double kFirstStep = 0.25, kLastStep = 2.5e-4, kMaxTravel = 1.;

  class Polisher {
  public:
    Polisher(MixedMesh &mesh, const SurfaceGeometry &surface, const PolishOptions &options)
      : mesh_(mesh), surface_(surface), options_(options), around_(mesh.points.size()),
        normals_(facing_normals(mesh, surface)), quality_(mesh.elements.size())
    {
      for(std::size_t i = 0; i < mesh_.elements.size(); i++) {
        const auto &e = mesh_.elements[i];
        for(int k = 0; k < corner_count(e); k++) around_[e[k]].push_back((int)i);
        quality_[i] = measure((int)i);
      }
    }

    PolishReport run()
    {
      PolishReport report;
      report.min_before = smallest();
      std::vector<char> moved(mesh_.points.size(), 0);
      // a node whose move was refused is tried again only once a node near it has moved
      settled_.assign(mesh_.points.size(), 0);
      for(int sweep = 0; sweep < options_.max_sweeps && !report.out_of_time; sweep++) {
        std::vector<int> bad;
        for(std::size_t i = 0; i < quality_.size(); i++)
          if(quality_[i] < options_.target) bad.push_back((int)i);
        if(bad.empty()) break;
        std::stable_sort(bad.begin(), bad.end(),
                         [&](int a, int b) { return quality_[a] < quality_[b]; });
        report.sweeps++;
        int moves = 0;
        for(int el : bad) {
          if(report.out_of_time) break;
          const auto e = mesh_.elements[el];
          for(int k = 0; k < corner_count(e); k++) {
            const int v = e[k];
            if(mesh_.locked[v] || settled_[v] || quality_[el] >= options_.target) continue;
            if(budget_.spent()) {
              report.out_of_time = true;
              break;
            }
            if(polish(v)) {
              moves++;
              moved[v] = 1;
              for(int near : around_[v])
                for(int w : mesh_.elements[near])
                  if(w >= 0) settled_[w] = 0;
            }
            else
              settled_[v] = 1;
          }
        }
        report.moves += moves;
        if(moves == 0) break;
      }
      report.nodes_moved = (int)std::count(moved.begin(), moved.end(), 1);
      report.min_after = smallest();
      return report;
    }

  private:
    double measure(int element) const
    {
      const auto &e = mesh_.elements[element];
      return inverse_condition_number(mesh_.points, e, element_normal(e, normals_));
    }

    double smallest() const
    {
      double q = 1.;
      for(double x : quality_) q = std::min(q, x);
      return q;
    }

    // the smallest measure around v, its node where mesh_.points[v] is now
    double around(int v) const
    {
      double q = std::numeric_limits<double>::infinity();
      for(int el : around_[v]) q = std::min(q, measure(el));
      return q;
    }

    // the length of the shortest edge at v
    double shortest_edge(int v) const
    {
      double h = std::numeric_limits<double>::infinity();
      for(int el : around_[v]) {
        const auto &e = mesh_.elements[el];
        const int c = corner_count(e);
        for(int k = 0; k < c; k++)
          if(e[k] == v)
            for(int w : {e[(k + 1) % c], e[(k + c - 1) % c]})
              h = std::min(h, (mesh_.points[w] - mesh_.points[v]).norm());
      }
      return h;
    }

    // Moves v to where the smallest measure around it is largest, if that raises it.
    bool polish(int v)
    {
      double before = std::numeric_limits<double>::infinity();
      for(int el : around_[v]) before = std::min(before, quality_[el]);
      const Eigen::Vector3d start = mesh_.points[v], n = normals_[v];
      const double edge = shortest_edge(v);
      if(!std::isfinite(before) || n.squaredNorm() == 0. || !(edge > 0.) || !std::isfinite(edge))
        return false;
      const Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);

      // compass search in the tangent plane at the node's place
      Eigen::Vector3d at = start;
      double best = before, step = kFirstStep * edge;
      for(int it = 0; it < kMaxSteps && step > kLastStep * edge; it++) {
        Eigen::Vector3d next = at;
        double value = best;
        for(int d = 0; d < kDirections; d++) {
          const double angle = 2. * 3.14159265358979323846 * d / kDirections;
          const Eigen::Vector3d p = at + step * (std::cos(angle) * t1 + std::sin(angle) * t2);
          if((p - start).norm() > kMaxTravel * edge) continue;
          mesh_.points[v] = p;
          const double q = around(v);
          if(q > value) {
            value = q;
            next = p;
          }
        }
        if(value > best) {
          best = value;
          at = next;
        }
        else
          step *= 0.5;
      }
      mesh_.points[v] = start;
      if(!(best > before + kGain)) return false;

      // onto the surface, kept only if still better there
      Eigen::Vector3d closest;
      Eigen::Vector2d uv;
      if(!surface_.project(at, mesh_.params[v], closest, uv) || !closest.allFinite() ||
         !uv.allFinite())
        return false;
      const Eigen::Vector2d old_uv = mesh_.params[v];
      Eigen::Vector3d normal = surface_.normal(uv);
      if(normal.dot(n) < 0.) normal = -normal;
      mesh_.points[v] = closest;
      mesh_.params[v] = uv;
      normals_[v] = normal;
      if(!(around(v) > before + kGain)) {
        mesh_.points[v] = start;
        mesh_.params[v] = old_uv;
        normals_[v] = n;
        return false;
      }
      for(int el : around_[v]) quality_[el] = measure(el);
      return true;
    }

    MixedMesh &mesh_;
    const SurfaceGeometry &surface_;
    const PolishOptions &options_;
    std::vector<std::vector<int>> around_;
    std::vector<Eigen::Vector3d> normals_;
    std::vector<double> quality_;
    std::vector<char> settled_;
    const TimeBudget budget_{options_.time_budget};
  };

}  // namespace

PolishReport polish_worst_elements(MixedMesh &mesh, const SurfaceGeometry &surface,
                                   const PolishOptions &options)
{
  if(mesh.params.size() != mesh.points.size() || mesh.locked.size() != mesh.points.size())
    return PolishReport();
  return Polisher(mesh, surface, options).run();
}

}  // namespace quadflow
