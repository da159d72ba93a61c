// src/core/parity_solver.cpp
// SPDX-License-Identifier: GPL-2.0-or-later
#include "quadflow/parity_solver.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <unordered_map>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>

#include <lemon/smart_graph.h>
#include <lemon/matching.h>

#include "quadflow/gf2_system.h"
#include "quadflow/mixed_mesh.h"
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

// The dual graph of one component: a node per surface (local ids in the order of
// `surfaces`), an edge per free curve between two of them, and each node's cheapest free
// curve to the outside (a curve of one surface).
DualGraph dual_graph(const Reduced &r, const std::vector<int> &surfaces,
                     std::vector<int> &local) {
  DualGraph g;
  g.n = int(surfaces.size());
  local.assign(r.S, -1);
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
  return g;
}

using Matching =
    lemon::MaxWeightedPerfectMatching<lemon::SmartGraph, lemon::SmartGraph::EdgeMap<double>>;

// One round's matching over the candidate pairs: a node per terminal, one for the outside
// when their count is odd, an edge per candidate weighted -cost (LEMON maximizes).
struct CandidateMatching {
  lemon::SmartGraph graph;
  std::vector<lemon::SmartGraph::Node> node;
  lemon::SmartGraph::Node outside = lemon::INVALID;
  lemon::SmartGraph::EdgeMap<double> weight{graph};
  std::unique_ptr<Matching> matching;
};

// The minimum-weight T-join of one component's odd surfaces (the terminals) as a perfect
// matching in the metric closure of its dual graph, on candidate pairs that the pricing above
// adds round by round.
class TJoin {
public:
  TJoin(const Reduced &r, const std::vector<int> &surfaces, const std::vector<int> &terminals)
      : terminals_(terminals), g_(dual_graph(r, surfaces, local_)), search_(g_, r.w),
        k_(int(terminals.size())), outside_(k_ % 2 == 1), term_of_(g_.n, -1),
        out_(k_, kLocked), exit_(k_, -1), searched_(k_, -1.), within_(k_) {
    for (int a = 0; a < k_; ++a) {
      term_of_[local_[terminals_[a]]] = a;
      search_.mark_terminal(local_[terminals_[a]]);
    }
  }

  int terminals() const { return k_; }
  void nearest_pairs(int nearest, const std::vector<int> &which);
  void chain_pairs();
  bool match(CandidateMatching &m) const;
  int price(const CandidateMatching &m);
  void flip(const CandidateMatching &m, std::vector<uint8_t> &x);

private:
  // a candidate pair (a < c) and its cost in the closure: a path, or both leaving the model
  struct Pair {
    int a, c;
    double cost;
  };
  int node_of(int a) const { return local_[terminals_[a]]; }
  bool add_pair(int a, int c, double path);
  int price_paths(const std::vector<double> &p);
  int price_outside(const std::vector<double> &p);
  void leave_model(int a, std::vector<uint8_t> &x);

  const std::vector<int> &terminals_;
  std::vector<int> local_;  // surface -> node of the dual graph
  DualGraph g_;
  Searcher search_;
  int k_;
  bool outside_;
  std::vector<int> term_of_;  // node -> terminal, or -1
  std::vector<double> out_;   // each terminal's cheapest way out of the model
  std::vector<int> exit_;     // and the node it leaves from
  std::vector<Pair> pairs_;
  std::unordered_map<uint64_t, int> candidates_;  // key -> index in pairs_
  // each terminal's search radius so far in the pricing, and the terminals found within it
  std::vector<double> searched_;
  std::vector<std::vector<std::pair<int, double>>> within_;
};

bool TJoin::add_pair(int a, int c, double path) {
  const double d = std::min(path, out_[a] + out_[c]);
  if (!std::isfinite(d)) return false;
  auto [it, fresh] = candidates_.emplace(undirected_edge_key(a, c), int(pairs_.size()));
  if (fresh) pairs_.push_back({std::min(a, c), std::max(a, c), d});
  else pairs_[it->second].cost = std::min(pairs_[it->second].cost, d);
  return fresh;
}

// The candidates of the terminals `which` (all when empty) among their `nearest` nearest.
void TJoin::nearest_pairs(int nearest, const std::vector<int> &which) {
  std::vector<std::vector<std::pair<int, double>>> near(k_);
  for (int i = 0; i < (which.empty() ? k_ : int(which.size())); ++i) {
    const int a = which.empty() ? i : which[i];
    search_.run(node_of(a), nearest, g_.has_boundary);
    out_[a] = search_.exit_cost;
    exit_[a] = search_.exit_node;
    for (int v : search_.settled_terminals) near[a].push_back({term_of_[v], search_.dist(v)});
  }
  for (int a = 0; a < k_; ++a)
    for (auto [c, d] : near[a]) add_pair(a, c, d);
}

// Pairs that make a perfect matching among the candidates certain: the terminals in
// depth-first order over the dual graph (connected), paired one after the other, each pair at
// its true distance; with an odd count, one that can leave the model is left to the outside.
void TJoin::chain_pairs() {
  std::vector<int> order, stack = {0};
  std::vector<char> seen(g_.n, 0);
  seen[0] = 1;
  while (!stack.empty()) {
    const int u = stack.back();
    stack.pop_back();
    if (term_of_[u] >= 0) order.push_back(term_of_[u]);
    for (auto [v, j] : g_.adj[u])
      if (!seen[v]) {
        seen[v] = 1;
        stack.push_back(v);
      }
  }
  if (outside_)
    for (std::size_t i = 0; i < order.size(); ++i)
      if (std::isfinite(out_[order[i]])) {
        order.erase(order.begin() + i);
        break;
      }
  for (std::size_t i = 0; i + 1 < order.size(); i += 2) {
    const int a = order[i], c = order[i + 1];
    search_.run(node_of(a), 0, false, node_of(c));
    add_pair(a, c, search_.dist(node_of(c)));
  }
}

