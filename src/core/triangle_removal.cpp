// src/core/triangle_removal.cpp: see include/quadflow/triangle_removal.h
// SPDX-License-Identifier: GPL-2.0-or-later
#include "quadflow/triangle_removal.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <map>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include <Eigen/Geometry>

#include "quadflow/edge_map.h"
#include "quadflow/element_quality.h"
#include "quadflow/mesh_orientation.h"
#include "quadflow/time_budget.h"

namespace quadflow {

namespace {

  using Element = std::array<int, 4>;

  // the sine of a corner on three locked nodes at or below which a walk may not create it
  const double kFrozenCorner = 0.1;
  // paths tried per triangle before it is left alone
  const int kMaxAttempts = 64;


  // The polygon of two elements that share the edge u -> v of the first, in the first's
  // orientation: the first from v round to u, then the second's nodes strictly between u
  // and v.
  std::vector<int> merge(const Element &first, const Element &second, int u, int v)
  {
    const int n1 = corner_count(first), n2 = corner_count(second);
    std::vector<int> polygon;
    int start = 0;
    while(first[start] != v) start++;
    for(int k = 0; k < n1; k++) polygon.push_back(first[(start + k) % n1]);
    start = 0;
    while(second[start] != u) start++;
    for(int k = 1; k < n2 - 1; k++) polygon.push_back(second[(start + k) % n2]);
    return polygon;
  }

  class Remover {
  public:
    Remover(MixedMesh &mesh, double repair_sine)
      : mesh_(mesh), repair_sine_(repair_sine), elements_(mesh.elements)
    {
      for(std::size_t i = 0; i < elements_.size(); i++) edges_.add(elements_[i], (int)i);
      // the boundary's edges, which nothing here changes
      for(const Element &e : elements_) {
        const int n = corner_count(e);
        for(int k = 0; k < n; k++)
          if(edges_.across(e[k], e[(k + 1) % n]) < 0)
            boundary_.insert(undirected_edge_key(e[k], e[(k + 1) % n]));
      }
      // the surface's normals, turned to the side the elements face
      if(mesh_.normals.size() == mesh_.points.size()) {
        normals_ = mesh_.normals;
        double side = 0.;
        for(const Element &e : elements_) {
          std::vector<int> ring(e.begin(), e.begin() + corner_count(e));
          Eigen::Vector3d n = Eigen::Vector3d::Zero();
          for(int v : ring) n += normals_[v];
          side += polygon_normal(mesh_.points, ring).dot(n);
        }
        if(side < 0.)
          for(auto &n : normals_) n = -n;
      }
    }

    // the normal an element or polygon is measured against: the mean of the surface's
    // normals at its nodes when known (what the smoother and Gmsh's SICN see: a warped quad
    // can look fine against its own plane), else the polygon's own
    Eigen::Vector3d normal_of(const std::vector<int> &polygon) const
    {
      if(normals_.empty()) return polygon_normal(mesh_.points, polygon);
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      for(int v : polygon) n += normals_[v];
      const double len = n.norm();
      return len > 0. ? Eigen::Vector3d(n / len) : polygon_normal(mesh_.points, polygon);
    }

    // checks manifoldness and orientation: every directed edge once
    std::string check() const
    {
      std::unordered_set<std::uint64_t> seen;
      for(std::size_t i = 0; i < elements_.size(); i++) {
        const Element &e = elements_[i];
        const int n = corner_count(e);
        for(int k = 0; k < n; k++) {
          const int a = e[k], b = e[(k + 1) % n];
          if(a < 0 || b < 0 || a >= (int)mesh_.points.size() || a == b)
            return "element " + std::to_string(i) + " has an invalid node";
          if(!seen.insert(edge_key(a, b)).second)
            return "edge " + std::to_string(a) + "-" + std::to_string(b) +
                   " is used twice in the same direction (non-manifold or "
                   "inconsistently oriented)";
        }
      }
      return "";
    }

