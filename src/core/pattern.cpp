// src/core/pattern.cpp: checks of a quad layout, and its chords.
// SPDX-License-Identifier: GPL-2.0-or-later
#include "quadflow/pattern.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <utility>

namespace quadflow {

namespace {

  using Edge = std::pair<int, int>;  // undirected: first < second
  Edge undirected(int a, int b) { return a < b ? Edge(a, b) : Edge(b, a); }

  int find(std::vector<int> &parent, int x)
  {
    while(parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }

  PatternError fail(const std::string &message, int quad = -1) { return {message, quad}; }

  // The signed area of a quad in the drawing. Its four terms are summed in ascending
  // order, so that the mirror image (x -> -x, the quad's nodes reversed), whose terms are
  // the same, gets exactly the same area.
  double drawn_area(const Pattern &p, const std::array<int, 4> &q)
  {
    std::array<double, 4> t;
    for(int k = 0; k < 4; k++) {
      const Eigen::Vector2d &u = p.points[q[k]], &v = p.points[q[(k + 1) % 4]];
      t[k] = u.x() * v.y() - u.y() * v.x();
    }
    std::sort(t.begin(), t.end());
    return (((t[0] + t[1]) + t[2]) + t[3]) / 2.;
  }

  // the drawing: distinct points, so that a quad's orientation is never a matter of
  // rounding (a quad with two points at one place read as counter-clockwise and its
  // mirror image as flat); size: the drawing's diagonal
  PatternError check_drawing(const Pattern &p, double &size)
  {
    const int V = (int)p.points.size();
    Eigen::Vector2d lo = p.points[0], hi = p.points[0];
    for(const auto &x : p.points) {
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
    size = (hi - lo).norm();
    if(!(size > 0.) || !std::isfinite(size)) return fail("the drawing has no extent");
    for(int a = 0; a < V; a++)
      for(int b = 0; b < a; b++)
        if((p.points[a] - p.points[b]).norm() <= 1e-9 * size)
          return fail("points " + std::to_string(b) + " and " + std::to_string(a) +
                      " are at the same place in the drawing");
    return {};
  }

  // vertices and quads: each quad of four distinct vertices in range, counter-clockwise;
  // each point in some quad (quads_at: how many)
  PatternError check_quads(const Pattern &p, double size, std::vector<int> &quads_at)
  {
    const int V = (int)p.points.size(), Q = (int)p.quads.size();
    quads_at.assign(V, 0);
    for(int q = 0; q < Q; q++) {
      const auto &quad = p.quads[q];
      for(int k = 0; k < 4; k++) {
        if(quad[k] < 0 || quad[k] >= V)
          return fail("vertex " + std::to_string(quad[k]) + " out of range 0.." +
                        std::to_string(V - 1),
                      q);
        for(int l = 0; l < k; l++)
          if(quad[l] == quad[k]) return fail("vertex " + std::to_string(quad[k]) + " twice", q);
        quads_at[quad[k]]++;
      }
      if(!(drawn_area(p, quad) > 1e-12 * size * size))
        return fail("not counter-clockwise (or flat) in the drawing", q);
    }
    for(int v = 0; v < V; v++)
      if(!quads_at[v]) return fail("point " + std::to_string(v) + " is in no quad");
    return {};
  }

  // edges: how many times each is used in each direction ([0]: as first->second, [1]:
  // reverse); open: the directed edges used once, the boundary
  using EdgeUses = std::map<Edge, std::array<int, 2>>;
  PatternError edge_uses(const Pattern &p, EdgeUses &uses,
                         std::set<std::pair<int, int>> &open)
  {
    for(const auto &quad : p.quads)
      for(int k = 0; k < 4; k++) {
        const int a = quad[k], b = quad[(k + 1) % 4];
        uses[undirected(a, b)][a < b ? 0 : 1]++;
      }
    for(const auto &[e, n] : uses) {
      if(n[0] > 1 || n[1] > 1)
        return fail("edge " + std::to_string(e.first) + "-" + std::to_string(e.second) +
                    " is used twice in the same direction (quads of both orientations)");
      if(n[0] + n[1] == 1) open.insert(n[0] ? std::make_pair(e.first, e.second)
                                            : std::make_pair(e.second, e.first));
    }
    return {};
  }

  // the boundary loop: exactly the open edges, in their direction, and a disk
  PatternError check_boundary(const Pattern &p, const EdgeUses &uses,
                              const std::set<std::pair<int, int>> &open,
                              std::vector<char> &on_boundary)
  {
    const int V = (int)p.points.size(), B = (int)p.boundary.size(), Q = (int)p.quads.size();
    on_boundary.assign(V, 0);
    for(int k = 0; k < B; k++) {
      const int a = p.boundary[k], b = p.boundary[(k + 1) % B];
      if(a < 0 || a >= V) return fail("boundary vertex " + std::to_string(a) + " out of range");
      if(on_boundary[a]) return fail("boundary vertex " + std::to_string(a) + " twice");
      on_boundary[a] = 1;
      if(!open.count({a, b}))
        return fail("boundary edge " + std::to_string(a) + "-" + std::to_string(b) +
                    (open.count({b, a}) ? " runs clockwise: the loop must be counter-clockwise"
                                        : " is not an edge of exactly one quad"));
    }
    if((int)open.size() != B)
      return fail("the quads have " + std::to_string(open.size()) +
                  " boundary edges, the loop lists " + std::to_string(B) +
                  " (a hole, or a second loop)");
    const int E = (int)uses.size();
    if(V - E + Q != 1) return fail("not a disk: V - E + F = " + std::to_string(V - E + Q));
    return {};
  }

  // corners: ascending positions in the loop, each in one quad; the other boundary
  // vertices in 2 quads, or 3 (boundary_irregular)
  PatternError check_corners(Pattern &p, const std::vector<int> &quads_at)
  {
    const int V = (int)p.points.size(), B = (int)p.boundary.size();
    for(std::size_t i = 0; i < p.corners.size(); i++) {
      const int c = p.corners[i];
      if(c < 0 || c >= B) return fail("corner position " + std::to_string(c) + " not in the loop");
      if(i && c <= p.corners[i - 1]) return fail("corner positions must ascend");
    }
    std::vector<char> is_corner(V, 0);
    for(int c : p.corners) is_corner[p.boundary[c]] = 1;
    p.boundary_irregular.clear();
    for(int k = 0; k < B; k++) {
      const int v = p.boundary[k];
      const bool ok = is_corner[v] ? quads_at[v] == 1 : (quads_at[v] == 2 || quads_at[v] == 3);
      if(!ok)
        return fail("boundary vertex " + std::to_string(v) + " is in " +
                    std::to_string(quads_at[v]) + " quads; a " +
                    (is_corner[v] ? "corner needs 1" : "vertex between corners needs 2 (or 3)"));
      if(!is_corner[v] && quads_at[v] == 3) p.boundary_irregular.push_back(v);
    }
    return {};
  }

  // The chord of each edge: opposite edges of a quad belong to the same chord; chords
  // numbered along the boundary from the first corner, then in the quads' order
  class ChordOfEdge {
  public:
    ChordOfEdge(const Pattern &p, const EdgeUses &uses)
    {
      for(const auto &[e, n] : uses) edge_id_.emplace(e, (int)edge_id_.size());
      const int E = (int)uses.size(), B = (int)p.boundary.size();
      parent_.resize(E);
      std::iota(parent_.begin(), parent_.end(), 0);
      for(const auto &quad : p.quads)
        for(int k = 0; k < 2; k++)
          parent_[find(parent_, id_of(quad, k))] = find(parent_, id_of(quad, k + 2));
      chord_of_root_.assign(E, -1);
      const int start = p.corners.empty() ? 0 : p.corners[0];
      for(int k = 0; k < B; k++)
        number(edge_id_.at(undirected(p.boundary[(start + k) % B],
                                      p.boundary[(start + k + 1) % B])));
      for(const auto &quad : p.quads)
        for(int k = 0; k < 4; k++) number(id_of(quad, k));
    }

    int count() const { return count_; }
    int of(int a, int b) { return chord_of_root_[find(parent_, edge_id_.at(undirected(a, b)))]; }
    int of(const Edge &e) { return of(e.first, e.second); }

  private:
    int id_of(const std::array<int, 4> &quad, int k) const
    {
      return edge_id_.at(undirected(quad[k], quad[(k + 1) % 4]));
    }
    void number(int edge)
    {
      const int root = find(parent_, edge);
      if(chord_of_root_[root] < 0) chord_of_root_[root] = count_++;
    }

    std::map<Edge, int> edge_id_;
    std::vector<int> parent_, chord_of_root_;
    int count_ = 0;
  };

  // sides and w_ij (how many edges of chord j side i has), and the boundary's length
  double side_chords(Pattern &p, ChordOfEdge &chord)
  {
    const int m = p.side_count(), B = (int)p.boundary.size();
    p.side_start.assign(m, 0);
    for(int i = 0; i < (int)p.corners.size(); i++) p.side_start[i] = p.corners[i];
    p.w.assign(m, std::vector<int>(chord.count(), 0));
    double boundary_length = 0.;
    for(int i = 0; i < m; i++) {
      const int from = p.side_start[i];
      const int to = (m == 1) ? from + B : (i + 1 < m ? p.side_start[i + 1] : p.side_start[0] + B);
      for(int k = from; k < to; k++) {
        const int a = p.boundary[k % B], b = p.boundary[(k + 1) % B];
        p.w[i][chord.of(a, b)]++;
        boundary_length += (p.points[a] - p.points[b]).norm();
      }
    }
    return boundary_length;
  }

  // chord widths, relative to the mean boundary edge
  PatternError chord_widths(Pattern &p, const EdgeUses &uses, ChordOfEdge &chord,
                            double boundary_length)
  {
    const int c = chord.count();
    std::vector<double> length(c, 0.);
    std::vector<int> count(c, 0);
    for(const auto &[e, n] : uses) {
      const int j = chord.of(e);
      length[j] += (p.points[e.first] - p.points[e.second]).norm();
      count[j]++;
    }
    const double mean_boundary = boundary_length / (int)p.boundary.size();
    if(!(mean_boundary > 0.)) return fail("the drawing has boundary edges of zero length");
    p.chord_width.assign(c, 0.);
    for(int j = 0; j < c; j++) p.chord_width[j] = length[j] / count[j] / mean_boundary;
    return {};
  }

}  // namespace

PatternError complete_pattern(Pattern &p)
{
  const int V = (int)p.points.size(), B = (int)p.boundary.size(), Q = (int)p.quads.size();
  if(V == 0) return fail("no points");
  if(Q == 0) return fail("no quads");
  if(B < 3) return fail("the boundary loop needs at least 3 vertices");
  double size = 0.;
  std::vector<int> quads_at;
  EdgeUses uses;
  std::set<std::pair<int, int>> open;
  std::vector<char> on_boundary;
  if(PatternError e = check_drawing(p, size); !e.message.empty()) return e;
  if(PatternError e = check_quads(p, size, quads_at); !e.message.empty()) return e;
  if(PatternError e = edge_uses(p, uses, open); !e.message.empty()) return e;
  if(PatternError e = check_boundary(p, uses, open, on_boundary); !e.message.empty()) return e;
  if(PatternError e = check_corners(p, quads_at); !e.message.empty()) return e;

  ChordOfEdge chord(p, uses);
  p.chord_count = chord.count();
  p.quad_edge_chord.assign(Q, {0, 0, 0, 0});
  for(int q = 0; q < Q; q++)
    for(int k = 0; k < 4; k++)
      p.quad_edge_chord[q][k] = chord.of(p.quads[q][k], p.quads[q][(k + 1) % 4]);
  const double boundary_length = side_chords(p, chord);
  if(PatternError e = chord_widths(p, uses, chord, boundary_length); !e.message.empty())
    return e;

  // irregular interior vertices: valence = number of quads at an interior vertex
  p.irregular = 0;
  for(int v = 0; v < V; v++)
    if(!on_boundary[v] && quads_at[v] != 4) p.irregular++;
  return {};
}

Pattern mirrored(const Pattern &p, PatternError *error)
{
  Pattern r;
  r.name = p.name + "~";
  r.source = p.source + " (mirrored)";
  r.points = p.points;
  for(auto &x : r.points) x.x() = -x.x();
  // the reversed loop, starting at the same vertex: position k becomes (B - k) % B
  const int B = (int)p.boundary.size();
  r.boundary.resize(B);
  for(int k = 0; k < B; k++) r.boundary[(B - k) % B] = p.boundary[k];
  for(int c : p.corners) r.corners.push_back((B - c) % B);
  std::sort(r.corners.begin(), r.corners.end());
  for(const auto &q : p.quads) r.quads.push_back({q[3], q[2], q[1], q[0]});
  const PatternError e = complete_pattern(r);
  if(error) *error = e;
  return r;
}

}  // namespace quadflow
