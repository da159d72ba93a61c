// src/core/parity_groups.cpp: see include/quadflow/parity_groups.h
// SPDX-License-Identifier: GPL-2.0-or-later
#include "quadflow/parity_groups.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace quadflow {

namespace {

  // the smallest cost of a flip: a flip toward the target still costs something, so that
  // no flip is free
  constexpr double kLeastFlipCost = 1e-6;
  // what a surface meshed already costs a repair that un-meshes it: more than any deviation
  constexpr double kRemeshedSurfaceCost = 1.;

  void check_curves(const ParityCurves &c)
  {
    const std::size_t n = c.segments.size();
    if(c.master.size() != n || c.follows.size() != n || c.locked.size() != n ||
       c.held.size() != n)
      throw std::invalid_argument("parity curves: per-curve arrays of different sizes");
    auto in_range = [n](int id) { return id >= 0 && id < (int)n; };
    for(const auto &s : c.surface_curves)
      for(int id : s)
        if(!in_range(id))
          throw std::invalid_argument("parity curves: curve id " + std::to_string(id) +
                                      " out of range");
    for(std::size_t i = 0; i < n; i++)
      if((c.master[i] != -1 && !in_range(c.master[i])) ||
         (c.follows[i] != -1 && !in_range(c.follows[i])))
        throw std::invalid_argument("parity curves: curve " + std::to_string(i) +
                                    " names a curve out of range");
  }

  // the curve a tie chain from c ends at (at most #C steps: a longer chain is a cycle)
  int tie_root(const ParityCurves &c, int id, bool with_ties)
  {
    if(!with_ties) return id;
    for(std::size_t steps = 0; c.follows[id] >= 0; steps++) {
      if(steps > c.follows.size())
        throw std::invalid_argument("parity curves: the ties of curve " + std::to_string(id) +
                                    " make a cycle");
      id = c.follows[id];
    }
    return id;
  }

  int master_of(const ParityCurves &c, int id) { return c.master[id] >= 0 ? c.master[id] : id; }

  void sort_unique(std::vector<int> &v)
  {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }

  // a group does not flip when a curve of it may not change
  bool group_locked(const ParityCurves &c, int root, const std::vector<int> &copies,
                    const std::vector<int> &tied, bool with_ties)
  {
    bool locked = c.locked[root] || (with_ties && c.held[root]);
    for(int s : copies) locked = locked || c.locked[s];
    for(int t : tied) locked = locked || (with_ties && c.held[t]);
    return locked;
  }

}  // namespace

ParityGroups group_parity_curves(const ParityCurves &curves, bool with_ties)
{
  check_curves(curves);
  ParityGroups g;
  g.softened = !with_ties;
  std::map<int, int> variable_of;  // root curve -> variable
  for(const auto &surface : curves.surface_curves) {
    g.surface_variables.emplace_back();
    for(int id : surface) {
      const int root = tie_root(curves, master_of(curves, id), with_ties);
      auto it = variable_of.find(root);
      if(it == variable_of.end()) {
        it = variable_of.emplace(root, (int)g.root.size()).first;
        g.root.push_back(root);
      }
      g.surface_variables.back().push_back(it->second);
    }
  }
  g.copies.resize(g.root.size());
  g.tied.resize(g.root.size());
  // a copy belongs to the group of its master, which may be tied to the root (a periodic
  // tube's copy: its circles copy circles that flip with the master tube's first circle)
  for(const auto &surface : curves.surface_curves)
    for(int id : surface) {
      const int master = master_of(curves, id), root = tie_root(curves, id, with_ties);
      const auto group = variable_of.find(tie_root(curves, master, with_ties));
      if(master != id && group != variable_of.end()) g.copies[group->second].push_back(id);
      if(root != id && variable_of.count(root)) g.tied[variable_of[root]].push_back(id);
    }
  for(std::size_t v = 0; v < g.root.size(); v++) {
    sort_unique(g.copies[v]);
    sort_unique(g.tied[v]);
    g.locked.push_back(group_locked(curves, g.root[v], g.copies[v], g.tied[v], with_ties));
  }
  return g;
}

bool flip_needs_target(const ParityGroups &groups, int v, FlipPricing pricing)
{
  // a split keeps every node, so copies and tied curves cannot follow it
  const bool alone = groups.copies[v].empty() && groups.tied[v].empty();
  return !groups.locked[v] && (pricing != FlipPricing::split_only || alone);
}

FlipPrice price_flip(const ParityGroups &groups, int v, int n, double target, int minimum,
                     FlipPricing pricing, int meshed)
{
  FlipPrice price;
  price.segments = n;
  if(!flip_needs_target(groups, v, pricing)) return price;
  const std::size_t others = groups.copies[v].size() + groups.tied[v].size();
  if(pricing == FlipPricing::split_only) {
    price.segments = n + 1;
    price.deviation =
      std::max(std::abs(n + 1 - target) - std::abs(n - target), kLeastFlipCost) / target;
    price.cost = price.deviation;
    for(int k = 0; k < meshed; k++) price.cost += kRemeshedSurfaceCost;
    return price;
  }
  // the added relative deviation from the target of the better of n + 1 and n - 1
  auto deviation = [&](int k) { return std::abs(k - target) / target; };
  price.segments = n + 1;
  double added = deviation(n + 1) - deviation(n);
  if(n - 1 >= std::max(1, minimum) && deviation(n - 1) - deviation(n) < added) {
    price.segments = n - 1;
    added = deviation(n - 1) - deviation(n);
  }
  // every curve of the group changes
  price.deviation = std::max(added, kLeastFlipCost) * (double)(1 + others);
  price.cost = pricing == FlipPricing::seed ? 1. / n : price.deviation;
  return price;
}

ParityProblem grouped_problem(const ParityGroups &groups, const ParityCurves &curves,
                              const std::vector<FlipPrice> &prices)
{
  if(prices.size() != groups.root.size())
    throw std::invalid_argument("grouped_problem: one price per variable expected");
  ParityProblem p;
  p.surface_curves = groups.surface_variables;
  for(std::size_t v = 0; v < groups.root.size(); v++) {
    p.segments.push_back(curves.segments[groups.root[v]]);
    p.flip_cost.push_back(prices[v].cost);
  }
  return p;
}

}  // namespace quadflow