    // Interior nodes in exactly two quads, which share the node's two edges: no position
    // makes both quads valid (their angles at the node add up to a full turn). The node goes
    // and the two quads become one; when that quad would have a corner on three locked nodes
    // at most kFrozenCorner (two boundary edges in a row), it becomes five quads instead
    // (five_quads), with new free nodes.
    std::vector<int> collapse_valence_two()
    {
      std::vector<int> gone;
      while(collapse_valence_two_pass(gone)) {
      }
      return gone;
    }

    // One pass of collapse_valence_two; returns true when it stopped early after splitting
    // into five quads (the node lists it keeps are stale then), to be run again.
    bool collapse_valence_two_pass(std::vector<int> &gone)
    {
      std::vector<std::vector<int>> around(mesh_.points.size());
      for(std::size_t id = 0; id < elements_.size(); id++)
        if(!removed(id))
          for(int k = 0; k < corner_count(elements_[id]); k++)
            around[elements_[id][k]].push_back((int)id);
      const bool has_locks = mesh_.locked.size() == mesh_.points.size();
      for(std::size_t v = 0; v < around.size(); v++) {
        if((has_locks && mesh_.locked[v]) || around[v].size() != 2) continue;
        const int q1 = around[v][0], q2 = around[v][1];
        if(removed(q1) || removed(q2) || corner_count(elements_[q1]) != 4 ||
           corner_count(elements_[q2]) != 4)
          continue;
        // q1 = (v, a, x, b) and q2 must be (v, b, y, a)
        const Element &e1 = elements_[q1];
        int k = 0;
        while(e1[k] != (int)v) k++;
        const int a = e1[(k + 1) % 4], x = e1[(k + 2) % 4], b = e1[(k + 3) % 4];
        const Element &e2 = elements_[q2];
        int j = 0;
        while(e2[j] != (int)v) j++;
        if(e2[(j + 1) % 4] != b || e2[(j + 3) % 4] != a) continue;
        const int y = e2[(j + 2) % 4];
        if(x == y || edges_.has_edge(x, y)) continue;
        const Element merged = {a, x, b, y};
        gone.push_back((int)v);
        if(frozen_bad(merged, normal_of({a, x, b, y}))) {
          five_quads({a, x, b, y}, q1, q2);
          return true;
        }
        edges_.remove(elements_[q1]);
        edges_.remove(elements_[q2]);
        elements_[q1] = merged;
        elements_[q2] = {-1, -1, -1, -1};
        edges_.add(merged, q1);
        around[v].clear();
        for(int n : {a, x, b, y}) {
          auto &list = around[n];
          list.erase(std::remove(list.begin(), list.end(), q2), list.end());
          if(std::find(list.begin(), list.end(), q1) == list.end()) list.push_back(q1);
        }
      }
      return false;
    }

    int repair_only(std::vector<int> &gone, int &added)
    {
      const std::size_t points = mesh_.points.size();
      const int n = repair_frozen_corners();
      gone = collapse_valence_two();
      added = (int)(mesh_.points.size() - points);
      compact();
      return n;
    }

    TriangleRemovalReport run(double time_budget)
    {
      const TimeBudget budget(time_budget);
      auto out_of_time = [&] { return budget.spent(); };
      TriangleRemovalReport report;
      for(const Element &e : elements_) report.triangles_before += corner_count(e) == 3;
      report.corners_repaired = repair_frozen_corners();
      // Each walk is planned in full before anything changes: a path whose pentagon cannot
      // be split (both diagonals exist already, or a split leaves a flat corner on three
      // locked nodes) excludes the quad where it stopped, a final merge that would leave
      // such a corner excludes that partner, and the search starts again.
      for(std::size_t t = 0; t < elements_.size(); t++) {
        if(removed(t) || corner_count(elements_[t]) != 3) continue;
        if(out_of_time()) {
          report.out_of_time = true;
          break;
        }
        Avoid avoid;
        for(int attempt = 0; attempt < kMaxAttempts; attempt++) {
          const std::vector<int> path = shortest_path((int)t, avoid);
          if(path.empty()) break;
          std::vector<Element> result;
          const int stop = plan(path, result);
          if(stop < 0) {
            commit(path, result);
            report.merged_pairs++;
            report.moves += (int)path.size() - 2;
            break;
          }
          if(stop + 1 == (int)path.size())
            avoid.merges.insert({path[stop - 1], path[stop]});
          else
            avoid.turns.insert({path[stop - 1], path[stop], path[stop + 1]});
        }
      }
      const std::size_t points = mesh_.points.size();
      if(!report.out_of_time) report.chords = insert_chords(out_of_time);
      report.nodes_removed = collapse_valence_two();
      report.nodes_added = (int)(mesh_.points.size() - points);
      compact();
      report.triangles_left = triangle_count(mesh_);
      report.out_of_time = (report.out_of_time || out_of_time()) && report.triangles_left > 0;
      return report;
    }

