// src/core/quad_valence.cpp: see include/quadflow/quad_valence.h
// SPDX-License-Identifier: GPL-2.0-or-later
#include "quadflow/quad_valence.h"

namespace quadflow {

ValenceCounts interior_valences(const MixedMesh &mesh)
{
  std::vector<int> valence(mesh.points.size(), 0);
  for(const auto &e : mesh.elements)
    for(int k = 0; k < corner_count(e); k++) valence[e[k]]++;
  ValenceCounts counts;
  for(std::size_t i = 0; i < valence.size(); i++) {
    const bool locked = i < mesh.locked.size() && mesh.locked[i];
    if(locked || valence[i] == 0) continue;
    counts.interior++;
    if(valence[i] == 3) counts.valence3++;
    else if(valence[i] == 5) counts.valence5++;
    else if(valence[i] != kRegularValence) counts.other++;
  }
  return counts;
}

}  // namespace quadflow
