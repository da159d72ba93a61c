// src/core/parity_solver.cpp
// SPDX-License-Identifier: GPL-2.0-or-later
#include "quadflow/parity_solver.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <unordered_map>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>

#include <lemon/smart_graph.h>
#include <lemon/matching.h>

#include "quadflow/gf2_system.h"
#include "quadflow/time_budget.h"

namespace quadflow {

namespace {

// The problem mod 2: A as rows and columns, b, and which curves may flip.
struct Reduced {
  int S = 0, C = 0;
  std::vector<std::vector<int>> rows;  // #S: curves of odd multiplicity, ascending
  std::vector<std::vector<int>> cols;  // #C: surfaces where the curve counts, ascending
  std::vector<int> b;                  // #S: parity of each boundary
  std::vector<char> free;              // #C: finite cost and in at least one row
  std::vector<double> w;               // #C: flip costs
};

Reduced reduce(const ParityProblem &p) {
  Reduced r;
  r.S = int(p.surface_curves.size());
  r.C = int(p.segments.size());
  if (p.flip_cost.size() != p.segments.size())
    throw std::invalid_argument("solve_parity: " + std::to_string(p.segments.size()) +
                                " segment counts but " + std::to_string(p.flip_cost.size()) +
                                " flip costs");
  for (int j = 0; j < r.C; ++j) {
    const double w = p.flip_cost[j];
    if (std::isnan(w) || w <= 0.)
      throw std::invalid_argument("solve_parity: curve " + std::to_string(j) +
                                  " has flip cost " + std::to_string(w) +
                                  " (must be > 0, or kLocked)");
    if (p.segments[j] < 0)
      throw std::invalid_argument("solve_parity: curve " + std::to_string(j) + " has " +
                                  std::to_string(p.segments[j]) + " segments");
  }
  r.w = p.flip_cost;
  r.rows.resize(r.S);
  r.cols.resize(r.C);
  r.b.assign(r.S, 0);
  r.free.assign(r.C, 0);
  for (int i = 0; i < r.S; ++i) {
    std::vector<int> ids = p.surface_curves[i];
    for (int j : ids)
      if (j < 0 || j >= r.C)
        throw std::invalid_argument("solve_parity: surface " + std::to_string(i) +
                                    " has curve " + std::to_string(j) + " outside [0, " +
                                    std::to_string(r.C) + ")");
    std::sort(ids.begin(), ids.end());
    for (size_t k = 0; k < ids.size();) {
      size_t e = k;
      while (e < ids.size() && ids[e] == ids[k]) ++e;
      if ((e - k) % 2) {  // a seam (twice) cancels
        r.rows[i].push_back(ids[k]);
        r.b[i] ^= p.segments[ids[k]] & 1;
      }
      k = e;
    }
    for (int j : r.rows[i]) r.cols[j].push_back(i);
  }
  for (int j = 0; j < r.C; ++j) r.free[j] = std::isfinite(r.w[j]) && !r.cols[j].empty();
  return r;
}

// Sum over the odd surfaces of the cheapest share a flip inside them can have: each odd
// surface holds a flipped curve, and a flipped curve j is shared by at most deg_j surfaces.
double share_bound(const Reduced &r, const std::vector<int> &odd) {
  double bound = 0.;
  for (int i : odd) {
    double best = kLocked;
    for (int j : r.rows[i])
      if (r.free[j]) best = std::min(best, r.w[j] / double(r.cols[j].size()));
    if (std::isfinite(best)) bound += best;
  }
  return bound;
}

// ---- exact: minimum-weight T-join on the dual graph of a manifold component --------------

struct DualGraph {
  int n = 0;
  std::vector<std::vector<std::pair<int, int>>> adj;  // local node -> (local node, curve)
  std::vector<double> boundary_cost;                  // cheapest curve to the outside
  std::vector<int> boundary_curve;                    // -1: none
  bool has_boundary = false;
};

// Dijkstra on the dual graph that can stop early and be run many times: only the nodes it
// touched are reset between runs.
class Searcher {
public:
  Searcher(const DualGraph &g, const std::vector<double> &w)
      : g_(g), w_(w), dist_(g.n, kLocked), pred_node_(g.n, -1), pred_curve_(g.n, -1),
        is_terminal_(g.n, 0) {}