  private:
    bool removed(std::size_t i) const { return elements_[i][0] < 0; }

    // A step of a dual path: the element entered and the edge crossed to enter it, directed
    // as in the element left (u -> v there, v -> u in the element entered).
    struct Crossing {
      int element, u, v;
    };

    // The triangles no walk could pair: each is joined to the nearest other triangle by a
    // chord of new nodes, laid along a path of quads (lay_chord), or when the two touch
    // and no such path exists, their quadrilateral is split into five quads. Returns the
    // number of pairs.
    template <class Stop> int insert_chords(const Stop &stop)
    {
      int chords = 0;
      for(std::size_t t = 0; t < elements_.size(); t++) {
        if(removed(t) || corner_count(elements_[t]) != 3) continue;
        if(stop()) break;
        const std::vector<Crossing> path = chord_path((int)t);
        if(!path.empty()) {
          lay_chord((int)t, path);
          chords++;
          continue;
        }
        const Element e = elements_[t];
        for(int k = 0; k < 3; k++) {
          const int other = edges_.across(e[k], e[(k + 1) % 3]);
          if(other < 0 || corner_count(elements_[other]) != 3) continue;
          if(split_in_five((int)t, other, e[k], e[(k + 1) % 3])) {
            chords++;
            break;
          }
        }
      }
      return chords;
    }

    // Breadth-first search from triangle t through quads (each element once) to the
    // nearest other triangle, not one next to t; the steps after t, that triangle last;
    // empty if there is none.
    std::vector<Crossing> chord_path(int t) const
    {
      std::unordered_map<int, Crossing> parent;  // element -> (element left, edge)
      std::deque<int> queue{t};
      parent[t] = {-1, -1, -1};
      while(!queue.empty()) {
        const int at = queue.front();
        queue.pop_front();
        const Element e = elements_[at];
        const int n = corner_count(e);
        for(int k = 0; k < n; k++) {
          const int u = e[k], v = e[(k + 1) % n];
          const int next = edges_.across(u, v);
          if(next < 0 || parent.count(next)) continue;
          const bool triangle = corner_count(elements_[next]) == 3;
          if(triangle && at == t) continue;
          parent[next] = {at, u, v};
          if(!triangle) {
            queue.push_back(next);
            continue;
          }
          std::vector<Crossing> path;
          for(int x = next; x != t; x = parent[x].element)
            path.push_back({x, parent[x].u, parent[x].v});
          std::reverse(path.begin(), path.end());
          return path;
        }
      }
      return {};
    }

