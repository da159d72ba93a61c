// src/core/winslow_smoother.cpp: see include/quadflow/winslow_smoother.h
// SPDX-License-Identifier: GPL-2.0-or-later
#include "quadflow/winslow_smoother.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>
#include <LBFGS.h>

#include "quadflow/time_budget.h"

namespace quadflow {

namespace {

  // An untangling stops when the worst det J (of a triangle against its ideal shape, 1 for
  // a perfect one) has not risen by kStallGain over the last kStallIterations updates of eps.
  const int kStallIterations = 5;
  const double kStallGain = 1e-3;

  double chi(double d, double eps) { return 0.5 * (d + std::sqrt(eps * eps + d * d)); }
  double chi_prime(double d, double eps) { return 0.5 + 0.5 * d / std::sqrt(eps * eps + d * d); }

  // One triangle of the energy: its nodes and the inverse of its ideal edge matrix.
  struct Triangle {
    int a, b, c;
    Eigen::Matrix2d inverse;  // (X_b - X_a, X_c - X_a)^-1
  };

  // the four corner triangles of a quad, or the triangle itself, with ideal shapes
  void add_element(const std::vector<Eigen::Vector2d> &p, const std::array<int, 4> &e,
                   std::vector<Triangle> &out)
  {
    const int n = e[3] < 0 ? 3 : 4;
    double sum = 0.;
    for(int k = 0; k < n; k++) sum += (p[e[(k + 1) % n]] - p[e[k]]).squaredNorm();
    const double size = std::sqrt(sum / n);
    if(!(size > 0.)) return;
    Eigen::Matrix2d ideal;
    if(n == 3) {
      ideal << size, 0.5 * size, 0., 0.5 * std::sqrt(3.) * size;
      out.push_back({e[0], e[1], e[2], ideal.inverse()});
      return;
    }
    ideal << size, 0., 0., size;
    for(int k = 0; k < 4; k++)
      out.push_back({e[k], e[(k + 1) % 4], e[(k + 3) % 4], ideal.inverse()});
  }

  class Energy {
  public:
    Energy(const std::vector<Triangle> &triangles, const std::vector<int> &free_index,
           std::vector<Eigen::Vector2d> &points, double lambda)
      : triangles_(triangles), free_(free_index), points_(points), lambda_(lambda)
    {
    }

    double eps = 1.;

    // writes x into the free nodes
    void scatter(const Eigen::VectorXd &x)
    {
      for(std::size_t i = 0; i < free_.size(); i++)
        if(free_[i] >= 0) points_[i] = Eigen::Vector2d(x[2 * free_[i]], x[2 * free_[i] + 1]);
    }

    // J of a triangle at the current points: its edge matrix times the ideal one's inverse
    Eigen::Matrix2d jacobian(const Triangle &t) const
    {
      Eigen::Matrix2d d;
      d.col(0) = points_[t.b] - points_[t.a];
      d.col(1) = points_[t.c] - points_[t.a];
      return d * t.inverse;
    }

    double operator()(const Eigen::VectorXd &x, Eigen::VectorXd &grad)
    {
      scatter(x);
      grad.setZero(x.size());
      double e = 0.;
      for(const Triangle &t : triangles_) {
        const Eigen::Matrix2d j = jacobian(t);
        const double det = j.determinant();
        const double c = chi(det, eps), cp = chi_prime(det, eps);
        const double s = j.squaredNorm();
        const double f = s / c, g = (det * det + 1.) / c;
        e += f + lambda_ * g;
        Eigen::Matrix2d cof;
        cof << j(1, 1), -j(1, 0), -j(0, 1), j(0, 0);
        // dE/dJ, then dE/dD = dE/dJ inverse^T
        const Eigen::Matrix2d de_dj =
          2. / c * j + ((2. * lambda_ * det - (f + lambda_ * g) * cp) / c) * cof;
        const Eigen::Matrix2d de_dd = de_dj * t.inverse.transpose();
        add(grad, t.b, de_dd.col(0));
        add(grad, t.c, de_dd.col(1));
        add(grad, t.a, -de_dd.col(0) - de_dd.col(1));
      }
      return e;
    }

    // smallest det J, and the energy at eps -> 0 (infinite if a triangle is not positive)
    void measure(double &min_det, double &energy) const
    {
      min_det = std::numeric_limits<double>::infinity();
      energy = 0.;
      for(const Triangle &t : triangles_) {
        const Eigen::Matrix2d j = jacobian(t);
        const double det = j.determinant();
        min_det = std::min(min_det, det);
        energy += det > 0. ? (j.squaredNorm() + lambda_ * (det * det + 1.)) / det
                           : std::numeric_limits<double>::infinity();
      }
    }