  void mark_terminal(int v) { is_terminal_[v] = 1; }

  // Settles nodes from source by distance until `terminals` other terminals are settled and
  // (when want_exit) a node with a curve to the outside is settled, or nothing is left.
  // Stops at once when `target` (>= 0) is settled. Fills settled_terminals in the order
  // found and the best exit (cost, node) among the settled nodes.
  void run(int source, int terminals, bool want_exit, int target = -1) {
    exit_cost = kLocked;
    exit_node = -1;
    frontier = kLocked;
    search(source, kLocked, [&](int u, double d) {
      if (u == target) return true;
      if (u != source && is_terminal_[u]) settled_terminals.push_back(u);
      if (g_.boundary_curve[u] >= 0 && d + g_.boundary_cost[u] < exit_cost) {
        exit_cost = d + g_.boundary_cost[u];
        exit_node = u;
      }
      // every node settled later is farther: its exit costs at least d
      const bool exit_done = !want_exit || exit_cost <= d;
      if (target < 0 && int(settled_terminals.size()) >= terminals && exit_done) {
        frontier = d;  // every node not settled is at least this far
        return true;
      }
      return false;
    });
  }

  // Settles every node within radius of source; fills settled_terminals (not the source).
  void run_within(int source, double radius) {
    search(source, radius, [&](int u, double) {
      if (u != source && is_terminal_[u]) settled_terminals.push_back(u);
      return false;
    });
  }

  double dist(int v) const { return dist_[v]; }

  void flip_path(int target, std::vector<uint8_t> &x) const {
    for (int v = target; pred_node_[v] >= 0; v = pred_node_[v]) x[pred_curve_[v]] ^= 1;
  }

  std::vector<int> settled_terminals;
  double exit_cost = kLocked;
  int exit_node = -1;
  double frontier = kLocked;  // after a run stopped early: no node closer was left out

private:
  // Dijkstra from source over the nodes within radius; visit(u, d) is called as each node is
  // settled and returns true to stop there.
  template <class Visit>
  void search(int source, double radius, const Visit &visit) {
    reset();
    settled_terminals.clear();
    // a binary heap of (distance, node), smallest first, kept between runs for its memory
    auto later = [](const Item &x, const Item &y) { return x > y; };
    std::vector<Item> &heap = heap_;
    heap.clear();
    set(source, 0., -1, -1);
    heap.push_back({0., source});
    while (!heap.empty()) {
      std::pop_heap(heap.begin(), heap.end(), later);
      const auto [d, u] = heap.back();
      heap.pop_back();
      if (d > dist_[u]) continue;
      if (d > radius || visit(u, d)) return;
      for (auto [v, j] : g_.adj[u]) {
        const double nd = d + w_[j];
        if (nd < dist_[v] && nd <= radius) {
          set(v, nd, u, j);
          heap.push_back({nd, v});
          std::push_heap(heap.begin(), heap.end(), later);
        }
      }
    }
  }

  void set(int v, double d, int pn, int pc) {
    if (dist_[v] == kLocked) touched_.push_back(v);
    dist_[v] = d;
    pred_node_[v] = pn;
    pred_curve_[v] = pc;
  }
  void reset() {
    for (int v : touched_) {
      dist_[v] = kLocked;
      pred_node_[v] = pred_curve_[v] = -1;
    }
    touched_.clear();
  }