    // A new free node at the weighted mean of nodes. Its parameters, a guess the caller
    // projects from, are those of the free nodes among them, else of the free nodes of
    // context (the elements around), else of all: a locked node on a seam may carry the
    // other period's parameters.
    int add_node(const std::vector<int> &from, const std::vector<double> &weight,
                 const std::vector<int> &context = {})
    {
      const int id = (int)mesh_.points.size();
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      for(std::size_t k = 0; k < from.size(); k++) p += weight[k] * mesh_.points[from[k]];
      const bool locks = mesh_.locked.size() == mesh_.points.size();
      if(mesh_.params.size() == mesh_.points.size()) {
        Eigen::Vector2d uv = Eigen::Vector2d::Zero();
        double sum = 0.;
        auto free = [&](int v) { return !locks || !mesh_.locked[v]; };
        for(std::size_t k = 0; k < from.size(); k++)
          if(free(from[k])) {
            uv += weight[k] * mesh_.params[from[k]];
            sum += weight[k];
          }
        if(sum == 0.)
          for(int v : context)
            if(free(v)) {
              uv += mesh_.params[v];
              sum += 1.;
            }
        if(sum == 0.)
          for(std::size_t k = 0; k < from.size(); k++) {
            uv += weight[k] * mesh_.params[from[k]];
            sum += weight[k];
          }
        mesh_.params.push_back(uv / sum);
      }
      auto mean_normal = [&](const std::vector<Eigen::Vector3d> &normals) {
        Eigen::Vector3d n = Eigen::Vector3d::Zero();
        for(int v : from) n += normals[v];
        const double len = n.norm();
        return len > 0. ? Eigen::Vector3d(n / len) : normals[from[0]];
      };
      if(mesh_.normals.size() == mesh_.points.size())
        mesh_.normals.push_back(mean_normal(mesh_.normals));
      if(!normals_.empty()) normals_.push_back(mean_normal(normals_));
      if(locks) mesh_.locked.push_back(0);
      mesh_.points.push_back(p);
      return id;
    }

    // Lays a chord from triangle t along path: a new node on every edge crossed. Each
    // triangle takes the node of its crossed edge as a fourth corner; a quad crossed
    // straight through becomes two quads, a quad entered and left by two edges of one
    // corner becomes three around a new node at its centre. No edge of the boundary is
    // touched and no existing corner changes its angle, except that a turn shares one.
    void lay_chord(int t, const std::vector<Crossing> &path)
    {
      std::vector<int> mid;
      for(std::size_t s = 0; s < path.size(); s++) {
        // the nodes of the two elements the edge lies between
        std::vector<int> around;
        for(int id : {s == 0 ? t : path[s - 1].element, path[s].element})
          for(int k = 0; k < corner_count(elements_[id]); k++)
            around.push_back(elements_[id][k]);
        mid.push_back(add_node({path[s].u, path[s].v}, {0.5, 0.5}, around));
      }
      std::vector<std::pair<int, std::vector<Element>>> replaced;
      // the triangle t: the new node after u on its edge u -> v
      auto insert_after = [](const Element &e, int a, int m) {
        Element q{};
        int j = 0;
        for(int k = 0; k < 3; k++) {
          q[j++] = e[k];
          if(e[k] == a) q[j++] = m;
        }
        return q;
      };
      replaced.push_back({t, {insert_after(elements_[t], path[0].u, mid[0])}});
      for(std::size_t s = 0; s < path.size(); s++) {
        const int id = path[s].element;
        const Element &e = elements_[id];
        if(s + 1 == path.size()) {  // the other triangle, entered by v -> u
          replaced.push_back({id, {insert_after(e, path[s].v, mid[s])}});
          break;
        }
        // w0 -> w1 is the edge entered by (v -> u here), a its node, b the exit's
        int r = 0;
        while(e[r] != path[s].v) r++;
        const int w0 = e[r], w1 = e[(r + 1) % 4], w2 = e[(r + 2) % 4], w3 = e[(r + 3) % 4];
        const int a = mid[s], b = mid[s + 1];
        const int x = path[s + 1].u;
        if(x == w2) {  // straight through, out by w2 -> w3
          replaced.push_back({id, {{w0, a, b, w3}, {a, w1, w2, b}}});
        }
        else if(x == w1) {  // out by w1 -> w2: a turn round w1
          const int c = add_node({w0, w1, w2, w3}, {0.25, 0.25, 0.25, 0.25});
          replaced.push_back({id, {{a, w1, b, c}, {w0, a, c, w3}, {c, b, w2, w3}}});
        }
        else {  // out by w3 -> w0: a turn round w0
          const int c = add_node({w0, w1, w2, w3}, {0.25, 0.25, 0.25, 0.25});
          replaced.push_back({id, {{w0, a, c, b}, {a, w1, w2, c}, {c, w2, w3, b}}});
        }
      }
      replace(replaced);
    }