// The matching on the candidates so far; false when they hold no perfect matching.
bool TJoin::match(CandidateMatching &m) const {
  m.node.resize(k_);
  for (int a = 0; a < k_; ++a) m.node[a] = m.graph.addNode();
  if (outside_) m.outside = m.graph.addNode();
  for (const Pair &q : pairs_) m.weight[m.graph.addEdge(m.node[q.a], m.node[q.c])] = -q.cost;
  if (outside_)
    for (int a = 0; a < k_; ++a)
      if (std::isfinite(out_[a])) m.weight[m.graph.addEdge(m.node[a], m.outside)] = -out_[a];
  m.matching = std::make_unique<Matching>(m.graph, m.weight);
  return m.matching->run();
}

double pricing_tolerance(double v) { return 1e-9 * (1. + std::abs(v)); }

// The pairs left out whose path is shorter than their potentials allow; how many were added.
int TJoin::price_paths(const std::vector<double> &p) {
  int added = 0;
  for (int a = 0; a < k_; ++a) {
    if (!(p[a] > 0.)) continue;  // its pairs are found from the other end
    const double radius = 2. * p[a] + pricing_tolerance(p[a]);
    if (radius > searched_[a]) {  // a search a little wider, kept for the next rounds
      searched_[a] = 1.25 * radius;
      search_.run_within(node_of(a), searched_[a]);
      within_[a].clear();
      for (int v : search_.settled_terminals)
        within_[a].push_back({term_of_[v], search_.dist(v)});
    }
    for (auto [c, d] : within_[a])
      if (d < p[a] + p[c] - pricing_tolerance(p[a] + p[c]) &&
          !candidates_.count(undirected_edge_key(a, c)))
        added += add_pair(a, c, d);
  }
  return added;
}

// The pairs left out whose cheapest join is through the outside and that the potentials
// break: out_a + out_c < p_a + p_c, i.e. out_c - p_c < p_a - out_a, a prefix of the sorted.
int TJoin::price_outside(const std::vector<double> &p) {
  int added = 0;
  std::vector<std::pair<double, int>> slack;
  for (int c = 0; c < k_; ++c)
    if (std::isfinite(out_[c])) slack.push_back({out_[c] - p[c], c});
  std::sort(slack.begin(), slack.end());
  for (int a = 0; a < k_; ++a) {
    if (!std::isfinite(out_[a])) continue;
    const double limit = p[a] - out_[a];
    for (auto [s, c] : slack) {
      if (s >= limit - pricing_tolerance(limit)) break;
      if (c != a && !candidates_.count(undirected_edge_key(a, c)))
        added += add_pair(a, c, kLocked);
    }
  }
  return added;
}

// The pairs left out whose dual constraint the matching's potentials break, added to the
// candidates; how many.
int TJoin::price(const CandidateMatching &m) {
  std::vector<double> p(k_);
  for (int a = 0; a < k_; ++a) p[a] = -m.matching->nodeValue(m.node[a]);
  const int added = price_paths(p);
  return g_.has_boundary ? added + price_outside(p) : added;
}

void TJoin::leave_model(int a, std::vector<uint8_t> &x) {
  search_.run(node_of(a), 0, false, exit_[a]);
  search_.flip_path(exit_[a], x);
  x[g_.boundary_curve[exit_[a]]] ^= 1;
}

// Toggles x along the matching's paths and ways out.
void TJoin::flip(const CandidateMatching &m, std::vector<uint8_t> &x) {
  std::vector<int> index(m.graph.maxNodeId() + 1, -1);
  for (int a = 0; a < k_; ++a) index[m.graph.id(m.node[a])] = a;
  for (int a = 0; a < k_; ++a) {
    const lemon::SmartGraph::Node mate = m.matching->mate(m.node[a]);
    const int c = (outside_ && mate == m.outside) ? -1 : index[m.graph.id(mate)];
    if (c >= 0 && c < a) continue;  // each pair once, from its smaller end
    if (c < 0) {
      leave_model(a, x);
      continue;
    }
    // the cost was the smaller of the path and both ways out: take the one it was
    search_.run(node_of(a), 0, false, node_of(c));
    const double path = search_.dist(node_of(c));
    if (out_[a] + out_[c] < path) {
      leave_model(a, x);
      leave_model(c, x);
    } else {
      search_.flip_path(node_of(c), x);
    }
  }
}

// Toggles x (over global curve ids) by a T-join of the component, minimum when it returns
// true in exact. Returns false when no matching could be completed.
bool solve_tjoin(const Reduced &r, const std::vector<int> &surfaces,
                 const std::vector<int> &terminals, int nearest_terminals,
                 const TimeBudget &budget, std::vector<uint8_t> &x, bool &exact) {
  TJoin t(r, surfaces, terminals);
  const int k = t.terminals();
  int nearest = std::min(std::max(1, k - 1), std::max(1, nearest_terminals));
  t.nearest_pairs(nearest, {});
  bool chained = false;
  exact = false;
  for (int round = 0;; ++round) {
    CandidateMatching m;
    if (!t.match(m)) {
      // too few candidates: first the chain, which completes a matching whenever one
      // exists, then (should that fail) wider searches for every terminal
      if (!chained) {
        chained = true;
        t.chain_pairs();
        continue;
      }
      if (nearest >= k - 1) return false;
      nearest = std::min(k - 1, 2 * nearest);
      t.nearest_pairs(nearest, {});
      continue;
    }
    const int added = t.price(m);
    if (added == 0 || round + 1 >= kMaxPricingRounds || budget.spent()) {
      exact = added == 0;
      t.flip(m, x);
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
