// src/core/mesh_orientation.cpp: consistent orientation of a mixed mesh, and its pillows.
// SPDX-License-Identifier: GPL-2.0-or-later
#include "quadflow/mesh_orientation.h"

#include <algorithm>
#include <map>
#include <unordered_map>
#include <utility>

#include "quadflow/element_quality.h"

namespace quadflow {

using Element = std::array<int, 4>;

int orient_consistently(std::vector<Element> &elements, std::string &error)
{
  std::unordered_map<std::uint64_t, std::vector<std::pair<int, int>>> sides;  // edge ->
  for(std::size_t i = 0; i < elements.size(); i++) {  // (element, +1 if a -> b, -1 if b -> a)
    const Element &e = elements[i];
    const int n = corner_count(e);
    for(int k = 0; k < n; k++) {
      const int a = e[k], b = e[(k + 1) % n];
      sides[undirected_edge_key(a, b)].push_back({(int)i, a < b ? 1 : -1});
    }
  }
  bool consistent = true;
  for(const auto &[edge, list] : sides) {
    if(list.size() > 2) {
      error = "edge " + std::to_string(edge >> 32) + "-" +
              std::to_string((std::uint32_t)edge) + " has " + std::to_string(list.size()) +
              " elements (non-manifold)";
      return 0;
    }
    consistent &= list.size() < 2 || list[0].second != list[1].second;
  }
  if(consistent) return 0;  // the usual case: nothing to search
  std::vector<int> flip(elements.size(), -1);  // -1: not reached yet
  std::vector<int> reversed;
  for(std::size_t seed = 0; seed < elements.size(); seed++) {
    if(flip[seed] >= 0) continue;
    std::vector<int> component{(int)seed};
    flip[seed] = 0;
    for(std::size_t q = 0; q < component.size(); q++) {
      const int at = component[q];
      const Element &e = elements[at];
      const int n = corner_count(e);
      for(int k = 0; k < n; k++) {
        const int a = e[k], b = e[(k + 1) % n];
        for(auto [other, dir] : sides[undirected_edge_key(a, b)]) {
          if(other == at) continue;
          const int mine = (a < b ? 1 : -1) * (flip[at] ? -1 : 1);
          // the neighbour must run the edge the other way once its flip is applied
          const int want = (dir == -mine) ? 0 : 1;
          if(flip[other] < 0) {
            flip[other] = want;
            component.push_back(other);
          }
          else if(flip[other] != want) {
            error = "the elements around edge " + std::to_string(a) + "-" +
                    std::to_string(b) + " cannot be oriented consistently";
            return 0;
          }
        }
      }
    }
    int flipped = 0;
    for(int id : component) flipped += flip[id];
    const bool invert = 2 * flipped > (int)component.size();
    for(int id : component)
      if(flip[id] != (int)invert) reversed.push_back(id);
  }
  for(int id : reversed) {
    Element &e = elements[id];
    if(corner_count(e) == 3)
      std::swap(e[1], e[2]);
    else
      std::swap(e[1], e[3]);
  }
  return (int)reversed.size();
}

int remove_pillows(MixedMesh &mesh, std::vector<Element> &original)
{
  std::map<std::array<int, 3>, std::vector<int>> triangles;
  std::vector<int> uses(mesh.points.size(), 0);
  for(std::size_t i = 0; i < mesh.elements.size(); i++) {
    const Element &e = mesh.elements[i];
    for(int k = 0; k < corner_count(e); k++) uses[e[k]]++;
    if(corner_count(e) != 3) continue;
    std::array<int, 3> nodes{e[0], e[1], e[2]};
    std::sort(nodes.begin(), nodes.end());
    triangles[nodes].push_back((int)i);
  }
  std::vector<char> removed(mesh.elements.size(), 0);
  std::vector<std::pair<int, Element>> replaced;
  std::vector<Element> added;
  int pillows = 0;
  for(const auto &[nodes, list] : triangles) {
    if(list.size() != 2) continue;
    int apex = -1, loose = 0;
    for(int v : nodes)
      if(uses[v] == 2) {
        apex = v;
        loose++;
      }
    if(loose != 1) continue;
    int b = -1, c = -1;
    for(int v : nodes)
      if(v != apex) (b < 0 ? b : c) = v;
    // the two quads on b-c, besides the pillow
    std::vector<int> sides;
    for(std::size_t i = 0; i < mesh.elements.size(); i++) {
      const Element &e = mesh.elements[i];
      if(removed[i] || (int)i == list[0] || (int)i == list[1]) continue;
      if(std::any_of(replaced.begin(), replaced.end(),
                     [&](const std::pair<int, Element> &r) { return r.first == (int)i; }))
        continue;
      const int n = corner_count(e);
      for(int k = 0; k < n; k++)
        if((e[k] == b && e[(k + 1) % n] == c) || (e[k] == c && e[(k + 1) % n] == b))
          sides.push_back((int)i);
    }
    if(sides.size() != 2) continue;
    double best = 0.;
    int chosen = -1;
    Element q1{}, q2{};
    for(int quad : sides) {
      const Element &e = mesh.elements[quad];
      if(corner_count(e) != 4) continue;
      int k = 0;
      while(!((e[k] == b || e[k] == c) && (e[(k + 1) % 4] == b || e[(k + 1) % 4] == c))) k++;
      const int u = e[k], v = e[(k + 1) % 4], x = e[(k + 2) % 4], y = e[(k + 3) % 4];
      const Element first{apex, v, x, y}, second{apex, y, u, v};
      // each new quad against the surface's normal at its nodes but the apex (where a
      // cone has none), on the side the split quad faces; without normals, against its own
      // normal if that faces the split quad's side
      const Eigen::Vector3d n = polygon_normal(mesh.points, {u, v, x, y});
      const bool normals = mesh.normals.size() == mesh.points.size();
      double facing = 1.;
      if(normals) {
        const Eigen::Vector3d m =
          mesh.normals[u] + mesh.normals[v] + mesh.normals[x] + mesh.normals[y];
        facing = m.dot(n) < 0. ? -1. : 1.;
      }
      double q = 1.;
      for(const Element &f : {first, second}) {
        Eigen::Vector3d nf = polygon_normal(mesh.points, {f[0], f[1], f[2], f[3]});
        if(normals) {
          nf = facing * (mesh.normals[f[1]] + mesh.normals[f[2]] + mesh.normals[f[3]]);
          nf.normalize();
        }
        else if(nf.dot(n) <= 0.)
          nf = n;
        q = std::min(q, scaled_jacobian(mesh.points, f, nf));
      }
      if(q > best) {
        best = q;
        chosen = quad;
        q1 = first;
        q2 = second;
      }
    }
    if(chosen < 0) continue;
    removed[list[0]] = removed[list[1]] = 1;
    replaced.push_back({chosen, q1});
    added.push_back(q2);
    uses[apex] += 2;  // used by the new quads only: another pillow cannot claim it
    pillows++;
  }
  if(!pillows) return 0;
  original = mesh.elements;
  for(const auto &[i, e] : replaced) mesh.elements[i] = e;
  std::vector<Element> kept;
  for(std::size_t i = 0; i < mesh.elements.size(); i++)
    if(!removed[i]) kept.push_back(mesh.elements[i]);
  kept.insert(kept.end(), added.begin(), added.end());
  mesh.elements.swap(kept);
  return pillows;
}

}  // namespace quadflow