    // Two triangles t and o sharing t's edge u -> v whose quadrilateral no walk could use
    // (a corner too flat, or reflex) become five quads (five_quads).
    bool split_in_five(int t, int o, int u, int v)
    {
      const std::vector<int> q = merge(elements_[t], elements_[o], u, v);
      if(q.size() != 4 || std::unordered_set<int>(q.begin(), q.end()).size() != 4)
        return false;
      five_quads(q, t, o);
      return true;
    }

    // The quadrilateral q (oriented like the mesh) as a smaller quad inside it and four quads
    // around, with four new free nodes halfway to its centre: the inner quad first. Each
    // corner of q is then shared by two quads, which the smoother can make valid whatever
    // the corner's angle.
    std::vector<Element> five_quad_split(const std::vector<int> &q)
    {
      int inner[4];
      for(int k = 0; k < 4; k++) {
        std::vector<double> w(4, 0.125);
        w[k] = 0.625;
        inner[k] = add_node(q, w);
      }
      std::vector<Element> parts{{inner[0], inner[1], inner[2], inner[3]}};
      for(int k = 0; k < 4; k++)
        parts.push_back({q[k], q[(k + 1) % 4], inner[(k + 1) % 4], inner[k]});
      return parts;
    }

    // The quadrilateral q that elements id1 and id2 cover, as five quads.
    void five_quads(const std::vector<int> &q, int id1, int id2)
    {
      const std::vector<Element> parts = five_quad_split(q);
      replace({{id1, {parts[0], parts[1]}}, {id2, {parts[2], parts[3], parts[4]}}});
    }

    // Quad id as five quads.
    void five_quads_of(int id)
    {
      const Element e = elements_[id];
      replace({{id, five_quad_split({e.begin(), e.begin() + 4})}});
    }

    // Each listed element is replaced by the first of its new elements; the others are
    // appended.
    void replace(const std::vector<std::pair<int, std::vector<Element>>> &replaced)
    {
      for(const auto &[id, parts] : replaced) edges_.remove(elements_[id]);
      for(const auto &[id, parts] : replaced)
        for(std::size_t k = 0; k < parts.size(); k++) {
          int at = id;
          if(k > 0) {
            at = (int)elements_.size();
            elements_.push_back(parts[k]);
          }
          else
            elements_[id] = parts[k];
          edges_.add(parts[k], at);
        }
    }

    // Moves a walk may not make: entering element `next` from `at` when coming from
    // `from` (a pentagon that cannot be split that way), or merging `at` into `next`.
    struct Avoid {
      std::set<std::array<int, 3>> turns;
      std::set<std::pair<int, int>> merges;
    };

    // Breadth-first search from triangle t across interior edges, through quads only, to
    // the nearest other triangle. Its states are the steps (from, at), so that a quad a
    // walk could not cross one way can still be crossed another way. Returns the elements
    // of the path, t first, that triangle last, each once; empty if there is none.
    std::vector<int> shortest_path(int t, const Avoid &avoid) const
    {
      using Step = std::pair<int, int>;
      std::map<Step, Step> parent;
      std::deque<Step> queue{{-1, t}};
      parent[{-1, t}] = {-1, -1};
      while(!queue.empty()) {
        const Step step = queue.front();
        queue.pop_front();
        const int from = step.first, at = step.second;
        const Element &e = elements_[at];
        const int n = corner_count(e);
        for(int k = 0; k < n; k++) {
          const int next = edges_.across(e[k], e[(k + 1) % n]);
          if(next < 0 || next == from || next == t) continue;
          const Step to{at, next};
          if(parent.count(to) || avoid.turns.count({from, at, next})) continue;
          const bool triangle = corner_count(elements_[next]) == 3;
          if(triangle && avoid.merges.count(to)) continue;
          parent[to] = step;
          if(!triangle) {
            queue.push_back(to);
            continue;
          }
          std::vector<int> path;
          for(Step p = to; p.second >= 0; p = parent[p]) path.push_back(p.second);
          std::reverse(path.begin(), path.end());
          std::set<int> distinct(path.begin(), path.end());
          if(distinct.size() == path.size()) return path;
        }
      }
      return {};
    }