  const DualGraph &g_;
  const std::vector<double> &w_;
  std::vector<double> dist_;
  std::vector<int> pred_node_, pred_curve_;
  std::vector<char> is_terminal_;
  std::vector<int> touched_;
  using Item = std::pair<double, int>;
  std::vector<Item> heap_;
};

// Each terminal is first paired with its options.nearest_terminals nearest terminals only,
// and the matching solved on these candidates. Its dual (node potentials y, LEMON's
// max-weight form with weights -D; blossom values are >= 0 and only help) proves it optimal
// for the whole metric closure when y_a + y_c >= -D(a, c) for every pair left out. With
// p = -y, a pair violates this only if D(a, c) < p_a + p_c <= 2 max(p_a, p_c): a search
// around each terminal a to radius 2 p_a finds every violated path, and the pairs whose
// cheapest join is through the outside are checked against the sorted out_c - p_c. The
// violated pairs join the candidates and the matching is solved again, until none is left
// (proven optimal) or after kMaxPricingRounds or once the time budget is spent (then
// optimal = false): every round's matching is a T-join, so the flips are valid either way.
constexpr int kMaxPricingRounds = 12;

// Toggles x (over global curve ids) by a T-join of the component, minimum when it returns
// true in exact. Returns false when no matching could be completed.
bool solve_tjoin(const Reduced &r, const std::vector<int> &surfaces,
                 const std::vector<int> &terminals, int nearest_terminals,
                 const TimeBudget &budget, std::vector<uint8_t> &x, bool &exact) {
  DualGraph g;
  g.n = int(surfaces.size());
  std::vector<int> local(r.S, -1);
  for (int k = 0; k < g.n; ++k) local[surfaces[k]] = k;
  g.adj.resize(g.n);
  g.boundary_cost.assign(g.n, kLocked);
  g.boundary_curve.assign(g.n, -1);
  for (int s : surfaces)
    for (int j : r.rows[s]) {
      if (!r.free[j]) continue;
      const auto &c = r.cols[j];
      if (c.size() == 1) {
        const int u = local[c[0]];
        if (r.w[j] < g.boundary_cost[u]) {
          g.boundary_cost[u] = r.w[j];
          g.boundary_curve[u] = j;
        }
        g.has_boundary = true;
      } else if (c[0] == s) {  // each two-surface curve once
        g.adj[local[c[0]]].push_back({local[c[1]], j});
        g.adj[local[c[1]]].push_back({local[c[0]], j});
      }
    }

  const int k = int(terminals.size());
  std::vector<int> term_of(g.n, -1);
  Searcher search(g, r.w);
  for (int a = 0; a < k; ++a) {
    term_of[local[terminals[a]]] = a;
    search.mark_terminal(local[terminals[a]]);
  }
  const bool outside = (k % 2 == 1);
  auto key = [](int a, int c) {
    return (uint64_t(uint32_t(std::min(a, c))) << 32) | uint32_t(std::max(a, c));
  };

  std::vector<double> out(k, kLocked);
  std::vector<int> exit(k, -1);
  // candidate pairs (a < c) and their cost in the closure: a path, or both leaving the model
  struct Pair {
    int a, c;
    double cost;
  };
  std::vector<Pair> pairs;
  std::unordered_map<uint64_t, int> candidates;  // key -> index in pairs
  auto add_pair = [&](int a, int c, double path) {
    const double d = std::min(path, out[a] + out[c]);
    if (!std::isfinite(d)) return false;
    auto [it, fresh] = candidates.emplace(key(a, c), int(pairs.size()));
    if (fresh) pairs.push_back({std::min(a, c), std::max(a, c), d});
    else pairs[it->second].cost = std::min(pairs[it->second].cost, d);
    return fresh;
  };
  // the candidates of the terminals `which` (all when empty) among their `nearest` nearest
  auto nearest_pairs = [&](int nearest, const std::vector<int> &which) {
    std::vector<std::vector<std::pair<int, double>>> near(k);
    for (int i = 0; i < (which.empty() ? k : int(which.size())); ++i) {
      const int a = which.empty() ? i : which[i];
      search.run(local[terminals[a]], nearest, g.has_boundary);
      out[a] = search.exit_cost;
      exit[a] = search.exit_node;
      for (int v : search.settled_terminals) near[a].push_back({term_of[v], search.dist(v)});
    }
    for (int a = 0; a < k; ++a)
      for (auto [c, d] : near[a]) add_pair(a, c, d);
  };
  // Pairs that make a perfect matching among the candidates certain: the terminals in
  // depth-first order over the dual graph (connected), paired one after the other, each
  // pair at its true distance; with an odd count, one that can leave the model is left to
  // the outside.
  auto chain_pairs = [&]() {
    std::vector<int> order, stack = {0};
    std::vector<char> seen(g.n, 0);
    seen[0] = 1;
    while (!stack.empty()) {
      const int u = stack.back();
      stack.pop_back();
      if (term_of[u] >= 0) order.push_back(term_of[u]);
      for (auto [v, j] : g.adj[u])
        if (!seen[v]) {
          seen[v] = 1;
          stack.push_back(v);
        }
    }
    if (outside)
      for (std::size_t i = 0; i < order.size(); ++i)
        if (std::isfinite(out[order[i]])) {
          order.erase(order.begin() + i);
          break;
        }
    for (std::size_t i = 0; i + 1 < order.size(); i += 2) {
      const int a = order[i], c = order[i + 1];
      search.run(local[terminals[a]], 0, false, local[terminals[c]]);
      add_pair(a, c, search.dist(local[terminals[c]]));
    }
  };
  int nearest = std::min(std::max(1, k - 1), std::max(1, nearest_terminals));
  nearest_pairs(nearest, {});
  bool chained = false;

  // each terminal's search radius so far in the pricing, and the terminals found within it
  std::vector<double> searched(k, -1.);
  std::vector<std::vector<std::pair<int, double>>> within(k);
  exact = false;
  for (int round = 0;; ++round) {
    lemon::SmartGraph mg;
    std::vector<lemon::SmartGraph::Node> node(k);
    for (int a = 0; a < k; ++a) node[a] = mg.addNode();
    lemon::SmartGraph::Node o = lemon::INVALID;
    if (outside) o = mg.addNode();
    lemon::SmartGraph::EdgeMap<double> weight(mg);
    for (const Pair &q : pairs) weight[mg.addEdge(node[q.a], node[q.c])] = -q.cost;
    if (outside)
      for (int a = 0; a < k; ++a)
        if (std::isfinite(out[a])) weight[mg.addEdge(node[a], o)] = -out[a];
    lemon::MaxWeightedPerfectMatching<lemon::SmartGraph, lemon::SmartGraph::EdgeMap<double>> m(
        mg, weight);
    if (!m.run()) {
      // too few candidates: first the chain, which completes a matching whenever one
      // exists, then (should that fail) wider searches for every terminal
      if (!chained) {
        chained = true;
        chain_pairs();
        continue;
      }
      if (nearest >= k - 1) return false;
      nearest = std::min(k - 1, 2 * nearest);
      nearest_pairs(nearest, {});
      continue;
    }

    // pricing: the pairs left out whose dual constraint the potentials break
    std::vector<double> p(k);
    for (int a = 0; a < k; ++a) p[a] = -m.nodeValue(node[a]);
    auto tol = [](double v) { return 1e-9 * (1. + std::abs(v)); };
    int added = 0;
    for (int a = 0; a < k; ++a) {
      if (!(p[a] > 0.)) continue;  // its pairs are found from the other end
      const double radius = 2. * p[a] + tol(p[a]);
      if (radius > searched[a]) {  // a search a little wider, kept for the next rounds
        searched[a] = 1.25 * radius;
        search.run_within(local[terminals[a]], searched[a]);
        within[a].clear();
        for (int v : search.settled_terminals) within[a].push_back({term_of[v], search.dist(v)});
      }
      for (auto [c, d] : within[a])
        if (d < p[a] + p[c] - tol(p[a] + p[c]) && !candidates.count(key(a, c)))
          added += add_pair(a, c, d);
    }
    if (g.has_boundary) {
      // out_a + out_c < p_a + p_c, i.e. out_c - p_c < p_a - out_a: a prefix of the sorted
      std::vector<std::pair<double, int>> slack;
      for (int c = 0; c < k; ++c)
        if (std::isfinite(out[c])) slack.push_back({out[c] - p[c], c});
      std::sort(slack.begin(), slack.end());
      for (int a = 0; a < k; ++a) {
        if (!std::isfinite(out[a])) continue;
        const double limit = p[a] - out[a];
        for (auto [s, c] : slack) {
          if (s >= limit - tol(limit)) break;
          if (c != a && !candidates.count(key(a, c))) added += add_pair(a, c, kLocked);
        }
      }
    }
    if (added == 0 || round + 1 >= kMaxPricingRounds || budget.spent()) {
      exact = added == 0;
      std::vector<int> index(mg.maxNodeId() + 1, -1);
      for (int a = 0; a < k; ++a) index[mg.id(node[a])] = a;
      auto leave_model = [&](int a) {
        search.run(local[terminals[a]], 0, false, exit[a]);
        search.flip_path(exit[a], x);
        x[g.boundary_curve[exit[a]]] ^= 1;
      };
      for (int a = 0; a < k; ++a) {
        const lemon::SmartGraph::Node mate = m.mate(node[a]);
        const int c = (outside && mate == o) ? -1 : index[mg.id(mate)];
        if (c >= 0 && c < a) continue;  // each pair once, from its smaller end
        if (c < 0) {
          leave_model(a);
          continue;
        }
        // the cost was the smaller of the path and both ways out: take the one it was
        search.run(local[terminals[a]], 0, false, local[terminals[c]]);
        const double path = search.dist(local[terminals[c]]);
        if (out[a] + out[c] < path) {
          leave_model(a);
          leave_model(c);
        } else {
          search.flip_path(local[terminals[c]], x);
        }
      }
      return true;
    }
  }
}

// ---- the seed's baseline: elimination, enumeration or greedy ------------------------------

struct Subsystem {
  std::vector<int> row_surfaces;  // local row -> surface
  std::vector<int> col_curves;    // local column -> curve
};

// Combinations of the null space enumerated between two looks at the clock
constexpr unsigned long long kEnumerationStride = 1ull << 12;

// Solves the rows (surfaces) and columns (free curves) of sub over GF(2); surfaces whose
// equation had to be dropped to make the system consistent are appended to dropped. Returns
// whether the result is proven optimal: not when the budget ran out in the enumeration or
// the greedy improvement, which then keep the best solution so far.
bool solve_by_elimination(const Reduced &r, const Subsystem &sub, int max_dim,
                          const TimeBudget &budget, std::vector<uint8_t> &x,
                          std::vector<int> &dropped) {
  std::vector<int> col_of(r.C, -1);
  for (size_t c = 0; c < sub.col_curves.size(); ++c) col_of[sub.col_curves[c]] = int(c);
  std::vector<char> active(sub.row_surfaces.size(), 1);
  Gf2Solution sol;
  for (;;) {
    std::vector<std::vector<int>> rows;
    std::vector<int> rhs, row_of;
    for (size_t i = 0; i < sub.row_surfaces.size(); ++i) {
      if (!active[i]) continue;
      const int s = sub.row_surfaces[i];
      std::vector<int> row;
      for (int j : r.rows[s])
        if (col_of[j] >= 0) row.push_back(col_of[j]);
      rows.push_back(row);
      rhs.push_back(r.b[s]);
      row_of.push_back(int(i));
    }
    sol = solve_gf2(int(sub.col_curves.size()), rows, rhs);
    if (sol.consistent) break;
    // rows whose sum reads 0 = 1: one of them with b = 1 must stay odd
    int drop = -1;
    for (int lr : sol.inconsistent_rows)
      if (rhs[lr]) drop = row_of[lr];
    active[drop] = 0;
    dropped.push_back(sub.row_surfaces[drop]);
  }

  const int nc = int(sub.col_curves.size());
  std::vector<double> w(nc);
  for (int c = 0; c < nc; ++c) w[c] = r.w[sub.col_curves[c]];
  std::vector<std::vector<int>> basis;  // sparse null-space vectors
  for (const auto &v : sol.null_space) {
    std::vector<int> nz;
    for (int c = 0; c < nc; ++c)
      if (v[c]) nz.push_back(c);
    basis.push_back(nz);
  }
  std::vector<uint8_t> cur = sol.particular;
  auto delta = [&](const std::vector<int> &v) {
    double d = 0.;
    for (int c : v) d += cur[c] ? -w[c] : w[c];
    return d;
  };
  auto apply = [&](const std::vector<int> &v) {
    for (int c : v) cur[c] ^= 1;
  };
  bool optimal = false;
  const int d = int(basis.size());
  if (d <= max_dim) {
    // Gray code: each step changes one coefficient of the combination
    double cost = 0.;
    for (int c = 0; c < nc; ++c) cost += cur[c] ? w[c] : 0.;
    double best = cost;
    std::vector<uint8_t> best_x = cur;
    const unsigned long long steps = 1ull << d;
    bool complete = true;
    for (unsigned long long s = 1; s < steps; ++s) {
      if (s % kEnumerationStride == 0 && budget.spent()) {
        complete = false;
        break;
      }
      const int bit = __builtin_ctzll(s);
      cost += delta(basis[bit]);
      apply(basis[bit]);
      if (cost < best - 1e-12) {
        best = cost;
        best_x = cur;
      }
    }
    cur = best_x;
    optimal = complete;
  } else {
    for (bool improved = true; improved && !budget.spent();) {
      improved = false;
      for (const auto &v : basis)
        if (delta(v) < -1e-12) {
          apply(v);
          improved = true;
        }
    }
  }
  for (int c = 0; c < nc; ++c)
    if (cur[c]) x[sub.col_curves[c]] ^= 1;
  return optimal;
}

// Connected components of surfaces joined by free curves.
std::vector<std::vector<int>> components(const Reduced &r) {
  std::vector<int> parent(r.S);
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (int j = 0; j < r.C; ++j)
    if (r.free[j])
      for (size_t k = 1; k < r.cols[j].size(); ++k)
        parent[find(r.cols[j][k])] = find(r.cols[j][0]);
  std::vector<std::vector<int>> out;
  std::vector<int> id(r.S, -1);
  for (int i = 0; i < r.S; ++i) {
    const int root = find(i);
    if (id[root] < 0) {
      id[root] = int(out.size());
      out.emplace_back();
    }
    out[id[root]].push_back(i);
  }
  return out;
}

// Cost of the curves a component's solve flipped: those where x differs from before.
double changed_cost(const Reduced &r, const std::vector<uint8_t> &before,
                    const std::vector<uint8_t> &x) {
  double c = 0.;
  for (int j = 0; j < r.C; ++j)
    if (x[j] != before[j]) c += r.w[j];
  return c;
}

ParitySolution finish(const ParityProblem &p, const Reduced &r, const std::vector<uint8_t> &x,
                      bool optimal) {
  ParitySolution s;
  for (int j = 0; j < r.C; ++j)
    if (x[j]) {
      s.flipped.push_back(j);
      s.cost += r.w[j];
    }
  for (int i = 0; i < r.S; ++i) s.odd_before += r.b[i];
  s.odd_surfaces = odd_surfaces(p, s.flipped);
  s.status = s.odd_surfaces.empty() ? ParityStatus::Solved : ParityStatus::Infeasible;
  s.optimal = optimal;
  return s;
}

}  // namespace

std::vector<int> odd_surfaces(const ParityProblem &problem, const std::vector<int> &flipped) {
  std::vector<uint8_t> parity(problem.segments.size());
  for (size_t j = 0; j < parity.size(); ++j) parity[j] = problem.segments[j] & 1;
  for (int j : flipped) parity.at(j) ^= 1;
  std::vector<int> odd;
  for (size_t i = 0; i < problem.surface_curves.size(); ++i) {
    int sum = 0;
    for (int j : problem.surface_curves[i]) sum ^= parity.at(j);
    if (sum) odd.push_back(int(i));
  }
  return odd;
}

ParitySolution solve_parity(const ParityProblem &problem, const ParityOptions &options) {
  const TimeBudget budget(options.time_budget);
  const Reduced r = reduce(problem);
  std::vector<uint8_t> x(r.C, 0);
  bool optimal = true;
  double bound = 0.;
  int left_odd_by_rule = 0;
  for (const std::vector<int> &comp : components(r)) {
    std::vector<int> odd;
    for (int s : comp)
      if (r.b[s]) odd.push_back(s);
    if (odd.empty()) continue;
    bool manifold = true, boundary = false;
    std::vector<int> curves;
    for (int s : comp)
      for (int j : r.rows[s])
        if (r.free[j]) {
          manifold &= r.cols[j].size() <= 2;
          boundary |= r.cols[j].size() == 1;
          if (r.cols[j][0] == s) curves.push_back(j);
        }

    if (manifold && options.use_tjoin) {
      if (odd.size() % 2 == 1 && !boundary) {
        // locked curves close this component with an odd total: one surface stays odd, the
        // one with the fewest free curves (the hardest to fix anyway)
        auto free_count = [&](int s) {
          return std::count_if(r.rows[s].begin(), r.rows[s].end(),
                               [&](int j) { return bool(r.free[j]); });
        };
        auto it = std::min_element(odd.begin(), odd.end(), [&](int a, int b) {
          return free_count(a) < free_count(b) || (free_count(a) == free_count(b) && a < b);
        });
        odd.erase(it);
        ++left_odd_by_rule;
      }
      if (odd.empty()) continue;
      std::vector<uint8_t> before = x;
      bool exact = false;
      if (solve_tjoin(r, comp, odd, options.nearest_terminals, budget, x, exact)) {
        if (exact) {
          bound += changed_cost(r, before, x);
        } else {
          optimal = false;
          bound += share_bound(r, odd);
        }
        continue;
      }
      x = before;  // not expected on a connected component; the baseline below still works
    }
    Subsystem sub{comp, curves};
    std::vector<int> dropped;
    std::vector<uint8_t> before = x;
    const bool opt =
        solve_by_elimination(r, sub, options.max_enumeration_dimension, budget, x, dropped);
    optimal &= opt;
    std::vector<int> still_odd;
    for (int s : odd)
      if (std::find(dropped.begin(), dropped.end(), s) == dropped.end()) still_odd.push_back(s);
    if (opt) {
      bound += changed_cost(r, before, x);
    } else {
      bound += share_bound(r, still_odd);
    }
  }
  ParitySolution s = finish(problem, r, x, optimal);
  s.lower_bound = optimal ? s.cost : std::min(bound, s.cost);
  s.left_odd_by_rule = left_odd_by_rule;
  return s;
}

ParitySolution solve_parity_by_elimination(const ParityProblem &problem,
                                           int max_enumeration_dimension) {
  const Reduced r = reduce(problem);
  Subsystem sub;
  for (int i = 0; i < r.S; ++i) sub.row_surfaces.push_back(i);
  for (int j = 0; j < r.C; ++j)
    if (r.free[j]) sub.col_curves.push_back(j);
  std::vector<uint8_t> x(r.C, 0);
  std::vector<int> dropped;
  const bool optimal =
      solve_by_elimination(r, sub, max_enumeration_dimension, TimeBudget(), x, dropped);
  ParitySolution s = finish(problem, r, x, optimal);
  std::vector<int> odd;
  for (int i = 0; i < r.S; ++i)
    if (r.b[i] && std::find(dropped.begin(), dropped.end(), i) == dropped.end())
      odd.push_back(i);
  s.lower_bound = optimal ? s.cost : std::min(s.cost, share_bound(r, odd));
  return s;
}

}  // namespace quadflow
