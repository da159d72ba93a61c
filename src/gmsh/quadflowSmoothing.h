// quadflow - the Winslow smoother and the polish on meshes already made, one
// surface at a time
// SPDX-License-Identifier: GPL-2.0-or-later

#ifndef QUADFLOW_SMOOTHING_H
#define QUADFLOW_SMOOTHING_H

#include <cstddef>

#include "quadflow/method_choice.h"

class GFace;

// What the smoother did, summed over the surfaces it was given
struct QuadflowSmoothed {
  int smoothed = 0, kept = 0, patches = 0, polished = 0;
  int irregularBefore = 0, irregularAfter = 0; // interior ones
  int cornersRepaired = 0; // elements re-split for a frozen corner, kept
  double minBefore = 1., minAfter = 1., sumBefore = 0., sumAfter = 0.;
  std::size_t elements = 0;
};

// The smoother (and the polish, when asked) on one surface's mesh, kept
// only when keep_smoothing says so; the quality of the mesh it leaves
quadflow::CandidateQuality quadflowSmoothSurface(GFace *gf,
                                                 QuadflowSmoothed &total);

#endif