    // the edge u -> v of a whose reverse v -> u is an edge of b
    static bool shared_edge(const Element &a, const Element &b, int &u, int &v)
    {
      const int na = corner_count(a), nb = corner_count(b);
      for(int i = 0; i < na; i++)
        for(int j = 0; j < nb; j++)
          if(a[i] == b[(j + 1) % nb] && a[(i + 1) % na] == b[j]) {
            u = a[i];
            v = a[(i + 1) % na];
            return true;
          }
      return false;
    }

    double shape(const Element &e, const Eigen::Vector3d &normal) const
    {
      return scaled_jacobian(mesh_.points, e, normal);
    }

    // the sine of the corner prev-at-next, signed against the normal
    double corner_sine(int prev, int at, int next, const Eigen::Vector3d &normal) const
    {
      const Eigen::Vector3d a = mesh_.points[next] - mesh_.points[at],
                            b = mesh_.points[prev] - mesh_.points[at];
      const double den = a.norm() * b.norm();
      return den > 0. ? a.cross(b).dot(normal) / den : -1.;
    }

    bool on_boundary(int a, int b) const
    {
      return boundary_.count(undirected_edge_key(a, b)) > 0;
    }

    // the position in e of a corner whose three nodes are locked and whose sine is at most
    // limit: no smoother can ever fix it (three nodes in a row on a straight boundary,
    // typically); -1 if there is none. With keep_sharp, a sharp corner between two edges of
    // the boundary is not one: it is the boundary's own corner (a cusp of the CAD, say),
    // which one element covers best; shared between two, each would get half its angle.
    int frozen_corner(const Element &e, const Eigen::Vector3d &normal, double limit,
                      bool keep_sharp = false) const
    {
      if(mesh_.locked.size() != mesh_.points.size()) return -1;
      const int n = corner_count(e);
      for(int k = 0; k < n; k++) {
        const int prev = e[(k + n - 1) % n], at = e[k], next = e[(k + 1) % n];
        if(!mesh_.locked[prev] || !mesh_.locked[at] || !mesh_.locked[next]) continue;
        const double sine = corner_sine(prev, at, next, normal);
        if(keep_sharp && sine > 0. && (mesh_.points[prev] - mesh_.points[at])
                              .dot(mesh_.points[next] - mesh_.points[at]) > 0. &&
           on_boundary(prev, at) && on_boundary(at, next))
          continue;
        if(sine <= limit) return k;
      }
      return -1;
    }

    bool frozen_bad(const Element &e, const Eigen::Vector3d &normal) const
    {
      return frozen_corner(e, normal, kFrozenCorner) >= 0;
    }

