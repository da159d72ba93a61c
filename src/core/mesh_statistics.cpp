// src/core/mesh_statistics.cpp
// SPDX-License-Identifier: GPL-2.0-or-later
#include "quadflow/mesh_statistics.h"

#include <algorithm>
#include <sstream>

namespace quadflow {

double MeshSummary::quad_fraction() const {
  const int elements = quads + triangles;
  return elements > 0 ? double(quads) / elements : 0.;
}

MeshSummary summarize_meshes(const std::vector<SurfaceMeshReport> &reports) {
  MeshSummary s;
  double sum_sicn = 0.;
  for (const SurfaceMeshReport &r : reports) {
    ++s.surfaces;
    ++s.by_method[r.method];
    s.quads += r.quads;
    s.triangles += r.triangles;
    if (r.attempts > 1) ++s.fallbacks;
    if (r.quads + r.triangles > 0) s.min_sicn = std::min(s.min_sicn, r.min_sicn);
    sum_sicn += r.sum_sicn;
    s.seconds += r.seconds;
    s.irregular_made += r.irregular_made;
    s.irregular_finished += r.irregular_finished;
  }
  const int elements = s.quads + s.triangles;
  s.mean_sicn = elements > 0 ? sum_sicn / elements : 0.;
  return s;
}

std::string describe_counts(const MeshSummary &summary) {
  std::ostringstream out;
  out << summary.surfaces << (summary.surfaces == 1 ? " surface" : " surfaces");
  if (!summary.by_method.empty()) {
    out << " (";
    bool first = true;
    for (const auto &[method, count] : summary.by_method) {
      out << (first ? "" : ", ") << count << " " << method;
      first = false;
    }
    out << ")";
  }
  out << ", " << summary.quads << " quads, " << summary.triangles << " triangles";
  return out.str();
}

KeptTriangles describe_kept_triangles(
    const std::vector<SurfaceMeshReport> &reports,
    const std::function<std::string(const SurfaceMeshReport &report)> &reason_of) {
  std::map<int, std::string> reason_by_tag;
  for (const SurfaceMeshReport &r : reports)
    if (r.triangles > 0)
      if (std::string why = reason_of(r); !why.empty()) reason_by_tag[r.tag] = why;
  std::vector<std::pair<std::string, std::vector<int>>> groups;
  for (const auto &tag_reason : reason_by_tag) {
    // (a structured binding cannot be captured by a lambda before C++20)
    const std::string &why = tag_reason.second;
    auto g = std::find_if(groups.begin(), groups.end(),
                          [&](const auto &group) { return group.first == why; });
    if (g == groups.end()) g = groups.insert(groups.end(), {why, {}});
    g->second.push_back(tag_reason.first);
  }
  KeptTriangles kept;
  kept.surfaces = (int)reason_by_tag.size();
  std::ostringstream out;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    out << (i ? "; " : "");
    for (std::size_t j = 0; j < groups[i].second.size(); ++j)
      out << (j ? ", " : "") << groups[i].second[j];
    out << " (" << groups[i].first << ")";
  }
  kept.text = out.str();
  return kept;
}

std::string describe_tag_ranges(std::vector<int> tags)
{
  std::sort(tags.begin(), tags.end());
  tags.erase(std::unique(tags.begin(), tags.end()), tags.end());
  std::string text;
  for(std::size_t first = 0; first < tags.size();) {
    std::size_t last = first;
    while(last + 1 < tags.size() && tags[last + 1] == tags[last] + 1) last++;
    if(!text.empty()) text += ", ";
    text += std::to_string(tags[first]);
    if(last > first) text += "-" + std::to_string(tags[last]);
    first = last + 1;
  }
  return text;
}

}  // namespace quadflow
