// src/core/pattern_mesh.cpp: refinement of a layout into a quad mesh, and its harmonic
// placement.
// SPDX-License-Identifier: GPL-2.0-or-later
#include "quadflow/pattern_mesh.h"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>
#include <utility>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

namespace quadflow {

PatternMesh pattern_mesh(const Pattern &p, const std::vector<int> &s)
{
  if((int)s.size() != p.chord_count) throw std::invalid_argument("pattern_mesh: #s != #chords");
  for(int x : s)
    if(x < 1) throw std::invalid_argument("pattern_mesh: a chord subdivision below 1");
  PatternMesh mesh;
  const int V = (int)p.points.size(), B = (int)p.boundary.size();
  mesh.layout_node.assign(V, -1);
  int next = 0;
  auto vertex_node = [&](int v) {
    if(mesh.layout_node[v] < 0) mesh.layout_node[v] = next++;
    return mesh.layout_node[v];
  };
  // each layout edge's nodes, from its smaller vertex id to its larger, ends included
  std::map<std::pair<int, int>, std::vector<int>> edge_nodes;
  std::map<std::pair<int, int>, int> edge_chord;
  for(std::size_t q = 0; q < p.quads.size(); q++)
    for(int k = 0; k < 4; k++) {
      const int a = p.quads[q][k], b = p.quads[q][(k + 1) % 4];
      edge_chord[{std::min(a, b), std::max(a, b)}] = p.quad_edge_chord[q][k];
    }
  auto make_edge = [&](int a, int b) {
    const std::pair<int, int> e(std::min(a, b), std::max(a, b));
    auto it = edge_nodes.find(e);
    if(it != edge_nodes.end()) return;
    const int n = s[edge_chord.at(e)];
    std::vector<int> nodes(n + 1);
    // numbered from a to b, stored from e.first to e.second
    std::vector<int> from_a(n + 1);
    from_a[0] = vertex_node(a);
    for(int k = 1; k < n; k++) from_a[k] = next++;
    from_a[n] = vertex_node(b);
    for(int k = 0; k <= n; k++) nodes[k] = (a == e.first) ? from_a[k] : from_a[n - k];
    edge_nodes.emplace(e, nodes);
  };
  auto node_on = [&](int a, int b, int k) {  // k-th node from a towards b
    const std::vector<int> &nodes = edge_nodes.at({std::min(a, b), std::max(a, b)});
    return a < b ? nodes[k] : nodes[nodes.size() - 1 - k];
  };
  // boundary first, in loop order from side 1; the last edge's end is the first node
  const int start = p.side_start.empty() ? 0 : p.side_start[0];
  for(int k = 0; k < B; k++)
    make_edge(p.boundary[(start + k) % B], p.boundary[(start + k + 1) % B]);
  mesh.boundary_nodes = next;
  for(const auto &q : p.quads)
    for(int k = 0; k < 4; k++) make_edge(q[k], q[(k + 1) % 4]);

  for(std::size_t q = 0; q < p.quads.size(); q++) {
    const auto &v = p.quads[q];
    const int na = s[p.quad_edge_chord[q][0]], nb = s[p.quad_edge_chord[q][1]];
    std::vector<int> grid((na + 1) * (nb + 1));
    auto at = [&](int i, int j) -> int & { return grid[j * (na + 1) + i]; };
    for(int j = 0; j <= nb; j++)
      for(int i = 0; i <= na; i++) {
        if(j == 0) at(i, j) = node_on(v[0], v[1], i);
        else if(j == nb) at(i, j) = node_on(v[3], v[2], i);
        else if(i == 0) at(i, j) = node_on(v[0], v[3], j);
        else if(i == na) at(i, j) = node_on(v[1], v[2], j);
        else at(i, j) = next++;
      }
    for(int j = 0; j < nb; j++)
      for(int i = 0; i < na; i++)
        mesh.quads.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
  }
  mesh.node_count = next;
  return mesh;
}

std::vector<Eigen::Vector2d> harmonic_positions(const PatternMesh &mesh,
                                                const std::vector<Eigen::Vector2d> &boundary)
{
  if((int)boundary.size() != mesh.boundary_nodes)
    throw std::invalid_argument("harmonic_positions: one position per boundary node");
  const int n = mesh.node_count, nb = mesh.boundary_nodes, ni = n - nb;
  std::vector<Eigen::Vector2d> x(n, Eigen::Vector2d::Zero());
  for(int k = 0; k < nb; k++) x[k] = boundary[k];
  if(ni == 0) return x;
  std::set<std::pair<int, int>> edges;
  for(const auto &q : mesh.quads)
    for(int k = 0; k < 4; k++) {
      const int a = q[k], b = q[(k + 1) % 4];
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  std::vector<Eigen::Triplet<double>> t;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(ni, 2);
  std::vector<double> degree(ni, 0.);
  for(const auto &[a, b] : edges)
    for(const auto &[u, v] : {std::make_pair(a, b), std::make_pair(b, a)}) {
      if(u < nb) continue;
      degree[u - nb] += 1.;
      if(v < nb) rhs.row(u - nb) += x[v].transpose();
      else t.emplace_back(u - nb, v - nb, -1.);
    }
  for(int k = 0; k < ni; k++) t.emplace_back(k, k, degree[k]);
  Eigen::SparseMatrix<double> L(ni, ni);
  L.setFromTriplets(t.begin(), t.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(L);
  const Eigen::MatrixXd y = solver.solve(rhs);
  for(int k = 0; k < ni; k++) x[nb + k] = y.row(k).transpose();
  return x;
}

std::vector<Eigen::Vector2d> transfinite_interior(const std::vector<Eigen::Vector2d> &bottom,
                                                  const std::vector<Eigen::Vector2d> &top,
                                                  const std::vector<Eigen::Vector2d> &left,
                                                  const std::vector<Eigen::Vector2d> &right)
{
  const int N = (int)bottom.size() - 1, M = (int)left.size() - 1;
  if(N < 1 || M < 1 || (int)top.size() != N + 1 || (int)right.size() != M + 1)
    throw std::invalid_argument("transfinite_interior: sides of N+1 and M+1 points");
  std::vector<Eigen::Vector2d> x;
  x.reserve(std::max(0, (N - 1) * (M - 1)));
  const Eigen::Vector2d &p00 = bottom[0], &p10 = bottom[N], &p01 = top[0], &p11 = top[N];
  for(int j = 1; j < M; j++)
    for(int i = 1; i < N; i++) {
      const double s = double(i) / N, t = double(j) / M;
      x.push_back((1 - t) * bottom[i] + t * top[i] + (1 - s) * left[j] + s * right[j] -
                  ((1 - s) * (1 - t) * p00 + s * (1 - t) * p10 + (1 - s) * t * p01 +
                   s * t * p11));
    }
  return x;
}

}  // namespace quadflow