    // Repairs elements with a frozen corner at a node b: merged with a neighbour across an
    // edge away from b, the polygon (4 to 6 nodes) is split again by a new edge from b, so
    // that b's angle is shared by two elements whose other nodes can move.
    int repair_frozen_corners()
    {
      int repaired = 0;
      for(std::size_t id = 0; id < elements_.size(); id++) {
        if(removed(id)) continue;
        const Element e = elements_[id];
        const int n = corner_count(e);
        std::vector<int> ring(e.begin(), e.begin() + n);
        const int k = frozen_corner(e, normal_of(ring), repair_sine_, true);
        if(k < 0) continue;
        const int b = e[k];
        double best = -2.;
        int best_other = -1;
        Element best_split[2];
        // a neighbour sharing two edges (a node of two quads: removed later, not here)
        bool twice = false;
        for(int j = 0; j < n; j++) {
          const int u = e[j], v = e[(j + 1) % n];
          if(u == b || v == b) continue;
          const int other = edges_.across(u, v);
          if(other < 0) continue;
          const std::vector<int> polygon = merge(e, elements_[other], u, v);
          const int m = (int)polygon.size();
          std::unordered_set<int> distinct(polygon.begin(), polygon.end());
          if((int)distinct.size() != m) twice = true;
          if(m > 6 || (int)distinct.size() != m) continue;
          const Eigen::Vector3d normal = normal_of(polygon);
          int i = 0;
          while(polygon[i] != b) i++;
          for(int step = 2; step <= m - 2; step++) {
            const int size_a = step + 1, size_b = m - step + 1;
            if(size_a > 4 || size_b > 4) continue;
            // no more triangles than before
            if((size_a == 3) + (size_b == 3) > (n == 3) + (corner_count(elements_[other]) == 3))
              continue;
            const int c = polygon[(i + step) % m];
            if(edges_.has_edge(b, c)) continue;
            Element parts[2] = {{-1, -1, -1, -1}, {-1, -1, -1, -1}};
            for(int t = 0; t < size_a; t++) parts[0][t] = polygon[(i + t) % m];
            for(int t = 0; t < size_b; t++) parts[1][t] = polygon[(i + step + t) % m];
            if(frozen_corner(parts[0], normal, repair_sine_) >= 0 ||
               frozen_corner(parts[1], normal, repair_sine_) >= 0)
              continue;
            const double q = std::min(shape(parts[0], normal), shape(parts[1], normal));
            if(q > best) {
              best = q;
              best_other = other;
              best_split[0] = parts[0];
              best_split[1] = parts[1];
            }
          }
        }
        if(best_other < 0) {
          // every neighbour has a frozen corner of its own (a quad on three nodes of a
          // smooth boundary whose neighbours run along it too): five quads, the corner
          // shared by two of them
          if(n == 4 && !twice) {
            five_quads_of((int)id);
            repaired++;
          }
          continue;
        }
        edges_.remove(elements_[id]);
        edges_.remove(elements_[best_other]);
        elements_[id] = best_split[0];
        elements_[best_other] = best_split[1];
        edges_.add(elements_[id], (int)id);
        edges_.add(elements_[best_other], best_other);
        repaired++;
      }
      return repaired;
    }

    // Plans the walk of triangle path[0] along the path and its merge with the last
    // element, without changing the mesh: result gets the new elements, one per path
    // element (the last one removed). Returns -1 on success, else the index in path of the
    // element that stopped the walk.
    int plan(const std::vector<int> &path, std::vector<Element> &result) const
    {
      result.clear();
      for(int id : path) result.push_back(elements_[id]);
      // edges the plan has added: a diagonal must be new to the mesh and to the plan
      std::unordered_set<std::uint64_t> added;
      auto exists = [&](int a, int b) {
        return edges_.has_edge(a, b) || added.count(edge_key(a, b)) || added.count(edge_key(b, a));
      };
      std::size_t moving = 0;  // index in path of the element holding the triangle
      for(std::size_t s = 1; s + 1 < path.size(); s++) {
        int u, v, x, y;
        if(!shared_edge(result[moving], result[s], u, v) ||
           !shared_edge(result[s], result[s + 1], x, y))
          return (int)s;
        const std::vector<int> polygon = merge(result[moving], result[s], u, v);
        std::unordered_set<int> distinct(polygon.begin(), polygon.end());
        if(polygon.size() != 5 || distinct.size() != 5) return (int)s;
        int i = 0;
        while(polygon[i] != x) i++;
        if(polygon[(i + 1) % 5] != y) return (int)s;
        auto at = [&](int k) { return polygon[((i + k) % 5 + 5) % 5]; };
        // the triangle keeps the exit edge x -> y, with the node before x or after y
        const Element splits[2][2] = {
          {{at(-1), at(0), at(1), -1}, {at(1), at(2), at(3), at(-1)}},
          {{at(0), at(1), at(2), -1}, {at(2), at(3), at(4), at(0)}}};
        const int diagonal[2][2] = {{at(-1), at(1)}, {at(0), at(2)}};
        const Eigen::Vector3d normal = normal_of(polygon);
        int best = -1;
        double best_shape = -2.;
        for(int c = 0; c < 2; c++) {
          // the diagonal must be a new edge, or the mesh would stop being manifold
          if(exists(diagonal[c][0], diagonal[c][1])) continue;
          if(frozen_bad(splits[c][0], normal) || frozen_bad(splits[c][1], normal)) continue;
          const double q =
            std::min(shape(splits[c][0], normal), shape(splits[c][1], normal));
          if(q > best_shape) {
            best_shape = q;
            best = c;
          }
        }
        if(best < 0) return (int)s;
        added.insert(edge_key(diagonal[best][0], diagonal[best][1]));
        result[s] = splits[best][0];
        result[moving] = splits[best][1];
        moving = s;
      }
      const std::size_t last = path.size() - 1;
      int u, v;
      if(!shared_edge(result[moving], result[last], u, v)) return (int)last;
      const std::vector<int> polygon = merge(result[moving], result[last], u, v);
      std::unordered_set<int> distinct(polygon.begin(), polygon.end());
      if(polygon.size() != 4 || distinct.size() != 4) return (int)last;
      const Element quad = {polygon[0], polygon[1], polygon[2], polygon[3]};
      if(frozen_bad(quad, normal_of(polygon))) return (int)last;
      result[moving] = quad;
      result[last] = {-1, -1, -1, -1};
      return -1;
    }