    double energy_at(const Eigen::VectorXd &x)
    {
      Eigen::VectorXd g;
      return (*this)(x, g);
    }

  private:
    void add(Eigen::VectorXd &grad, int node, const Eigen::Vector2d &v) const
    {
      const int i = free_[node];
      if(i < 0) return;
      grad[2 * i] += v.x();
      grad[2 * i + 1] += v.y();
    }

    const std::vector<Triangle> &triangles_;
    const std::vector<int> &free_;
    std::vector<Eigen::Vector2d> &points_;
    double lambda_;
  };

}  // namespace

WinslowReport winslow_smooth(std::vector<Eigen::Vector2d> &points,
                             const std::vector<std::array<int, 4>> &elements,
                             const std::vector<char> &locked, const WinslowOptions &options)
{
  WinslowReport report;
  std::vector<Triangle> triangles;
  triangles.reserve(4 * elements.size());
  for(const auto &e : elements) add_element(points, e, triangles);

  // free nodes: not locked and in some element
  std::vector<int> free_index(points.size(), -1);
  int n_free = 0;
  for(const auto &e : elements)
    for(int k = 0; k < (e[3] < 0 ? 3 : 4); k++)
      if(!locked[e[k]] && free_index[e[k]] < 0) free_index[e[k]] = n_free++;

  Energy energy(triangles, free_index, points, options.lambda);
  energy.measure(report.min_det_before, report.energy_before);
  report.min_det_after = report.min_det_before;
  report.energy_after = report.energy_before;
  report.untangled = report.min_det_before > 0.;
  if(n_free == 0 || triangles.empty()) return report;

  Eigen::VectorXd x(2 * n_free);
  for(std::size_t i = 0; i < points.size(); i++)
    if(free_index[i] >= 0) x.segment<2>(2 * free_index[i]) = points[i];
  const std::vector<Eigen::Vector2d> original = points;

  LBFGSpp::LBFGSParam<double> param;
  param.m = 7;
  param.max_iterations = options.max_inner;
  param.epsilon = 1e-8;
  param.epsilon_rel = 1e-4;
  param.past = 2;
  param.delta = 1e-5;
  param.max_linesearch = 40;
  LBFGSpp::LBFGSSolver<double> solver(param);

  double min_det = report.min_det_before, dummy;
  // the first eps: small for a valid mesh, of the order of the worst fold otherwise
  energy.eps = std::sqrt(1e-12 + 0.04 * std::pow(std::min(min_det, 0.), 2));
  double previous = energy.energy_at(x);
  // the worst det J after each outer iteration, to give up an untangling that stalls (a
  // boundary no placement of the free nodes can make valid, a cusp of the CAD say)
  std::vector<double> worst;
  const TimeBudget budget(options.time_budget);
  for(int outer = 0; outer < options.max_outer; outer++) {
    if(budget.spent()) {
      report.out_of_time = true;
      break;
    }
    report.outer_iterations++;
    Eigen::VectorXd trial = x;
    double fx = previous;
    try {
      report.lbfgs_iterations += solver.minimize(energy, trial, fx);
    } catch(const std::exception &) {
      // a line search that cannot progress keeps the best point it reached
    }
    if(!std::isfinite(fx)) break;
    x = trial;
    energy.scatter(x);
    energy.measure(min_det, dummy);
    const double current = energy.energy_at(x);
    const bool valid = min_det > 0.;
    const double decrease = previous > 0. ? (previous - current) / previous : 0.;
    // the paper's update: sigma from the relative decrease, mu from chi at the worst det
    const double sigma = std::max(1. - current / previous, 0.1);
    const double mu = (1. - sigma) * chi(min_det, energy.eps);
    energy.eps = min_det < mu ? 2. * std::sqrt(mu * (mu - min_det)) : 1e-10;
    const double at_new_eps = energy.energy_at(x);
    if(valid && std::abs(decrease) < options.tolerance) break;
    worst.push_back(min_det);
    const int k = kStallIterations;
    if(!valid && (int)worst.size() > k && min_det < worst[worst.size() - 1 - k] + kStallGain)
      break;
    previous = at_new_eps;
  }
  energy.scatter(x);
  energy.measure(report.min_det_after, report.energy_after);
  report.untangled = report.min_det_after > 0.;
  // a diverged minimization leaves the points where they were
  if(!x.allFinite() || !std::isfinite(report.min_det_after)) {
    points = original;
    energy.measure(report.min_det_after, report.energy_after);
    report.untangled = report.min_det_after > 0.;
    return report;
  }
  // never leave a valid input folded
  if(report.min_det_before > 0. && !report.untangled) {
    points = original;
    report.min_det_after = report.min_det_before;
    report.energy_after = report.energy_before;
    report.untangled = true;
  }
  return report;
}

}  // namespace quadflow
