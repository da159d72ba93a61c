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

}  // namespace quadflow