    void commit(const std::vector<int> &path, const std::vector<Element> &result)
    {
      for(int id : path) edges_.remove(elements_[id]);
      for(std::size_t s = 0; s < path.size(); s++) {
        elements_[path[s]] = result[s];
        if(result[s][0] >= 0) edges_.add(result[s], path[s]);
      }
    }

    void compact()
    {
      std::vector<Element> kept;
      kept.reserve(elements_.size());
      for(std::size_t i = 0; i < elements_.size(); i++)
        if(!removed(i)) kept.push_back(elements_[i]);
      mesh_.elements = kept;
    }

    MixedMesh &mesh_;
    const double repair_sine_;  // corners repaired at or below this sine
    std::vector<Element> elements_;
    EdgeMap edges_;
    std::unordered_set<std::uint64_t> boundary_;  // undirected edges used by one element
    std::vector<Eigen::Vector3d> normals_;  // empty when the mesh has none
  };

}  // namespace

// Orients the mesh consistently when it is not (a manifold listed partly backwards);
// returns the elements reversed, or -1 with error set (the elements then unchanged).
static int orient(MixedMesh &mesh, std::string &error)
{
  const int reversed = orient_consistently(mesh.elements, error);
  return error.empty() ? reversed : -1;
}

double corner_sine_after_split(double coarse_sine, double splits)
{
  return std::sin(std::asin(coarse_sine) / splits);
}

TriangleRemovalReport remove_triangles(MixedMesh &mesh, const TriangleRemovalOptions &options)
{
  TriangleRemovalReport report;
  std::string error;
  std::vector<Element> original;
  const int pillows = remove_pillows(mesh, original);
  const int reversed = orient(mesh, error);
  Remover remover(mesh, options.repair_sine);
  report.error = error.empty() ? remover.check() : error;
  if(!report.error.empty()) {
    if(pillows) mesh.elements.swap(original);  // unchanged, as promised
    report.triangles_before = report.triangles_left = triangle_count(mesh);
    return report;
  }
  report = remover.run(options.time_budget);
  report.reoriented = reversed;
  report.pillows = pillows;
  report.triangles_before += 2 * pillows;
  return report;
}

TriangleRemovalReport repair_frozen_corners(MixedMesh &mesh, double repair_sine)
{
  TriangleRemovalReport report;
  report.triangles_before = triangle_count(mesh);
  std::vector<Element> original;
  report.pillows = remove_pillows(mesh, original);
  report.triangles_left = triangle_count(mesh);
  std::string error;
  report.reoriented = std::max(0, orient(mesh, error));
  Remover remover(mesh, repair_sine);
  report.error = error.empty() ? remover.check() : error;
  if(!report.error.empty()) {
    if(report.pillows) mesh.elements.swap(original);  // unchanged, as promised
    report.pillows = 0;
    report.triangles_left = report.triangles_before;
    return report;
  }
  report.corners_repaired = remover.repair_only(report.nodes_removed, report.nodes_added);
  return report;
}

}  // namespace quadflow
